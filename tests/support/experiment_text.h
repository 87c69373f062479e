#pragma once
// The shipped experiment file as text, and the parser's message for a variant of it: what
// the collide config tests edit and check.

#include <fstream>
#include <sstream>
#include <string>

#include "sim/collide/experiment_config.h"
#include "src/common/errors.h"

namespace mrms::testing {

// experiments/table1.yaml of the source tree.
inline std::string shipped_experiment_text() {
  std::ifstream in(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The InputError message parse_experiment gives for text ("" when it is accepted).
inline std::string experiment_error(const std::string& text) {
  try {
    mrms::collide::parse_experiment(text, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace mrms::testing
