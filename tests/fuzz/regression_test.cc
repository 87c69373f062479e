// Regression test of one fuzz target (MRMS_FUZZ_TARGET), in the normal build: every seed
// of corpus/TARGET/ and every input a fuzzer once crashed on (regressions/TARGET/) must be
// accepted or rejected with an InputError; anything else (another exception, a signal, an
// MRMS_CHECK abort) fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests/fuzz/fuzz_target.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSource{MRMS_SOURCE_DIR};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void run_all(const fs::path& dir, size_t min_files) {
  const auto files = files_in(dir);
  ASSERT_GE(files.size(), min_files) << dir;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const std::string bytes = read_bytes(f);
    EXPECT_NO_THROW(mrms::fuzz::run_one(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  }
}

TEST(MRMS_FUZZ_SUITE, ShippedInputIsAccepted) {
  const std::string bytes = read_bytes(kSource / MRMS_FUZZ_ACCEPTED);
  ASSERT_FALSE(bytes.empty()) << MRMS_FUZZ_ACCEPTED;
  EXPECT_TRUE(mrms::fuzz::run_one(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
}

TEST(MRMS_FUZZ_SUITE, SeedCorpus) { run_all(kSource / "tests/fuzz/corpus" / MRMS_FUZZ_TARGET, 2); }

TEST(MRMS_FUZZ_SUITE, CrashInputs) { run_all(kSource / "tests/fuzz/regressions" / MRMS_FUZZ_TARGET, 0); }

}  // namespace
