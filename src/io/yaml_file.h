#pragma once
// Reading a YAML file a user named, with the suite's error policy: a missing file, a
// directory, bad YAML, a duplicate or complex key or non-UTF-8 text is an InputError
// naming the file (and the key path) and what it was meant to be. Every reader of user
// YAML (the tools, the cube config, the experiment file) goes through it.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "src/common/errors.h"
#include "src/common/text_file.h"
#include "src/common/utf8.h"

namespace mrms::io {

namespace detail {

inline std::string yaml_child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Walks the whole document once. yaml-cpp keeps every pair of a mapping but its lookup
// returns the first of duplicate keys (and other readers the last), so duplicates are
// found here while iterating; complex keys ("? [a, b]") would throw a conversion error
// in every reader; invalid UTF-8 would make the JSON writer throw much later.
inline void check_yaml_node(const YAML::Node& n, const std::string& path, const std::string& source, int depth,
                            long* budget) {
  const std::string where = source + ": " + (path.empty() ? std::string("top level") : path);
  // aliases can make a small file a huge tree ("billion laughs"); nothing the suite reads
  // has more than a few thousand nodes or a depth above 10
  if (--*budget < 0) throw InputError(source + ": too many YAML nodes (aliases expanding?); expected a small settings file");
  if (depth > 64) throw InputError(where + ": nested too deeply (more than 64 levels)");
  if (n.IsScalar()) {
    if (!is_valid_utf8(n.Scalar()))
      throw InputError(where + ": expected UTF-8 text, got '" + escaped_bytes(n.Scalar()) + "'");
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      check_yaml_node(n[i], path + "[" + std::to_string(i) + "]", source, depth + 1, budget);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw InputError(where + ": complex mapping key (a list or mapping used as a key); expected a plain name");
      const std::string& key = kv.first.Scalar();
      if (!is_valid_utf8(key))
        throw InputError(where + ": key '" + escaped_bytes(key) + "': expected UTF-8 text");
      const std::string child = yaml_child_path(path, key);
      if (!seen.insert(key).second) throw InputError(source + ": " + child + ": duplicate key (each key may appear once)");
      check_yaml_node(kv.second, child, source, depth + 1, budget);
    }
  }
}

}  // namespace detail

// Throws InputError for a duplicate or complex mapping key or non-UTF-8 text anywhere in
// the document; `source` (the file name) starts every message.
inline void check_yaml_document(const YAML::Node& root, const std::string& source) {
  long budget = 1000000;
  detail::check_yaml_node(root, "", source, 0, &budget);
}

// Parses and checks YAML text; `source` names it in messages.
inline YAML::Node parse_yaml_text(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
  check_yaml_document(root, source);
  return root;
}

// `what` names the file's role in messages, e.g. "postures file", "config file".
inline YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  const std::string text = read_text_file(path, what);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(what + " '" + path + "' is not valid YAML: " + e.what());
  }
  check_yaml_document(root, path);
  return root;
}

}  // namespace mrms::io
