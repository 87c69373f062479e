#pragma once
// The self-motion manifold of the Panda at an end-effector pose, discretised by q7: every
// joint configuration inside the joint limits that puts the TCP at p_tcp_W with the flange
// orientation R_WF, for q7 on a uniform grid over its range.
//
// Completeness: for each q7 the closed form (panda_inverse_kinematics.h) returns every
// real root of the two trigonometric equations and both shoulder branches, so the
// enumeration at a grid value is complete by construction; tests/sim/workspace/
// self_motion_test.cc checks it against a dense random-seed numeric IK search.

#include <Eigen/Core>
#include <vector>

#include "src/robot/panda_inverse_kinematics.h"
#include "src/robot/robot.h"

namespace mrms {

// End-effector pose: TCP position and flange orientation, base frame W.
struct EndEffectorPose {
  Eigen::Vector3d p_tcp_W{Eigen::Vector3d::Zero()};     // [m]
  Eigen::Matrix3d R_WF{Eigen::Matrix3d::Identity()};    // flange axes in W
};

struct SelfMotionOptions {
  // q7 grid: this many values spaced uniformly over joint 7's range, both ends included.
  // 72 gives a step of 0.082 rad on the Panda's +-2.8973 rad.
  int q7_samples{72};
  // two roots closer than this in every joint are one configuration (double roots) [rad]
  double duplicate_tol_rad{1e-9};
};

// One configuration on the manifold.
struct SelfMotionConfiguration {
  Vector7d q{Vector7d::Zero()};  // [rad], inside the joint limits
  int q7_index{0};               // grid index of q7
  int branch{0};                 // IK branch 0..7 (panda_inverse_kinematics.h)
};

// The enumerator for one Robot (Panda kinematics). Immutable, thread-safe to share.
class PandaSelfMotion {
 public:
  // Checks that the robot has the Panda's 7 hinge joints and that the DH model reproduces
  // its flange pose (MuJoCo forward kinematics) to 1e-7 m / 1e-7 rad at test postures;
  // throws InputError otherwise (e.g. another URDF) or for options out of range.
  PandaSelfMotion(const Robot& robot, const SelfMotionOptions& options = {});

  const SelfMotionOptions& options() const { return options_; }
  const PandaDh& dh() const { return dh_; }
  // q7 grid value for index i [rad].
  double q7_at(int index) const;

  // Flange pose for an end-effector pose (TCP offset of the robot's options).
  Eigen::Isometry3d flange_pose_W(const EndEffectorPose& pose) const;

  // All configurations at the pose, ordered by q7 index then branch. Empty if unreachable.
  std::vector<SelfMotionConfiguration> enumerate(const EndEffectorPose& pose) const;

  // Solutions at one given q7 (not necessarily on the grid), within limits, deduplicated.
  std::vector<SelfMotionConfiguration> solve_at_q7(const EndEffectorPose& pose, double q7_rad) const;

  // Limit-respecting representative of q (joints shifted by 2 pi into their range);
  // false if some joint has none.
  bool fit_to_limits(Vector7d* q) const;

  const Vector7d& lower_rad() const { return lower_; }
  const Vector7d& upper_rad() const { return upper_; }

 private:
  SelfMotionOptions options_;
  PandaDh dh_;
  Eigen::Vector3d tcp_offset_F_;
  Vector7d lower_, upper_;
};

// End-effector pose of posture q by the robot's own forward kinematics (sets the posture).
EndEffectorPose end_effector_pose(RobotKinematics& kin, const Eigen::VectorXd& q);

}  // namespace mrms
