// Tests sim/tools/safety_commands.h: `collide check` and `collide vmax` as a user runs them: the result files agree with
// the verdict rule, and bad input exits 2 naming the flag, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;
using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("collide", args); }
fs::path fresh_dir(const std::string& name) { return mrms::testing::fresh_temp_dir("collide_safety_test_" + name); }

TEST(SafetyCommandsTest, CheckWritesItsTablesAndTheVerdictFollowsTheLimit) {
  const fs::path d = fresh_dir("check");
  const ToolRun r = run("check --region hand --posture q_min --velocity 0.3 --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Hands/fingers"), std::string::npos) << r.out;
  for (const char* f : {"check.json", "check.csv", "check.md", "manifest.json"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  const auto j = nlohmann::json::parse(mrms::testing::read_file(d / "check.json"));
  ASSERT_EQ(j["regions"].size(), 1u);
  const auto& h = j["regions"][0];
  EXPECT_EQ(h["region"], "hand");
  EXPECT_EQ(h["limit_transient_N"].get<double>(), 280.0);
  EXPECT_EQ(h["pass"].get<bool>(), h["peak_force_N"].get<double>() <= 280.0);
  EXPECT_GT(h["peak_force_N"].get<double>(), 0.0);
  // a second run refuses to overwrite
  const ToolRun again = run("check --region hand --out " + d.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("exists; use --force"), std::string::npos) << again.err;
}

TEST(SafetyCommandsTest, BadInputExits2NamingTheFlagAndWritesNothing) {
  const fs::path d = fresh_dir("bad");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"check --region knee", "--region: unknown body region 'knee'"},
      {"check --region hand --velocity fast", "--velocity"},
      {"check --region hand --velocity 0", "--velocity: expected a speed in [0.001, 2] m/s, got 0"},
      {"check --region hand --velocity 3", "--velocity: expected a speed in [0.001, 2] m/s, got 3"},
      {"check --region hand --posture q_mid", "--posture: unknown posture 'q_mid'; expected one of: q_max, q_min"},
      {"check --region hand --direction 1,0", "--direction: expected 3 comma-separated numbers"},
      {"check --region hand --direction 0,0,0", "--direction: expected a finite non-zero vector"},
      {"check --region hand --point elbow", "unknown point 'elbow'"},
      {"check --region hand --threads 0", "--threads: expected an integer in [1, 256], got '0'"},
      {"check --region hand --armature -1", "--armature"},
      {"check --region hand --robot /nonexistent.urdf", "/nonexistent.urdf"},
      {"check --region hand --experiment /nonexistent.yaml", "/nonexistent.yaml"},
      {"check", "--region is required"},
      {"vmax --region all --max-speed 0", "--max-speed: expected a speed in [0.001, 2] m/s"},
      {"vmax --region elbow", "--region: unknown body region 'elbow'"},
  };
  for (const auto& c : cases) {
    const ToolRun r = run(c.args + " --out " + d.string());
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_FALSE(fs::exists(d)) << c.args;
  }
}

TEST(SafetyCommandsTest, VmaxOfOneRegionBracketsTheSimulatedVerdict) {
  const fs::path d = fresh_dir("vmax");
  const ToolRun r = run("vmax --region chest --posture q_max --no-plots --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(mrms::testing::read_file(d / "vmax.json"));
  const auto& v = j["regions"][0];
  const double vmax = v["v_max_sim_mps"].get<double>();
  ASSERT_GT(vmax, 0.01);
  EXPECT_LE(v["peak_force_at_v_max_N"].get<double>(), 280.0);
  EXPECT_FALSE(v["capped"].get<bool>());
  // 1 mm/s above it the strike fails, at it it passes: the bisection's bracket
  const fs::path c1 = fresh_dir("vmax_at"), c2 = fresh_dir("vmax_above");
  char at[32], above[32];
  std::snprintf(at, sizeof at, "%.17g", vmax);
  std::snprintf(above, sizeof above, "%.17g", vmax + 1e-3);
  const ToolRun p = run(std::string("check --region chest --posture q_max --velocity ") + at + " --out " + c1.string());
  const ToolRun f = run(std::string("check --region chest --posture q_max --velocity ") + above + " --out " + c2.string());
  ASSERT_EQ(p.status, 0) << p.err;
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_TRUE(nlohmann::json::parse(mrms::testing::read_file(c1 / "check.json"))["regions"][0]["pass"].get<bool>());
  EXPECT_FALSE(nlohmann::json::parse(mrms::testing::read_file(c2 / "check.json"))["regions"][0]["pass"].get<bool>());
}

// A region where no transient contact is permitted has no safe speed: the tables say so and
// the bar chart, which would have nothing to draw, is left out with a note (gnuplot failed
// on the all-empty chart before)
TEST(SafetyCommandsTest, VmaxWithNoSafeSpeedWritesItsTablesAndNoChart) {
  const fs::path d = fresh_dir("vmax_skull");
  const ToolRun r = run("vmax --region skull --posture q_min --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("no bar chart: no region has a safe speed"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(mrms::testing::read_file(d / "vmax.json"));
  EXPECT_TRUE(j["regions"][0]["v_max_sim_mps"].is_null());
  EXPECT_FALSE(fs::exists(d / "vmax_limits.png"));
}

}  // namespace

namespace {

// collide takes an MJCF arm: the shipped Panda exported by mrm --save-mjcf (effort limits
// as force-limited motors) strikes the hand and the thighs (where the torques clamp at the
// limits) with the URDF route's peaks, to the rounding of the two routes' dynamics
// (1e-13 relative seen; 1e-9).
TEST(SafetyCommandsTest, MjcfRobotStrikesLikeItsUrdf) {
  const fs::path d = fresh_dir("mjcf");
  fs::create_directories(d);
  ASSERT_EQ(mrms::testing::run_tool("mrm", "--save-mjcf " + (d / "panda.xml").string()).status, 0);
  for (const char* region : {"hand", "thigh"}) {
    const std::string o = std::string(" --out ") + (d / region).string();
    const ToolRun u = run(std::string("check --region ") + region + " --posture q_min" + o + "_u");
    // another file than the experiment's robot: its flange and TCP are named
    const ToolRun m = run(std::string("check --region ") + region + " --posture q_min --robot " + (d / "panda.xml").string() +
                          " --flange panda_link8 --tcp-offset 0,0,0.1034" + o + "_m");
    ASSERT_EQ(u.status, 0) << u.err;
    ASSERT_EQ(m.status, 0) << m.err;
    const auto peak = [&](const std::string& suffix) {
      return nlohmann::json::parse(mrms::testing::read_file(d / (region + suffix) / "check.json"))["regions"][0]["peak_force_N"]
          .get<double>();
    };
    EXPECT_NEAR(peak("_m"), peak("_u"), 1e-9 * peak("_u")) << region;
  }
  const ToolRun bad = run("check --region hand --robot " + (d / "hand_u/check.json").string() + " --out " + (d / "b").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_FALSE(fs::exists(d / "b"));
}

}  // namespace
