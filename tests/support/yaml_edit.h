#pragma once
// Variants of a shipped YAML file for tests, edited as YAML (not as text): set one key
// path ("rig.sensor.rate_hz", "paper[0].force_N") to a value given as YAML text.

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

namespace mrms::testing {

// The document `yaml_text` with the node at `path` replaced by `value_yaml`, a one-line
// (flow) YAML value inserted as text: "1e-300", "[1, 2]", "{a: 1}", "\"tcp\xff\"". Throws std::invalid_argument for a path that does
// not exist, so a test cannot silently edit nothing.
inline std::string with_yaml_value(const std::string& yaml_text, const std::string& path, const std::string& value_yaml) {
  YAML::Node root = YAML::Load(yaml_text);
  YAML::Node n = root;
  size_t pos = 0;
  while (pos < path.size()) {
    if (path[pos] == '[') {
      const size_t close = path.find(']', pos);
      const size_t i = std::stoul(path.substr(pos + 1, close - pos - 1));
      if (!n.IsSequence() || i >= n.size()) throw std::invalid_argument("no item " + path.substr(0, close + 1));
      n.reset(n[i]);
      pos = close + 1;
    } else {
      if (path[pos] == '.') ++pos;
      const size_t end = path.find_first_of(".[", pos);
      const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      if (!n.IsMap() || !n[key]) throw std::invalid_argument("no key " + path.substr(0, end));
      n.reset(n[key]);
      pos = end == std::string::npos ? path.size() : end;
    }
  }
  // the value goes in as text, byte for byte: the emitter would escape invalid UTF-8 into
  // valid code points, and hostile values are what these variants are for
  const std::string placeholder = "MRMS_TEST_VALUE_PLACEHOLDER";
  n = placeholder;
  YAML::Emitter out;
  out << root;
  std::string text = std::string(out.c_str()) + "\n";
  text.replace(text.find(placeholder), placeholder.size(), value_yaml);
  return text;
}

}  // namespace mrms::testing
