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
#include <map>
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
  EXPECT_FALSE(fs::exists(dir));
}

TEST(StagedOutputTest, FolderReplacesTheTargetOnlyOnCommit) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_folder");
  fs::create_directories(root / "out");
  std::ofstream(root / "out" / "old.txt") << "old";
  const auto before = snapshot(root);
  {
    OutputFolder f(root / "out", true, {"old.txt"});
    f.write("new.txt", "new");
    f.write("sub/deeper.txt", "deeper");
  }  // not committed: the old result stays, the staging folder and the lock go
  EXPECT_EQ(snapshot(root), before);
  {
    OutputFolder f(root / "out", true, {"old.txt"});
    f.write("new.txt", "new");
    f.write("sub/deeper.txt", "deeper");
    ASSERT_EQ(f.entries().size(), 2u);
    EXPECT_EQ(f.entries()[0].name, "new.txt");
    EXPECT_EQ(f.entries()[1].name, "sub/deeper.txt");
    EXPECT_EQ(f.entries()[1].bytes, 6u);
    f.commit();
  }
  EXPECT_FALSE(fs::exists(root / "out" / "old.txt"));
  EXPECT_EQ(mrms::testing::read_file(root / "out" / "new.txt"), "new");
  EXPECT_EQ(mrms::testing::read_file(root / "out" / "sub" / "deeper.txt"), "deeper");
  // nothing else beside it: no staging folder, no old result, no lock file
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  struct stat st;
  ASSERT_EQ(::stat((root / "out").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0755u);
  fs::remove_all(root);
}

TEST(StagedOutputTest, FolderIsReplacedOnlyWithForceAndOnlyIfItIsAResult) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_refuse");
  fs::create_directories(root / "result");
  std::ofstream(root / "result" / "table1.json") << "{}";
  fs::create_directories(root / "home");
  std::ofstream(root / "home" / "thesis.tex") << "years of work";
  std::ofstream(root / "file") << "x";
  fs::create_directory_symlink(root / "result", root / "link");
  fs::create_directories(root / "empty");
  const auto before = snapshot(root);
  const auto refused = [&](const fs::path& target, bool force, const std::string& message) {
    try {
      OutputFolder f(target, force, {"table1.json"});
      ADD_FAILURE() << target << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused(root / "result", false, "output '" + (root / "result").string() + "' exists; use --force to replace it");
  refused(root / "home", true, "exists and is not a previous result (no table1.json); not replacing it");
  refused(root / "file", true, "exists and is not a folder");
  refused(root / "link", true, "is a symbolic link");
  refused(root / ".", true, "expected the name of a folder");
  refused(root / "..", true, "expected the name of a folder");
  std::string nul = (root / "x").string();
  nul.push_back('\0');
  nul += "y";
  refused(fs::path(nul), true, "without NUL bytes");
  EXPECT_EQ(snapshot(root), before);
  // an empty folder is nobody's work: replaced without --force; a trailing '/' is the folder
  OutputFolder f(root.string() + "/empty/", false, {"table1.json"});
  f.write("table1.json", "{}");
  f.commit();
  EXPECT_TRUE(fs::is_regular_file(root / "empty" / "table1.json"));
  fs::remove_all(root);
}

TEST(StagedOutputTest, MissingParentsAreCreatedAndRemovedIfNothingIsCommitted) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_parents");
  fs::create_directories(root);
  { OutputFolder f(root / "a" / "b" / "out", false, {"x"}); }
  EXPECT_TRUE(fs::is_empty(root));
  {
    OutputFolder f(root / "a" / "b" / "out", false, {"x"});
    f.write("x", "1");
    f.commit();
  }
  EXPECT_EQ(mrms::testing::read_file(root / "a" / "b" / "out" / "x"), "1");
  fs::remove_all(root);
}

std::string host_name() {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  return host;
}

TEST(StagedOutputTest, SecondWriterIsRefusedNamingTheFirstUntilItEnds) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_lock");
  fs::create_directories(root);
  {
    OutputFolder first(root / "out", false, {"x"});
    try {
      OutputFolder second(root / "out", true, {"x"});
      FAIL() << "two writers of one folder";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("output '" + (root / "out").string() + "' is being written by PID " +
                                           std::to_string(::getpid()) + " on host " + host_name()),
                std::string::npos)
          << e.what();
    }
    first.write("x", "first");
    first.commit();
  }
  // released by the commit: the next writer (with --force) goes ahead
  OutputFolder third(root / "out", true, {"x"});
  third.write("x", "third");
  third.commit();
  EXPECT_EQ(mrms::testing::read_file(root / "out" / "x"), "third");
  fs::remove_all(root);
}

// A child writes "new" into target over "old" and stops itself at each commit step
// (the kill-test hook); returns the child's pid. The parent sees each stop with waitpid.
pid_t start_stopping_writer(const fs::path& target) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  ::setenv(OutputFolder::kStopAtCommitStepsEnv, "1", 1);
  if (!::freopen("/dev/null", "w", stderr)) ::_exit(5);  // the hook's "commit step NAME" lines
  try {
    OutputFolder f(target, true, {"a.txt"});
    f.write("a.txt", "new a");
    f.write("sub/b.txt", "new b, longer");
    f.commit();
  } catch (...) {
    ::_exit(3);
  }
  ::_exit(0);
}

// The folder is either the old result or the new one, each whole.
void expect_old_or_new(const fs::path& target, const std::map<std::string, std::string>& old_state,
                       const std::map<std::string, std::string>& new_state, const std::string& when) {
  const auto now = snapshot(target);
  EXPECT_TRUE(now == old_state || now == new_state) << when << ": the folder is neither the old result nor the new one";
}

TEST(StagedOutputTest, KillAtEveryCommitStepLeavesTheOldOrTheNewFolderWhole) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_kill");
  const fs::path target = root / "out";
  // (snapshot lists folders as "<dir>")
  const std::map<std::string, std::string> new_state = {
      {"a.txt", "new a"}, {"sub", "<dir>"}, {"sub/b.txt", "new b, longer"}};
  // the steps of commit(), in order (old_aside only where the file system cannot exchange)
  int steps = 0;
  for (int kill_at = 0;; ++kill_at) {
    fs::remove_all(root);
    fs::create_directories(target / "sub");
    std::ofstream(target / "a.txt") << "old a";
    std::ofstream(target / "sub" / "b.txt") << "old b";
    const auto old_state = snapshot(target);
    const pid_t child = start_stopping_writer(target);
    ASSERT_GT(child, 0);
    int status = 0, stops = 0;
    bool killed = false;
    while (true) {
      ASSERT_EQ(::waitpid(child, &status, WUNTRACED), child);
      if (!WIFSTOPPED(status)) break;
      // stopped at a step: what a kill at this instant leaves
      expect_old_or_new(target, old_state, new_state, "stopped at step " + std::to_string(stops));
      if (stops++ == kill_at) {
        ::kill(child, SIGKILL);
        killed = true;
      } else {
        ::kill(child, SIGCONT);
      }
    }
    if (!killed) {
      // ran through every step: the new result, and nothing beside it
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
      EXPECT_EQ(snapshot(target), new_state);
      EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
      steps = stops;
      break;
    }
    ASSERT_TRUE(WIFSIGNALED(status));
    expect_old_or_new(target, old_state, new_state, "killed at step " + std::to_string(kill_at));
    // the lock died with the writer; its leftovers are hidden and the next writer removes them
    for (const auto& e : fs::directory_iterator(root)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "out" || name[0] == '.') << name;
    }
    {
      OutputFolder next(target, true, {"a.txt"});
      next.write("a.txt", "next");
      next.commit();
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1) << "leftovers not removed";
  }
  EXPECT_GE(steps, 5);  // staged, synced, replaced, old_removed, unlocked
  fs::remove_all(root);
}

TEST(StagedOutputTest, HundredTrialsOfTwoConcurrentWritersNeverMixTheirFiles) {
  const fs::path root = mrms::testing::fresh_temp_dir("staged_race");
  const fs::path target = root / "out";
  int both_committed = 0, one_refused = 0;
  for (int trial = 0; trial < 100; ++trial) {
    fs::remove_all(root);
    fs::create_directories(root);
    pid_t writers[2];
    for (int w = 0; w < 2; ++w) {
      writers[w] = ::fork();
      ASSERT_GE(writers[w], 0);
      if (writers[w] == 0) {
        const std::string me = "writer " + std::to_string(w);
        try {
          OutputFolder f(target, true, {"a.txt"});
          for (const char* name : {"a.txt", "b.txt", "c.txt"}) {
            f.write(name, me);
            ::usleep(static_cast<useconds_t>((trial * 7 + w * 13) % 5) * 100);
          }
          f.commit();
        } catch (const OutputError&) {
          ::_exit(3);  // refused: another writer holds the folder
        } catch (...) {
          ::_exit(4);
        }
        ::_exit(0);
      }
    }
    int ok = 0;
    for (const pid_t p : writers) {
      int status = 0;
      ASSERT_EQ(::waitpid(p, &status, 0), p);
      ASSERT_TRUE(WIFEXITED(status));
      ASSERT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3) << WEXITSTATUS(status);
      ok += WEXITSTATUS(status) == 0;
    }
    ASSERT_GE(ok, 1) << "trial " << trial << ": both writers refused";
    (ok == 2 ? both_committed : one_refused)++;
    const auto state = snapshot(target);
    ASSERT_EQ(state.size(), 3u) << "trial " << trial;
    const std::string first = state.begin()->second;
    for (const auto& [name, text] : state) EXPECT_EQ(text, first) << "trial " << trial << ": " << name << " from another run";
  }
  EXPECT_EQ(both_committed + one_refused, 100);
  fs::remove_all(root);
}

TEST(StagedOutputTest, AFullDiskIsNamedAsSuch) {
  EXPECT_EQ(io_error_reason(ENOSPC), "disk full");
  try {
    write_text("/dev/full", "x");  // every write fails with ENOSPC
    FAIL() << "wrote to /dev/full";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '/dev/full': disk full");
  }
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
