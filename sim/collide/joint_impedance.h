#pragma once
// Joint-impedance controller with gravity compensation and feed-forward, like the Panda's
// internal joint impedance (libfranka setJointImpedance):
//
//   tau = K (q_d - q) + D (qd_d - qd) + [M(q) qdd_d + c(q, qd) + g(q)]
//
// K from libfranka's examples_common.cpp setDefaultBehavior (panda-facts.md d); D_i =
// 2 zeta sqrt(K_i M_ii(q_contact)) (per-joint critical damping at zeta = 1 on the diagonal
// inertia at the contact posture: the libfranka default damping is not published). The
// feed-forward uses the simulated robot's own dynamics (a perfect model).

#include <Eigen/Core>
#include <mujoco/mujoco.h>
#include <vector>

#include "sim/collide/approach_trajectory.h"

namespace mrms::collide {

struct JointImpedanceParams {
  Eigen::VectorXd K_Nm_per_rad;  // n
  Eigen::VectorXd D_Nms_per_rad; // n
  Eigen::VectorXd tau_max_Nm;    // n; <= 0 or empty: no clamping
  bool feedforward{true};
};

class JointImpedance {
 public:
  explicit JointImpedance(JointImpedanceParams p) : p_(std::move(p)), vec_(0) {}
  // Writes the robot torques (dofs 0..n-1) into d->qfrc_applied. Needs qM and qfrc_bias
  // current (after mj_step1). Returns true when a torque had to be clamped.
  bool apply(const mjModel* m, mjData* d, const JointReference& ref);
  const JointImpedanceParams& params() const { return p_; }

 private:
  JointImpedanceParams p_;
  std::vector<mjtNum> vec_, res_;
};

}  // namespace mrms::collide
