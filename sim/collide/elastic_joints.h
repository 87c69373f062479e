#pragma once
// The springs of elastic joints (harmonic drive + torque sensor): joint i couples its link
// dof q_i and its rotor dof theta_i with
//
//   tau_s = K_i (theta_i - q_i) + D_i (theta_dot_i - q_dot_i),
//
// applied +tau_s to the link and -tau_s to the rotor through qfrc_applied (explicitly: the
// caller keeps omega dt small, omega = sqrt(K (1/J_m + 1/J_link))). A single joint of link
// inertia J_l and rotor inertia J_m oscillates at sqrt(K (1/J_m + 1/J_l)) and deflects by
// tau / K under a static torque tau (tests/sim/collide/elastic_joints_test.cc).

#include <Eigen/Core>
#include <mujoco/mujoco.h>
#include <vector>

namespace mrms::collide {

struct ElasticJoints {
  std::vector<int> link_dof, link_qpos, rotor_dof, rotor_qpos;  // one per joint
  Eigen::VectorXd stiffness_Nm_per_rad, damping_Nms_per_rad;   // one per joint

  // Sets qfrc_applied of each link dof to +tau_s and subtracts tau_s from its rotor dof
  // (which holds the motor torque already). Returns max |theta - q| [rad].
  double apply(mjData* d) const;
};

}  // namespace mrms::collide
