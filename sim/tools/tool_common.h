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
  bool no_hand{false};      // --no-hand
  std::string armature;     // --armature (kg m^2)
  std::string tcp_offset;   // --tcp-offset x,y,z (m, flange frame)
  std::string flange;       // --flange LINK
};

void add_robot_options(CLI::App& app, RobotArgs* args);

// Validated RobotOptions from the parsed arguments (throws InputError).
RobotOptions robot_options(const RobotArgs& args);

// Prints the URDF converter's warnings (urdf_to_mjcf.h: geoms it skipped, urdfdom's
// warnings) to stderr as "TOOL: warning: ...": the robot is used as converted, but the
// user learns what was left out.
void print_robot_warnings(const std::string& tool, const Robot& robot);

// Description of the robot model options, for result files.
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
