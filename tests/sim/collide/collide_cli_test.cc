// Tests the collide tool: bad input exits 2 with a clear message and writes nothing;
// results are byte-identical across runs; existing output is not overwritten.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;

using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("collide", args); }
std::string read(const fs::path& p) { return mrms::testing::read_file(p); }
fs::path fresh_dir(const std::string& name) { return mrms::testing::fresh_temp_dir("collide_cli_test_" + name); }

TEST(collide_Cli, UnknownScenarioListsTheValidOnes) {
  const fs::path d = fresh_dir("badscenario");
  const ToolRun r = run("--scenario III --out " + d.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("collide: error: unknown scenario 'III'; expected one of: I, II, all"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d));
}

TEST(collide_Cli, BadCommandLinesExit2) {
  EXPECT_EQ(run("--no-such-option").status, 2);
  EXPECT_EQ(run("--repeat zero").status, 2);
  const ToolRun r = run("--repeat 0 --out " + fresh_dir("r0").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--repeat"), std::string::npos);
  const ToolRun f = run("calibrate --fit I:q_mid");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("unknown Table I row 'I:q_mid'"), std::string::npos) << f.err;
}

TEST(collide_Cli, BadExperimentFileExits2NamingTheKey) {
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

TEST(collide_Cli, ResultsAreByteIdenticalAndNotOverwritten) {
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
