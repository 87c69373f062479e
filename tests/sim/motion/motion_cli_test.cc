// The motion tool as a user runs it: the result folder complete and linked, the planned
// joint trajectory checked by the real `mrm --trajectory` (the first independent route, as a
// user would run it), existing output refused, every bad input refused with exit status 2,
// a message naming the waypoint or key and nothing written; execute and strike on a short
// task.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;
using mrms::testing::ToolRun;

ToolRun motion(const std::string& args) { return mrms::testing::run_tool("motion", args); }
std::string slurp(const fs::path& p) { return mrms::testing::read_file(p); }

const std::string kLimits = std::string(MRMS_SOURCE_DIR) + "/experiments/motions/panda_limits.yaml";

// a task file in a fresh folder
fs::path write_task(const std::string& name, const std::string& waypoints, const std::string& extra = "") {
  const fs::path dir = mrms::testing::fresh_created_temp_dir("motion_cli_" + name);
  std::ofstream(dir / (name + ".yaml")) << "name: " << name << "\nlimits: " << kLimits << "\nwaypoints:\n" << waypoints << extra;
  return dir / (name + ".yaml");
}

const std::string kStart = "  - {position_m: [0.515, 0.0, 0.15], tool_down_yaw_rad: 0.7853981633974483}\n";
const std::string kLift = kStart + "  - {position_m: [0.515, 0.0, 0.30]}\n";

TEST(MotionCliTest, PlanWritesTheFolderAndMrmTrajectoryFindsNoViolation) {
  const fs::path task = write_task("lift", kLift, "samples: 300\n");
  const fs::path out = task.parent_path() / "out";
  const ToolRun r = motion("plan --task " + task.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("baseline"), std::string::npos);
  for (const char* f : {"motion.json", "comparison.csv", "report.md", "report.html", "manifest.json", "plots/compare_speed.png",
                        "plots/compare_mrm.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const char* s : {"baseline", "local", "database"})
    for (const char* f : {"joint_trajectory.csv", "samples.csv", "summary.json", "speed.png", "joints.svg", "phase_plane.png"})
      EXPECT_TRUE(fs::exists(out / s / f)) << s << "/" << f;
  // every file the report links or embeds is there
  const std::string md = slurp(out / "report.md");
  const std::regex link(R"(\]\(([^)]+)\))");
  int links = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it, ++links)
    EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
  EXPECT_GT(links, 20);
  const auto top = nlohmann::json::parse(slurp(out / "motion.json"));
  EXPECT_EQ(top["tool"], "motion");
  ASSERT_EQ(top["strategies"].size(), 3u);
  // route 1 by the real tool: `mrm --trajectory` on each planned file, every region
  for (const char* s : {"baseline", "local", "database"}) {
    const fs::path check = out / (std::string("check_") + s);
    const ToolRun m = mrms::testing::run_tool(
        "mrm", "--trajectory " + (out / s / "joint_trajectory.csv").string() + " --region all --no-plots --quiet --out " + check.string());
    ASSERT_EQ(m.status, 0) << m.err;
    const auto j = nlohmann::json::parse(slurp(check / "trajectory.json"));
    ASSERT_FALSE(j["regions"].empty());
    for (const auto& region : j["regions"]) {
      // mrm's "all" holds skull and face too, where ISO/TS 15066 permits no transient contact
      // (every motion fails them); the plan's regions are the other ten
      if (!region["transient_permitted"].get<bool>()) continue;
      EXPECT_EQ(region["violations"], 0) << s << " " << region.dump();
      // the plan aims at 99.9 %: the file's finite differences stay below 99.95 %
      EXPECT_LT(region["worst_speed_over_limit"].get<double>(), 0.9995) << s;
    }
    const auto summary = nlohmann::json::parse(slurp(out / s / "summary.json"));
    EXPECT_EQ(summary["file_check"]["violations"], 0);
  }
}

TEST(MotionCliTest, ExistingOutputIsRefusedWithoutForce) {
  const fs::path task = write_task("refuse", kLift, "samples: 100\n");
  const fs::path out = task.parent_path() / "out";
  ASSERT_EQ(motion("plan --no-plots --strategies baseline --task " + task.string() + " --out " + out.string()).status, 0);
  const auto before = mrms::testing::snapshot(out);
  const ToolRun again = motion("plan --no-plots --strategies baseline --task " + task.string() + " --out " + out.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(mrms::testing::snapshot(out), before);
  EXPECT_EQ(motion("plan --no-plots --force --strategies baseline --task " + task.string() + " --out " + out.string()).status, 0);
  // --force never replaces a folder that is not a motion result
  const fs::path other = task.parent_path() / "other";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine";
  EXPECT_EQ(motion("plan --no-plots --force --strategies baseline --task " + task.string() + " --out " + other.string()).status, 2);
  EXPECT_EQ(slurp(other / "notes.txt"), "mine");
}

TEST(MotionCliTest, BadInputExitsTwoNamingWhatAndWritesNothing) {
  struct Case {
    std::string name, waypoints, extra, args, expected;
  };
  const std::vector<Case> cases = {
      {"unreachable", kStart + "  - {position_m: [1.5, 0.0, 0.3]}\n", "", "", "waypoints[1] (1.5, 0, 0.3) m: unreachable"},
      {"limits", kStart + "  - {position_m: [0.05, 0.0, 0.1]}\n", "", "", "waypoints[1] (0.05, 0, 0.1) m: outside the joint limits on every IK branch"},
      {"singular", kStart + "  - {position_m: [0.79988, 0.0, 0.226]}\n", "", "", "a path through a singularity"},
      {"zero", kStart + "  - {position_m: [0.515, 0.0, 0.15]}\n", "", "", "waypoints[0] and waypoints[1]: a zero-length segment"},
      {"region", kLift, "", "--region knee", "--region: unknown body region 'knee'"},
      {"skull", kLift, "", "--region skull", "no transient contact"},
      {"face", kLift, "regions: [chest, face]\n", "", "regions: 'face' (Face): ISO/TS 15066 permits no transient contact"},
      {"point", kLift, "points: [tcp, panda_link99]\n", "", "points:"},
      {"key", kLift, "sampels: 100\n", "", "sampels: unknown key"},
      {"mass", kLift, "", "--mass heavy", "--mass: expected directional, mrm or max"},
      {"strategy", kLift, "", "--strategies fast", "--strategies: unknown strategy 'fast'"},
  };
  for (const Case& c : cases) {
    const fs::path task = write_task("bad_" + c.name, c.waypoints, c.extra);
    const fs::path out = task.parent_path() / "out";
    const ToolRun r = motion("plan --no-plots --task " + task.string() + " --out " + out.string() + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("motion: error: ", 0), 0u) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  EXPECT_EQ(motion("plan --task /nonexistent/task.yaml --out /tmp/never").status, 2);
  const fs::path task = write_task("bad_clip", kLift);
  const ToolRun clip = motion("execute --clip-size 641x480 --task " + task.string() + " --out " + (task.parent_path() / "out").string());
  EXPECT_EQ(clip.status, 2);
  EXPECT_NE(clip.err.find("--clip-size: expected an even WIDTHxHEIGHT"), std::string::npos) << clip.err;
  EXPECT_FALSE(fs::exists(task.parent_path() / "out"));
}

TEST(MotionCliTest, ExecuteAndStrikeAShortTask) {
  const fs::path task = write_task("short", kLift, "samples: 200\n");
  const fs::path out = task.parent_path() / "out";
  // a small clip: the software renderer's cost grows with the pixels (~0.1 s a 640x480 frame)
  const ToolRun e = motion("execute --no-plots --clip-size 320x240 --strategies database --task " + task.string() + " --out " +
                           out.string());
  ASSERT_EQ(e.status, 0) << e.err;
  for (const char* f : {"database/execution.csv", "database/clip.mp4", "database/still.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(slurp(out / "database/still.png").substr(1, 3), "PNG");
  const auto ex = nlohmann::json::parse(slurp(out / "database/summary.json"))["execution"];
  EXPECT_LT(ex["max_tcp_error_m"].get<double>(), 1e-3);
  EXPECT_LT(ex["worst_speed_over_limit"].get<double>(), 1.002);
  const fs::path struck = task.parent_path() / "struck";
  const ToolRun s = motion("strike --no-plots --no-clip --no-vmax --tightest 1 --evenly 0 --strategies baseline --task " +
                           task.string() + " --out " + struck.string());
  ASSERT_EQ(s.status, 0) << s.err;
  const auto summary = nlohmann::json::parse(slurp(struck / "baseline/summary.json"));
  ASSERT_EQ(summary["strikes"].size(), 1u);
  const auto& st = summary["strikes"][0];
  EXPECT_TRUE(st["struck"].get<bool>());
  EXPECT_EQ(st["why"], "tightest margin");
  EXPECT_GT(st["peak_force_N"].get<double>(), 0.0);
  EXPECT_NE(slurp(struck / "report.md").find("Check 3: strikes of the ISO/TS 15066 body-region rig"), std::string::npos);
}

}  // namespace
