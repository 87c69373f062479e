// The render_bench program as a user runs it: hostile options exit 2 naming the option,
// print nothing on stdout and leave the output folder as it was (tests/benchmarks/
// render_benchmark.cc runs through the tools' ToolMain).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/hostile_cases.h"

namespace {

TEST(RenderBenchCliTest, HostileOptionsExit2) {
  const std::filesystem::path out = mrms::testing::fresh_temp_dir("render_bench_cli");
  std::filesystem::create_directories(out);
  std::ofstream(out / "notes.txt") << "a user's file\n";
  mrms::testing::expect_hostile_cases(
      "render_bench",
      {
          {"--frames 1e9", 2, "--frames: expected an integer in [1, 100000], got '1e9'"},
          {"--frames 0", 2, "--frames: expected an integer in [1, 100000], got '0'"},
          {"--frames -3", 2, "--frames: expected an integer"},
          {"--frames 2 --output {out}/missing/clip.mp4", 2, "--output: folder '{out}/missing' does not exist"},
          {"--frames 2 --still {out}/missing/still.png", 2, "--still: folder '{out}/missing' does not exist"},
          {"--frames 2 --output \"$(printf '{out}/\\377.mp4')\"", 2, "expected UTF-8 text"},
          {"--no-such-option", 2, "--no-such-option"},
      },
      out);
  std::filesystem::remove_all(out);
}

}  // namespace
