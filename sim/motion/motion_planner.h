#pragma once
// The planner: a task (motion_task.h) on a robot, resolved by each redundancy strategy
// (redundancy.h) and time-scaled by the SMU (speed_scaling.h), with the checks that refuse
// a bad task before any planning and the summary numbers the outputs report.
//
// Before planning (InputError naming the waypoint or key, nothing planned):
//   - the limits' joints are the robot's, in its order, and no limit is wider than the
//     robot file's (a plan beyond the robot's own limits is not a plan);
//   - every point of interest names a link of the robot (Robot::point);
//   - Panda: every waypoint has an in-limit posture (closed-form IK over q7: "unreachable"
//     when no IK branch exists at any q7, "outside the joint limits on every branch" when
//     branches exist but none inside the limits), and every path pose sampled at least every
//     kPathCheckSpacing_m has a posture where the task Jacobian keeps full rank ("a path
//     through a singularity" otherwise);
//   - start_posture, if given: one angle per joint, inside the limits, on the first pose.
// What a robot gets: the shipped Panda (or any robot the closed-form Panda IK reproduces,
// PandaSelfMotion) all three strategies and the checks above; another robot with 7 joints
// baseline and local by numerical continuation from the task's start_posture (required),
// the database strategy not run (it needs the closed-form self-motion), and its waypoints
// checked only by the continuation itself; a robot with 6 joints or fewer baseline only (no
// self-motion to use).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/motion/motion_task.h"
#include "sim/motion/redundancy.h"
#include "sim/motion/speed_scaling.h"
#include "sim/motion/tcp_path.h"
#include "src/robot/robot.h"
#include "src/robot/self_motion.h"

namespace mrms::motion {

// Spacing of the pre-planning singularity check along the path [m].
inline constexpr double kPathCheckSpacing_m = 0.01;

// The Panda's ready posture (franka_ros / libfranka examples' start pose) [rad]: what a
// usual planner starts from, so the baseline starts at the IK solution nearest it.
inline const Eigen::Matrix<double, 7, 1> kPandaReadyPosture =
    (Eigen::Matrix<double, 7, 1>() << 0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4).finished();

struct PlanOptions {
  std::vector<Strategy> strategies{Strategy::kBaseline, Strategy::kLocal, Strategy::kDatabase};
  std::optional<std::string> regions;  // --region: replaces the task's regions
  std::optional<MassMode> mass;        // --mass
};

// Where along the plan the speed is closest to its limit.
struct WorstMargin {
  double margin_mps{std::numeric_limits<double>::infinity()};  // limit - speed (smallest)
  double ratio{0.0};  // speed / limit there
  int sample{-1}, point{-1}, region{-1};
  double s_m{0.0}, t_s{0.0};
};

struct StrategyPlan {
  Strategy strategy{Strategy::kBaseline};
  bool run{true};
  std::string not_run;  // !run: why the strategy does not apply
  ResolvedPath resolved;
  TimedMotion timed;
  std::vector<double> attractor_mrm_kg;  // database: the attractor's MRM per sample (NaN: none)
  double wall_s{0.0};                    // resolution + time scaling (not written to result files)
  // summary (ok() only)
  double mean_mrm_kg{0.0}, max_mrm_kg{0.0};  // at the first point, averaged over the path length
  double mean_mass_kg{0.0};                  // the mass mode's mass at the first point, same average
  WorstMargin worst;
  bool ok() const { return run && resolved.complete && timed.feasible; }
  // why it has no timed motion ("" when ok)
  std::string failure() const;
};

struct MotionPlan {
  MotionTask task;  // with the command line's overrides applied
  TcpPath path;
  PathGrid grid;
  SpeedLimitSettings limits;
  std::vector<std::string> point_labels;
  bool panda{false};  // the closed-form self-motion applies
  std::vector<StrategyPlan> strategies;
  const StrategyPlan* find(Strategy s) const;
};

// Checks the task against the robot (the list above) and plans every strategy of options.
// Throws InputError for a bad task; a strategy that stops (a forced branch switch, a limit)
// or cannot be scaled is a status in its StrategyPlan.
MotionPlan plan_motion(const Robot& robot, const MotionTask& task, const PlanOptions& options = {});

// plan_motion in its two parts, for callers that plan strategies one at a time (the
// benchmark times the second alone): the checks and what every strategy shares, then one
// strategy (its start posture, resolution and time scaling).
struct PlanContext {
  MotionPlan plan;               // the task, path, grid and limits; no strategies yet
  ResolutionSetup setup;         // its path pointer is set by plan_strategy
  Eigen::VectorXd q_base;        // the baseline's start posture
  std::shared_ptr<const PandaSelfMotion> self_motion;  // null without the closed form
};
PlanContext prepare_plan(const Robot& robot, const MotionTask& task, const PlanOptions& options = {});
StrategyPlan plan_strategy(RobotKinematics& kin, const PlanContext& context, Strategy strategy);

}  // namespace mrms::motion
