#include "sim/python/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <mutex>
#include <utility>

namespace mrms::python {
namespace {

thread_local std::vector<std::string> t_warnings;

// noexcept(false): the exception leaves through MuJoCo's C frames to the binding's catch
void on_error(const char* msg) noexcept(false) { throw MujocoError(std::string("mujoco error: ") + msg); }

void on_warning(const char* msg) {
  // a bounded list: a warning inside a loop of 10^6 postures must not grow memory
  constexpr std::size_t kMaxWarnings = 16;
  if (t_warnings.size() < kMaxWarnings) t_warnings.emplace_back(msg);
}

}  // namespace

void install_mujoco_python_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_error;
    mju_user_warning = on_warning;
  });
}

std::vector<std::string> take_mujoco_warnings() { return std::exchange(t_warnings, {}); }

}  // namespace mrms::python
