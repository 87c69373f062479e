#pragma once
// The jobs of the `motion` tool: plan a task with the three redundancy strategies and the
// SMU's time scaling; plan and execute it in MuJoCo; plan, execute and strike it with the
// ISO/TS 15066 body-region rig. Each writes one result folder (sim/motion/motion_report.h),
// all files or none, and returns the exit status; the computing is the library's
// (sim/motion/).

#include <string>

#include "sim/tools/tool_common.h"
#include "sim/tools/tool_main.h"

namespace mrms::tools {

// How far a job goes.
enum class MotionJob { kPlan, kExecute, kStrike };

struct MotionArgs {
  std::string task;          // --task FILE.yaml (required)
  OutputArgs output;         // default results/motion/<task name>
  std::string region;        // --region: replaces the task's regions (all, KEY or KEY,KEY)
  std::string mass;          // --mass directional|mrm|max
  std::string strategies;    // --strategies baseline,local,database (default all three)
  std::string experiment;    // --experiment: the controller and strike rig (default table1.yaml)
  bool no_plots{false}, no_clip{false}, quiet{false};
  std::string clip_size;     // --clip-size WIDTHxHEIGHT (default 640x480)
  int tightest{3}, evenly{3};  // strike: instants
  bool no_vmax{false};         // strike: no bisection for findings
};

// Declares the options every job shares on cmd.
void add_motion_options(CLI::App* cmd, MotionArgs* a, MotionJob job);

int run_motion_command(const MotionArgs& a, const RobotArgs& robot_args, MotionJob job, int argc, char** argv);

}  // namespace mrms::tools
