#include "sim/collide/experiment_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/studies/unknowns.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/text_file.h"
#include "src/io/yaml_file.h"
#include "src/io/yaml_section.h"

namespace mrms::collide {
namespace {

using io::Section;

// Value ranges of the experiment file (documented in experiment_config.h).
constexpr size_t kMaxJoints = 64;
constexpr double kMaxAngleRad = 4.0 * M_PI;    // two turns: beyond any revolute joint's range
constexpr double kMinVelocityMps = 1e-3;        // 1 mm/s
constexpr double kMaxVelocityMps = 2.0;         // above the Panda's 1.7 m/s Cartesian limit
constexpr double kMaxForceN = 1e4;
constexpr double kMaxArmatureKgm2 = 10.0;
constexpr double kMaxToolM = 1.0;               // the Panda's reach is 0.855 m
constexpr double kMinMassKg = 1e-3;
constexpr double kMaxRigMassKg = 50.0;
constexpr double kMinTimestepS = 1e-6;
constexpr double kMaxTimestepS = 1e-3;
constexpr double kMaxPerturbRel = 0.5;

// a path named in a file, relative to that file's folder (absolute paths unchanged)
std::string resolve_beside(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.empty() || p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).string();
}

// postures: name -> joint angles [rad]
// A posture or scenario name becomes part of file names (run_I_q_min.json), CSV column
// names and row names ("I:q_min"): letters, digits, '_', '-' and '.', not starting with '.'
void check_name(Section& s, const std::string& name, const char* what) {
  bool ok = !name.empty() && name.size() <= 64 && name[0] != '.' && name[0] != '-';
  for (char ch : name)
    ok = ok && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.');
  if (!ok)
    s.fail(s.key(name), std::string("expected a ") + what +
                            " name of 1..64 letters, digits, '_', '-' or '.' (not starting with '.' or '-'): it names "
                            "result files and CSV columns");
}

void read_postures(Section& top, ExperimentConfig& c) {
  Section s = top.sub("postures");
  for (const auto& kv : s.node()) {
    const std::string name = kv.first.as<std::string>();
    check_name(s, name, "posture");
    const auto v = s.numbers(name, 0);
    if (v.empty() || v.size() > kMaxJoints) s.fail(s.key(name), "expected 1.." + std::to_string(kMaxJoints) + " joint angles");
    for (size_t i = 0; i < v.size(); ++i) s.check(name + "[" + std::to_string(i) + "]", v[i], -kMaxAngleRad, kMaxAngleRad, "rad");
    c.postures[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  if (c.postures.empty()) s.fail("postures", "expected at least one posture");
  s.finish();
}

// scenarios: name -> speed of the striking point [m/s]
void read_scenarios(Section& top, ExperimentConfig& c) {
  Section s = top.sub("scenarios");
  for (const auto& kv : s.node()) {
    const std::string name = kv.first.as<std::string>();
    check_name(s, name, "scenario");
    Section sc = s.sub(name);
    c.scenario_velocity_mps[name] = sc.in_range("velocity_mps", kMinVelocityMps, kMaxVelocityMps, "m/s");
    sc.finish();
  }
  if (c.scenario_velocity_mps.empty()) s.fail("scenarios", "expected at least one scenario");
  s.finish();
}

// paper: the rows of Table I, checked against the postures and scenarios read before
void read_paper_rows(Section& top, ExperimentConfig& c) {
  const YAML::Node l = top.take("paper");
  if (!l.IsSequence()) top.fail("paper", "expected a list of rows");
  for (size_t i = 0; i < l.size(); ++i) {
    Section r(l[i], "paper[" + std::to_string(i) + "]", c.source);
    PaperRow row;
    row.scenario = r.text("scenario");
    row.configuration = r.text("configuration");
    row.force_N = r.in_range("force_N", 1e-3, kMaxForceN, "N");
    row.sd_N = r.in_range("sd_N", 0.0, row.force_N, "N (at most the mean force)");
    if (r.has("mrm_kg")) row.mrm_kg = r.in_range("mrm_kg", 1e-3, 1e3, "kg");
    // one posture has one MRM: rows of the same configuration must agree
    for (const PaperRow& o : c.paper) {
      if (o.configuration == row.configuration && !(o.mrm_kg == row.mrm_kg) && !(std::isnan(o.mrm_kg) && std::isnan(row.mrm_kg)))
        r.fail(r.key("mrm_kg"), "expected the same value as the other rows of configuration '" + row.configuration +
                                    "' (" + Section::fmt(o.mrm_kg) + "), got " + Section::fmt(row.mrm_kg));
    }
    if (!c.scenario_velocity_mps.count(row.scenario)) r.fail(r.key("scenario"), "no scenario named '" + row.scenario + "'");
    if (!c.postures.count(row.configuration)) r.fail(r.key("configuration"), "no posture named '" + row.configuration + "'");
    r.finish();
    c.paper.push_back(row);
  }
}

// robot: the model options and the striking point's frame
void read_robot(Section& top, ExperimentConfig& c) {
  Section s = top.sub("robot");
  c.robot.hand = s.boolean("hand");
  c.robot.armature_kgm2 = s.in_range("armature_kgm2", 0.0, kMaxArmatureKgm2, "kg m^2");
  const auto t = s.numbers("tcp_offset_m", 3);
  for (int i = 0; i < 3; ++i) s.check("tcp_offset_m[" + std::to_string(i) + "]", t[i], -kMaxToolM, kMaxToolM, "m");
  c.robot.tcp_offset_F = Eigen::Vector3d(t[0], t[1], t[2]);
  c.robot.flange_link = s.text("flange_link");
  // optional: the robot's URDF or MJCF, relative to the experiment file's folder
  if (s.has("urdf")) c.robot.urdf_path = resolve_beside(c.source, s.text("urdf"));
  s.finish();
}

// strike: the striking point, direction and spheres
void read_strike(Section& top, ExperimentConfig& c) {
  Section s = top.sub("strike");
  c.strike.point = s.text("point");
  const YAML::Node d = s.take("direction");
  if (d.IsScalar()) {
    if (d.Scalar() != "tool_z") s.fail(s.key("direction"), "expected tool_z or a list of 3 numbers, got '" + d.Scalar() + "'");
    c.strike.direction_mode = DirectionMode::kToolZ;
  } else {
    const auto v = s.to_numbers(d, s.key("direction"), 3);
    const Eigen::Vector3d u(v[0], v[1], v[2]);
    // normalised below: its norm must neither overflow nor vanish
    for (int i = 0; i < 3; ++i) s.check("direction[" + std::to_string(i) + "]", v[i], -1e6, 1e6, "");
    if (!(u.norm() > 1e-6)) s.fail(s.key("direction"), "expected a non-zero vector (norm above 1e-6)");
    c.strike.direction_mode = DirectionMode::kVector;
    c.strike.direction_W = u.normalized();
  }
  c.strike.impactor_radius_m = s.in_range("impactor_radius_m", 1e-3, 0.1, "m");
  if (s.has("primitives")) {
    const YAML::Node l = s.take("primitives");
    if (!l.IsSequence()) s.fail(s.key("primitives"), "expected a list of {name, centre_m, radius_m}");
    std::set<std::string> names;
    for (size_t i = 0; i < l.size(); ++i) {
      Section p(l[i], s.key("primitives") + "[" + std::to_string(i) + "]", c.source);
      ImpactorPrimitive prim;
      prim.name = p.text("name");
      if (!names.insert(prim.name).second) p.fail(p.key("name"), "duplicate primitive name '" + prim.name + "'");
      const auto v = p.numbers("centre_m", 3);
      prim.centre_L = Eigen::Vector3d(v[0], v[1], v[2]);
      if (prim.centre_L.norm() > 0.5) p.fail(p.key("centre_m"), "expected a point within 0.5 m of the link frame");
      prim.radius_m = p.in_range("radius_m", 1e-3, 0.1, "m");
      p.finish();
      c.strike.primitives.push_back(prim);
    }
  }
  s.finish();
}

// rig.cover: its contact law and the parameters a calibration may fit
void read_cover(Section& rig, ExperimentConfig& c) {
  Section s = rig.sub("cover");
  CoverConfig& v = c.cover;
  const std::string law = s.choice("law", {"hertz_layer", "power", "linear"});
  v.law = law == "hertz_layer" ? CoverLawKind::kHertzLayer : law == "power" ? CoverLawKind::kPower : CoverLawKind::kLinear;
  v.shore_a = s.number("shore_a");
  if (!(v.shore_a > 0.0 && v.shore_a < 100.0)) s.fail(s.key("shore_a"), "expected a hardness in (0, 100)");
  const std::string rel = s.choice("hardness_relation", {"gent", "qi", "ruess"});
  v.hardness_relation = rel == "gent" ? HardnessRelation::kGent : rel == "qi" ? HardnessRelation::kQi : HardnessRelation::kRuess;
  v.thickness_m = s.in_range("thickness_m", 1e-4, 0.1, "m");
  c.pendulum.cover_density_kg_m3 = s.in_range("density_kg_m3", 10.0, 5000.0, "kg/m^3");
  v.layer_correction = s.boolean("layer_correction");
  v.modulus_scale = s.in_range("modulus_scale", 0.01, 100.0, "");
  v.damping_s_per_m = s.in_range("damping_s_per_m", 0.0, 10.0, "s/m");
  if (s.has("k")) v.k_power = s.in_range("k", 1.0, 1e12, "N/m^exponent");
  if (s.has("exponent")) v.exponent = s.in_range("exponent", 1.0, 3.0, "");
  if (v.law != CoverLawKind::kHertzLayer && !s.has("k")) s.fail(s.key("k"), "missing (required by law " + law + ")");
  v.free = s.strings("free");
  for (const auto& f : v.free)
    if (f != "modulus_scale" && f != "damping_s_per_m")
      s.fail(s.key("free"), "expected parameters among modulus_scale, damping_s_per_m, got '" + f + "'");
  v.fitted_on = s.strings("fitted_on");
  s.finish();
}

// rig: pendulum, plate, cover and sensor
void read_rig(Section& top, ExperimentConfig& c) {
  Section rig = top.sub("rig");
  {
    Section s = rig.sub("pendulum");
    PendulumConfig& p = c.pendulum;
    p.length_m = s.in_range("length_m", 0.05, 5.0, "m");
    p.arm_mass_kg = s.in_range("arm_mass_kg", kMinMassKg, kMaxRigMassKg, "kg");
    p.load_mass_kg = s.in_range("load_mass_kg", 0.0, kMaxRigMassKg, "kg");
    p.load_radius_m = s.in_range("load_radius_m", 1e-3, 0.5, "m");
    p.sensor_mass_kg = s.in_range("sensor_mass_kg", kMinMassKg, kMaxRigMassKg, "kg");
    p.sensor_thickness_m = s.in_range("sensor_thickness_m", 1e-3, 0.5, "m");
    p.sensor_radius_m = s.in_range("sensor_radius_m", 1e-3, 0.5, "m");
    s.finish();
  }
  {
    Section s = rig.sub("plate");
    c.pendulum.plate_mass_kg = s.in_range("mass_kg", kMinMassKg, kMaxRigMassKg, "kg");
    c.pendulum.plate_side_m = s.in_range("side_m", 0.01, 1.0, "m");
    c.pendulum.plate_thickness_m = s.in_range("thickness_m", 1e-3, 0.1, "m");
    s.finish();
  }
  read_cover(rig, c);
  {
    Section s = rig.sub("sensor");
    c.sensor.rate_hz = s.in_range("rate_hz", 10.0, 1e5, "Hz");
    c.sensor.filter_cutoff_hz = s.in_range("filter_cutoff_hz", 0.0, 0.5 * c.sensor.rate_hz, "Hz (0: none; at most the Nyquist rate rate_hz / 2)");
    c.sensor.phase_s = s.non_negative("phase_s");
    if (c.sensor.phase_s >= 1.0 / c.sensor.rate_hz) s.fail(s.key("phase_s"), "expected a phase below one sample period");
    s.finish();
  }
  rig.finish();
}

// controller: the joint impedance law
void read_controller(Section& top, ExperimentConfig& c) {
  Section s = top.sub("controller");
  c.controller.stiffness_Nm_per_rad = s.numbers("stiffness_Nm_per_rad", 0);
  if (c.controller.stiffness_Nm_per_rad.empty() || c.controller.stiffness_Nm_per_rad.size() > kMaxJoints)
    s.fail(s.key("stiffness_Nm_per_rad"), "expected one value per joint");
  for (size_t i = 0; i < c.controller.stiffness_Nm_per_rad.size(); ++i)
    s.check("stiffness_Nm_per_rad[" + std::to_string(i) + "]", c.controller.stiffness_Nm_per_rad[i], 0.0, 1e5, "Nm/rad");
  c.controller.damping_ratio = s.in_range("damping_ratio", 0.0, 10.0, "");
  c.controller.feedforward = s.boolean("feedforward");
  c.controller.clamp_torque = s.boolean("clamp_torque");
  s.finish();
}

// robot_physics (optional): elastic joints, control loop, reflex
void read_robot_physics(Section& top, ExperimentConfig& c) {
  Section rp = top.sub("robot_physics");
  // a per-joint list of n values, each in [lo, hi]
  auto joint_list = [](Section& s, const std::string& k, double lo, double hi, const std::string& unit) {
    const auto v = s.numbers(k, 7);
    for (size_t i = 0; i < v.size(); ++i)
      if (!(v[i] >= lo && v[i] <= hi))
        s.fail(s.key(k) + "[" + std::to_string(i) + "]",
               "expected a value in [" + Section::fmt(lo) + ", " + Section::fmt(hi) + "] " + unit + ", got " + Section::fmt(v[i]));
    return v;
  };
  {
    Section s = rp.sub("joint_elasticity");
    JointElasticityConfig& e = c.physics.elasticity;
    e.enabled = s.boolean("enabled");
    e.stiffness_Nm_per_rad = joint_list(s, "stiffness_Nm_per_rad", 1.0e2, 1.0e8, "Nm/rad");
    e.damping_Nms_per_rad = joint_list(s, "damping_Nms_per_rad", 0.0, 1.0e4, "Nms/rad");
    e.rotor_inertia_kgm2 = joint_list(s, "rotor_inertia_kgm2", 0.0, 10.0, "kg m^2");
    s.finish();
  }
  {
    Section s = rp.sub("control_loop");
    ControlLoopConfig& l = c.physics.control_loop;
    l.rate_hz = s.number("rate_hz");
    if (l.rate_hz != 0.0) s.check("rate_hz", l.rate_hz, 500.0, 1e4, "Hz (or 0: the controller runs every physics step)");
    // rate vs timestep: checked with the simulation section below
    l.torque_rate_limit_Nm_per_s = s.number("torque_rate_limit_Nm_per_s");
    if (l.torque_rate_limit_Nm_per_s != 0.0)
      s.check("torque_rate_limit_Nm_per_s", l.torque_rate_limit_Nm_per_s, 100.0, 1e4, "Nm/s (or 0: no limit)");
    s.finish();
  }
  {
    Section s = rp.sub("reflex");
    ReflexConfig& r = c.physics.reflex;
    r.enabled = s.boolean("enabled");
    r.joint_torque_threshold_Nm = joint_list(s, "joint_torque_threshold_Nm", 5.0, 100.0, "Nm");
    r.force_threshold_N = s.in_range("force_threshold_N", 5.0, 100.0, "N");
    s.finish();
  }
  rp.finish();
}

// approach: the trajectory's phases [s]
void read_approach(Section& top, ExperimentConfig& c) {
  Section s = top.sub("approach");
  c.approach.acceleration_time_s = s.in_range("acceleration_time_s", 0.01, 2.0, "s");
  c.approach.cruise_time_s = s.in_range("cruise_time_s", 0.0, 2.0, "s");
  c.approach.after_contact_s = s.in_range("after_contact_s", 0.005, 1.0, "s");
  s.finish();
}

// simulation: timestep and logging, checked against the sensor rate and control loop read before
void read_simulation(Section& top, ExperimentConfig& c) {
  Section s = top.sub("simulation");
  c.sim.timestep_s = s.in_range("timestep_s", kMinTimestepS, kMaxTimestepS, "s");
  // the sensor model filters and samples the simulated force: at least 10 steps per
  // sensor period keeps the simulation's Nyquist rate 10x above the filter cut-off
  const double coarsest = 0.1 / c.sensor.rate_hz;
  if (c.sim.timestep_s > coarsest)
    s.fail(s.key("timestep_s"), "expected at most 1/(10 rig.sensor.rate_hz) = " + Section::fmt(coarsest) + " s, got " +
                                    Section::fmt(c.sim.timestep_s));
  c.sim.state_log_interval_s = s.in_range("state_log_interval_s", kMinTimestepS, 0.1, "s");
  c.sim.ik_step_m = s.in_range("ik_step_m", 1e-6, 1e-2, "m");
  const double rate = c.physics.control_loop.rate_hz;
  if (rate > 0.0 && rate * c.sim.timestep_s > 1.0 + 1e-9)
    s.fail("robot_physics.control_loop.rate_hz",
           "expected a control period no shorter than simulation.timestep_s (rate <= " + Section::fmt(1.0 / c.sim.timestep_s) +
               " Hz), got " + Section::fmt(rate) + " Hz");
  s.finish();
}

// perturb: the spread of the perturbed repetitions
void read_perturb(Section& top, ExperimentConfig& c) {
  Section s = top.sub("perturb");
  // relative ranges below 1 keep every perturbed value positive
  c.perturb.velocity_rel = s.in_range("velocity_rel", 0.0, kMaxPerturbRel, "(relative)");
  c.perturb.modulus_rel = s.in_range("modulus_rel", 0.0, kMaxPerturbRel, "(relative)");
  c.perturb.damping_rel = s.in_range("damping_rel", 0.0, kMaxPerturbRel, "(relative)");
  c.perturb.pendulum_mass_rel = s.in_range("pendulum_mass_rel", 0.0, kMaxPerturbRel, "(relative)");
  c.perturb.sensor_phase = s.boolean("sensor_phase");
  s.finish();
}

// target (optional): what the robot strikes
void read_target(Section& top, ExperimentConfig& c) {
  Section s = top.sub("target");
  c.target.kind = parse_target_kind(s.text("kind"), c.source + ": " + s.key("kind"));
  if (is_body_region(c.target.kind)) {
    const std::string region = s.text("region");
    try {
      iso15066_body_region(region);
    } catch (const InputError& e) {
      s.fail(s.key("region"), e.what());
    }
    c.target.region = region;
  }
  s.finish();
}

// The `unknowns` section as data: every entry's shape, range and source (what each entry
// means, and whether the file documents every parameter, is checked against the registry
// by sim/studies/unknowns.h's check_unknowns).
UnknownRange read_unknown_range(Section& ranges, const std::string& name, const std::string& source) {
  const std::string key = ranges.key(name);
  const YAML::Node node = ranges.take(name);
  if (!node.IsMap()) ranges.fail(key, "expected a mapping with keys low, high, scale, source");
  Section e(node, key, source);
  UnknownRange r;
  r.name = name;
  r.low = e.number("low");
  r.high = e.number("high");
  r.scale = e.text("scale");
  r.source = e.text("source");
  e.finish();
  if (r.scale != "linear" && r.scale != "log" && r.scale != "boolean")
    e.fail(e.key("scale"), "expected one of linear, log, boolean, got '" + r.scale + "'");
  if (r.scale == "boolean" && !(r.low == 0.0 && r.high == 1.0)) e.fail(key, "expected low 0 and high 1 for a boolean");
  if (!(r.low < r.high)) e.fail(key, "expected low < high, got " + Section::fmt(r.low) + " and " + Section::fmt(r.high));
  if (r.scale == "log" && !(r.low > 0.0)) e.fail(e.key("low"), "expected a value > 0 for scale log");
  if (r.source.find_first_not_of(" \t") == std::string::npos) e.fail(e.key("source"), "expected a non-empty source");
  return r;
}

// A list of parameter names, each named once; at least one unless allow_empty.
std::vector<std::string> read_unknown_names(const Section& s, const YAML::Node& list, const std::string& key,
                                            bool allow_empty) {
  if (!list.IsSequence() || (!allow_empty && list.size() == 0))
    s.fail(key, allow_empty ? "expected a list of parameter names" : "expected a non-empty list of parameter names");
  std::vector<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!list[i].IsScalar()) s.fail(k, "expected a parameter name");
    const std::string name = list[i].Scalar();
    if (std::find(names.begin(), names.end(), name) != names.end()) s.fail(k, "'" + name + "' named twice");
    names.push_back(name);
  }
  return names;
}

UnknownsConfig read_unknowns(Section& top, const std::string& source) {
  const YAML::Node node = top.take("unknowns");
  if (!node.IsMap()) throw InputError(source + ": unknowns: expected a mapping with keys ranges, free and (optional) candidates");
  Section s(node, "unknowns", source);
  UnknownsConfig out;
  const YAML::Node ranges = s.take("ranges");
  if (!ranges.IsMap()) s.fail(s.key("ranges"), "expected a mapping of parameter name -> {low, high, scale, source}");
  Section rs(ranges, s.key("ranges"), source);
  for (const auto& kv : ranges) out.ranges.push_back(read_unknown_range(rs, kv.first.as<std::string>(), source));
  if (!s.has("free")) s.fail(s.key("free"), "missing (required; [] for none)");
  out.free = read_unknown_names(s, s.take("free"), s.key("free"), true);
  if (s.has("candidates")) {
    const YAML::Node cands = s.take("candidates");
    if (!cands.IsMap() || cands.size() == 0)
      s.fail(s.key("candidates"), "expected a mapping of candidate name -> list of parameter names");
    for (const auto& kv : cands) {
      const std::string name = kv.first.as<std::string>();
      const std::string key = s.key("candidates") + "." + name;
      if (name.empty() || name.find_first_of(" ,=") != std::string::npos)
        s.fail(key, "expected a name without spaces, commas or '='");
      out.candidates.push_back({name, read_unknown_names(s, kv.second, key, false)});
    }
  }
  s.finish();
  return out;
}

}  // namespace

const char* to_string(CoverLawKind k) {
  switch (k) {
    case CoverLawKind::kHertzLayer: return "hertz_layer";
    case CoverLawKind::kPower: return "power";
    case CoverLawKind::kLinear: return "linear";
  }
  return "?";
}
const char* to_string(HardnessRelation r) {
  switch (r) {
    case HardnessRelation::kGent: return "gent";
    case HardnessRelation::kQi: return "qi";
    case HardnessRelation::kRuess: return "ruess";
  }
  return "?";
}

const char* to_string(DirectionMode m) {
  switch (m) {
    case DirectionMode::kToolZ: return "tool_z";
    case DirectionMode::kVector: return "vector";
  }
  return "?";
}

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = io::parse_yaml_text(yaml_text, source);
  ExperimentConfig c;
  c.source = source;
  Section top(root, "", source);
  // in this order: later sections check against earlier ones
  read_postures(top, c);
  read_scenarios(top, c);
  read_paper_rows(top, c);
  read_robot(top, c);
  read_strike(top, c);
  read_rig(top, c);
  read_controller(top, c);
  if (top.has("robot_physics")) read_robot_physics(top, c);
  read_approach(top, c);
  read_simulation(top, c);
  read_perturb(top, c);
  if (top.has("target")) read_target(top, c);
  if (top.has("unknowns")) c.unknowns = read_unknowns(top, source);
  top.finish();
  return c;
}

ExperimentConfig load_experiment(const std::string& path) { return parse_experiment(read_text_file(path, "experiment file"), path); }

CoverLawParams cover_law_params(const ExperimentConfig& cfg) {
  if (is_body_region(cfg.target.kind)) return body_region_law(iso15066_body_region(cfg.target.region));
  CoverLawParams p;
  p.kind = cfg.cover.law;
  p.youngs_modulus_Pa = shore_a_to_modulus_Pa(cfg.cover.shore_a, cfg.cover.hardness_relation);
  p.modulus_scale = cfg.cover.modulus_scale;
  p.impactor_radius_m = cfg.strike.impactor_radius_m;
  p.thickness_m = cfg.cover.thickness_m;
  p.layer_correction = cfg.cover.layer_correction;
  p.k_power = cfg.cover.k_power;
  p.exponent = cfg.cover.exponent;
  p.damping_s_per_m = cfg.cover.damping_s_per_m;
  return p;
}

}  // namespace mrms::collide
