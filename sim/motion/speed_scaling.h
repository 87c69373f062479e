#pragma once
// The Safe Motion Unit's speed scaling of a resolved joint path (redundancy.h): the
// time-optimal s(t) (src/metrics/path_parametrisation.h, TOPP-RA) under
//   - the ISO/TS 15066 transient speed limit of every point of interest p and body region r:
//       |dp/ds| sdot + v_human <= f v_max,r(m_p),  v_max = 2 F_qs / sqrt(mu k_H),
//     with the robot mass m_p of the mass mode (motion_task.h: m_u along the point's
//     direction of motion dp/ds, the MRM, or the largest principal mass) and f =
//     kSpeedLimitFraction; a first-order bound sdot^2 <= ((f v_max - v_human) / |dp/ds|)^2,
//     since the direction of motion of a point is fixed by the path, not by its speed;
//   - each joint's velocity limit (first order: |q'_j| sdot <= qd_max,j) and acceleration
//     limit (second order: |q'_j sddot + q''_j sdot^2| <= qdd_max,j).
// Each rest-to-rest stretch of the path is scaled on its own and the times are joined. Not a
// global slow-down factor: the speed follows the tightest limit at every sample.
//
// Frames: W the robot base. Units: m, s, kg, rad.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/motion/motion_task.h"
#include "sim/motion/redundancy.h"
#include "src/metrics/iso15066.h"
#include "src/robot/robot.h"

namespace mrms::motion {

// The speed limits are planned to this fraction of v_max. Why: the joint trajectory file
// is checked by finite differences of its samples (`mrm --trajectory`), which differ from
// the planned joint velocities by O(h^2) (~1e-6 relative at the default 1000 samples,
// measured in motion_planner_test); 0.1 % keeps every such check clear of the limit, and
// costs 0.1 % of cycle time.
inline constexpr double kSpeedLimitFraction = 0.999;

struct SpeedLimitSettings {
  std::vector<PointOfInterest> points;  // the first is the MRM strategies' point
  std::vector<const BodyRegion*> regions;
  MassMode mass{MassMode::kDirectional};
  double human_speed_mps{0.0};
  Eigen::VectorXd velocity_rad_s, acceleration_rad_s2;  // per joint
};

// What limits the motion at a sample.
enum class LimitKind {
  kNone,               // nothing binds (e.g. a plateau between two ramps)
  kRest,               // a start or stop of a stretch
  kSpeed,              // the ISO/TS 15066 speed limit of a point (point, region)
  kJointVelocity,      // joint `index`
  kJointAcceleration,  // joint `index` (accelerating or braking)
};
const char* to_string(LimitKind k);

struct SampleBinding {
  LimitKind kind{LimitKind::kNone};
  int index{-1};   // kSpeed: the point; joint kinds: the joint
  int region{-1};  // kSpeed: index into the settings' regions
};
// "speed tcp (Lower legs)", "joint velocity panda_joint4", "rest", ... for files and plots.
std::string binding_label(const SampleBinding& b, const SpeedLimitSettings& set, const Robot& robot,
                          const std::vector<std::string>& point_labels);

// One point of interest along the timed motion, per sample.
struct PointTrack {
  std::vector<double> speed_mps;    // |v| planned
  std::vector<double> mass_kg;      // the mass mode's robot mass (NaN where the point does not move)
  std::vector<double> m_u_kg;       // reflected mass along the direction of motion (NaN: not moving)
  std::vector<double> mrm_kg;       // MRM at the point (+inf where singular)
  std::vector<double> max_mass_kg;  // largest principal mass
  std::vector<double> limit_mps;    // strictest region's v_max with mass_kg, minus v_human (inf: not moving)
  std::vector<std::vector<double>> region_limit_mps;  // [region][sample]: v_max,r (inf: not moving)
};

// The phase plane of one stretch: the path speed sdot against s with each limit curve.
struct PhasePlane {
  std::vector<double> s_m, sd;                 // the solution
  std::vector<double> speed_limit;             // sdot bound of the points' speed limits
  std::vector<double> joint_velocity_limit;    // of the joint velocity limits
  std::vector<double> acceleration_limit;      // the joint accelerations' limit curve (MVC)
  std::vector<double> controllable;            // upper end of the controllable set (sqrt K_hi)
};

struct TimedMotion {
  bool feasible{false};
  std::string message;  // !feasible: why, where
  // per sample (a stop between stretches once)
  std::vector<double> s_m, t_s, sd, sdd;
  Eigen::MatrixXd q, qd, qdd;  // n x samples
  Eigen::MatrixXd dq_ds, d2q_ds2;  // the path's derivatives at the samples (a stop: the stretch before's)
  std::vector<PointTrack> points;
  std::vector<SampleBinding> binding;
  std::vector<PhasePlane> phase;  // per stretch
  double cycle_time_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
};

// The commanded state at time t (clamped to [0, cycle time]; at rest from its end on): s(t) with the constant path
// acceleration of the step holding t, q(s) by cubic Hermite interpolation of the samples'
// q and dq/ds, d2q/ds2 linearly; qd = q' sdot, qdd = q' sddot + q'' sdot^2.
struct MotionState {
  double t_s{0.0}, s_m{0.0}, sd{0.0}, sdd{0.0};
  Eigen::VectorXd q, qd, qdd;
};
MotionState motion_state_at(const TimedMotion& m, double t);

// Scales a complete resolved path. Infeasibility (e.g. the human's speed alone at the limit)
// is a status with the message naming the path coordinate.
TimedMotion scale_speed(RobotKinematics& kin, const ResolvedPath& path, const TcpPath& tcp_path,
                        const SpeedLimitSettings& settings);

}  // namespace mrms::motion
