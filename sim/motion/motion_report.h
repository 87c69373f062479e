#pragma once
// The result folder of `motion plan | execute | strike` (the tool: sim/tools/motion_main.cc):
//
//   motion.json               the task, the settings, every strategy's summary and the
//                             cycle-time reductions against the baseline (the folder's marker)
//   comparison.csv            one row per strategy: cycle time, reduction, MRM, worst margin
//   report.md, report.html    the comparison, the plots, the independent checks
//   plots/compare_speed.*     every strategy's speed and limit along the path
//   plots/compare_mrm.*       every strategy's MRM along the path
//   STRATEGY/joint_trajectory.csv   time,JOINT,... : the format `mrm --trajectory` reads
//   STRATEGY/samples.csv      per sample: s, t, sdot, q, qd, per point speed, limit, masses,
//                             MRM and each region's limit, the binding constraint
//   STRATEGY/summary.json     cycle time, worst margin and where, mean/max MRM, what binds
//                             where (runs of samples), notes; or why the strategy stopped
//   STRATEGY/speed.*, joints.*, phase_plane.*   plots (PNG, SVG)
//   execute adds STRATEGY/execution.csv (per logged sample: q, q_ref, TCP error, executed
//   speed and limit per point), STRATEGY/execution.* (plot), clip.mp4 and still.png;
//   strike adds STRATEGY/strikes.csv and the strikes in summary.json.
//
// Pure content generation (text and plot descriptions); writing is the tool's (staged, all
// files or none).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/motion/motion_execution.h"
#include "sim/motion/motion_planner.h"
#include "sim/motion/motion_strikes.h"
#include "sim/render/plot.h"
#include "sim/report/report_document.h"

namespace mrms::motion {

// Route 1: the written joint_trajectory.csv read back and checked as `mrm --trajectory`
// does (sim/tools/trajectory_file.h, src/robot/trajectory_check.h: joint velocities by
// finite differences of the file's samples, m_u along the point's velocity).
struct FileCheck {
  bool run{false};
  std::string point;             // the point checked (the plan's first)
  int violations{0};             // samples above some region's limit
  double worst_ratio{0.0};       // max speed / limit over samples and regions
  double max_speed_difference{0.0};  // max |FD speed - planned speed| / planned limit
};

// What the independent routes found for one strategy (each optional).
struct StrategyChecks {
  FileCheck file;
  bool executed{false};
  ExecutionResult execution;
  bool struck{false};
  std::vector<MotionStrike> strikes;
  std::string clip_mp4, still_png;  // relative paths, empty when not rendered
};

// How the folder was made, for the report.
struct ReportContext {
  std::string command_line, suite_version, mujoco_version;
  std::vector<std::string> notes;  // e.g. why plots or clips are missing
  bool plots{true};
};

// Text files of the folder (relative names). checks: one per plan.strategies entry.
std::vector<std::pair<std::string, std::string>> motion_result_files(const MotionPlan& plan, const Robot& robot,
                                                                     const std::vector<StrategyChecks>& checks,
                                                                     const std::string& robot_json);

// The plots of the folder: relative stem (no extension) and the plot.
struct NamedPlot {
  std::string stem;
  render::ForceTimePlot plot;
};
std::vector<NamedPlot> motion_plots(const MotionPlan& plan, const Robot& robot, const std::vector<StrategyChecks>& checks);

// report.md / report.html's content.
report::ReportDocument motion_report(const MotionPlan& plan, const Robot& robot, const std::vector<StrategyChecks>& checks,
                                     const ReportContext& context);

// The cycle-time reduction of s against the baseline, (T_base - T_s) / T_base (NaN when
// either has no timed motion).
double cycle_time_reduction(const MotionPlan& plan, const StrategyPlan& s);

}  // namespace mrms::motion
