#pragma once
// A motion task as data (experiments/motions/*.yaml): the TCP path as waypoints, the
// body regions at risk, the points of interest checked, the human's speed, the robot's
// joint limits with their sources, and the planner's settings. Loading is strict (unknown
// and duplicate keys refused, every value range-checked, each message naming the key path);
// what needs the robot (joint names, reachability) is checked by the planner before it
// plans (motion_planner.h).
//
// File layout (every key but `waypoints` and `limits` optional, defaults below):
//   name: pick_and_place                  # 1..64 of [A-Za-z0-9_.-] (names result files)
//   description: text
//   limits: panda_limits.yaml             # a file beside the task, or the mapping itself
//   orientation: fixed | tool_axis        # default fixed
//   blend_m: 0.03                         # default corner blend (per waypoint: blend_m)
//   waypoints:
//     - {position_m: [x, y, z], tool_down_yaw_rad: 0.785}   # fixed: flange Rx(pi) Rz(yaw)
//     - {position_m: [x, y, z], rpy_rad: [r, p, y]}         # fixed: flange Rz(y) Ry(p) Rx(r)
//     - {position_m: [x, y, z], tool_axis: [x, y, z]}       # tool_axis: flange z along it
//     - {position_m: [x, y, z]}            # orientation as the waypoint before
//   regions: all | KEY | [KEY, ...]        # default all
//   points: [tcp, "panda_link4:0,0,0.05"]  # default [tcp]; the first one's MRM is minimised
//   mass: directional | mrm | max          # default directional
//   human_speed_mps: 0.0                   # default 0
//   samples: 1000                          # path grid points, default 1000
//   start_posture: [q1, ..., qn]           # default: the IK solution nearest the ready posture
//   redundancy: {...}                      # RedundancyOptions (redundancy.h), all optional
//
// Limits (`limits:` file or mapping): `joints: [NAME, ...]` (the robot's joints in its
// order), `position_rad: {lower: [...], upper: [...], source: TEXT}`, `velocity_rad_s:
// {values: [...], source: TEXT}`, `acceleration_rad_s2: {values: [...], source: TEXT}`.
// Effort limits are the robot file's (URDF <limit effort>), used by the executing
// controller's torque clamp. The planner refuses limits wider than the robot file's.
//
// Ranges, and why: positions each |x| <= 2 m (the Panda reaches 0.855 m; beyond 2 m no
// cobot reaches); blend_m [0, 0.5] m; human_speed_mps [0, 2] m/s (ISO/TS 15066's walking
// speed is 1.6 m/s, Annex A uses it for the body's approach); samples [10, 100000] (below
// 10 the finite differences of the path mean nothing; 100000 is 4 um on a 0.4 m path);
// velocities (0, 100] rad/s, accelerations (0, 1e4] rad/s^2 (above any arm's drives: a unit
// error, e.g. deg/s).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "src/metrics/iso15066.h"

namespace mrms::motion {

// How the tool's orientation is held along the path.
enum class OrientationMode {
  kFixed,     // the full flange orientation at each waypoint (1-D self-motion on a 7-joint arm)
  kToolAxis,  // the flange z axis only, the rotation about it free (2-D self-motion)
};
const char* to_string(OrientationMode m);

struct Waypoint {
  Eigen::Vector3d p_tcp_W{Eigen::Vector3d::Zero()};    // [m], base frame
  Eigen::Matrix3d R_WF{Eigen::Matrix3d::Identity()};   // kFixed: flange axes in W
  Eigen::Vector3d tool_axis_W{0.0, 0.0, -1.0};         // kToolAxis: flange z in W (unit)
  double blend_m{0.0};  // corner blend: the arc starts and ends this far from the waypoint [m]
};

// The robot mass the speed limit is computed with, at every point of interest.
enum class MassMode {
  kDirectional,  // m_u along the point's velocity (the default; ISO/TS 15066's reflected mass)
  kMrm,          // the MRM: direction-free (the paper's proposal; can be below m_u)
  kMax,          // the largest principal mass: the worst direction
};
const char* to_string(MassMode m);
// "directional", "mrm" or "max"; InputError naming `what` otherwise.
MassMode parse_mass_mode(const std::string& text, const std::string& what);

// Joint limits with their sources (one entry per joint, in the robot's order).
struct JointLimits {
  std::vector<std::string> joints;
  Eigen::VectorXd lower_rad, upper_rad, velocity_rad_s, acceleration_rad_s2;
  std::string position_source, velocity_source, acceleration_source;
  std::string file;  // where they were read ("" when inline)
};

// Gains and tolerances of the three redundancy strategies (redundancy.h), all per metre of
// TCP path (the resolution is geometric: time comes later, from the speed scaling).
struct RedundancyOptions {
  // local: null-space descent dq/ds = -k N dMRM/dq [rad^2 / (kg m)]; near a minimum of
  // curvature ~2 kg/rad^2 this closes the gap to the moving minimum over ~1/(k 2) = 2.5 cm
  double local_gain{20.0};
  // database: attraction dq/ds = -k N (q - q*(s)) [1/m]: the lag behind a moving
  // minimum is its rate dq*/ds over k, ~2 cm at k = 50
  double database_gain_per_m{50.0};
  // exact minima at knots this far apart along the path, interpolated between [m]
  double database_knot_spacing_m{0.04};
  // the attractor leaves the minimum it follows for a lower one of the same component only
  // when that is lower by this fraction of the MRM (database_attractor.h)
  double database_switch_fraction{0.02};
  // joint-limit avoidance, the same for all strategies: within this of a limit a joint is
  // pushed back through the null space, linearly harder to limit_gain at the limit
  double limit_margin_rad{0.15};
  double limit_gain_per_m{10.0};  // [rad/m]
  // no strategy's null-space rate exceeds this [rad/m] (a far-off attractor or a steep
  // gradient would otherwise demand joint speeds the time scaling then has to pay for)
  double max_null_rate_rad_per_m{4.0};
};

struct MotionTask {
  std::string name;
  std::string description;
  std::string source;  // the file it came from
  OrientationMode orientation{OrientationMode::kFixed};
  std::vector<Waypoint> waypoints;  // at least 2
  std::vector<const BodyRegion*> regions;  // transient contact permitted in each
  std::string regions_spec{"all"};         // as written: "all", a key or keys joined by ","
  std::vector<std::string> points{"tcp"};  // Robot::point specs
  MassMode mass{MassMode::kDirectional};
  double human_speed_mps{0.0};
  int samples{1000};
  std::optional<Eigen::VectorXd> start_posture;
  JointLimits limits;
  RedundancyOptions redundancy;
};

// Reads a task file. Throws InputError naming the file and key.
MotionTask load_motion_task(const std::string& path);
// The same from YAML text; `source` names it in messages and resolves a limits file name.
MotionTask parse_motion_task(const std::string& yaml_text, const std::string& source);

// The regions of a spec: "all" (every region where ISO/TS 15066 permits transient contact),
// one key, or keys separated by commas. Skull/forehead and face are refused with the
// reason (no transient contact is permitted there: no speed is safe). InputError naming
// `what` (e.g. "--region", "FILE: regions").
std::vector<const BodyRegion*> parse_region_set(const std::string& spec, const std::string& what);

}  // namespace mrms::motion
