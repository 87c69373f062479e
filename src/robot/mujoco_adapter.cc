#include "src/robot/mujoco_adapter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "src/common/errors.h"

namespace mrms {
namespace {

void on_mujoco_error(const char* msg) {
  std::fprintf(stderr, "mujoco error: %s\n", msg);
  std::fflush(stderr);
  std::_Exit(3);
}

void on_mujoco_warning(const char* msg) { std::fprintf(stderr, "mujoco warning: %s\n", msg); }

constexpr const char* kVfsName = "model.xml";

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
}

MjModelPtr load_model_from_xml(const std::string& mjcf_text) {
  // mjVFS holds fixed arrays of file slots: too large for the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVfsName, static_cast<int>(mjcf_text.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError("MuJoCo could not allocate its virtual file for the model");
  }
  const int slot = mj_findFileVFS(vfs.get(), kVfsName);
  std::memcpy(vfs->filedata[slot], mjcf_text.data(), mjcf_text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kVfsName, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(std::string("MuJoCo rejected the model: ") + error);
  return MjModelPtr(m);
}

MjDataPtr make_data(const mjModel* m) {
  mjData* d = mj_makeData(m);
  MRMS_CHECK(d != nullptr, "mj_makeData failed");
  return MjDataPtr(d);
}

}  // namespace mrms
