// Tests the exit-status policy of src/common/errors.h: each kind of exception maps to its
// status and message prefix, and nothing escapes (README "Exit status").
#include "src/common/errors.h"

#include <gtest/gtest.h>

#include <functional>
#include <new>
#include <stdexcept>
#include <string>

namespace mrms {
namespace {

struct Outcome {
  int status;
  std::string err;
};

Outcome report(const std::function<void()>& thrower) {
  ::testing::internal::CaptureStderr();
  int status = -1;
  try {
    thrower();
  } catch (...) {
    status = report_current_exception("tool");
  }
  return {status, ::testing::internal::GetCapturedStderr()};
}

TEST(ErrorsTest, EachKindMapsToItsExitStatus) {
  const struct {
    const char* name;
    std::function<void()> thrower;
    int status;
    const char* err;
  } cases[] = {
      {"input", [] { throw InputError("--q: expected 7 numbers"); }, kExitBadInput, "tool: error: --q: expected 7 numbers\n"},
      {"output", [] { throw OutputError("cannot write '/x/y'"); }, kExitBadInput, "tool: error: cannot write '/x/y'\n"},
      {"external", [] { throw ExternalToolError("gnuplot failed"); }, kExitExternalTool, "tool: error: gnuplot failed\n"},
      {"bug", [] { throw std::logic_error("vector index"); }, kExitInternal, "tool: internal error: vector index\n"},
      {"out of memory", [] { throw std::bad_alloc(); }, kExitInternal, "tool: error: out of memory\n"},
      {"not an exception", [] { throw 42; }, kExitInternal, "tool: internal error: unknown exception\n"},
  };
  for (const auto& c : cases) {
    const Outcome o = report(c.thrower);
    EXPECT_EQ(o.status, c.status) << c.name;
    EXPECT_EQ(o.err, c.err) << c.name;
  }
  // the statuses the README documents
  EXPECT_EQ(kExitBadInput, 2);
  EXPECT_EQ(kExitMujoco, 3);
  EXPECT_EQ(kExitExternalTool, 4);
  EXPECT_EQ(kExitInternal, 1);
}

}  // namespace
}  // namespace mrms
