#pragma once
// MuJoCo's error and warning callbacks during tests: as in MuJoCo's own test fixtures, a
// MuJoCo warning is a test failure and a MuJoCo error fails the test program (MuJoCo
// cannot unwind from an error, so the handler cannot return into it). Library code never
// installs process-wide handlers; every test executable gets this guard as a GoogleTest
// environment (mujoco_test_environment.cc, added by mrms_add_test), and a test may also
// hold a MujocoTestGuard of its own.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>

namespace mrms::testing {

class MujocoTestGuard {
 public:
  MujocoTestGuard() : error_(mju_user_error), warning_(mju_user_warning) {
    mju_user_error = &on_error;
    mju_user_warning = &on_warning;
  }
  ~MujocoTestGuard() {
    mju_user_error = error_;
    mju_user_warning = warning_;
  }
  MujocoTestGuard(const MujocoTestGuard&) = delete;
  MujocoTestGuard& operator=(const MujocoTestGuard&) = delete;

 private:
  static void on_error(const char* msg) {
    std::fprintf(stderr, "test failure: mujoco error: %s\n", msg);
    std::fflush(stderr);
    std::abort();
  }
  static void on_warning(const char* msg) { ADD_FAILURE() << "mujoco warning: " << msg; }

  void (*error_)(const char*);
  void (*warning_)(const char*);
};

}  // namespace mrms::testing
