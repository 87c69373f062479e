#pragma once
// The check a planner runs before executing a motion: along a sampled joint trajectory,
// per sample the MRM at a point, the point's velocity (joint velocities by finite
// differences of the samples), the reflected mass along that velocity, and the ISO/TS
// 15066 transient speed limit v_max = F_max / sqrt(mu k) of body regions with it
// (src/metrics/iso15066.h); a sample violates a region's limit when the point is faster.
//
// Frames: W the robot base. Units: s, rad (or m), m/s, kg.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/metrics/iso15066.h"
#include "src/robot/robot.h"

namespace mrms {

// The times a trajectory may have: |t| <= 1e9 s (31 years; beyond it the finite differences
// overflow: 1e300 s), and steps of at least 1e-9 s and 1e-9 of the span (a 1 kHz
// controller's 1 ms is far above both; smaller steps are rounding, and 1e-200 s steps
// would make the velocities infinite).
inline constexpr double kMaxTrajectoryTimeS = 1e9;
inline constexpr double kMinTrajectoryStepS = 1e-9;
inline constexpr double kMinTrajectoryStepRel = 1e-9;

// Samples of a joint trajectory: times strictly increasing, q one column per sample.
struct JointTrajectory {
  std::vector<double> t_s;
  Eigen::MatrixXd q;  // dof x samples [rad] or [m]
};

// Per region: the limit per sample and where it is exceeded.
struct RegionTrack {
  const BodyRegion* region{nullptr};
  std::vector<double> limit_mps;  // per sample; 0 where no transient contact is permitted
  std::vector<char> violation;    // per sample: speed > limit
  int violations{0};
  double first_violation_t_s{0.0};  // valid when violations > 0
  double worst_ratio{0.0};          // max over samples of speed / limit (inf where the limit is 0 and the point moves)
};

struct TrajectoryCheck {
  std::vector<double> t_s;
  std::vector<double> mrm_kg;          // +inf at a singular posture
  std::vector<double> speed_mps;       // |v| of the point
  std::vector<double> m_v_kg;          // reflected mass along v; NaN where the point is at rest
  std::vector<RegionTrack> regions;
  int singular_samples{0};
};

// Joint velocities [rad/s] by finite differences on the (possibly uneven) samples:
// second-order central differences inside, first-order one-sided at the two ends (exact for
// motions linear in t, and for quadratics inside). dof x samples; needs >= 2 samples.
Eigen::MatrixXd joint_velocities(const JointTrajectory& traj);

// Evaluates the trajectory at the point for the regions. Throws InputError for fewer than
// 2 samples, times not finite, outside +-kMaxTrajectoryTimeS or not strictly increasing,
// a step below the minimum above, a row count other than dof(), a posture
// Robot::check_posture rejects, or a sample whose speed is not finite (naming the sample).
TrajectoryCheck check_trajectory(const Robot& robot, const PointOfInterest& poi, const JointTrajectory& traj,
                                 const std::vector<const BodyRegion*>& regions, bool allow_outside_limits = false);

}  // namespace mrms
