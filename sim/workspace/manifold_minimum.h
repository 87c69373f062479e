#pragma once
// Exact minima of the MRM, the GIM and the mean collision force (16) over the self-motion
// manifold of one end-effector pose, joint limits included.
//
// Method: the manifold is a list of q7 intervals per IK branch (PandaSelfMotion::
// intervals, ends refined to round-off). On each interval the metrics are evaluated at its
// two ends and at the q7 grid values inside it (at least one inner point); every sample
// that is a discrete local minimum of a metric brackets a local minimum, which Brent's
// minimiser (src/metrics/brent.h) refines inside the two adjacent cells. The manifold's
// minimum is the smallest of these refined minima and of all interval ends, so a minimum
// on a joint limit (an interval end) is found exactly, and a smooth interior one to
// round-off in the metric (Brent stops at sqrt(eps) relative in q7; the metric's error is
// quadratic in that). Maxima are the largest sampled value (not refined).
//
// The 5-D task (TCP position and tool axis fixed, rotation about the tool free) adds the
// tool yaw as an outer variable: the inner minimum above on a yaw grid of kTaskYawSamples
// over the full turn, each metric's discrete local minima over the (periodic) grid refined
// by Brent in yaw.

#include <vector>

#include "sim/workspace/cube_config.h"
#include "src/robot/robot.h"
#include "src/robot/self_motion.h"

namespace mrms::workspace {

// Yaw grid of the 5-D task: 24 values, 15 degrees apart.
inline constexpr int kTaskYawSamples = 24;

// One configuration with its metrics.
struct ManifoldPoint {
  Vector7d q{Vector7d::Zero()};  // [rad]
  int branch{-1};                // IK branch, -1 if none was found
  double mrm_kg{0.0}, gim_kg32{0.0}, force_N{0.0};
};

struct ManifoldMinima {
  std::vector<SelfMotionInterval> intervals;  // fixed yaw only (empty for the 5-D task)
  int samples{0};             // configurations evaluated for the bracketing (ends + grid)
  int singular{0};            // of which translationally singular (skipped)
  ManifoldPoint mrm_min, gim_min, force_min;  // each metric's minimiser (branch -1: none)
  double mrm_max_kg{0.0}, force_max_N{0.0};   // largest sampled values
  double pose_error_max_m{0.0}, pose_error_max_rad{0.0};  // worst evaluated posture vs. the pose (MuJoCo FK)
  // options.local_minima (fixed yaw only): every local minimum of the MRM on the manifold -
  // each refined bracket and each interval end lower than its neighbours - with the index of
  // its interval in `intervals` (what the motion planner's database strategy follows along a
  // path: sim/motion/database_attractor.h)
  std::vector<ManifoldPoint> mrm_local_minima;
  std::vector<int> mrm_local_minimum_interval;
};

// Settings: the metrics' body model and the bracketing grid (self_motion's q7 grid).
struct ManifoldMinimaOptions {
  StruckBody body;
  double velocity_mps{1.0};
  double force_rel_tol{1e-8};
  // false: the mean collision force is not evaluated (force_min stays branch -1, force_max_N
  // 0): for callers of the MRM alone, since the force's quadrature is most of the cost
  bool force{true};
  // true: also list every local MRM minimum (ManifoldMinima::mrm_local_minima)
  bool local_minima{false};
};

// Minima at a full pose (TCP position and flange orientation).
ManifoldMinima manifold_minima(RobotKinematics& kin, const PandaSelfMotion& self_motion, const EndEffectorPose& pose,
                               const PointOfInterest& poi, const ManifoldMinimaOptions& options);

// Minima of the 5-D task: TCP at p_tcp_W, flange z along -z0, yaw free.
ManifoldMinima manifold_minima_tool_axis(RobotKinematics& kin, const PandaSelfMotion& self_motion,
                                         const Eigen::Vector3d& p_tcp_W, const PointOfInterest& poi,
                                         const ManifoldMinimaOptions& options);

}  // namespace mrms::workspace
