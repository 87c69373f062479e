#pragma once
// The registry of the experiment's unknowns: every parameter of the Table I replay that the
// paper does not state, by name, with where it lives in collide::ExperimentConfig. Their documented
// ranges and sources are in the experiment file (`unknowns.ranges`, read strictly here);
// `collide sensitivity` varies them, `collide calibrate --free` fits any subset.
//
// Adding a parameter is one registry entry in unknowns.cc (name, config path, getter and
// setter) plus its range and source in the experiment file; a file that has an `unknowns`
// section must document every registry entry, so a new entry cannot go unranged.
//
// Values are in the parameter's own units (relative parameters: a factor on the file's
// values, nominal 1; boolean parameters: 0 = false, 1 = true). The unit coordinate
// u in [0, 1] maps onto [low, high] linearly or, for scale "log", in log space.

#include <functional>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"

namespace mrms::studies {

struct UnknownParam {
  std::string name;         // key in unknowns.ranges, e.g. "pendulum.length_m"
  std::string config_path;  // what it sets, e.g. "pendulum.length_m" or "controller.stiffness_Nm_per_rad[*] x"
  bool relative{false};     // a factor on the file's value(s): nominal 1 whatever the file says
  bool boolean{false};      // 0/1; must be documented with scale "boolean"
  // value in cfg (relative parameters: 1); set is applied to a copy of the file's config
  std::function<double(const collide::ExperimentConfig&)> get;
  std::function<void(collide::ExperimentConfig&, double)> set;
};

// Every unknown, in a fixed order (sensitivity outputs and charts follow it).
const std::vector<UnknownParam>& unknown_registry();
// Throws InputError listing the registry names when name is not one of them.
const UnknownParam& find_unknown(const std::string& name);

// The documented range of name in cfg (InputError if the file documents none).
const collide::UnknownRange& unknown_range(const collide::ExperimentConfig& cfg, const std::string& name);
// Nominal value of a parameter in cfg (the file's value; 1 for relative parameters).
double unknown_nominal(const collide::ExperimentConfig& cfg, const std::string& name);

// [0, 1] <-> [low, high] (log scale in log space; boolean: u >= 0.5 -> 1).
double from_unit(const collide::UnknownRange& r, double u);
double to_unit(const collide::UnknownRange& r, double x);

// A copy of base with names[i] set to values[i] (own units). A value equal to the current
// one leaves the config untouched (so the nominal point is the file's config exactly).
// Throws InputError for an unknown name or a count mismatch.
collide::ExperimentConfig apply_unknowns(const collide::ExperimentConfig& base, const std::vector<std::string>& names,
                                const std::vector<double>& values);

// Checks cfg's `unknowns` section (read as data by collide::parse_experiment) against the
// registry: every entry names a registry parameter with the scale of its kind (boolean for
// a switch), the file's nominal value lies inside its range, every registry entry is
// documented, and `free` and every candidate name documented continuous parameters.
// Throws InputError naming the file and the key. A file without the section passes.
void check_unknowns(const collide::ExperimentConfig& cfg);

// collide::parse_experiment / load_experiment, then check_unknowns: how every tool reads an
// experiment file, so a study never meets an unchecked section.
collide::ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source);
collide::ExperimentConfig load_experiment(const std::string& path);

}  // namespace mrms::studies
