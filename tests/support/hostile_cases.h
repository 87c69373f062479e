#pragma once
// Table-driven tests of hostile command lines: every case must exit with its status, name
// the culprit in its message, print nothing on stdout, and leave the output folder
// byte-identical (hidden partials included).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/tool_run.h"

namespace mrms::testing {

struct HostileCase {
  std::string args;      // "{out}" is the watched output folder, "{data}" tests/data
  int status;            // expected exit status
  std::string message;   // expected substring of stderr ("{out}", "{data}" replaced too)
};

inline std::string expand(std::string s, const std::filesystem::path& out) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{out}", out.string()},
                                   std::pair<std::string, std::string>{"{data}", test_data("").string()}}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
  }
  return s;
}

// Runs every case against `out` (which should hold whatever a user might have there).
inline void expect_hostile_cases(const std::string& tool, const std::vector<HostileCase>& cases,
                                 const std::filesystem::path& out) {
  for (const HostileCase& c : cases) {
    const std::string args = expand(c.args, out);
    const auto before = snapshot(out);
    const ToolRun r = run_tool(tool, args);
    EXPECT_EQ(r.status, c.status) << tool << " " << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expand(c.message, out)), std::string::npos)
        << tool << " " << args << "\nexpected: " << expand(c.message, out) << "\ngot: " << r.err;
    EXPECT_EQ(r.out, "") << tool << " " << args;
    EXPECT_EQ(snapshot(out), before) << tool << " " << args << ": the output folder changed";
  }
}

}  // namespace mrms::testing
