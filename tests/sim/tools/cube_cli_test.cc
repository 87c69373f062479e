// The cube command as a user runs it: a sharded run merged equals the single run byte for
// byte, the optimiser's JSON, and the bad-input cases (exit 2, message, nothing written).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/render/plot.h"
#include "sim/workspace/spearman.h"
#include "tests/support/hostile_cases.h"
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
    EXPECT_EQ(slurp(single / f), slurp(merged / f)) << f;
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
  if (!mrms::render::check_plotter_available().available) GTEST_SKIP() << "gnuplot with pngcairo/svg not installed";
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
  const fs::path cfg = mrms::testing::fresh_created_temp_dir("cube_cli_bad_config") / "cube_cli_bad.yaml";
  std::ofstream(cfg) << "grid_points: 3\nq7_sample: 10\n";
  ToolRun r = run("sweep --no-plots --config " + cfg.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("q7_sample: unknown key"), std::string::npos) << r.err;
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
  EXPECT_EQ(slurp(out / "cube.csv"), before);
  r = run("sweep" + kSmall20 + "--force --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(out / "cube.csv"), before);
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

namespace {

TEST(CubeCliTest, CorrelateReplaysPosturesAlongTheManifold) {
  const fs::path out = fresh_dir("cube_cli_correlate");
  const ToolRun r = run("correlate --n 5 --q7-samples 72 --no-plots --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["postures"].get<int>(), 5);
  // 5 data rows + header
  const std::string csv = slurp(out / "correlate.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  // the summary's rank correlations are those of the written rows: recomputed from the
  // CSV's columns (10 significant digits keep the ranks of 5 distinct values)
  std::map<std::string, std::vector<double>> col;
  std::istringstream lines(csv);
  std::string line, header;
  std::getline(lines, header);
  std::vector<std::string> names;
  for (std::istringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  while (std::getline(lines, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; std::getline(cells, cell, ','); ++c) col[names.at(c)].push_back(std::stod(cell));
  }
  const std::vector<double>& peak = col.at("peak_force_300hz_N");
  ASSERT_EQ(peak.size(), 5u);
  const std::pair<const char*, const char*> metrics[] = {
      {"mrm", "mrm_kg"}, {"reflected_mass_normal", "reflected_mass_normal_kg"}, {"gim", "gim_kg1.5"}};
  for (const auto& [key, column] : metrics) {
    const double rho = j["spearman_peak_300hz"][key].get<double>();
    EXPECT_NEAR(rho, mrms::workspace::spearman_rho(peak, col.at(column)), 1e-12) << key;
  }
  const ToolRun bad = run("correlate --task q_mid --no-plots --out " + fresh_dir("cube_cli_correlate_bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("q_mid"), std::string::npos) << bad.err;
}

}  // namespace


// ---- hostile input: exit 2 naming the culprit, nothing on stdout, output untouched ----

namespace hostile {

using mrms::testing::HostileCase;

fs::path watched_folder(const std::string& name) {
  const fs::path out = fresh_dir(name);
  fs::create_directories(out / "empty_dir");
  std::ofstream(out / "notes.txt") << "a user's file\n";
  return out;
}

TEST(CubeCliTest, HostileConfigFilesExit2NamingTheFileAndKey) {
  const fs::path out = watched_folder("cube_cli_hostile_config");
  const std::string sweep = "sweep --no-plots --grid 2 --q7-samples 4 --out {out}/c --config ";
  mrms::testing::expect_hostile_cases(
      "cube",
      {
          {sweep + "{out}/empty_dir", 2, "config file '{out}/empty_dir' is a directory"},
          {sweep + "{out}/missing.yaml", 2, "cannot read config file '{out}/missing.yaml'"},
          {sweep + "{data}/cube/duplicate_key.yaml", 2, "duplicate_key.yaml: side_m: duplicate key"},
          {sweep + "{data}/yaml/complex_key.yaml", 2, "complex_key.yaml: top level: complex mapping key"},
          {sweep + "{data}/cube/side_out_of_range.yaml", 2, "side_out_of_range.yaml: side_m: expected a value in [0, 2] m"},
          {sweep + "{data}/cube/velocity_out_of_range.yaml", 2,
           "velocity_out_of_range.yaml: velocity_mps: expected a value in [0, 5] m/s, got 1e+09"},
          {sweep + "{data}/cube/non_utf8_value.yaml", 2, "non_utf8_value.yaml: point: expected UTF-8 text, got 'tcp\\xFF'"},
          {sweep + "{data}/cube/unknown_key.yaml", 2,
           "unknown_key.yaml: q7_sample: unknown key (valid here: centre_m, force_rel_tol, grid_points, point, q7_samples, "
           "radial_bin_m, region, side_m, task, tool_yaw_rad, velocity_mps)"},
          {sweep + "{data}/cube/grid_points_not_integer.yaml", 2, "grid_points_not_integer.yaml: grid_points: expected an integer, got 2.5"},
      },
      out);
  fs::remove_all(out);
}

TEST(CubeCliTest, HostileValuesExit2NamingTheOption) {
  const fs::path out = watched_folder("cube_cli_hostile_values");
  const std::string sweep = "sweep --no-plots --out {out}/c ";
  mrms::testing::expect_hostile_cases(
      "cube",
      {
          {sweep + "--threads -1", 2, "--threads: expected an integer in [1, 1024], got '-1'"},
          {sweep + "--threads 0", 2, "--threads: expected an integer in [1, 1024], got '0'"},
          {sweep + "--grid 0", 2, "--grid: expected an integer in [1, 1000], got '0'"},
          {sweep + "--grid 3.5", 2, "--grid: expected an integer"},
          {sweep + "--q7-samples 2000000000", 2, "--q7-samples: expected an integer in [2, 100000]"},
          {"enumerate --posture q_min --q7-samples 2000000000", 2, "--q7-samples: expected an integer in [2, 100000]"},
          {"enumerate --posture q_min --q7-samples -1", 2, "--q7-samples: expected an integer"},
          {"optimise --json --tcp 0.515,0,0.226 --tool-yaw nan", 2, "--tool-yaw: expected a finite number, got 'nan'"},
          {"optimise --json --tcp 0.515,0,0.226 --tool-yaw 1e9", 2, "--tool-yaw: expected a value in"},
          {"optimise --json --tcp 0.515,0,0.226 --database {out}/empty_dir", 2,
           "minima database '{out}/empty_dir' is a directory"},
          {"optimise --json --tcp 0.515,0,0.226 --database {out}/notes.txt", 2, "notes.txt: not a minima database"},
          {"optimise --json --posture q_min --manipulability-weight nan", 2, "--manipulability-weight"},
          {"optimise --json --tcp 1e300,0,0.2", 2, "--tcp (item 1): expected a value in [-2, 2] m, got 1e+300"},
          {"optimise --json --posture \"$(printf 'q_min\\377')\"", 2, "expected UTF-8 text, got 'q_min\\xFF'"},
          {"sweep --no-plots --out \"$(printf '{out}/c\\376')\"", 2, "expected UTF-8 text"},
          {"correlate --no-plots --n 1000000000 --out {out}/c", 2, "--n: expected a count in [3, 1000]"},
      },
      out);
  fs::remove_all(out);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(CubeCliTest, CorruptShardHeadersAreRefusedByName) {
  const fs::path parts = fresh_dir("cube_cli_corrupt_parts");
  ASSERT_EQ(run("sweep --grid 2 --q7-samples 4 --no-plots --threads 1 --shard 1/2 --out " + parts.string()).status, 0);
  const std::string good = slurp(parts / "shard-1-of-2.csv");
  const fs::path out = watched_folder("cube_cli_corrupt");
  const struct {
    const char* name;
    std::string text, message;
  } cases[] = {
      {"negative shard", replaced(good, "# shard: 1/2", "# shard: -1/2"), "shard K: expected an integer in [1, 2], got '-1'"},
      {"negative count", replaced(good, "# shard: 1/2", "# shard: 1/-2"), "shard N: expected an integer in [1, 1000000], got '-2'"},
      {"huge count", replaced(good, "# shard: 1/2", "# shard: 1/99999999999"), "shard N: expected an integer"},
      {"shard beyond count", replaced(good, "# shard: 1/2", "# shard: 3/2"), "shard K: expected an integer in [1, 2]"},
      {"negative points", replaced(good, "# points: 8", "# points: -8"), "points: expected an integer in [1, 1000000000]"},
      {"float points", replaced(good, "# points: 8", "# points: 1e300"), "points: expected an integer"},
      {"points not the grid", replaced(good, "# points: 8", "# points: 9"), "points 9 do not match the config's grid of 8"},
      {"grid in config", replaced(good, "\"grid_points\":2", "\"grid_points\":-2"), "grid_points"},
      {"float grid in config", replaced(good, "\"grid_points\":2", "\"grid_points\":2.5"), "grid_points: expected an integer"},
      {"corrupt index", replaced(good, "\n0,", "\n1e300,"), "column index: expected an integer"},
      {"invalid UTF-8 config", replaced(good, "\"tcp\"", "\"tc\xff\""), "sweep file config line"},
  };
  for (const auto& c : cases) {
    std::ofstream(parts / "bad.csv", std::ios::binary) << c.text;
    mrms::testing::expect_hostile_cases(
        "cube", {{"merge --no-plots --out {out}/merged " + (parts / "bad.csv").string(), 2, c.message}}, out);
  }
  fs::remove_all(parts);
  fs::remove_all(out);
}

}  // namespace hostile

namespace hostile {

// A gnuplot that passes the terminal check and then fails: the sweep fails after its
// staging folder holds files, and must leave the output folder as it was (exit 4).
TEST(CubeCliTest, FailingPlotterLeavesTheOutputFolderAsItWas) {
  const fs::path out = watched_folder("cube_cli_failing_plotter");
  ASSERT_EQ(run("sweep --no-plots --grid 2 --q7-samples 4 --threads 1 --out " + (out / "c").string()).status, 0);
  const fs::path bin = fresh_dir("cube_cli_fake_gnuplot");
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\n"
                                    "if [ \"$1\" = -e ] && [ \"$2\" = 'set terminal pngcairo; set terminal svg' ]; then exit 0; fi\n"
                                    "echo 'fake gnuplot: failing on purpose' >&2\nexit 1\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  ::setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  mrms::testing::expect_hostile_cases(
      "cube",
      {
          {"sweep --grid 2 --q7-samples 4 --threads 1 --out {out}/new", 4, "fake gnuplot: failing on purpose"},
          {"sweep --grid 2 --q7-samples 4 --threads 1 --force --out {out}/c", 4, "gnuplot failed"},
      },
      out);
  ::setenv("PATH", path.c_str(), 1);
  fs::remove_all(bin);
  fs::remove_all(out);
}

}  // namespace hostile
