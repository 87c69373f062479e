// Tests src/common/staged_output.h: outputs appear complete or not at all, failures leave
// the folder as it was, and partials are hidden and named for what they are.
#include "src/common/staged_output.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include "src/common/errors.h"
#include "tests/support/tool_run.h"

namespace mrms {
namespace {

namespace fs = std::filesystem;
using mrms::testing::snapshot;

TEST(StagedOutputTest, FileIsRenamedIntoPlaceOnlyOnCommit) {
  const fs::path dir = mrms::testing::fresh_temp_dir("staged_file");
  fs::create_directories(dir);
  {
    StagedFile f(dir / "a.txt");
    EXPECT_EQ(f.partial().parent_path(), dir);
    EXPECT_EQ(f.partial().filename().string().rfind(".a.txt.partial-" + std::to_string(::getpid()) + "-", 0), 0u)
        << f.partial();
    f.write("hello");
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    f.commit();
  }
  EXPECT_EQ(mrms::testing::read_file(dir / "a.txt"), "hello");
  struct stat st;
  ASSERT_EQ(::stat((dir / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  const auto before = snapshot(dir);
  {
    StagedFile f(dir / "a.txt");
    f.write("half");
  }  // not committed: the old file stays, the partial goes
  EXPECT_EQ(snapshot(dir), before);
  fs::remove_all(dir);
}

TEST(StagedOutputTest, MissingFolderIsAnOutputErrorNamingIt) {
  const fs::path dir = mrms::testing::fresh_temp_dir("staged_missing");
  try {
    StagedFile f(dir / "sub" / "a.txt");
    FAIL() << "accepted a missing folder";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "sub").string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(StagedFolder(dir / "sub" / "out"), OutputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(StagedOutputTest, FolderReplacesTheTargetOnlyOnCommit) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_folder");
  fs::create_directories(root / "out");
  std::ofstream(root / "out" / "old.txt") << "old";
  const auto before = snapshot(root);
  {
    StagedFolder f(root / "out");
    f.write("new.txt", "new");
  }
  EXPECT_EQ(snapshot(root), before);
  {
    StagedFolder f(root / "out");
    f.write("new.txt", "new");
    f.commit();
  }
  EXPECT_FALSE(fs::exists(root / "out" / "old.txt"));
  EXPECT_EQ(mrms::testing::read_file(root / "out" / "new.txt"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  fs::remove_all(root);
}

TEST(StagedOutputTest, FailedMultiFileWriteLeavesNothing) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_multi");
  fs::create_directories(root);
  // a name that cannot be created (a folder component that is a file) fails the second
  // file after the first is staged: neither may remain, nor the folder this call created
  std::ofstream(root / "blocker") << "x";
  const auto before = snapshot(root);
  EXPECT_THROW(write_output_files(root / "new" / "deeper", {{"a.txt", "a"}, {"../../blocker/b.txt", "b"}}, false),
               OutputError);
  EXPECT_EQ(snapshot(root), before);
  write_output_files(root / "new", {{"a.txt", "a"}, {"b.txt", "b"}}, false);
  EXPECT_EQ(mrms::testing::read_file(root / "new" / "b.txt"), "b");
  fs::remove_all(root);
}

TEST(StagedOutputTest, KilledWriterLeavesOnlyAHiddenPartial) {
  // a child stages a file and is killed with SIGKILL before it commits: the target must not
  // exist; what remains is a hidden partial named after the target
  const fs::path dir = mrms::testing::fresh_temp_dir("staged_killed");
  fs::create_directories(dir);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    StagedFile f(dir / "result.json");
    f.write("{\"partial\": ");
    ::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(dir / "result.json"));
  int partials = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.rfind(".result.json.partial-" + std::to_string(child) + "-", 0), 0u) << name;
    ++partials;
  }
  EXPECT_EQ(partials, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrms
