// sim/tools/tool_main.h: the exit-code policy also holds for an error thrown on a worker
// thread (src/common/parallel_for.h rethrows it on the caller, where ToolMain maps it).
#include "sim/tools/tool_main.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "src/common/errors.h"
#include "src/common/parallel_for.h"

namespace mrms::tools {
namespace {

// Runs ToolMain("tool") with no arguments on body; restores the MuJoCo handlers the test
// guard installed (ToolMain installs the tools' own).
int run_tool(const std::function<int()>& body, std::string* err) {
  void (*error)(const char*) = mju_user_error;
  void (*warning)(const char*) = mju_user_warning;
  ToolMain tm("tool", "test tool");
  char arg0[] = "tool";
  char* argv[] = {arg0, nullptr};
  ::testing::internal::CaptureStderr();
  const int status = tm.run(1, argv, body);
  *err = ::testing::internal::GetCapturedStderr();
  mju_user_error = error;
  mju_user_warning = warning;
  return status;
}

// a job on a worker thread (never on the caller, worker 0) throws e
template <class E>
int throw_on_a_worker(const E& e) {
  parallel_for(8, 2, [&](int, int w) {
    if (w != 0) throw e;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  });
  return 0;
}

TEST(ToolMainTest, BadInputFoundByAWorkerExitsTwoWithItsMessage) {
  std::string err;
  const int status = run_tool([] { return throw_on_a_worker(InputError("--region: unknown region 'nose'")); }, &err);
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_NE(err.find("tool: error: --region: unknown region 'nose'"), std::string::npos) << err;
}

TEST(ToolMainTest, AnyOtherErrorOfAWorkerIsAnInternalErrorNotATermination) {
  std::string err;
  const int status = run_tool([] { return throw_on_a_worker(std::out_of_range("vector::_M_range_check")); }, &err);
  EXPECT_EQ(status, kExitInternal);
  EXPECT_NE(err.find("tool: internal error: vector::_M_range_check"), std::string::npos) << err;
}

}  // namespace
}  // namespace mrms::tools
