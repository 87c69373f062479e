// Fuzz target: the URDF-to-MJCF converter (src/robot/urdf_to_mjcf), both model forms, and
// the standalone MJCF document made from its result. The input is the URDF text.
#include <console_bridge/console.h>

#include "src/robot/urdf_to_mjcf.h"
#include "tests/fuzz/fuzz_target.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  // urdfdom reports parse problems through console_bridge: silence it (millions of runs);
  // what it found must come back as an InputError anyway
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  for (const MjcfForm form : {MjcfForm::kScene, MjcfForm::kDynamics}) {
    MjcfOptions options;
    options.form = form;
    const RobotMjcf robot = urdf_to_mjcf(input, options);
    (void)standalone_mjcf(robot);
  }
  return true;
}

}  // namespace mrms::fuzz
