#pragma once
// A YAML mapping read strictly, for every settings file of the suite: each read names the
// key's path in messages ("FILE: rig.cover.k: expected a value > 0, got -1"), a missing
// required key lists the keys of the mapping not read yet (a typo shows up as a missing
// key), and finish() rejects every key nobody read (a typo must not fall back silently to
// a default), listing the keys this mapping knows: those read and those asked about with
// has() (the optional ones). The document is checked first by yaml_file.h (duplicate keys, UTF-8).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "src/common/errors.h"
#include "src/common/parse.h"

namespace mrms::io {

// A YAML mapping read strictly: every key must be consumed, each read names its path.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source) : node_(node), path_(std::move(path)), source_(source) {
    if (!node_ || !node_.IsMap()) fail(path_.empty() ? "top level" : path_, "expected a mapping");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + key + ": " + what);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  // Whether the optional key k is present; k counts as a valid key of this mapping.
  bool has(const std::string& k) const {
    known_.insert(k);
    return static_cast<bool>(node_[k]);
  }

  YAML::Node take(const std::string& k) {
    const YAML::Node n = node_[k];
    if (!n) {
      // a typo shows up as a missing key: name the keys of this mapping nobody asked for yet
      std::string others;
      for (const auto& kv : node_) {
        const std::string o = kv.first.as<std::string>();
        if (!used_.count(o)) others += (others.empty() ? "" : ", ") + key(o);
      }
      fail(key(k), "missing (required)" + (others.empty() ? std::string() : "; not yet read here: " + others));
    }
    used_.insert(k);
    return n;
  }
  double number(const std::string& k) { return to_number(take(k), key(k)); }
  double positive(const std::string& k) {
    const double x = number(k);
    if (!(x > 0.0)) fail(key(k), "expected a value > 0, got " + fmt(x));
    return x;
  }
  double non_negative(const std::string& k) {
    const double x = number(k);
    if (!(x >= 0.0)) fail(key(k), "expected a value >= 0, got " + fmt(x));
    return x;
  }
  // A number in [lo, hi] (unit for the message); the ranges and their reasons are listed
  // in experiment_config.h.
  double in_range(const std::string& k, double lo, double hi, const std::string& unit) {
    const double x = number(k);
    check(k, x, lo, hi, unit);
    return x;
  }
  void check(const std::string& k, double x, double lo, double hi, const std::string& unit) const {
    if (!(x >= lo && x <= hi))
      fail(key(k), "expected a value in [" + fmt(lo) + ", " + fmt(hi) + "]" + (unit.empty() ? "" : " " + unit) + ", got " +
                       fmt(x));
  }
  // An integer within +-1e9 written as a number ("3", "3.0", "1e3").
  int integer(const std::string& k) {
    const YAML::Node n = take(k);
    const double x = to_number(n, key(k));
    if (x != std::floor(x) || std::abs(x) > 1e9) fail(key(k), "expected an integer, got " + n.Scalar());
    return static_cast<int>(x);
  }
  bool boolean(const std::string& k) {
    const YAML::Node n = take(k);
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "true") return true;
    if (s == "false") return false;
    fail(key(k), "expected true or false, got '" + s + "'");
  }
  std::string text(const std::string& k) {
    const YAML::Node n = take(k);
    if (!n.IsScalar()) fail(key(k), "expected a string");
    return n.Scalar();
  }
  std::string choice(const std::string& k, const std::vector<std::string>& valid) {
    const std::string s = text(k);
    std::string list;
    for (const auto& v : valid) {
      if (v == s) return s;
      list += (list.empty() ? "" : ", ") + v;
    }
    fail(key(k), "expected one of " + list + ", got '" + s + "'");
  }
  std::vector<double> numbers(const std::string& k, size_t n) {
    const YAML::Node l = take(k);
    return to_numbers(l, key(k), n);
  }
  std::vector<std::string> strings(const std::string& k) {
    const YAML::Node l = take(k);
    if (!l.IsSequence()) fail(key(k), "expected a list of strings");
    std::vector<std::string> out;
    for (size_t i = 0; i < l.size(); ++i) {
      if (!l[i].IsScalar()) fail(key(k) + "[" + std::to_string(i) + "]", "expected a string");
      out.push_back(l[i].Scalar());
    }
    return out;
  }
  Section sub(const std::string& k) { return Section(take(k), key(k), source_); }
  const YAML::Node& node() const { return node_; }

  // Rejects keys nobody read (a typo must not fall back to a default).
  void finish() const {
    std::set<std::string> known = known_;
    known.insert(used_.begin(), used_.end());
    std::string valid;
    for (const auto& u : known) valid += (valid.empty() ? "" : ", ") + u;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail(key(k), "unknown key (valid here: " + valid + ")");
    }
  }

  static std::string fmt(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }
  double to_number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(what, "expected a number");
    try {
      return parse_number(n.Scalar(), "x");
    } catch (const InputError&) {
      fail(what, "expected a number, got '" + n.Scalar() + "'");
    }
  }
  std::vector<double> to_numbers(const YAML::Node& l, const std::string& what, size_t n) const {
    if (!l.IsSequence()) fail(what, "expected a list of " + std::to_string(n) + " numbers");
    if (n && l.size() != n) fail(what, "expected " + std::to_string(n) + " numbers, got " + std::to_string(l.size()));
    std::vector<double> out;
    for (size_t i = 0; i < l.size(); ++i) out.push_back(to_number(l[i], what + "[" + std::to_string(i) + "]"));
    return out;
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
  mutable std::set<std::string> known_;  // keys asked about with has()
};

}  // namespace mrms::io
