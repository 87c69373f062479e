#include "sim/studies/unknowns.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "sim/collide/experiment_ranges.h"
#include "src/common/errors.h"
#include "src/common/number_format.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {

// What set(c, x) put into c, checked with the experiment file's own ranges
// (experiment_ranges.h; InputError naming `what`, the value and the key), per registry
// name. A parameter without one is checked for finiteness only.
using ValueCheck = std::function<void(const ExperimentConfig&, const std::string& what)>;
std::map<std::string, ValueCheck>& value_checks() {
  static std::map<std::string, ValueCheck> checks;
  return checks;
}


constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// Direction of motion as azimuth (about z0, from +x0) and elevation (from the x0-y0 plane)
// in degrees. tool_z counts as +x0 (the flange z axis at q_min and q_max to 1e-2: robot_test).
void direction_angles(const ExperimentConfig& c, double* az_deg, double* el_deg) {
  if (c.strike.direction_mode != DirectionMode::kVector) {
    *az_deg = *el_deg = 0.0;
    return;
  }
  const Eigen::Vector3d& u = c.strike.direction_W;
  *az_deg = std::atan2(u.y(), u.x()) * kDegPerRad;
  *el_deg = std::asin(std::clamp(u.z() / u.norm(), -1.0, 1.0)) * kDegPerRad;
}
void set_direction(ExperimentConfig& c, double az_deg, double el_deg) {
  const double az = az_deg / kDegPerRad, el = el_deg / kDegPerRad;
  c.strike.direction_mode = DirectionMode::kVector;
  c.strike.direction_W = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

UnknownParam field(std::string name, std::string path, double& (*ref)(ExperimentConfig&), const KeyRange* range) {
  UnknownParam p;
  p.name = std::move(name);
  p.config_path = std::move(path);
  p.get = [ref](const ExperimentConfig& c) { return ref(const_cast<ExperimentConfig&>(c)); };
  p.set = [ref](ExperimentConfig& c, double x) { ref(c) = x; };
  if (range) {
    value_checks()[p.name] = [ref, range](const ExperimentConfig& c, const std::string& what) {
      check_key_range(*range, ref(const_cast<ExperimentConfig&>(c)), what);
    };
  }
  return p;
}

// every element of a list checked with range (the list as it is after a factor)
void check_elements(const std::vector<double>& v, const KeyRange& range, const std::string& what) {
  for (size_t i = 0; i < v.size(); ++i) check_key_range(range, v[i], what + " -> element " + std::to_string(i));
}

// A switch of the config: 0 = false, 1 = true.
UnknownParam flag(std::string name, std::string path, bool& (*ref)(ExperimentConfig&)) {
  UnknownParam p;
  p.name = std::move(name);
  p.config_path = std::move(path);
  p.boolean = true;
  p.get = [ref](const ExperimentConfig& c) { return ref(const_cast<ExperimentConfig&>(c)) ? 1.0 : 0.0; };
  p.set = [ref](ExperimentConfig& c, double x) { ref(c) = x >= 0.5; };
  return p;
}

// A number of the config switched between 0 (off) and on_value: 0 = off, 1 = on.
UnknownParam switched_value(std::string name, std::string path, double on_value, double& (*ref)(ExperimentConfig&)) {
  UnknownParam p;
  p.name = std::move(name);
  p.config_path = std::move(path);
  p.boolean = true;
  p.get = [ref](const ExperimentConfig& c) { return ref(const_cast<ExperimentConfig&>(c)) > 0.0 ? 1.0 : 0.0; };
  p.set = [ref, on_value](ExperimentConfig& c, double x) { ref(c) = x >= 0.5 ? on_value : 0.0; };
  return p;
}

// A factor on every element of a per-joint list (nominal 1 whatever the file says).
UnknownParam scale(std::string name, std::string path, std::vector<double>& (*ref)(ExperimentConfig&),
                   const KeyRange* range = nullptr) {
  UnknownParam p;
  p.name = std::move(name);
  p.config_path = std::move(path);
  p.relative = true;
  p.get = [](const ExperimentConfig&) { return 1.0; };
  p.set = [ref](ExperimentConfig& c, double x) {
    for (double& v : ref(c)) v *= x;
  };
  if (range) {
    value_checks()[p.name] = [ref, range](const ExperimentConfig& c, const std::string& what) {
      check_elements(ref(const_cast<ExperimentConfig&>(c)), *range, what);
    };
  }
  return p;
}

// A plain double field of the config.
#define MRMS_UNKNOWN_FIELD(NAME, MEMBER, RANGE) \
  field(NAME, #MEMBER, [](ExperimentConfig& c) -> double& { return c.MEMBER; }, RANGE)

std::vector<UnknownParam> make_registry() {
  std::vector<UnknownParam> r;
  {  // striking direction (the paper states none)
    UnknownParam az;
    az.name = "strike.azimuth_deg";
    az.config_path = "strike.direction (vector; azimuth about z0 from +x0)";
    az.get = [](const ExperimentConfig& c) { double a, e; direction_angles(c, &a, &e); return a; };
    az.set = [](ExperimentConfig& c, double x) { double a, e; direction_angles(c, &a, &e); set_direction(c, x, e); };
    r.push_back(az);
    UnknownParam el;
    el.name = "strike.elevation_deg";
    el.config_path = "strike.direction (vector; elevation from the x0-y0 plane)";
    el.get = [](const ExperimentConfig& c) { double a, e; direction_angles(c, &a, &e); return e; };
    el.set = [](ExperimentConfig& c, double x) { double a, e; direction_angles(c, &a, &e); set_direction(c, a, x); };
    r.push_back(el);
  }
  {  // striking point along the tool axis (strike.point tcp)
    UnknownParam p;
    p.name = "strike.tcp_offset_z_m";
    p.config_path = "robot.tcp_offset_m[2]";
    // (an experiment states its TCP: robot.tcp_offset_m is a required key)
    p.get = [](const ExperimentConfig& c) { return c.robot.tcp_offset_F.value().z(); };
    p.set = [](ExperimentConfig& c, double x) { c.robot.tcp_offset_F.value().z() = x; };
    value_checks()[p.name] = [](const ExperimentConfig& c, const std::string& what) {
      check_key_range(key_ranges::kTcpOffset, c.robot.tcp_offset_F.value().z(), what);
    };
    r.push_back(p);
  }
  r.push_back(MRMS_UNKNOWN_FIELD("strike.impactor_radius_m", strike.impactor_radius_m, &key_ranges::kImpactorRadius));
  r.push_back(MRMS_UNKNOWN_FIELD("pendulum.length_m", pendulum.length_m, &key_ranges::kPendulumLength));
  r.push_back(MRMS_UNKNOWN_FIELD("pendulum.arm_mass_kg", pendulum.arm_mass_kg, &key_ranges::kArmMass));
  r.push_back(MRMS_UNKNOWN_FIELD("pendulum.sensor_mass_kg", pendulum.sensor_mass_kg, &key_ranges::kSensorMass));
  r.push_back(MRMS_UNKNOWN_FIELD("plate.mass_kg", pendulum.plate_mass_kg, &key_ranges::kPlateMass));
  r.push_back(MRMS_UNKNOWN_FIELD("cover.modulus_scale", cover.modulus_scale, &key_ranges::kModulusScale));
  r.push_back(MRMS_UNKNOWN_FIELD("cover.thickness_m", cover.thickness_m, &key_ranges::kCoverThickness));
  r.push_back(MRMS_UNKNOWN_FIELD("cover.damping_s_per_m", cover.damping_s_per_m, &key_ranges::kCoverDamping));
  r.push_back(flag("cover.layer_correction", "rig.cover.layer_correction",
                   [](ExperimentConfig& c) -> bool& { return c.cover.layer_correction; }));
  r.push_back(scale("controller.stiffness_scale", "controller.stiffness_Nm_per_rad[*] x",
                    [](ExperimentConfig& c) -> std::vector<double>& { return c.controller.stiffness_Nm_per_rad; },
                    &key_ranges::kControllerStiffness));
  r.push_back(MRMS_UNKNOWN_FIELD("controller.damping_ratio", controller.damping_ratio, &key_ranges::kDampingRatio));
  r.push_back(flag("controller.feedforward", "controller.feedforward",
                   [](ExperimentConfig& c) -> bool& { return c.controller.feedforward; }));
  r.push_back(MRMS_UNKNOWN_FIELD("robot.armature_kgm2", robot.armature_kgm2, &key_ranges::kArmature));
  r.push_back(MRMS_UNKNOWN_FIELD("sensor.filter_cutoff_hz", sensor.filter_cutoff_hz, nullptr));
  value_checks()[r.back().name] = [](const ExperimentConfig& c, const std::string& what) {
    // the file caps rig.sensor.filter_cutoff_hz at the output's Nyquist rate (above it the
    // filter is none); the study deliberately samples cut-offs above it (the firmware's
    // setting is unknown), so only a cut-off >= 0 is required here
    const double f = c.sensor.filter_cutoff_hz;
    if (!(f >= 0.0 && std::isfinite(f))) throw InputError(what + " = " + significant(f, 6) + ": expected a cut-off >= 0 Hz (0: none)");
  };
  {
    UnknownParam p;
    p.name = "sensor.phase_fraction";
    p.config_path = "rig.sensor.phase_s x rate_hz";
    p.get = [](const ExperimentConfig& c) { return c.sensor.phase_s * c.sensor.rate_hz; };
    p.set = [](ExperimentConfig& c, double x) { c.sensor.phase_s = x / c.sensor.rate_hz; };
    value_checks()[p.name] = [](const ExperimentConfig& c, const std::string& what) {
      // rig.sensor.phase_s: [0, 1 / rate_hz)
      const double f = c.sensor.phase_s * c.sensor.rate_hz;
      if (!(f >= 0.0 && f < 1.0))
        throw InputError(what + " = " + significant(f, 6) + ": expected a fraction in [0, 1) (rig.sensor.phase_s is below one sample period)");
    };
    r.push_back(p);
  }
  {
    UnknownParam p;
    p.name = "scenarios.velocity_scale";
    p.config_path = "scenarios.*.velocity_mps x";
    p.relative = true;
    p.get = [](const ExperimentConfig&) { return 1.0; };
    p.set = [](ExperimentConfig& c, double x) {
      for (auto& [name, v] : c.scenario_velocity_mps) v *= x;
    };
    value_checks()[p.name] = [](const ExperimentConfig& c, const std::string& what) {
      for (const auto& [name, v] : c.scenario_velocity_mps) check_key_range(key_ranges::kVelocity, v, what + " -> " + name);
    };
    r.push_back(p);
  }
  // the physics a real Panda adds (robot_physics; all off in the shipped prior)
  r.push_back(flag("robot_physics.joint_elasticity", "robot_physics.joint_elasticity.enabled",
                   [](ExperimentConfig& c) -> bool& { return c.physics.elasticity.enabled; }));
  r.push_back(scale("robot_physics.joint_stiffness_scale", "robot_physics.joint_elasticity.stiffness_Nm_per_rad[*] x",
                    [](ExperimentConfig& c) -> std::vector<double>& { return c.physics.elasticity.stiffness_Nm_per_rad; }));
  r.push_back(scale("robot_physics.rotor_inertia_scale", "robot_physics.joint_elasticity.rotor_inertia_kgm2[*] x",
                    [](ExperimentConfig& c) -> std::vector<double>& { return c.physics.elasticity.rotor_inertia_kgm2; }));
  // off: the controller runs every physics step; on: the FCI's 1 kHz with the torque held
  r.push_back(switched_value("robot_physics.control_loop_1khz", "robot_physics.control_loop.rate_hz (0 or 1000)", 1000.0,
                             [](ExperimentConfig& c) -> double& { return c.physics.control_loop.rate_hz; }));
  // libfranka's limitRate bound on commanded torques (rate_limiting.h kMaxTorqueRate)
  r.push_back(switched_value("robot_physics.torque_rate_limit",
                             "robot_physics.control_loop.torque_rate_limit_Nm_per_s (0 or 1000)", 1000.0,
                             [](ExperimentConfig& c) -> double& { return c.physics.control_loop.torque_rate_limit_Nm_per_s; }));
  r.push_back(flag("robot_physics.reflex", "robot_physics.reflex.enabled",
                   [](ExperimentConfig& c) -> bool& { return c.physics.reflex.enabled; }));
  {
    UnknownParam p = scale("robot_physics.reflex_threshold_scale", "robot_physics.reflex thresholds (joint torques and force) x",
                           [](ExperimentConfig& c) -> std::vector<double>& { return c.physics.reflex.joint_torque_threshold_Nm; });
    const auto set_torques = p.set;
    p.set = [set_torques](ExperimentConfig& c, double x) {
      set_torques(c, x);
      c.physics.reflex.force_threshold_N *= x;
    };
    r.push_back(p);
  }
  return r;
}

#undef MRMS_UNKNOWN_FIELD

std::string registry_names() {
  std::string s;
  for (const auto& p : unknown_registry()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

}  // namespace

const std::vector<UnknownParam>& unknown_registry() {
  static const std::vector<UnknownParam> r = make_registry();
  return r;
}

const UnknownParam& find_unknown(const std::string& name) {
  for (const auto& p : unknown_registry())
    if (p.name == name) return p;
  throw InputError("unknown parameter '" + name + "'; expected one of: " + registry_names());
}

const UnknownRange& unknown_range(const ExperimentConfig& cfg, const std::string& name) {
  find_unknown(name);
  for (const auto& r : cfg.unknowns.ranges)
    if (r.name == name) return r;
  throw InputError(cfg.source + ": unknowns.ranges documents no range for '" + name + "'");
}

double unknown_nominal(const ExperimentConfig& cfg, const std::string& name) { return find_unknown(name).get(cfg); }

double from_unit(const UnknownRange& r, double u) {
  if (r.scale == "boolean") return u >= 0.5 ? 1.0 : 0.0;
  if (r.scale == "log") return std::exp(std::log(r.low) + u * (std::log(r.high) - std::log(r.low)));
  return r.low + u * (r.high - r.low);
}

double to_unit(const UnknownRange& r, double x) {
  if (r.scale == "boolean") return x >= 0.5 ? 1.0 : 0.0;
  if (r.scale == "log") return (std::log(x) - std::log(r.low)) / (std::log(r.high) - std::log(r.low));
  return (x - r.low) / (r.high - r.low);
}

// Besides unknowns.h's errors: a value the experiment file would refuse in the key it sets
// (NaN, inf, a negative mass or thickness, a factor <= 0, a switch other than 0 or 1) is an
// InputError through the file's own ranges, so --synthetic plate.mass_kg=-1 is refused as
// rig.plate.mass_kg: -1 is (and a fitted value never leaves them: check_range).
ExperimentConfig apply_unknowns(const ExperimentConfig& base, const std::vector<std::string>& names,
                                const std::vector<double>& values) {
  if (names.size() != values.size())
    throw InputError("apply_unknowns: " + std::to_string(names.size()) + " names but " + std::to_string(values.size()) +
                     " values");
  ExperimentConfig c = base;
  for (size_t i = 0; i < names.size(); ++i) {
    const UnknownParam& p = find_unknown(names[i]);
    const double x = values[i];
    const std::string what = names[i];
    if (!std::isfinite(x)) throw InputError(what + " = " + significant(x, 6) + ": expected a finite value");
    if (p.boolean && x != 0.0 && x != 1.0)
      throw InputError(what + " = " + significant(x, 6) + ": expected 0 (off) or 1 (on): the parameter is a switch");
    if (p.relative && !(x > 0.0)) throw InputError(what + " = " + significant(x, 6) + ": expected a factor > 0 on the file's values");
    if (p.get(c) != x) {
      p.set(c, x);
      unknown_registry();  // fills value_checks
      const auto check = value_checks().find(p.name);
      if (check != value_checks().end()) check->second(c, what);
    }
  }
  return c;
}

namespace {

// What check_unknowns finds wrong: "FILE: KEY: WHAT", as the loader's messages.
[[noreturn]] void fail(const ExperimentConfig& cfg, const std::string& key, const std::string& what) {
  throw InputError(cfg.source + ": " + key + ": " + what);
}

// One entry of unknowns.ranges against the parameter it documents and the file's nominal
// value of it.
void check_range(const ExperimentConfig& cfg, const UnknownRange& r) {
  const std::string key = "unknowns.ranges." + r.name;
  const UnknownParam* param = nullptr;
  for (const auto& p : unknown_registry())
    if (p.name == r.name) param = &p;
  if (!param) fail(cfg, key, "unknown parameter (valid: " + registry_names() + ")");
  if (param->boolean != (r.scale == "boolean"))
    fail(cfg, key + ".scale", param->boolean ? "expected boolean (the parameter is a switch)"
                                            : "expected linear or log (the parameter is continuous)");
  const double nominal = param->get(cfg);
  if (!(nominal >= r.low && nominal <= r.high))
    fail(cfg, key, "the file's value " + significant(nominal, 6) + " (" + param->config_path + ") lies outside [" + significant(r.low, 6) + ", " +
                       significant(r.high, 6) + "]");
  // a study samples the whole range: both ends must give a config the file's key ranges accept
  if (param->boolean) return;
  for (const double end : {r.low, r.high}) {
    try {
      apply_unknowns(cfg, {r.name}, {end});
    } catch (const InputError& e) {
      fail(cfg, key, std::string("the range's end leaves the experiment file's own range: ") + e.what());
    }
  }
}

// A list of parameters to fit (unknowns.free, a candidate): each documented and continuous.
void check_fitted(const ExperimentConfig& cfg, const std::vector<std::string>& names, const std::string& key) {
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const auto documented = [&](const UnknownRange& r) { return r.name == names[i]; };
    if (std::none_of(cfg.unknowns.ranges.begin(), cfg.unknowns.ranges.end(), documented))
      fail(cfg, k, "'" + names[i] + "' is not a documented unknown (valid: " + registry_names() + ")");
    if (find_unknown(names[i]).boolean)
      fail(cfg, k, "'" + names[i] + "' is a switch; only continuous parameters can be fitted");
  }
}

}  // namespace

void check_unknowns(const ExperimentConfig& cfg) {
  if (cfg.unknowns.ranges.empty() && cfg.unknowns.free.empty() && cfg.unknowns.candidates.empty()) return;
  for (const UnknownRange& r : cfg.unknowns.ranges) check_range(cfg, r);
  std::set<std::string> ranged;
  for (const UnknownRange& r : cfg.unknowns.ranges) ranged.insert(r.name);
  for (const auto& p : unknown_registry())
    if (!ranged.count(p.name))
      fail(cfg, "unknowns.ranges." + p.name, "missing: every unknown of the registry needs a range and a source");
  check_fitted(cfg, cfg.unknowns.free, "unknowns.free");
  for (const auto& [name, params] : cfg.unknowns.candidates) check_fitted(cfg, params, "unknowns.candidates." + name);
}

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source) {
  ExperimentConfig c = collide::parse_experiment(yaml_text, source);
  check_unknowns(c);
  return c;
}

ExperimentConfig load_experiment(const std::string& path) {
  ExperimentConfig c = collide::load_experiment(path);
  check_unknowns(c);
  return c;
}

}  // namespace mrms::studies
