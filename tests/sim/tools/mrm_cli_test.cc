// The mrm command as a user runs it: outputs, and every bad-input case (exit 2, a message
// naming what was wrong, nothing on stdout).

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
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

// ---- robots other than the shipped Panda: locks, dropped subtrees, armature, no Panda default ----

std::string arm_file() { return mrms::testing::test_data("robots/two_link_arm.xml").string(); }

TEST(MrmCliTest, TheJsonNamesTheRobotFileWhatWasDroppedLockedAndEachJointsArmature) {
  const ToolRun r = run("--robot " + arm_file() + " --lock j1=0.5 --point tip --q 0.2 --armature 0.05 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("armature: 0.05 kg m^2 is added to the file's own armature (up to 0.1 on 1 of 1 joints)"),
            std::string::npos) << r.err;
  const auto robot = nlohmann::json::parse(r.out)["robot"];
  EXPECT_EQ(robot["file"], "two_link_arm.xml");
  EXPECT_EQ(robot["file_kind"], "mjcf");
  EXPECT_EQ(robot["shipped_panda"], false);
  EXPECT_EQ(robot["locked_joints"], nlohmann::json::parse(R"([{"joint": "j1", "value": 0.5}])"));
  EXPECT_TRUE(robot["flange_link"].is_null());
  EXPECT_TRUE(robot["tcp_offset_m"].is_null());
  EXPECT_EQ(robot["dof"], 1);
  ASSERT_EQ(robot["joints"].size(), 1u);
  EXPECT_EQ(robot["joints"][0]["name"], "j2");
  EXPECT_DOUBLE_EQ(robot["joints"][0]["armature"].get<double>(), 0.15);
  EXPECT_EQ(robot["joints"][0]["armature_file"], 0.1);
  EXPECT_EQ(robot["joints"][0]["armature_option"], 0.05);
  EXPECT_EQ(robot["joints"][0]["armature_source"], "file+option");
  // the shipped Panda: its own flange and TCP, a URDF without armature
  const auto panda = nlohmann::json::parse(run("--posture q_min --json --no-hand --point flange").out)["robot"];
  EXPECT_EQ(panda["file_kind"], "urdf");
  EXPECT_EQ(panda["shipped_panda"], true);
  EXPECT_EQ(panda["dropped_subtrees"], nlohmann::json::parse(R"(["panda_hand"])"));
  EXPECT_EQ(panda["flange_link"], "panda_link8");
  EXPECT_EQ(panda["tcp_offset_m"], nlohmann::json::parse("[0.0, 0.0, 0.1034]"));
  EXPECT_EQ(panda["joints"][0]["armature_source"], "none");
}

TEST(MrmCliTest, ALockedJointIsHeldAndQGivesTheOthers) {
  // the arm with j1 locked at 0.5 is the arm at q = (0.5, q2)
  const ToolRun locked = run("--robot " + arm_file() + " --lock j1=0.5 --point tip --q 0.2 --json");
  const ToolRun full = run("--robot " + arm_file() + " --point tip --q 0.5,0.2 --json");
  ASSERT_EQ(locked.status, 0) << locked.err;
  ASSERT_EQ(full.status, 0) << full.err;
  const auto a = nlohmann::json::parse(locked.out), b = nlohmann::json::parse(full.out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a["point"]["position_m"][i].get<double>(), b["point"]["position_m"][i].get<double>(), 1e-15);
  // (a planar arm: its tip cannot move along z, so both are singular postures)
  EXPECT_EQ(a["status"], "singular");
  EXPECT_EQ(b["status"], "singular");
  mrms::testing::expect_hostile_cases(
      "mrm",
      {
          {"--robot " + arm_file() + " --lock j1=0.5 --point tip --q 0.5,0.2 --json", 2, "posture: expected 1 joint values, got 2"},
          {"--robot " + arm_file() + " --lock j9=0.5 --point tip --q 0.2 --json", 2,
           "locked joint 'j9': no movable joint of that name; expected one of: j1, j2"},
          {"--robot " + arm_file() + " --lock j1=3 --point tip --q 0.2 --json", 2, "locked joint 'j1' = 3: outside its limits [-2, 2] rad"},
          {"--robot " + arm_file() + " --lock j1 --point tip --q 0.2 --json", 2, "--lock: expected JOINT=VALUE[,JOINT=VALUE...], got 'j1'"},
          {"--robot " + arm_file() + " --lock j1=x --point tip --q 0.2 --json", 2, "--lock value of j1: expected a finite number, got 'x'"},
          {"--robot " + arm_file() + " --lock j1=0,j2=0 --point tip --json --q 0", 2, "no movable joint left after locking"},
      },
      mrms::testing::fresh_created_temp_dir("mrm_cli_lock"));
}

TEST(MrmCliTest, NoPandaDefaultReachesAnotherRobot) {
  const std::string arm = "--robot " + arm_file() + " --q 0.3,0.2 --json";
  mrms::testing::expect_hostile_cases(
      "mrm",
      {
          {arm + " --point tcp", 2, "point 'tcp' needs the robot's flange: '" + arm_file() + "' is not the shipped Panda"},
          {arm + " --point flange", 2, "whose panda_link8 is not assumed on another robot; name it (--flange LINK)"},
          {arm + " --point tcp --flange l2", 2, "point 'tcp' needs the TCP offset: '" + arm_file() + "' is not the shipped Panda"},
          {arm + " --point tip --no-hand", 2,
           "hand = false (--no-hand) drops the Franka Hand of the shipped Panda (the subtree of panda_hand); robot '" + arm_file() +
               "' is another robot: name the body to drop (--drop-subtree BODY)"},
          {arm + " --point tip --drop-subtree nothere", 2, "MJCF: no body named 'nothere' to drop"},
          {arm + " --point tip --drop-subtree hand", 2, "unknown point 'tip'"},  // the site went with its body
      },
      mrms::testing::fresh_created_temp_dir("mrm_cli_defaults"));
  // named, they work: a site as the point, or the flange and TCP given
  const ToolRun site = run(arm + " --point tip");
  const ToolRun tcp = run(arm + " --point tcp --flange l2 --tcp-offset 0.4,0,0");  // the site: 0.3 + 0.1 along x of l2
  ASSERT_EQ(site.status, 0) << site.err;
  ASSERT_EQ(tcp.status, 0) << tcp.err;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(nlohmann::json::parse(site.out)["point"]["position_m"][i].get<double>(),
                nlohmann::json::parse(tcp.out)["point"]["position_m"][i].get<double>(), 1e-15);
  EXPECT_EQ(nlohmann::json::parse(site.out)["principal_masses_kg"], nlohmann::json::parse(tcp.out)["principal_masses_kg"]);
  const ToolRun dropped = run(arm + " --point l2:0.3,0,0 --drop-subtree hand");
  ASSERT_EQ(dropped.status, 0) << dropped.err;
  EXPECT_EQ(nlohmann::json::parse(dropped.out)["robot"]["dropped_subtrees"], nlohmann::json::parse(R"(["hand"])"));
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
  const std::string dir = mrms::testing::fresh_created_temp_dir("mrm_cli_test_inputs").string() + "/";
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


// A folder of this test process under the temp dir: tests of other checkouts may run at
// the same time and write files of the same names.
std::string own_temp_dir() {
  const std::string d = ::testing::TempDir() + "mrms_" + std::to_string(::getpid()) + "/";
  std::filesystem::create_directories(d);
  return d;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = own_temp_dir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The shipped Panda URDF with the first `from` replaced by `to` (which must be there).
std::string panda_edit(const std::string& from, const std::string& to) {
  std::string urdf = mrms::testing::read_file(mrms::default_panda_urdf_path());
  const auto at = urdf.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? urdf : urdf.replace(at, from.size(), to);
}

// A mesh geometry is skipped (geoms carry no mass in the metrics model): the tool says so on
// stderr, and the metrics are those of the robot without that geom.
TEST(MrmCliTest, SkippedMeshGeometryIsReportedOnStderr) {
  const std::string mesh = write_temp("panda_mesh.urdf", panda_edit("<geometry><cylinder radius=\"0.075\" length=\"0.14\"/></geometry>",
                                                                    "<geometry><mesh filename=\"link0.stl\"/></geometry>"));
  // a copy of the Panda is another robot: its flange and TCP are named (no Panda default)
  const ToolRun with_mesh = run("--posture q_min --json --flange panda_link8 --tcp-offset 0,0,0.1034 --robot " + mesh);
  ASSERT_EQ(with_mesh.status, 0) << with_mesh.err;
  EXPECT_NE(with_mesh.err.find("mrm: warning: link 'panda_link0': mesh geometry skipped"), std::string::npos) << with_mesh.err;
  const ToolRun shipped = run("--posture q_min --json");
  ASSERT_EQ(shipped.status, 0) << shipped.err;
  EXPECT_EQ(shipped.err, "");
  EXPECT_EQ(nlohmann::json::parse(with_mesh.out)["mrm_kg"], nlohmann::json::parse(shipped.out)["mrm_kg"]);
}

// Hostile robot inputs: exit 2, a message naming the input, nothing on stdout (--json).
TEST(MrmCliTest, HostileRobotInputExitsWith2NamingTheInput) {
  struct Case {
    std::string args;
    std::vector<std::string> in_message;
  };
  const std::string q = std::string("--q ") + kQmin + " --json";
  const std::string dir = mrms::testing::fresh_created_temp_dir("mrm_cli_test_inputs").string() + "/";
  // a regression: mass="nan" on a link used to give q_min an MRM of 1.19 kg, exit 0
  const std::string nan_mass = write_temp("panda_nan_mass.urdf", panda_edit("<mass value=\"0.646926\"/>", "<mass value=\"nan\"/>"));
  const std::string neg_mass = write_temp("panda_neg_mass.urdf", panda_edit("<mass value=\"0.646926\"/>", "<mass value=\"-0.6\"/>"));
  const std::string inverted = write_temp("panda_inverted.urdf", panda_edit("lower=\"-3.0718\" upper=\"-0.0698\"", "lower=\"-0.0698\" upper=\"-3.0718\""));
  const std::string bad_inertia = write_temp("panda_bad_inertia.urdf", panda_edit("ixx=\"0.70337\"", "ixx=\"-0.70337\""));
  const std::string loop = write_temp("panda_loop.urdf", panda_edit("</robot>", "<joint name=\"back\" type=\"fixed\"><parent link=\"panda_link5\"/><child link=\"panda_link3\"/></joint></robot>"));
  std::string chain = "<robot name='chain'><link name='l0'/>";
  for (int i = 1; i < 2000; ++i) {
    const std::string a = std::to_string(i - 1), b = std::to_string(i);
    chain += "<link name='l" + b + "'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>"
             "</inertial></link><joint name='j" + b + "' type='fixed'><parent link='l" + a + "'/><child link='l" + b + "'/></joint>";
  }
  const std::string deep = write_temp("deep_chain.urdf", chain + "</robot>");
  std::string nesting = "<robot name='n'>";
  for (int i = 0; i < 100000; ++i) nesting += "<a>";
  const std::string nested = write_temp("nested.urdf", nesting);
  const std::vector<Case> cases = {
      {q + " --armature 1e300", {"--armature", "[0, 1000] kg m^2", "got 1e+300"}},
      {q + " --armature 1000.001", {"--armature", "[0, 1000]"}},
      {q + " --tcp-offset 0,0,1e300", {"--tcp-offset", "+-10 m"}},
      {q + " --tcp-offset 0,-10.5,0", {"--tcp-offset", "+-10 m"}},
      {q + " --point panda_link7:0,0,1e300", {"point offset of 'panda_link7:0,0,1e300'", "+-10 m"}},
      {q + " --region chest --velocity 1e9", {"--velocity", "[0, 20] m/s", "1e9"}},
      {q + " --region chest --velocity -1", {"--velocity", "[0, 20] m/s"}},
      {"--q 1.81,-1.76,1e300,-2.43,-2.35,1.86,-2.27 --allow-outside-limits --json", {"panda_joint3", "+-100 rad"}},
      {q + " --robot " + dir, {"robot URDF", "is a directory"}},
      {q + " --robot '" + dir + "robot\xFF.urdf'", {"--robot", "UTF-8"}},
      {q + " --flange 'link\xFF'", {"--flange", "UTF-8"}},
      {"--posture 'q_min\xC3' --json", {"--posture", "UTF-8"}},
      {"--posture q_min --postures '" + dir + "p\xE0.yaml' --json", {"--postures", "UTF-8"}},
      {q + " --point 'panda_link7\xF5'", {"--point", "UTF-8"}},
      {"--posture q_min --json --robot " + nan_mass, {"panda_nan_mass.urdf", "panda_link2", "mass [nan]"}},
      {"--posture q_min --json --robot " + neg_mass, {"panda_neg_mass.urdf", "panda_link2", "mass", "got -0.6"}},
      {"--posture q_min --json --robot " + inverted, {"panda_inverted.urdf", "panda_joint4", "lower < upper"}},
      {"--posture q_min --json --robot " + bad_inertia, {"panda_bad_inertia.urdf", "panda_link1", "principal moments"}},
      {"--posture q_min --json --robot " + loop, {"panda_loop.urdf", "panda_link3", "child of two joints"}},
      {"--posture q_min --json --robot " + deep, {"deep_chain.urdf", "links from the root"}},
      {"--posture q_min --json --robot " + nested, {"nested.urdf", "nested deeper than 100"}},
  };
  for (const Case& c : cases) {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args.substr(0, 200) << "\n" << r.err;
    for (const std::string& s : c.in_message) {
      EXPECT_NE(r.err.find(s), std::string::npos) << c.args.substr(0, 200) << "\nstderr: " << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << c.args.substr(0, 200);
  }
}

// Walks a JSON result: every number finite (the writer prints a NaN as null, so a null
// needs a reason: `allowed_null` lists the ones that may be).
void expect_all_finite(const nlohmann::json& j, const std::string& path, const std::set<std::string>& allowed_null) {
  if (j.is_null()) {
    EXPECT_TRUE(allowed_null.count(path)) << path << " is null";
  }
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
  }
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) expect_all_finite(v, path + "/" + k, allowed_null);
  }
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) expect_all_finite(j[i], path + "/" + std::to_string(i), allowed_null);
  }
}

// The largest values accepted never print inf or NaN with status ok.
TEST(MrmCliTest, ExtremeAcceptedValuesPrintFiniteNumbers) {
  const std::string args = std::string("--q ") + kQmin +
                           " --armature 1000 --tcp-offset 10,-10,10 --direction 1e300,-1e300,1e-300 --region chest "
                           "--velocity 20";
  const ToolRun r = run(args + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  expect_all_finite(j, "", {});
  const ToolRun text = run(args);
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* bad : {"inf", "nan", "INF", "NAN"}) EXPECT_EQ(text.out.find(bad), std::string::npos) << text.out;
}

// Only the direction of --direction matters: 1e200,0,0 (its squared norm overflows) and
// 1e-200,0,0 (underflows) are the x axis.
TEST(MrmCliTest, DirectionOfAnyFiniteSizeIsNormalised) {
  auto reflected = [](const std::string& dir) {
    const ToolRun r = run(std::string("--q ") + kQmin + " --json --direction " + dir);
    EXPECT_EQ(r.status, 0) << dir << ": " << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out)["reflected_mass_kg"].get<double>() : std::nan("");
  };
  const double x = reflected("1,0,0");
  EXPECT_EQ(reflected("1e200,0,0"), x);
  EXPECT_EQ(reflected("1e-200,0,0"), x);
  // (3, 4, 0) / 5 by two routes: round-off only
  const double d = reflected("0.6,0.8,0");
  EXPECT_NEAR(reflected("3e200,4e200,0"), d, 1e-14 * d);
  EXPECT_NEAR(reflected("3e-200,4e-200,0"), d, 1e-14 * d);
}

}  // namespace

// ---- hostile input: exit 2 naming the culprit, nothing on stdout ----

namespace {

// MJCF files each wrong in one way (tests/data/robots/hostile): refused before MuJoCo compiles
// them, naming the file, the line of the file and the attribute; what MuJoCo itself refuses,
// on the file's line too. None of them may give exit 0 with a smaller mass.
TEST(MrmCliTest, HostileMjcfFilesExit2NamingFileLineAndAttribute) {
  const std::filesystem::path out = mrms::testing::fresh_temp_dir("mrm_cli_hostile_mjcf");
  std::filesystem::create_directories(out);
  const std::filesystem::path big = mrms::testing::fresh_created_temp_dir("mrm_cli_hostile_mjcf_big") / "bodies_100000.xml";
  {
    std::ofstream f(big);
    f << "<mujoco><worldbody>\n";
    for (int i = 0; i < 100000; ++i)
      f << "<body name=\"b" << i << "\"><joint name=\"j" << i << "\"/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body>\n";
    f << "</worldbody></mujoco>\n";
  }
  const std::string q = " --point tip --q 0.3,0.2 --json";
  // the file they are variants of is accepted
  const ToolRun base = run("--robot " + mrms::testing::test_data("robots/two_link_arm.xml").string() + q);
  EXPECT_EQ(base.status, 0) << base.err;
  auto file = [](const std::string& name) { return "--robot {data}/robots/hostile/" + name; };
  mrms::testing::expect_hostile_cases(
      "mrm",
      {
          {file("negative_welded_mass.xml") + q, 2,
           "negative_welded_mass.xml': line 15: <inertial> mass=\"-0.73\": expected a finite value in (0, 100000] kg"},
          {file("zero_mass_with_inertia.xml") + q, 2,
           "zero_mass_with_inertia.xml': line 15: <inertial> mass=\"0\": a body without mass has no inertia either"},
          {file("negative_armature.xml") + q, 2, "negative_armature.xml': line 12: <joint name=\"j2\"> armature=\"-0.005\""},
          {file("negative_default_armature.xml") + q, 2, "negative_default_armature.xml': line 5: <joint> armature=\"-5\""},
          {file("triangle_inequality.xml") + q, 2, "triangle_inequality.xml': line 15: <inertial> diaginertia="},
          {file("fullinertia_not_positive_definite.xml") + q, 2,
           "fullinertia_not_positive_definite.xml': line 13: <inertial> fullinertia="},
          {file("unknown_attribute.xml") + q, 2, "unknown_attribute.xml': line 12: <joint name=\"j2\"> springrefs=\"1\": not an attribute"},
          {file("frame_element.xml") + q, 2, "frame_element.xml': line 16: <frame>: refused"},
          {file("nan_ref.xml") + q, 2, "nan_ref.xml': line 12: <joint name=\"j2\"> ref=\"nan\""},
          {file("include.xml") + q, 2, "include.xml': line 4: <include>: refused"},
          {file("mujoco_error_on_line_12.xml") + q, 2, "attribute 'range' has too much data\nElement 'joint', line 12"},
          {"--robot " + big.string() + " --point b0 --q 0 --json", 2, "line 1002: <body>: more than 1000 bodies"},
      },
      out);
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(big.parent_path());
}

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
          {"--json --posture \"$(printf 'q_\\377')\"", 2, "value of --posture (argument 3): expected UTF-8 text, got 'q_\\xFF'"},
          {"--json --robot \"$(printf '/tmp/\\377.urdf')\" --posture q_min", 2, "expected UTF-8 text"},
      },
      out);
  std::filesystem::remove_all(out);
}

}  // namespace
