#pragma once
// Reading a YAML file a user named, with the suite's error policy: a missing file or bad
// YAML is an InputError naming the file and what it was meant to be. Header-only, so that
// libraries reading user YAML (tools, the cube config) share it without a link dependency.

#include <yaml-cpp/yaml.h>

#include <string>

#include "src/common/errors.h"

namespace mrms::tools {

// `what` names the file's role in messages, e.g. "postures file", "config file".
inline YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("cannot read " + what + " '" + path + "' (missing or unreadable)");
  } catch (const YAML::Exception& e) {
    throw InputError(what + " '" + path + "' is not valid YAML: " + e.what());
  }
}

}  // namespace mrms::tools
