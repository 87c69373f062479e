#pragma once
// Joint-impedance controller with gravity compensation and feed-forward, like the Panda's
// internal joint impedance (libfranka setJointImpedance):
//
//   tau = K (q_d - q) + D (qd_d - qd) + [M(q) qdd_d + c(q, qd) + g(q)]
//
// K from libfranka's examples_common.cpp setDefaultBehavior; D_i =
// 2 zeta sqrt(K_i M_ii(q_contact)) (per-joint critical damping at zeta = 1 on the diagonal
// inertia at the contact posture: the libfranka default damping is not published). The
// feed-forward uses the simulated robot's own dynamics (a perfect model).
//
// Elastic joints (rotor dofs given): the controller acts on the motor side. It feeds back
// the rotor angle theta and velocity (collocated, so passive for any K_joint) and shifts
// the rotor reference by the spring deflection the feed-forward torque needs:
//
//   theta_d = q_d + tau_ff / K_joint,   tau_ff = [M qdd_d + c + g]_link
//   tau_m   = K (theta_d - theta) + D (qd_d - theta_dot) + tau_ff + J_m qdd_d
//
// so that at rest the link sits at q_d, and for K_joint -> inf (theta = q) it is the rigid
// law above on a robot with armature J_m.

#include <Eigen/Core>
#include <mujoco/mujoco.h>
#include <vector>

#include "sim/collide/approach_trajectory.h"
#include "sim/collide/experiment_config.h"
#include "src/robot/robot.h"

namespace mrms::collide {

struct JointImpedanceParams {
  Eigen::VectorXd K_Nm_per_rad;  // n
  Eigen::VectorXd D_Nms_per_rad; // n
  Eigen::VectorXd tau_max_Nm;    // n; <= 0 or empty: no clamping
  bool feedforward{true};
  // elastic joints: empty for rigid joints (link dofs 0..n-1 are fed back and actuated)
  std::vector<int> rotor_dof, rotor_qpos;      // n each
  Eigen::VectorXd joint_stiffness_Nm_per_rad;  // n
  Eigen::VectorXd rotor_inertia_kgm2;          // n
};

// The rigid law of a controller config (experiment_config.h `controller`): K from it,
// D_i = 2 zeta sqrt(K_i M_ii) on the robot's inertia M (n x n) at the posture the caller
// chose, torques clamped at the robot file's effort limits when clamp_torque. Throws
// InputError unless the config has one stiffness per joint.
JointImpedanceParams rigid_impedance_params(const ControllerConfig& c, const Robot& robot, const Eigen::MatrixXd& M);

class JointImpedance {
 public:
  explicit JointImpedance(JointImpedanceParams p) : p_(std::move(p)), vec_(0) {}
  // Computes the commanded torques (n) into tau_Nm. Needs qM and qfrc_bias current (after
  // mj_step1). Returns true when a torque had to be clamped.
  bool compute(const mjModel* m, const mjData* d, const JointReference& ref, Eigen::VectorXd* tau_Nm);
  // Writes commanded torques into d->qfrc_applied of the actuated dofs (links or rotors).
  void write(mjData* d, const Eigen::VectorXd& tau_Nm) const;
  // compute + write.
  bool apply(const mjModel* m, mjData* d, const JointReference& ref);
  bool elastic() const { return !p_.rotor_dof.empty(); }
  const JointImpedanceParams& params() const { return p_; }

 private:
  JointImpedanceParams p_;
  std::vector<mjtNum> vec_, res_;
  Eigen::VectorXd tau_;
};

}  // namespace mrms::collide
