#pragma once
// What the command-line tools share: robot options, named postures, and the error policy
// (bad input: message on stderr, exit status 2, nothing written).

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>
#include <nlohmann/json.hpp>
#include <string>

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

// Description of the robot model options, for result files.
nlohmann::json robot_json(const Robot& robot);

// experiments/table1.yaml of the data folder (src/common/data_path.h).
std::string default_experiment_path();

// Reads postures.NAME (a list of numbers) from a YAML file. Throws InputError naming the
// file, the key and the valid posture names.
Eigen::VectorXd load_named_posture(const std::string& yaml_path, const std::string& name);

// The one error policy of the tools (src/common/errors.h): installs the MuJoCo handlers
// (a MuJoCo error prints "mujoco error: ..." and exits 3), rejects arguments that are not
// UTF-8, parses the command line and runs body(), mapping every exception to an exit
// status: command-line, input and output errors print "NAME: error: ..." and return 2, a
// failing external program returns 4, anything else is an internal error (1); --help
// returns 0.
int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// Writes all files or none into dir: refuses existing files unless force (InputError naming
// the file), stages them into partial files renamed into place when all are complete
// (src/common/staged_output.h).
void write_output_files(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files, bool force);

// manifest.json of a run: the only result file that holds time, host and command line.
std::string run_manifest_json(const std::string& tool, int argc, char** argv, double wall_s);

}  // namespace mrms::tools
