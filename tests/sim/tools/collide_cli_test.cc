// Tests the collide tool: bad input exits 2 with a clear message and writes nothing;
// results are byte-identical across runs; existing output is not overwritten.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "src/io/result_manifest.h"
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
TEST(CollideCliTest, StudyCommandsRefuseBadValuesExit2NamingTheOption) {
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
          // issue 22: --synthetic values through the experiment file's own key ranges (before:
          // NaN forces judged "reproduces: yes", and SIGABRT for a negative plate mass)
          {"calibrate --free cover.thickness_m --synthetic cover.thickness_m=-0.01 --out {out}/c", 2,
           "--synthetic cover.thickness_m = -0.01: expected a value in [0.0001, 0.1] m (the range of rig.cover.thickness_m "
           "in the experiment file)"},
          {"calibrate --free cover.thickness_m --synthetic plate.mass_kg=-1 --out {out}/c", 2,
           "--synthetic plate.mass_kg = -1: expected a value in [0.001, 50] kg (the range of rig.plate.mass_kg"},
          {"calibrate --free cover.thickness_m --synthetic controller.stiffness_scale=1e9 --out {out}/c", 2,
           "--synthetic controller.stiffness_scale -> element 0 = "},
          {"calibrate --free cover.thickness_m --synthetic controller.stiffness_scale=-1 --out {out}/c", 2,
           "--synthetic controller.stiffness_scale = -1: expected a factor > 0"},
          {"calibrate --free cover.thickness_m --synthetic controller.feedforward=0.5 --out {out}/c", 2,
           "--synthetic controller.feedforward = 0.5: expected 0 (off) or 1 (on)"},
          {"calibrate --free cover.thickness_m --synthetic sensor.phase_fraction=1 --out {out}/c", 2,
           "--synthetic sensor.phase_fraction = 1: expected a fraction in [0, 1)"},
          // two candidates of one name: the second's rows would overwrite the first's
          {"calibrate --free-set a=cover.thickness_m --free-set a=plate.mass_kg --out {out}/c", 2,
           "--free-set: the name 'a' is given twice"},
          {"calibrate --free cover.thickness_m --free-set free=plate.mass_kg --out {out}/c", 2,
           "--free-set: the name 'free' is given twice (--free is the set named free)"},
      },
      out);
  fs::remove_all(out);
}

// The report's section "Why the replay differs from Table I": on by default (the fast
// level), absent with --explain none; the Table I files are the same either way.
TEST(CollideCliTest, ReportExplainsTheRatiosUnlessAskedNotTo) {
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

// ---- a results folder is whole or absent (issue 22) ----

namespace {

// Absent, or complete: its manifest lists every file with its size (what cube merge and the
// other readers check) and the Table I result is there.
void expect_absent_or_complete(const fs::path& out, const std::string& when) {
  if (!fs::exists(out)) return;
  try {
    mrms::io::check_result_folder(out);
  } catch (const mrms::InputError& e) {
    ADD_FAILURE() << when << ": " << e.what();
  }
  EXPECT_TRUE(fs::is_regular_file(out / "table1.json")) << when;
}

// Runs collide with the commit-step hook (it stops itself at each step of its commit) and
// checks the folder at every stop; kills it at stop number kill_at (-1: never). Returns
// the number of stops seen.
int run_collide_stopping(const std::string& args, const fs::path& out, int kill_at) {
  const std::string cmd = "exec " + mrms::testing::bin_dir() + "/collide " + args + " >/dev/null 2>&1";
  const pid_t child = ::fork();
  if (child == 0) {
    ::setenv(mrms::OutputFolder::kStopAtCommitStepsEnv, "1", 1);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0, stops = 0;
  while (::waitpid(child, &status, WUNTRACED) == child && WIFSTOPPED(status)) {
    expect_absent_or_complete(out, args + ": stopped at commit step " + std::to_string(stops));
    ::kill(child, stops++ == kill_at ? SIGKILL : SIGCONT);
  }
  if (kill_at < 0 || kill_at >= stops) {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args;
  } else {
    EXPECT_TRUE(WIFSIGNALED(status)) << args;
  }
  expect_absent_or_complete(out, args + (kill_at >= 0 ? ": killed at step " + std::to_string(kill_at) : ": done"));
  return stops;
}

TEST(CollideCliTest, KillDuringTheCommitLeavesTheFolderAbsentOrComplete) {
  const fs::path root = fresh_dir("kill_commit");
  fs::create_directories(root);
  const fs::path out = root / "r";
  const std::string args = "--scenario I --no-plots --explain none --quiet --out " + out.string();
  // a new folder: absent until the rename, then complete (staged, synced, replaced, ...)
  const int steps = run_collide_stopping(args, out, -1);
  EXPECT_GE(steps, 5);
  ASSERT_TRUE(fs::exists(out / "manifest.json"));
  const std::string first = mrms::testing::read_file(out / "manifest.json");
  // --force over it, killed just after the exchange and just before it: the old or the new
  // result, whole; the lock died with the writer, so the next run goes ahead and leaves
  // nothing beside the folder
  run_collide_stopping("--force " + args, out, 2);
  const std::string second = mrms::testing::read_file(out / "manifest.json");
  EXPECT_NE(second, first) << "killed after the exchange: the new result";
  run_collide_stopping("--force " + args, out, 1);
  EXPECT_EQ(mrms::testing::read_file(out / "manifest.json"), second) << "killed before the exchange: the old result";
  run_collide_stopping("--force " + args, out, -1);
  EXPECT_NE(mrms::testing::read_file(out / "manifest.json"), second);
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1) << "leftovers beside the folder";
  fs::remove_all(root);
}

}  // namespace
