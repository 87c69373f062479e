// Every test executable runs under the MuJoCo guard (mujoco_test_guard.h).
#include <memory>

#include "tests/support/mujoco_test_guard.h"

namespace {

class MujocoGuardEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { guard_ = std::make_unique<mrms::testing::MujocoTestGuard>(); }
  void TearDown() override { guard_.reset(); }

 private:
  std::unique_ptr<mrms::testing::MujocoTestGuard> guard_;
};

[[maybe_unused]] ::testing::Environment* const kMujocoGuard =
    ::testing::AddGlobalTestEnvironment(new MujocoGuardEnvironment);

}  // namespace
