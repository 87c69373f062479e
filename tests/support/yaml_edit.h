#pragma once
// Variants of a shipped YAML file for tests, edited as YAML (not as text): set one key
// path ("rig.sensor.rate_hz", "paper[0].force_N") to a value given as YAML text, add a key
// to a mapping, or remove one. Each throws std::invalid_argument for a path that does not
// exist (or a key that already does), so a test cannot silently edit nothing.

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

namespace mrms::testing {
namespace detail {

// The node at `path` below root ("" is root itself).
inline YAML::Node node_at(YAML::Node root, const std::string& path) {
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
  return n;
}

// root as text with the placeholder node replaced by value_yaml, byte for byte: the emitter
// would escape invalid UTF-8 into valid code points, and hostile values are what these
// variants are for
inline std::string emit_with_value(const YAML::Node& root, const std::string& placeholder, const std::string& value_yaml) {
  YAML::Emitter out;
  out << root;
  std::string text = std::string(out.c_str()) + "\n";
  text.replace(text.find(placeholder), placeholder.size(), value_yaml);
  return text;
}

inline const std::string kPlaceholder = "MRMS_TEST_VALUE_PLACEHOLDER";

}  // namespace detail

// The document `yaml_text` with the node at `path` replaced by `value_yaml`, a one-line
// (flow) YAML value inserted as text: "1e-300", "[1, 2]", "{a: 1}", "\"tcp\xff\"".
inline std::string with_yaml_value(const std::string& yaml_text, const std::string& path, const std::string& value_yaml) {
  YAML::Node root = YAML::Load(yaml_text);
  YAML::Node n = detail::node_at(root, path);
  n = detail::kPlaceholder;
  return detail::emit_with_value(root, detail::kPlaceholder, value_yaml);
}

// The document with `key: value_yaml` added to the mapping at `map_path` ("" for the top).
inline std::string with_yaml_key(const std::string& yaml_text, const std::string& map_path, const std::string& key,
                                 const std::string& value_yaml) {
  YAML::Node root = YAML::Load(yaml_text);
  YAML::Node map = detail::node_at(root, map_path);
  if (!map.IsMap()) throw std::invalid_argument(map_path + " is not a mapping");
  if (map[key]) throw std::invalid_argument(map_path + " has a key " + key + " already");
  map[key] = detail::kPlaceholder;
  return detail::emit_with_value(root, detail::kPlaceholder, value_yaml);
}

// The document without the key at `path` (the last step of path must be a key).
inline std::string without_yaml_key(const std::string& yaml_text, const std::string& path) {
  YAML::Node root = YAML::Load(yaml_text);
  const size_t dot = path.find_last_of('.');
  const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  YAML::Node map = detail::node_at(root, parent);
  if (!map.IsMap() || !map[key]) throw std::invalid_argument("no key " + path);
  map.remove(key);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mrms::testing
