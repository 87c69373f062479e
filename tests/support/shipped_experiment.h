#pragma once
// The shipped experiment (experiments/table1.yaml) parsed once, and the robot it names:
// the fixtures of the tests that replay, build rigs or check body regions on it.

#include <string>

#include "sim/collide/experiment_config.h"
#include "src/robot/robot.h"

namespace mrms::testing {

inline const collide::ExperimentConfig& shipped_config() {
  static const collide::ExperimentConfig c = collide::load_experiment(MRMS_SOURCE_DIR "/experiments/table1.yaml");
  return c;
}

// The robot of shipped_config().robot.
inline const Robot& shipped_robot() {
  static const Robot r(shipped_config().robot);
  return r;
}

}  // namespace mrms::testing
