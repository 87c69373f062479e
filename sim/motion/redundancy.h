#pragma once
// Redundancy resolution along a TCP path (tcp_path.h): the joint path q(s), continuous and
// inside the joint limits, by three strategies that differ only in their null-space term.
//
// Every strategy integrates the same differential IK on the path grid s_0 < ... < s_N:
//   q_k+1 = q_k + (s_k+1 - s_k) [J^+ xi'(s_k) + N z(q_k, s_k)],   N = I - J^+ J,
// then Newton steps q <- q + J^+ e onto the pose of s_k+1 (to 1e-12 m / rad). J is the task
// Jacobian (6 x n: TCP velocity and flange angular velocity; tool-axis tasks 5 x n: the
// angular velocity across the tool axis), J^+ = J^T (J J^T)^-1, xi' the task's rate per
// metre of path. Numerical continuation cannot jump between IK branches; a step that would
// (a joint moving more than max_joint_step_rad in one sample), the task Jacobian losing rank
// (sigma_min < kSingularSigma) or a joint reaching its limit stops the resolution there,
// with a message naming the path coordinate and the waypoints around it.
//
// The null-space term z [rad/m], capped at max_null_rate_rad_per_m (RedundancyOptions in
// motion_task.h), is
//   baseline:  z = z_lim: the minimum-joint-velocity resolution (what a planner on J^+ does)
//   local:     z = -k_local dMRM/dq + z_lim, dMRM/dq analytic (src/robot/mrm_gradient.h) at
//              the task's first point of interest
//   database:  z = -k_db (q - q*(s)) + z_lim, q*(s) the exact MRM minimum of the self-motion
//              manifold at the path's own poses (database_attractor.h)
// and z_lim, the same in all three, pushes a joint back from a limit when it is within
// limit_margin_rad of it, linearly up to limit_gain_per_m at the limit.
//
// Start postures (each strategy starts at rest at its own posture on the first waypoint's
// manifold; moving there is not part of the task): baseline the task's start_posture or the
// Panda's closed-form IK solution nearest its ready posture; local that posture descended
// along the self-motion to a local MRM minimum (sim/workspace/posture_optimiser.h); database
// the exact MRM minimum at the first waypoint.
//
// Derivatives of the joint path (for the time scaling) are finite differences of the
// samples on each rest-to-rest stretch (second order, one-sided at its ends), i.e. of the
// path the robot is commanded, not of the ODE's right-hand side.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/motion/motion_task.h"
#include "sim/motion/tcp_path.h"
#include "src/robot/robot.h"

namespace mrms::motion {

class DatabaseAttractor;

enum class Strategy { kBaseline, kLocal, kDatabase };
const char* to_string(Strategy s);
inline constexpr Strategy kAllStrategies[] = {Strategy::kBaseline, Strategy::kLocal, Strategy::kDatabase};

// Smallest singular value of the task Jacobian (J J^T's root) at which the path counts as
// singular [m/rad, mixed with rad/rad]: at 1e-3 a 1 mm/s TCP component needs 1 rad/s.
inline constexpr double kSingularSigma = 1e-3;
// A joint moving more than this in one sample is a jump (a branch switch), not a path [rad].
inline constexpr double kMaxJointStep_rad = 0.05;

// The grid of a path: N+1 values of s, rest-to-rest stretches between the path's stops,
// uniform inside each (stretch j has max(8, its share of samples - 1) steps).
struct PathGrid {
  std::vector<double> s;
  std::vector<int> stretch_begin;  // index of each stretch's first point, then N (the last point)
  int stretches() const { return static_cast<int>(stretch_begin.size()) - 1; }
};
PathGrid make_path_grid(const TcpPath& path, int samples);

// Derivatives of one stretch's joint path (columns begin..end of ResolvedPath::q).
struct StretchDerivatives {
  int begin{0}, end{0};    // inclusive sample indices
  Eigen::MatrixXd dq_ds;   // n x (end - begin + 1) [rad/m]
  Eigen::MatrixXd d2q_ds2; // [rad/m^2]
};

struct ResolvedPath {
  Strategy strategy{Strategy::kBaseline};
  bool complete{false};
  int stop_index{-1};            // !complete: the last sample reached
  std::string stop_message;      // !complete: why it stopped, where
  std::vector<double> s;         // the grid (the samples reached)
  Eigen::MatrixXd q;             // n x samples [rad]
  std::vector<StretchDerivatives> stretches;  // complete only
  Eigen::VectorXd q_start;
  double max_pose_error_m{0.0}, max_pose_error_rad{0.0};  // of every sample, robot FK
  double min_sigma{0.0};         // smallest singular value of the task Jacobian met
  std::vector<std::string> notes;  // e.g. the database's continuity events
};

// What every strategy shares: the robot, the path and its grid, the limits, the point whose
// MRM the MRM strategies minimise.
struct ResolutionSetup {
  const Robot* robot{nullptr};
  const TcpPath* path{nullptr};
  PathGrid grid;
  PointOfInterest tcp;      // the task frame: TCP position, flange orientation
  PointOfInterest primary;  // the MRM's point (the task's first point of interest)
  Eigen::VectorXd lower_rad, upper_rad;  // position limits the plan keeps (task's within the robot's)
  RedundancyOptions options;
};

// Integrates the path from q_start (on the first pose). attractor: the database's (needed
// for kDatabase, ignored otherwise).
ResolvedPath resolve_path(RobotKinematics& kin, const ResolutionSetup& setup, Strategy strategy,
                          const Eigen::VectorXd& q_start, DatabaseAttractor* attractor);

// Newton (minimum-norm) steps of q onto the path's pose at s; false if not within 1e-10 m /
// rad after 50 steps. Joints are not clamped (callers check the limits).
bool project_to_path(RobotKinematics& kin, const ResolutionSetup& setup, double s, Eigen::VectorXd* q);

// Smallest singular value of the task Jacobian at q for the path point at s.
double task_sigma_min(RobotKinematics& kin, const ResolutionSetup& setup, double s, const Eigen::VectorXd& q);

}  // namespace mrms::motion
