#pragma once
// A per-process scratch folder for targets whose code under test reads a named file.

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace mrms::fuzz {

// Writes `text` to NAME in the process's scratch folder (created once, under TMPDIR or
// /tmp) and returns the path.
inline std::string write_temp_file(const std::string& name, const std::string& text) {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/mrms-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("fuzz harness: cannot create a scratch folder");
    return pattern;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("fuzz harness: cannot write " + path);
  return path;
}

}  // namespace mrms::fuzz
