// The mrm command as a user runs it: outputs, and every bad-input case (exit 2, a message
// naming what was wrong, nothing on stdout).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <fstream>
#include <string>

#include "src/robot/posture_metrics.h"
#include "tests/support/hostile_cases.h"
#include "tests/support/tool_run.h"

namespace {

using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("mrm", args); }

const char* kQmin = "1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27";

TEST(MrmCliTest, JsonOfQminMatchesTheLibrary) {
  const ToolRun r = run(std::string("--q ") + kQmin + " --point tcp --json --direction 1,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"mrm_kg", "principal_masses_kg", "gim", "manipulability", "reflected_mass_kg"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // the same numbers through the library (same model, same point): the tool adds nothing
  const mrms::Robot robot(mrms::RobotOptions{});
  mrms::RobotKinematics kin(robot);
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished();
  const auto pm = mrms::posture_metrics(kin, q, robot.point("tcp"));
  EXPECT_DOUBLE_EQ(j["mrm_kg"].get<double>(), pm.mrm_kg);
  const auto m = j["principal_masses_kg"].get<std::vector<double>>();
  ASSERT_EQ(m.size(), 3u);
  EXPECT_LE(m[0], m[1]);
  EXPECT_LE(m[1], m[2]);
  EXPECT_DOUBLE_EQ(j["reflected_mass_kg"].get<double>(), mrms::reflected_mass(pm.Lambda_v_inv, Eigen::Vector3d::UnitX()));
}

TEST(MrmCliTest, NegativeFirstAngleAndNamedPosture) {
  EXPECT_EQ(run("--q=-1.8,0.3,0,-1.5,0,1.5,0 --json").status, 0);
  EXPECT_EQ(run("--q -1.8,0.3,0,-1.5,0,1.5,0 --json").status, 0);
  const ToolRun named = run("--posture q_min --json");
  const ToolRun typed = run(std::string("--q ") + kQmin + " --json");
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_EQ(nlohmann::json::parse(named.out)["mrm_kg"], nlohmann::json::parse(typed.out)["mrm_kg"]);
  const ToolRun region = run("--posture q_max --region chest --velocity 0.3 --json");
  ASSERT_EQ(region.status, 0) << region.err;
  EXPECT_GT(nlohmann::json::parse(region.out)["region"]["transient_speed_limit_mps"].get<double>(), 0.0);
}

TEST(MrmCliTest, BadInputExitsWithStatus2AndAMessage) {
  struct Case {
    std::string args, expect_in_message;
  };
  const std::vector<Case> cases = {
      {"--q 1,2,3", "expected 7 joint values, got 3"},
      {"--q 1.81,-1.76,x,-2.43,-2.35,1.86,-2.27", "expected a finite number, got 'x'"},
      {"--q 1.81,-1.76,nan,-2.43,-2.35,1.86,-2.27", "expected a finite number"},
      {"--q 1.81,,-0.75,-2.43,-2.35,1.86,-2.27", "expected a finite number, got ''"},
      {"--q 1.81,-1.76,-0.75,0.5,-2.35,1.86,-2.27", "panda_joint4"},
      {std::string("--q ") + kQmin + " --point elbow", "unknown point 'elbow'"},
      {std::string("--q ") + kQmin + " --point panda_link7:1,2", "expected 3 comma-separated numbers"},
      {std::string("--q ") + kQmin + " --direction 0,0,0", "non-zero"},
      {std::string("--q ") + kQmin + " --direction 1,0", "expected 3"},
      {std::string("--q ") + kQmin + " --region knee", "unknown body region 'knee'"},
      {std::string("--q ") + kQmin + " --velocity 1", "--velocity needs --region"},
      {std::string("--q ") + kQmin + " --robot /nonexistent.urdf", "cannot read robot URDF"},
      {std::string("--q ") + kQmin + " --armature -1", "--armature"},
      {"--posture q_mid", "unknown posture 'q_mid'"},
      {"--posture q_min --postures /nonexistent.yaml", "cannot read postures file"},
      {"", "exactly one of --q and --posture"},
      {std::string("--q ") + kQmin + " --bogus", "bogus"},
  };
  for (const Case& c : cases) {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect_in_message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  // malformed files: a URDF that is not XML, a postures file that is not YAML or lacks the key
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "bad.urdf") << "<robot name='x'><link name='a'/><joint";
  std::ofstream(dir + "bad.yaml") << "postures: [unclosed";
  std::ofstream(dir + "nokey.yaml") << "other: 1\n";
  const std::vector<Case> files = {
      {std::string("--q ") + kQmin + " --robot " + dir + "bad.urdf", "not a valid URDF"},
      {"--posture q_min --postures " + dir + "bad.yaml", "is not valid YAML"},
      {"--posture q_min --postures " + dir + "nokey.yaml", "expected a mapping 'postures'"},
  };
  for (const Case& c : files) {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect_in_message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  // outside the limits is allowed on request
  EXPECT_EQ(run("--q 1.81,-1.76,-0.75,0.5,-2.35,1.86,-2.27 --allow-outside-limits").status, 0);
}

}  // namespace

// ---- hostile input: exit 2 naming the culprit, nothing on stdout ----

namespace {

TEST(MrmCliTest, HostilePosturesFilesAndArgumentsExit2) {
  const std::filesystem::path out = mrms::testing::fresh_temp_dir("mrm_cli_hostile");
  std::filesystem::create_directories(out / "empty_dir");
  mrms::testing::expect_hostile_cases(
      "mrm",
      {
          {"--json --posture q_min --postures {data}/postures/duplicate_posture.yaml", 2,
           "duplicate_posture.yaml: postures.q_min: duplicate key"},
          {"--json --posture q_min --postures {data}/postures/complex_key.yaml", 2,
           "complex_key.yaml: postures: complex mapping key"},
          {"--json --posture q_min --postures {data}/postures/non_utf8_name.yaml", 2,
           "non_utf8_name.yaml: postures: key 'q_\\xC3(': expected UTF-8 text"},
          {"--json --posture q_min --postures {out}/empty_dir", 2, "postures file '{out}/empty_dir' is a directory"},
          {"--json --posture short --postures {data}/postures/short_posture.yaml", 2, "expected 7"},
          {"--json --posture \"$(printf 'q_\\377')\"", 2, "argument 3: expected UTF-8 text, got 'q_\\xFF'"},
          {"--json --robot \"$(printf '/tmp/\\377.urdf')\" --posture q_min", 2, "expected UTF-8 text"},
      },
      out);
  std::filesystem::remove_all(out);
}

}  // namespace
