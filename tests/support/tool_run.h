#pragma once
// Running the suite's command-line tools from tests, as a user would: one helper for every
// CLI test (exit status, stdout, stderr), and the small file helpers they share.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace mrms::testing {

struct ToolRun {
  int status{-1};  // exit status (-1: killed by a signal)
  std::string out, err;
};

// The folder of the built tools: MRMS_BIN_DIR (set by ctest), else build/bin.
inline std::string bin_dir() {
  const char* d = std::getenv("MRMS_BIN_DIR");
  return d ? d : "build/bin";
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A new, empty folder path under the system temp dir, unique per process (ctest -j runs
// tests in parallel; removed first if it exists). The folder itself is not created.
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// The same folder, created: for a test's own input files (a fixed name in the shared temp
// dir would be written by parallel tests and checkouts at once).
inline std::filesystem::path fresh_created_temp_dir(const std::string& name) {
  const std::filesystem::path d = fresh_temp_dir(name);
  std::filesystem::create_directories(d);
  return d;
}

// Every entry below dir (hidden ones too) with its content ("<dir>" for folders): equal
// snapshots before and after a run mean the run left the folder byte-identical.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> s;
  if (!std::filesystem::exists(dir)) return s;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    s[rel] = e.is_directory() ? std::string("<dir>") : read_file(e.path());
  }
  return s;
}

// The shipped test inputs (tests/data/).
inline std::filesystem::path test_data(const std::string& rel) {
  return std::filesystem::path(MRMS_SOURCE_DIR) / "tests" / "data" / rel;
}

// Runs a shell command line with stdin from /dev/null, capturing stdout and stderr.
inline ToolRun run_command(const std::string& command_line) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("mrms_tool_run_" + std::to_string(::getpid()) + ".err");
  const std::string cmd = command_line + " 2>" + err_file.string() + " </dev/null";
  ToolRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = read_file(err_file);
  std::filesystem::remove(err_file);
  return r;
}

// Runs "<bin_dir>/<tool> <args>" through the shell with stdin from /dev/null.
inline ToolRun run_tool(const std::string& tool, const std::string& args) {
  return run_command(bin_dir() + "/" + tool + " " + args);
}

}  // namespace mrms::testing
