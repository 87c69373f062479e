#pragma once
// The self-motion manifold of the Panda at an end-effector pose: every joint configuration
// inside the joint limits that puts the TCP at p_tcp_W with the flange orientation R_WF.
// With q7 as the parameter, each of the 8 IK branches (panda_inverse_kinematics.h) is a
// continuous curve q(q7) wherever it exists, so the manifold is a union of q7 intervals,
// one list per branch (intervals()), and a uniform q7 grid samples it (enumerate()).
//
// Interval ends: a branch leaves the manifold where one of its functions
//   f(q7) = min(existence margin of its trigonometric equations, joint margins q1..q6)
// (each joint's margin is its signed angular distance to the nearest limit, on the circle,
// so it has no jump where atan2 wraps) changes sign, or at the q7 range ends. f is sampled
// on a fine q7 grid; each sign change is refined by Brent's zero finder to round-off (the
// end returned lies on the feasible side). A piece narrower than the grid step shows up as
// a sample that is a discrete local maximum of f below 0; a gap as a discrete local
// minimum above 0 of one constraint (not necessarily the active one at the samples);
// where such an extremum is within 4 neighbour differences of 0, Brent's minimiser finds
// it inside the two adjacent cells and adds it as a sample. This is complete for
// constraints with at most one extremum per grid cell (what it leaves on the cube:
// sim/workspace/README.md); the tests
// compare against a q7-free random-restart IK (tests/sim/workspace/manifold_minimum_test.cc).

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
  // intervals(): the feasibility grid has (q7_samples - 1) * this + 1 values (72 -> step
  // 0.041 rad); it only costs closed-form IK, no metrics. 2 halves the spacing at which
  // two extrema of the feasibility function could share a cell and hide a piece; on the
  // 9 x 9 x 9 cube 1, 2 and 4 give the same intervals (README)
  int interval_refinement{2};
};

// How an interval of the manifold ends.
enum class IntervalEnd {
  kQ7Limit,     // q7's own range ends
  kJointLimit,  // joint `joint` (0-based, 0..5) reaches a limit
  kBranchEnd,   // the branch's roots merge with a neighbour branch's (discriminant 0)
};
const char* to_string(IntervalEnd end);

// One q7 interval on which an IK branch exists and respects every joint limit.
struct SelfMotionInterval {
  int branch{0};                        // IK branch 0..7
  double q7_lo_rad{0.0}, q7_hi_rad{0.0};  // closed interval [rad], lo <= hi
  IntervalEnd lo_end{IntervalEnd::kQ7Limit}, hi_end{IntervalEnd::kQ7Limit};
  int lo_joint{-1}, hi_joint{-1};       // joint at its limit for kJointLimit ends, else -1
  Vector7d q_lo{Vector7d::Zero()}, q_hi{Vector7d::Zero()};  // end postures, inside the limits
};

// One configuration on the manifold.
struct SelfMotionConfiguration {
  Vector7d q{Vector7d::Zero()};  // [rad], inside the joint limits
  int q7_index{0};               // grid index of q7 (-1: an interval end, not on the grid)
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

  // The manifold as intervals, ordered by branch then q7. Empty if unreachable.
  std::vector<SelfMotionInterval> intervals(const EndEffectorPose& pose) const;

  // The intervals sampled: per interval its lower end, the q7 grid values inside, its
  // upper end (ordered by branch, then q7).
  std::vector<SelfMotionConfiguration> sample_intervals(const EndEffectorPose& pose) const;

  // Feasibility function f of the header comment for one branch at q7 (>= 0: the branch
  // exists and is inside the limits there). Fills *q (fitted to the limits) if f >= 0.
  double branch_feasibility(const Eigen::Isometry3d& T_WF, int branch, double q7_rad, Vector7d* q = nullptr) const;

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
