// Where the shipped data is found at run time (src/common/data_path.h): the environment
// variable first, else share/mrm_suite next to the program's bin/ folder, else an error
// naming the variable; a copied tool far from any share folder shows the last two.

#include "src/common/data_path.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "src/common/errors.h"
#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;

// Restores MRMS_DATA_DIR when a test ends (tests run one per process, but also together
// when the binary is run by hand).
class DataPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("MRMS_DATA_DIR")) saved_ = v, had_ = true;
    ::unsetenv("MRMS_DATA_DIR");
  }
  void TearDown() override {
    if (had_) ::setenv("MRMS_DATA_DIR", saved_.c_str(), 1);
    else ::unsetenv("MRMS_DATA_DIR");
  }

 private:
  std::string saved_;
  bool had_{false};
};

TEST_F(DataPathTest, BuildTreeShareFolderLinksToTheSources) {
  // this test binary lives in build/tests: ../share/mrm_suite is the build tree's folder
  const fs::path dir = mrms::data_dir();
  EXPECT_EQ(dir, mrms::installed_data_dir());
  EXPECT_EQ(dir.filename(), "mrm_suite");
  EXPECT_TRUE(fs::equivalent(dir / "models", fs::path(MRMS_SOURCE_DIR) / "models"));
  EXPECT_TRUE(fs::equivalent(dir / "experiments", fs::path(MRMS_SOURCE_DIR) / "experiments"));
  // files are named by the path they resolve to: the source file
  EXPECT_EQ(mrms::data_file("models/panda/panda.urdf"), fs::path(MRMS_SOURCE_DIR) / "models/panda/panda.urdf");
  EXPECT_TRUE(fs::is_regular_file(mrms::data_file("models/panda/panda.urdf")));
}

TEST_F(DataPathTest, EnvironmentVariableWins) {
  ::setenv("MRMS_DATA_DIR", "/nonexistent/mrms-data", 1);
  // taken as given: a missing file below it is reported by whoever opens it, with its path
  EXPECT_EQ(mrms::data_dir(), fs::path("/nonexistent/mrms-data"));
  EXPECT_EQ(mrms::data_file("experiments/table1.yaml"), fs::path("/nonexistent/mrms-data/experiments/table1.yaml"));
  ::setenv("MRMS_DATA_DIR", "", 1);  // empty counts as unset
  EXPECT_EQ(mrms::data_dir(), mrms::installed_data_dir());
}

// A tool copied into a folder with no share/mrm_suite beside it: the error names the
// variable and the folder looked in; with the variable set the same copy works.
TEST_F(DataPathTest, ToolWithoutShareFolderNeedsTheVariable) {
  const fs::path root = mrms::testing::fresh_temp_dir("mrms_data_path_test");
  fs::create_directories(root / "bin");
  fs::copy_file(fs::path(mrms::testing::bin_dir()) / "mrm", root / "bin" / "mrm");
  const std::string tool = (root / "bin" / "mrm").string();
  const mrms::testing::ToolRun missing = mrms::testing::run_command(tool + " --posture q_min --json");
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_EQ(missing.out, "");
  EXPECT_NE(missing.err.find("MRMS_DATA_DIR"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find((root / "share" / "mrm_suite").string()), std::string::npos) << missing.err;

  const mrms::testing::ToolRun with_env =
      mrms::testing::run_command("MRMS_DATA_DIR=" + std::string(MRMS_SOURCE_DIR) + " " + tool + " --posture q_min --json");
  EXPECT_EQ(with_env.status, 0) << with_env.err;
  const mrms::testing::ToolRun in_tree = mrms::testing::run_tool("mrm", "--posture q_min --json");
  EXPECT_EQ(with_env.out, in_tree.out);
  fs::remove_all(root);
}

}  // namespace
