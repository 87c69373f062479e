// The cube command as a user runs it: a sharded run merged equals the single run byte for
// byte, the optimiser's JSON, and the bad-input cases (exit 2, message, nothing written).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/workspace/cube_plots.h"
#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;

using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("cube", args); }

std::string slurp(const fs::path& p) { return mrms::testing::read_file(p); }
fs::path fresh_dir(const std::string& name) { return mrms::testing::fresh_temp_dir(name); }

const std::string kSmall = " --grid 3 --q7-samples 16 --no-plots ";
const std::string kSmall20 = " --grid 3 --q7-samples 20 --no-plots ";

TEST(CubeCliTest, MergedShardsEqualTheSingleRun) {
  const fs::path single = fresh_dir("cube_cli_single"), parts = fresh_dir("cube_cli_parts"),
                 merged = fresh_dir("cube_cli_merged");
  ASSERT_EQ(run("sweep" + kSmall + "--threads 2 --out " + single.string()).status, 0);
  for (const char* k : {"1/3", "2/3", "3/3"}) {
    const ToolRun r = run("sweep" + kSmall + "--threads 1 --shard " + std::string(k) + " --out " + parts.string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const ToolRun m = run("merge --no-plots --out " + merged.string() + " " + (parts / "shard-3-of-3.csv").string() + " " +
                       (parts / "shard-1-of-3.csv").string() + " " + (parts / "shard-2-of-3.csv").string());
  ASSERT_EQ(m.status, 0) << m.err;
  for (const char* f : {"cube.csv", "minima.csv", "radial.csv", "summary.json"}) {
    EXPECT_TRUE(slurp(single / f) == slurp(merged / f)) << f;
    EXPECT_FALSE(slurp(single / f).empty()) << f;
  }
  // a missing part is refused and writes nothing
  const fs::path incomplete = fresh_dir("cube_cli_incomplete");
  const ToolRun bad = run("merge --no-plots --out " + incomplete.string() + " " + (parts / "shard-1-of-3.csv").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("missing"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(incomplete));
}

TEST(CubeCliTest, PlotsAreWritten) {
  if (!mrms::workspace::gnuplot_available()) GTEST_SKIP() << "gnuplot with pngcairo/svg not installed";
  const fs::path out = fresh_dir("cube_cli_plots");
  const ToolRun r = run("sweep --grid 3 --q7-samples 16 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"fig6.png", "fig6.svg", "fig6_excess.png", "fig7.png", "fig7.svg"}) {
    const std::string png = slurp(out / f);
    EXPECT_GT(png.size(), 1000u) << f;
  }
  EXPECT_EQ(slurp(out / "fig6.png").substr(1, 3), "PNG");
}

TEST(CubeCliTest, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = fresh_dir("cube_cli_bad");
  const fs::path cfg = fs::path(::testing::TempDir()) / "cube_cli_bad.yaml";
  std::ofstream(cfg) << "grid_points: 3\nq7_sample: 10\n";
  ToolRun r = run("sweep --no-plots --config " + cfg.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown key 'q7_sample'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("sweep" + kSmall + "--shard 4/3 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  r = run("sweep" + kSmall + "--threads 0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
  r = run("optimise --q 1,2,3");
  EXPECT_EQ(r.status, 2);
  r = run("optimise --posture q_max --tcp 0.5,0,0.3");
  EXPECT_EQ(r.status, 2);
}

TEST(CubeCliTest, ExistingOutputNeedsForce) {
  const fs::path out = fresh_dir("cube_cli_force");
  ASSERT_EQ(run("sweep" + kSmall + "--out " + out.string()).status, 0);
  const std::string before = slurp(out / "cube.csv");
  ToolRun r = run("sweep" + kSmall20 + "--out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(out / "cube.csv") == before);
  r = run("sweep" + kSmall20 + "--force --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(slurp(out / "cube.csv") != before);
  // --force never replaces a folder that is not a cube result
  const fs::path other = fresh_dir("cube_cli_other");
  fs::create_directories(other);
  std::ofstream(other / "precious.txt") << "keep";
  r = run("sweep" + kSmall + "--force --out " + other.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(fs::exists(other / "precious.txt"));
}

TEST(CubeCliTest, OptimiseFromQmaxLowersTheMrm) {
  const ToolRun r = run("optimise --posture q_max --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["mrm_kg"].get<double>(), j["mrm_start_kg"].get<double>());
  EXPECT_LT(j["pose_error_m"].get<double>(), 1e-8);
}

TEST(CubeCliTest, EnumerateListsConfigurations) {
  const ToolRun r = run("enumerate --posture q_min");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("interval,branch,point,q1_rad", 0), 0u);
  EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 50);
  // every interval is listed with both ends
  EXPECT_NE(r.out.find(",lo:"), std::string::npos);
  size_t lo = 0, hi = 0;
  for (size_t p = r.out.find(",lo:"); p != std::string::npos; p = r.out.find(",lo:", p + 1)) ++lo;
  for (size_t p = r.out.find(",hi:"); p != std::string::npos; p = r.out.find(",hi:", p + 1)) ++hi;
  EXPECT_EQ(lo, hi);
  EXPECT_GT(lo, 0u);
}

}  // namespace

#ifdef MRMS_HAVE_COLLIDE
namespace {

TEST(CubeCliTest, CorrelateReplaysPosturesAlongTheManifold) {
  const fs::path out = fresh_dir("cube_cli_correlate");
  const ToolRun r = run("correlate --n 5 --q7-samples 72 --no-plots --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["postures"].get<int>(), 5);
  for (const char* k : {"mrm", "reflected_mass_normal", "gim"}) {
    const double rho = j["spearman_peak_300hz"][k].get<double>();
    EXPECT_GE(rho, -1.0);
    EXPECT_LE(rho, 1.0);
  }
  // 5 data rows + header
  const std::string csv = slurp(out / "correlate.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  const ToolRun bad = run("correlate --task q_mid --no-plots --out " + fresh_dir("cube_cli_correlate_bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("q_mid"), std::string::npos) << bad.err;
}

}  // namespace
#endif
