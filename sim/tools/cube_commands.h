#pragma once
// The jobs of the `cube` tool: the sweep over the ISO 9283 cube and the merge of its
// shards, the self-motion listing of a pose, the MRM posture optimiser and the correlation
// study with the collide rig. Each takes its parsed options and returns the exit status;
// the computing is the library's (sim/workspace/), result texts are built before anything
// is written, and every result folder is written all or nothing.

#include <string>
#include <vector>

#include "sim/tools/tool_common.h"
#include "sim/tools/tool_main.h"

namespace mrms::tools {

struct SweepArgs {
  std::string config;  // empty: experiments/cube.yaml
  OutputArgs output;   // required
  std::string shard;   // K/N: part K of N into OUT/shard-K-of-N.csv
  std::string grid, q7_samples, threads;  // empty: not given (parsed strictly)
  bool no_plots{false}, no_progress{false};
};
// command: the command line, for the manifest (command_line()).
int run_sweep_command(const SweepArgs& a, const RobotArgs& robot_args, const std::string& command);

struct MergeArgs {
  OutputArgs output;               // required
  std::vector<std::string> parts;  // shard-K-of-N.csv, all N
  bool no_plots{false};
};
int run_merge_command(const MergeArgs& a, const std::string& command);

// The pose of a job: exactly one of --q, --posture (from --postures) or, where the job
// takes a pose, --tcp with --tool-yaw.
struct PostureArgs {
  std::string q_text, posture, postures_file, tcp_text;
  std::string tool_yaw{"0.7853981633974483"};  // parsed strictly: CLI11 would take "nan"
};
void add_posture_options(CLI::App* app, PostureArgs* a);

struct EnumerateArgs {
  PostureArgs pose;
  std::string q7_samples;  // empty: the default grid
  std::string point{"tcp"};
};
int run_enumerate_command(const EnumerateArgs& a, const RobotArgs& robot_args);

struct OptimiseArgs {
  PostureArgs pose;
  std::string database;  // minima.csv seeds (--tcp only)
  double manipulability_weight{0.0};
  std::string point{"tcp"};
  bool json{false};
};
int run_optimise_command(const OptimiseArgs& a, const RobotArgs& robot_args);

struct CorrelateArgs {
  std::string experiment, task{"q_min"}, scenario{"I"};
  OutputArgs output;  // required
  int n{20}, q7_samples{360};
  bool no_plots{false};
};
int run_correlate_command(const CorrelateArgs& a, const RobotArgs& robot_args, const std::string& command);

}  // namespace mrms::tools
