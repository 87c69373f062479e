#pragma once
// MRM posture optimisation in the null space: for a fixed end-effector pose (TCP position
// and flange orientation), descend the MRM (optionally minus a multiple of the coupled
// manipulability (15)) along the self-motion, with the analytic gradient dMRM/dq
// (mrm_gradient.h), inside the joint limits.
//
// Method: projected gradient with an active set. At q the task Jacobian J (6 x 7: TCP
// translation, flange rotation) and the free joints (not at a limit that the descent would
// push through) give the direction d = -(I - J_f^+ J_f) g on the free joints; a step
// along d (at most max_step_rad per joint, halved until the objective decreases) is
// followed by Newton corrections back onto the pose, with the joints clamped to their
// limits.

#include <Eigen/Core>
#include <vector>

#include "sim/workspace/cube_results.h"
#include "src/robot/robot.h"
#include "src/robot/self_motion.h"

namespace mrms::workspace {

struct PostureOptimiserOptions {
  // objective = MRM - manipulability_weight * coupled manipulability (15) [kg per unit of
  // (15)]; 0 minimises the MRM alone. The (15) term's gradient is by central differences.
  double manipulability_weight{0.0};
  int max_iterations{500};
  double max_step_rad{0.05};      // largest joint change of one step
  double min_step_rad{1e-7};      // converged when no step this large decreases the objective
  double objective_tol_kg{1e-10}; // converged when a step improves less than this
  int newton_iterations{30};      // pose corrections per step
  double pose_tol_m{1e-10};       // pose held to this [m] ...
  double pose_tol_rad{1e-10};     // ... and this [rad]
};

enum class OptimiserStatus {
  kConverged,       // no descent step found (local minimum on the manifold or at a limit)
  kIterationLimit,  // max_iterations reached
  kLostPose,        // a Newton correction failed at the start (pose unreachable from the seed)
};
const char* to_string(OptimiserStatus status);

struct OptimiserResult {
  OptimiserStatus status{OptimiserStatus::kConverged};
  Vector7d q_start{Vector7d::Zero()}, q{Vector7d::Zero()};  // [rad]
  double mrm_start_kg{0}, mrm_kg{0};
  double objective_start{0}, objective{0};
  int iterations{0};
  PoseError pose_error;  // final posture vs. the target pose (robot forward kinematics)
};

class PostureOptimiser {
 public:
  PostureOptimiser(const Robot& robot, const PointOfInterest& poi, const PostureOptimiserOptions& options = {});

  // Local descent from q_start, holding the pose of q_start.
  OptimiserResult from_posture(RobotKinematics& kin, const Vector7d& q_start) const;

  // Local descent from q_start, holding the given pose (q_start is first moved onto it).
  OptimiserResult descend(RobotKinematics& kin, const Vector7d& q_start, const EndEffectorPose& pose) const;

  // Best of descents from seeds: the exact MRM minimum of the self-motion manifold
  // (manifold_minimum.h), the objective-minimal q7 grid sample (differs from it with a
  // manipulability weight), and the nearest database entry of the same orientation (if a
  // database is given). status kLostPose with q zero if the pose is unreachable.
  OptimiserResult for_pose(RobotKinematics& kin, const PandaSelfMotion& self_motion, const EndEffectorPose& pose,
                           const std::vector<MinimaEntry>* database) const;

  // Objective at q (sets the posture).
  double objective(RobotKinematics& kin, const Vector7d& q, double* mrm_kg = nullptr) const;

 private:
  // Newton (minimum-norm) corrections onto the pose; false if not within tolerance.
  bool project_to_pose(RobotKinematics& kin, const EndEffectorPose& pose, Vector7d* q) const;
  Vector7d clamp(const Vector7d& q) const;

  const Robot* robot_;
  PointOfInterest poi_, tcp_;
  PostureOptimiserOptions options_;
  Vector7d lower_, upper_;
};

}  // namespace mrms::workspace
