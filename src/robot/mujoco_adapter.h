#pragma once
// The thin adapter around MuJoCo 2.2.2: the only place of src/ that calls mj_* for model
// loading and error handling. MuJoCo's C API drifts between versions, so everything above
// this layer uses these wrappers.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace mrms {

// Installs MuJoCo error and warning handlers: MuJoCo's default error handler waits for Enter
// on stdin, which would hang a batch run or CI. Errors print "mujoco error: ..." to stderr
// and exit with status 3 (a MuJoCo error cannot be unwound through its C frames); warnings
// print "mujoco warning: ..." to stderr. Idempotent and thread-safe. Process-wide, so only
// programs call it (every tool through ToolMain::run, sim/tools/tool_main.h), never library code; tests
// install their own (tests/support/mujoco_test_guard.h).
void install_mujoco_handlers();

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text held in memory (through MuJoCo's virtual file system). Throws
// InputError with MuJoCo's message when the model is rejected.
MjModelPtr load_model_from_xml(const std::string& mjcf_text);

// Allocates an mjData for the model (one per thread).
MjDataPtr make_data(const mjModel* m);

}  // namespace mrms
