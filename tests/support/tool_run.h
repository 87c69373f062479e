#pragma once
// Running the suite's command-line tools from tests, as a user would: one helper for every
// CLI test (exit status, stdout, stderr), and the small file helpers they share.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// A new, empty folder under the system temp dir (removed first if it exists).
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  return d;
}

// Runs "<bin_dir>/<tool> <args>" through the shell with stdin from /dev/null.
inline ToolRun run_tool(const std::string& tool, const std::string& args) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("mrms_tool_run_" + tool + "_" + std::to_string(::getpid()) + ".err");
  const std::string cmd = bin_dir() + "/" + tool + " " + args + " 2>" + err_file.string() + " </dev/null";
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

}  // namespace mrms::testing
