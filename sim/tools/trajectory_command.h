#pragma once
// `mrm --trajectory FILE`: the ISO/TS 15066 speed check of a whole joint trajectory
// (src/robot/trajectory_check.h), written as trajectory.csv (per sample), trajectory.json
// (summary, violation intervals), and trajectory_speed.png/.svg (the point's speed against
// the limit over time, violations shaded).

#include <string>

#include "src/robot/robot.h"

namespace mrms::tools {

struct TrajectoryArgs {
  std::string trajectory;  // --trajectory FILE (.csv, .yaml)
  std::string region;      // --region KEY or all (default all)
  std::string out;         // --out DIR (default results/trajectory)
  bool force{false}, no_plots{false}, quiet{false}, allow_outside_limits{false};
};

// Runs the check for the point spec; returns the exit status (4: the plot failed after the
// results were written).
int run_trajectory_command(const TrajectoryArgs& a, const Robot& robot, const std::string& point, int argc, char** argv);

}  // namespace mrms::tools
