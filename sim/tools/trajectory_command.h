#pragma once
// `mrm --trajectory FILE`: the ISO/TS 15066 speed check of a whole joint trajectory
// (src/robot/trajectory_check.h), written as trajectory.csv (per sample), trajectory.json
// (summary, violation intervals), and trajectory_speed.png/.svg (the point's speed against
// the limit over time, violations shaded).

#include <string>

#include "sim/tools/tool_main.h"
#include "src/robot/robot.h"

namespace mrms::tools {

struct TrajectoryArgs {
  std::string trajectory;  // --trajectory FILE (.csv, .yaml)
  std::string region;      // --region KEY or all (default all)
  OutputArgs output;        // --out DIR (default results/trajectory), --force
  bool no_plots{false}, quiet{false}, allow_outside_limits{false};
};

// Runs the check for the point spec and writes the result folder whole; returns the exit
// status (the plot failing is an ExternalToolError: exit 4, nothing written).
int run_trajectory_command(const TrajectoryArgs& a, const Robot& robot, const std::string& point, int argc, char** argv);

}  // namespace mrms::tools
