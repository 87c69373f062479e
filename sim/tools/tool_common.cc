#include "sim/tools/tool_common.h"

#include <mujoco/mujoco.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "src/common/data_path.h"
#include "src/common/build_info.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/staged_output.h"
#include "src/common/utf8.h"
#include "src/io/result_manifest.h"
#include "src/io/yaml_file.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms::tools {

void add_robot_options(CLI::App& app, RobotArgs* a) {
  std::ostringstream armature, offset;
  armature << "rotor inertia ADDED to every joint's own [kg m^2], 0.." << kMaxArmature
           << " (default 0): a URDF's joints have none; an MJCF file's joints keep their own armature (listed by "
              "--json): leave this out to use the file's, as a value passed again is counted twice";
  offset << "TCP in the flange frame x,y,z [m], each within +-" << kMaxPointOffset_m
         << " (the shipped Panda's: 0,0,0.1034, its Franka Hand's TCP; another robot has none: give it for --point tcp)";
  app.add_option("--robot", a->urdf, "robot file: URDF, or MJCF (root <mujoco>) (default: the shipped Panda, models/panda/panda.urdf)");
  app.add_flag("--no-hand", a->no_hand,
               "the shipped Panda without its Franka Hand (shorthand for --drop-subtree panda_hand; refused on another robot)");
  app.add_option("--drop-subtree", a->drop_subtree, "remove the subtree of this link (URDF) or body (MJCF); repeat or comma-separate")
      ->delimiter(',');
  app.add_option("--lock", a->lock,
                 "JOINT=VALUE[,JOINT=VALUE...]: hold joints rigid at a value [rad or m] (the model reduced as Pinocchio's "
                 "buildReducedModel does); --q then gives the other joints in order");
  app.add_option("--armature", a->armature, armature.str());
  app.add_option("--tcp-offset", a->tcp_offset, offset.str());
  app.add_option("--flange", a->flange,
                 "flange link, body or site of the robot (the shipped Panda's: panda_link8; another robot has none: name it "
                 "for --point flange and tcp)");
}

// The ranges are Robot's (robot.h, urdf_to_mjcf.h); checked here first to name the flag.
RobotOptions robot_options(const RobotArgs& a) {
  RobotOptions o;
  o.urdf_path = a.urdf;
  check_utf8(a.urdf, "--robot");
  check_utf8(a.flange, "--flange");
  check_utf8(a.lock, "--lock");
  o.hand = !a.no_hand;
  for (const std::string& d : a.drop_subtree) {
    check_utf8(d, "--drop-subtree");
    if (d.empty()) throw InputError("--drop-subtree: expected a link or body name, got an empty one");
    o.drop_subtrees.push_back(d);
  }
  o.locked_joints = parse_joint_locks(a.lock, "--lock");
  if (!a.armature.empty()) {
    o.armature_kgm2 = parse_number(a.armature, "--armature");
    check_armature(o.armature_kgm2, "--armature");
  }
  if (!a.tcp_offset.empty()) {
    const auto v = parse_number_list(a.tcp_offset, "--tcp-offset");
    if (v.size() != 3) throw InputError("--tcp-offset: expected 3 comma-separated numbers (x,y,z in m), got " + std::to_string(v.size()));
    const Eigen::Vector3d t(v[0], v[1], v[2]);
    if (t.cwiseAbs().maxCoeff() > kMaxPointOffset_m) {
      std::ostringstream s;
      s << "--tcp-offset: expected x,y,z within +-" << kMaxPointOffset_m << " m of the flange, got " << a.tcp_offset;
      throw InputError(s.str());
    }
    o.tcp_offset_F = t;
  }
  if (!a.flange.empty()) o.flange_link = a.flange;
  return o;
}

void print_robot_warnings(const std::string& tool, const Robot& robot) {
  for (const auto& w : robot.mjcf().warnings) std::fprintf(stderr, "%s: warning: %s\n", tool.c_str(), w.c_str());
}

nlohmann::json robot_json(const Robot& robot) {
  const RobotOptions& o = robot.options();
  nlohmann::json locked = nlohmann::json::array(), joints = nlohmann::json::array();
  for (const JointLock& l : o.locked_joints) locked.push_back({{"joint", l.joint}, {"value", l.value}});
  for (const JointInfo& j : robot.joints()) {
    const char* source = j.armature_file > 0.0 ? (j.armature_added > 0.0 ? "file+option" : "file")
                                               : (j.armature_added > 0.0 ? "option" : "none");
    joints.push_back({{"name", j.name},
                      {"armature", j.armature_file + j.armature_added},
                      {"armature_file", j.armature_file},
                      {"armature_option", j.armature_added},
                      {"armature_source", source}});
  }
  const auto& tcp = robot.tcp_offset_F();
  return {{"file", std::filesystem::path(o.urdf_path).filename().string()},
          {"file_kind", robot.file_kind()},
          {"shipped_panda", robot.shipped_panda()},
          {"dropped_subtrees", robot.dropped_subtrees()},
          {"locked_joints", locked},
          {"armature_added_kgm2", o.armature_kgm2},
          {"flange_link", robot.flange_link().empty() ? nlohmann::json(nullptr) : nlohmann::json(robot.flange_link())},
          {"tcp_offset_m", tcp ? nlohmann::json{(*tcp)[0], (*tcp)[1], (*tcp)[2]} : nlohmann::json(nullptr)},
          {"dof", robot.dof()},
          {"joints", joints}};
}

Eigen::VectorXd load_named_posture(const std::string& path, const std::string& name) {
  const YAML::Node root = io::load_yaml_file(path, "postures file");
  const YAML::Node postures = root["postures"];
  if (!postures || !postures.IsMap()) throw InputError("postures file '" + path + "': expected a mapping 'postures'");
  std::string names;
  for (const auto& kv : postures) names += (names.empty() ? "" : ", ") + kv.first.as<std::string>();
  const YAML::Node p = postures[name];
  if (!p) throw InputError("unknown posture '" + name + "' in '" + path + "'; expected one of: " + names);
  if (!p.IsSequence()) throw InputError("posture '" + name + "' in '" + path + "': expected a list of joint angles [rad]");
  Eigen::VectorXd q(static_cast<Eigen::Index>(p.size()));
  for (size_t i = 0; i < p.size(); ++i) {
    const std::string what = "posture '" + name + "' item " + std::to_string(i + 1);
    if (!p[i].IsScalar()) throw InputError(what + ": expected a number");
    q[static_cast<Eigen::Index>(i)] = parse_number(p[i].Scalar(), what);
  }
  return q;
}

std::string experiment_or_default(const std::string& given) { return given.empty() ? default_experiment_path() : given; }

std::string command_line(int argc, char** argv) {
  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
  return cmd;
}

void commit_results(OutputFolder& folder, const std::string& tool, const std::string& command, double wall_s) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const io::RunRecord run{tool, suite_version_number(), mj_versionString(), host, when, command, wall_s};
  folder.write(io::kManifestName, io::result_manifest_json(run, folder.entries()));
  folder.commit();
}

}  // namespace mrms::tools
