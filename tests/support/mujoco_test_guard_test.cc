// Tests tests/support/mujoco_test_guard.h: a MuJoCo warning fails the running test, and the
// guard restores the handlers it replaced.
#include "tests/support/mujoco_test_guard.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

namespace mrms::testing {
namespace {

void record(const char*) {}

TEST(MujocoTestGuardTest, WarningIsATestFailure) {
  // the environment's guard is active in every test
  EXPECT_NONFATAL_FAILURE(mju_warning("model is near-singular"), "model is near-singular");
}

TEST(MujocoTestGuardTest, RestoresThePreviousHandlers) {
  void (*const before_error)(const char*) = mju_user_error;
  void (*const before_warning)(const char*) = mju_user_warning;
  mju_user_warning = &record;
  {
    const MujocoTestGuard guard;
    EXPECT_NE(mju_user_warning, &record);
  }
  EXPECT_EQ(mju_user_warning, &record);
  EXPECT_EQ(mju_user_error, before_error);
  mju_user_warning = before_warning;
}

}  // namespace
}  // namespace mrms::testing
