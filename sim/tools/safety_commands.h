#pragma once
// The ISO/TS 15066 subcommands of the collide tool: `collide check` (simulate a strike of a
// body region, peak force against the permissible force, PASS/FAIL) and `collide vmax`
// (largest safe speed per region, simulated and by eq. (16)); and the robot options every
// collide command shares (--robot, --no-hand, --armature, --flange, --tcp-offset), which
// override the experiment's robot section.

#include <CLI/CLI.hpp>
#include <string>

#include "sim/collide/experiment_config.h"
#include "sim/tools/tool_common.h"

namespace mrms::tools {

struct SafetyArgs {
  std::string experiment, out, region, posture{"q_min"}, velocity{"0.3"}, direction, point, max_speed{"2"};
  bool clamped{false}, force{false}, quiet{false}, no_plots{false};
  int threads{2};
  tools::RobotArgs robot;
};

CLI::App* add_check_command(CLI::App& app, SafetyArgs* a);
CLI::App* add_vmax_command(CLI::App& app, SafetyArgs* a);
int run_check_command(const SafetyArgs& a, int argc, char** argv);
int run_vmax_command(const SafetyArgs& a, int argc, char** argv);

// The experiment's robot options with those given on the command line replacing them.
RobotOptions collide_robot_options(const collide::ExperimentConfig& cfg, const RobotArgs& a);

}  // namespace mrms::tools
