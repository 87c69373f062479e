#pragma once
// What the command-line tools share besides their shape (tool_main.h): robot options,
// named postures, the experiment file's default, the command line, and the commit of a
// result folder with its manifest (src/common/staged_output.h's OutputFolder,
// src/io/result_manifest.h).

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <filesystem>
#include <utility>
#include <vector>
#include <nlohmann/json.hpp>
#include <string>

#include "src/common/data_path.h"
#include "src/common/staged_output.h"
#include "src/robot/robot.h"

namespace mrms::tools {

struct RobotArgs {
  std::string urdf;         // --robot
  bool no_hand{false};      // --no-hand (the shipped Panda's shorthand for --drop-subtree panda_hand)
  std::vector<std::string> drop_subtree;  // --drop-subtree BODY[,BODY...] (repeatable)
  std::string lock;         // --lock JOINT=VALUE[,JOINT=VALUE...] (rad or m)
  std::string armature;     // --armature (kg m^2), added to every joint's own
  std::string tcp_offset;   // --tcp-offset x,y,z (m, flange frame)
  std::string flange;       // --flange LINK
  // True when any option is given (commands that take the experiment's robot refuse them)
  bool any() const {
    return !urdf.empty() || no_hand || !drop_subtree.empty() || !lock.empty() || !armature.empty() || !tcp_offset.empty() ||
           !flange.empty();
  }
};

void add_robot_options(CLI::App& app, RobotArgs* args);

// Validated RobotOptions from the parsed arguments (throws InputError).
RobotOptions robot_options(const RobotArgs& args);

// Prints the URDF converter's warnings (urdf_to_mjcf.h: geoms it skipped, urdfdom's
// warnings) to stderr as "TOOL: warning: ...": the robot is used as converted, but the
// user learns what was left out.
void print_robot_warnings(const std::string& tool, const Robot& robot);

// The robot of a result file: the file and its kind, whether it is the shipped Panda, what was
// dropped and locked, the flange and TCP (null where the robot has none), and per joint its
// effective armature with its source (the file's own, the option's, both or none).
nlohmann::json robot_json(const Robot& robot);

// experiments/table1.yaml of the data folder (src/common/data_path.h).
using mrms::default_experiment_path;

// The experiment file given (--experiment), else the default.
std::string experiment_or_default(const std::string& given);

// The command line as the manifest and the reports state it: the arguments joined by spaces.
std::string command_line(int argc, char** argv);

// Reads postures.NAME (a list of numbers) from a YAML file. Throws InputError naming the
// file, the key and the valid posture names.
Eigen::VectorXd load_named_posture(const std::string& yaml_path, const std::string& name);

// Writes manifest.json (the run: tool, versions, host, time, command line, wall time; and
// the folder's record: every file it holds, with its size) into the staged folder, then
// commits it (the folder appears whole under its name). Throws OutputError.
void commit_results(OutputFolder& folder, const std::string& tool, const std::string& command, double wall_s);

}  // namespace mrms::tools
