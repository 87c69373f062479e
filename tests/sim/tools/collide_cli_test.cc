// Tests the collide tool: bad input exits 2 with a clear message and writes nothing;
// results are byte-identical across runs; existing output is not overwritten.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/hostile_cases.h"
#include "tests/support/tool_run.h"
#include "tests/support/yaml_edit.h"

namespace {

namespace fs = std::filesystem;

using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("collide", args); }
std::string read(const fs::path& p) { return mrms::testing::read_file(p); }
fs::path fresh_dir(const std::string& name) { return mrms::testing::fresh_temp_dir("collide_cli_test_" + name); }

TEST(CollideCliTest, UnknownScenarioListsTheValidOnes) {
  const fs::path d = fresh_dir("badscenario");
  const ToolRun r = run("--scenario III --out " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("collide: error: unknown scenario 'III'; expected one of: I, II, all"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d));
}

TEST(CollideCliTest, BadCommandLinesExit2) {
  EXPECT_EQ(run("--no-such-option").status, 2);
  EXPECT_EQ(run("--repeat zero").status, 2);
  const ToolRun r = run("--repeat 0 --out " + fresh_dir("r0").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--repeat"), std::string::npos);
  const ToolRun f = run("calibrate --fit I:q_mid");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("unknown Table I row 'I:q_mid'"), std::string::npos) << f.err;
}

TEST(CollideCliTest, BadExperimentFileExits2NamingTheKey) {
  const fs::path d = fresh_dir("badfile");
  fs::create_directories(d);
  std::string text = read(fs::path(MRMS_SOURCE_DIR) / "experiments/table1.yaml");
  text.replace(text.find("rate_hz: 300"), 12, "rate_hz: fast");
  std::ofstream(d / "bad.yaml") << text;
  const ToolRun r = run("--experiment " + (d / "bad.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("rig.sensor.rate_hz: expected a number, got 'fast'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_EQ(run("--experiment " + (d / "missing.yaml").string()).status, 2);
}

TEST(CollideCliTest, ResultsAreByteIdenticalAndNotOverwritten) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  ASSERT_EQ(run("--scenario I --out " + a.string()).status, 0);
  ASSERT_EQ(run("--scenario I --out " + b.string()).status, 0);
  for (const char* f : {"table1.json", "table1.csv", "table1.md", "run_I_q_min.json", "run_I_q_min_series.csv",
                        "run_I_q_max_300hz.csv"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(read(a / f), read(b / f)) << f;
  }
  const std::string before = read(a / "table1.json");
  const ToolRun again = run("--scenario I --out " + a.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("exists; use --force"), std::string::npos);
  EXPECT_EQ(read(a / "table1.json"), before);
  EXPECT_EQ(run("--scenario I --force --out " + a.string()).status, 0);
}

}  // namespace

// ---- hostile input: exit 2 naming the culprit, nothing on stdout, output untouched ----

namespace {

using mrms::testing::HostileCase;

std::string shipped_experiment() { return read(fs::path(MRMS_SOURCE_DIR) / "experiments/table1.yaml"); }

// A folder with what a user may have in it: a previous result and an unrelated file.
fs::path watched_folder(const std::string& name) {
  const fs::path out = fresh_dir(name);
  fs::create_directories(out / "previous");
  std::ofstream(out / "previous" / "table1.csv") << "an earlier result\n";
  std::ofstream(out / "notes.txt") << "a user's file\n";
  return out;
}

TEST(CollideCliTest, HostileCommandLinesExit2NamingTheOption) {
  const fs::path out = watched_folder("hostile_cli");
  const fs::path in = fresh_dir("hostile_cli_inputs");
  fs::create_directories(in);
  std::ofstream(in / "short.yaml") << mrms::testing::with_yaml_value(shipped_experiment(), "postures.q_min", "[1.81, -1.76]");
  const std::string short_exp = " --experiment " + (in / "short.yaml").string();
  mrms::testing::expect_hostile_cases(
      "collide",
      {
          {"--scenario I --perturb --seed -1 --out {out}/r", 2, "--seed: expected an integer in [0, 9223372036854775807], got '-1'"},
          {"--scenario I --perturb --seed 18446744073709551616 --out {out}/r", 2, "--seed: expected an integer"},
          {"--scenario I --perturb --seed 1e3 --out {out}/r", 2, "--seed: expected an integer"},
          {"--scenario I --repeat 1000000000 --out {out}/r", 2, "--repeat: expected a count in [1, 1000]"},
          {"--print-mjcf --posture q_min" + short_exp, 2, "--posture q_min (" + (in / "short.yaml").string() + ")"},
          {"--save-mjcf {out}/rig.xml --posture q_min" + short_exp, 2, "--posture q_min"},
          {"--scenario I --out {out}/r --experiment {out}/previous", 2, "experiment file '{out}/previous' is a directory"},
          {"--scenario I --out \"$(printf '{out}/r\\377')\"", 2, "expected UTF-8 text, got '{out}/r\\xFF'"},
          {"--scenario I --out {out}/r --experiment \"$(printf '{out}/\\351t\\351.yaml')\"", 2, "expected UTF-8 text"},
          {"--scenario I --out {out}/r --fps nan", 2, "--fps"},
      },
      out);
  fs::remove_all(out);
  fs::remove_all(in);
}

TEST(CollideCliTest, ExperimentValuesOutOfRangeExit2NamingTheKey) {
  const fs::path out = watched_folder("hostile_values");
  const fs::path in = fresh_dir("hostile_values_inputs");
  fs::create_directories(in);
  const struct {
    const char* path;
    const char* value;
    const char* message;
  } edits[] = {
      {"scenarios.I.velocity_mps", "1e9", "scenarios.I.velocity_mps: expected a value in [0.001, 2] m/s, got 1e+09"},
      {"scenarios.I.velocity_mps", "1e-300", "scenarios.I.velocity_mps: expected a value in [0.001, 2] m/s, got 1e-300"},
      {"simulation.timestep_s", "1e-300", "simulation.timestep_s: expected a value in [1e-06, 0.001] s"},
      // inside the absolute range but too coarse for the 300 Hz sensor's filter
      {"simulation.timestep_s", "5e-4", "simulation.timestep_s: expected at most 1/(10 rig.sensor.rate_hz)"},
      {"simulation.ik_step_m", "1e-300", "simulation.ik_step_m: expected a value in [1e-06, 0.01] m"},
      {"rig.sensor.filter_cutoff_hz", "200", "rig.sensor.filter_cutoff_hz: expected a value in [0, 150] Hz"},
      {"perturb.velocity_rel", "1.5", "perturb.velocity_rel: expected a value in [0, 0.5]"},
      {"perturb.modulus_rel", "2", "perturb.modulus_rel: expected a value in [0, 0.5]"},
      {"perturb.pendulum_mass_rel", "1", "perturb.pendulum_mass_rel: expected a value in [0, 0.5]"},
      {"rig.pendulum.arm_mass_kg", "1e-30", "rig.pendulum.arm_mass_kg: expected a value in [0.001, 50] kg"},
      {"rig.cover.thickness_m", "1e300", "rig.cover.thickness_m: expected a value in"},
      {"strike.direction", "[1e200, 0, 0]", "strike.direction[0]: expected a value in"},
      {"strike.point", "\"tcp\xff\"", "strike.point: expected UTF-8 text, got 'tcp\\xFF'"},
      {"postures", "{\"q_\xc3\x28\": [1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27]}", "postures: key 'q_\\xC3(': expected UTF-8 text"},
      {"scenarios", "{? [I, II] : {velocity_mps: 0.3}}", "scenarios: complex mapping key"},
  };
  std::vector<HostileCase> cases;
  int k = 0;
  for (const auto& e : edits) {
    const fs::path f = in / ("variant" + std::to_string(k++) + ".yaml");
    std::ofstream(f, std::ios::binary) << mrms::testing::with_yaml_value(shipped_experiment(), e.path, e.value);
    cases.push_back({"--scenario I --perturb --out {out}/r --experiment " + f.string(), 2, f.string() + ": " + e.message});
  }
  // a duplicate key: yaml-cpp would let the first win silently
  std::ofstream(in / "duplicate.yaml") << shipped_experiment() << "\nscenarios:\n  I: {velocity_mps: 0.15}\n";
  cases.push_back({"--scenario I --out {out}/r --experiment " + (in / "duplicate.yaml").string(), 2,
                   (in / "duplicate.yaml").string() + ": scenarios: duplicate key"});
  mrms::testing::expect_hostile_cases("collide", cases, out);
  fs::remove_all(out);
  fs::remove_all(in);
}

// The study commands and the report's explanation refuse bad values before any run and
// leave the output folder as it was.
TEST(collide_Cli, StudyCommandsRefuseBadValuesExit2NamingTheOption) {
  const fs::path out = watched_folder("hostile_study_cli");
  mrms::testing::expect_hostile_cases(
      "collide",
      {
          {"--scenario I --explain bogus --out {out}/r", 2, "--explain: expected none, fast or full, got 'bogus'"},
          {"--scenario I --explain full --threads 0 --out {out}/r", 2, "--threads: expected an integer in [1, 256], got '0'"},
          {"--scenario I --explain full --threads 2.5 --out {out}/r", 2, "--threads: expected an integer in [1, 256], got '2.5'"},
          {"sensitivity --levels 1 --out {out}/s", 2, "--levels: expected an integer in [2, 100], got '1'"},
          {"sensitivity --threads 300 --out {out}/s", 2, "--threads: expected an integer in [1, 256], got '300'"},
          {"calibrate --starts 0 --out {out}/c", 2, "--starts: expected an integer in [1, 1000], got '0'"},
          {"calibrate --max-evals x --out {out}/c", 2, "--max-evals: expected an integer in [1, 100000], got 'x'"},
          {"--scenario I --explain fast --out {out}/r --experiment {out}/previous", 2, "is a directory"},
          {"map --threads -1 --no-sim --out {out}/m", 2, "--threads: expected a count >= 1, got -1"},
          {"map --shard 3/2 --out {out}/m", 2, "--shard: expected integers 1 <= K <= N, got '3/2'"},
          {"map --shard 1/2 --no-sim --out {out}/m", 2, "--shard splits the simulated map: drop --no-sim"},
          {"map --merge {out}/no-such-part.csv --out {out}/m", 2, "cannot read map part '{out}/no-such-part.csv'"},
          {"map --map {out}/no-such-map.yaml --no-sim --out {out}/m", 2, "cannot read map file '{out}/no-such-map.yaml'"},
          {"sensitivity --seed -1 --out {out}/s", 2, "--seed: expected an integer in [0, 9223372036854775807], got '-1'"},
          {"sensitivity --params nope --out {out}/s", 2, "unknown parameter 'nope'; expected one of: strike.azimuth_deg"},
          {"sensitivity --levels 3 --out {out}/s", 2, "--levels: expected an even count >= 2, got 3"},
          {"sensitivity --trajectories 0 --out {out}/s", 2, "--trajectories"},
          {"calibrate --free nope --out {out}/c", 2, "unknown parameter 'nope'"},
          {"calibrate --free controller.feedforward --out {out}/c", 2, "'controller.feedforward' is a switch"},
          {"calibrate --free cover.thickness_m,cover.thickness_m --out {out}/c", 2, "'cover.thickness_m' named twice"},
          {"calibrate --free-set =a --out {out}/c", 2, "--free-set: expected NAME=a,b,..., got '=a'"},
          {"calibrate --free cover.thickness_m --fit I:q_mid --out {out}/c", 2, "unknown Table I row 'I:q_mid'"},
          {"calibrate --free cover.thickness_m --synthetic cover.thickness_m --out {out}/c", 2,
           "--synthetic: expected name=value, got 'cover.thickness_m'"},
          {"calibrate --free cover.thickness_m --starts 0 --out {out}/c", 2, "--starts"},
      },
      out);
  fs::remove_all(out);
}

// The report's section "Why the replay differs from Table I": on by default (the fast
// level), absent with --explain none; the Table I files are the same either way.
TEST(collide_Cli, ReportExplainsTheRatiosUnlessAskedNotTo) {
  const fs::path a = fresh_dir("explain_default"), b = fresh_dir("explain_none");
  ASSERT_EQ(run("--scenario I --no-plots --quiet --out " + a.string()).status, 0);
  ASSERT_EQ(run("--scenario I --no-plots --quiet --explain none --out " + b.string()).status, 0);
  const std::string with = mrms::testing::read_file(a / "report.md"), without = mrms::testing::read_file(b / "report.md");
  EXPECT_NE(with.find("## Why the replay differs from Table I"), std::string::npos);
  EXPECT_NE(with.find("### Conclusion"), std::string::npos);
  EXPECT_NE(with.find("why/map_eq16_tcp.csv"), std::string::npos) << "the map's data linked";
  EXPECT_TRUE(fs::exists(a / "why" / "map_eq16_tcp.csv"));
  EXPECT_EQ(without.find("Why the replay differs"), std::string::npos);
  EXPECT_FALSE(fs::exists(b / "why"));
  for (const char* f : {"table1.json", "table1.csv", "table1.md", "run_I_q_min.json", "run_I_q_max_300hz.csv"})
    EXPECT_EQ(mrms::testing::read_file(a / f), mrms::testing::read_file(b / f)) << f;
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
