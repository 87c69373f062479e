#include "sim/collide/experiment_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/collide/unknowns.h"
#include "src/common/errors.h"
#include "src/common/parse.h"

namespace mrms::collide {
namespace {

// A YAML mapping read strictly: every key must be consumed, each read names its path.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source) : node_(node), path_(std::move(path)), source_(source) {
    if (!node_ || !node_.IsMap()) fail(path_, "expected a mapping");
  }
  ~Section() = default;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + key + ": " + what);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const std::string& k) const { return static_cast<bool>(node_[k]); }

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
  double number_opt(const std::string& k, double def) { return has(k) ? number(k) : def; }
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
  void mark_all_used() {
    for (const auto& kv : node_) used_.insert(kv.first.as<std::string>());
  }

  // Rejects keys nobody read (a typo must not fall back to a default).
  void finish() const {
    std::string valid;
    for (const auto& u : used_) valid += (valid.empty() ? "" : ", ") + u;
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
};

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

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
  ExperimentConfig c;
  c.source = source;
  Section top(root, "", source);

  {  // postures: name -> 7 angles
    Section s = top.sub("postures");
    for (const auto& kv : s.node()) {
      const std::string name = kv.first.as<std::string>();
      const auto v = s.numbers(name, 0);
      c.postures[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    }
    if (c.postures.empty()) s.fail("postures", "expected at least one posture");
    s.finish();
  }
  {
    Section s = top.sub("scenarios");
    for (const auto& kv : s.node()) {
      const std::string name = kv.first.as<std::string>();
      Section sc = s.sub(name);
      c.scenario_velocity_mps[name] = sc.positive("velocity_mps");
      sc.finish();
    }
    if (c.scenario_velocity_mps.empty()) s.fail("scenarios", "expected at least one scenario");
    s.finish();
  }
  {
    const YAML::Node l = top.take("paper");
    if (!l.IsSequence()) top.fail("paper", "expected a list of rows");
    for (size_t i = 0; i < l.size(); ++i) {
      Section r(l[i], "paper[" + std::to_string(i) + "]", source);
      PaperRow row;
      row.scenario = r.text("scenario");
      row.configuration = r.text("configuration");
      row.force_N = r.positive("force_N");
      row.sd_N = r.non_negative("sd_N");
      if (!c.scenario_velocity_mps.count(row.scenario)) r.fail(r.key("scenario"), "no scenario named '" + row.scenario + "'");
      if (!c.postures.count(row.configuration)) r.fail(r.key("configuration"), "no posture named '" + row.configuration + "'");
      r.finish();
      c.paper.push_back(row);
    }
  }
  {
    Section s = top.sub("robot");
    c.robot.hand = s.boolean("hand");
    c.robot.armature_kgm2 = s.non_negative("armature_kgm2");
    const auto t = s.numbers("tcp_offset_m", 3);
    c.robot.tcp_offset_F = Eigen::Vector3d(t[0], t[1], t[2]);
    c.robot.flange_link = s.text("flange_link");
    s.finish();
  }
  {
    Section s = top.sub("strike");
    c.strike.point = s.text("point");
    const YAML::Node d = s.take("direction");
    if (d.IsScalar()) {
      if (d.Scalar() != "tool_z") s.fail(s.key("direction"), "expected tool_z or a list of 3 numbers, got '" + d.Scalar() + "'");
      c.strike.direction_mode = "tool_z";
    } else {
      const auto v = s.to_numbers(d, s.key("direction"), 3);
      const Eigen::Vector3d u(v[0], v[1], v[2]);
      if (!(u.norm() > 0.0)) s.fail(s.key("direction"), "expected a non-zero vector");
      c.strike.direction_mode = "vector";
      c.strike.direction_W = u.normalized();
    }
    c.strike.impactor_radius_m = s.positive("impactor_radius_m");
    s.finish();
  }
  {
    Section rig = top.sub("rig");
    {
      Section s = rig.sub("pendulum");
      PendulumConfig& p = c.pendulum;
      p.length_m = s.positive("length_m");
      p.arm_mass_kg = s.positive("arm_mass_kg");
      p.load_mass_kg = s.non_negative("load_mass_kg");
      p.load_radius_m = s.positive("load_radius_m");
      p.sensor_mass_kg = s.positive("sensor_mass_kg");
      p.sensor_thickness_m = s.positive("sensor_thickness_m");
      p.sensor_radius_m = s.positive("sensor_radius_m");
      s.finish();
    }
    {
      Section s = rig.sub("plate");
      c.pendulum.plate_mass_kg = s.positive("mass_kg");
      c.pendulum.plate_side_m = s.positive("side_m");
      c.pendulum.plate_thickness_m = s.positive("thickness_m");
      s.finish();
    }
    {
      Section s = rig.sub("cover");
      CoverConfig& v = c.cover;
      const std::string law = s.choice("law", {"hertz_layer", "power", "linear"});
      v.law = law == "hertz_layer" ? CoverLawKind::kHertzLayer : law == "power" ? CoverLawKind::kPower : CoverLawKind::kLinear;
      v.shore_a = s.number("shore_a");
      if (!(v.shore_a > 0.0 && v.shore_a < 100.0)) s.fail(s.key("shore_a"), "expected a hardness in (0, 100)");
      const std::string rel = s.choice("hardness_relation", {"gent", "qi", "ruess"});
      v.hardness_relation = rel == "gent" ? HardnessRelation::kGent : rel == "qi" ? HardnessRelation::kQi : HardnessRelation::kRuess;
      v.thickness_m = s.positive("thickness_m");
      c.pendulum.cover_density_kg_m3 = s.positive("density_kg_m3");
      v.layer_correction = s.boolean("layer_correction");
      v.modulus_scale = s.positive("modulus_scale");
      v.damping_s_per_m = s.non_negative("damping_s_per_m");
      if (s.has("k")) v.k_power = s.positive("k");
      if (s.has("exponent")) v.exponent = s.positive("exponent");
      if (v.law != CoverLawKind::kHertzLayer && !s.has("k")) s.fail(s.key("k"), "missing (required by law " + law + ")");
      v.free = s.strings("free");
      for (const auto& f : v.free)
        if (f != "modulus_scale" && f != "damping_s_per_m")
          s.fail(s.key("free"), "expected parameters among modulus_scale, damping_s_per_m, got '" + f + "'");
      v.fitted_on = s.strings("fitted_on");
      s.finish();
    }
    {
      Section s = rig.sub("sensor");
      c.sensor.rate_hz = s.positive("rate_hz");
      c.sensor.filter_cutoff_hz = s.non_negative("filter_cutoff_hz");
      c.sensor.phase_s = s.non_negative("phase_s");
      if (c.sensor.phase_s >= 1.0 / c.sensor.rate_hz) s.fail(s.key("phase_s"), "expected a phase below one sample period");
      s.finish();
    }
    rig.finish();
  }
  {
    Section s = top.sub("controller");
    c.controller.stiffness_Nm_per_rad = s.numbers("stiffness_Nm_per_rad", 0);
    for (double k : c.controller.stiffness_Nm_per_rad)
      if (!(k >= 0.0)) s.fail(s.key("stiffness_Nm_per_rad"), "expected values >= 0");
    c.controller.damping_ratio = s.non_negative("damping_ratio");
    c.controller.feedforward = s.boolean("feedforward");
    c.controller.clamp_torque = s.boolean("clamp_torque");
    s.finish();
  }
  {
    Section s = top.sub("approach");
    c.approach.acceleration_time_s = s.positive("acceleration_time_s");
    c.approach.cruise_time_s = s.non_negative("cruise_time_s");
    c.approach.after_contact_s = s.positive("after_contact_s");
    s.finish();
  }
  {
    Section s = top.sub("simulation");
    c.sim.timestep_s = s.positive("timestep_s");
    c.sim.state_log_interval_s = s.positive("state_log_interval_s");
    c.sim.ik_step_m = s.positive("ik_step_m");
    s.finish();
  }
  {
    Section s = top.sub("perturb");
    c.perturb.velocity_rel = s.non_negative("velocity_rel");
    c.perturb.modulus_rel = s.non_negative("modulus_rel");
    c.perturb.damping_rel = s.non_negative("damping_rel");
    c.perturb.pendulum_mass_rel = s.non_negative("pendulum_mass_rel");
    c.perturb.sensor_phase = s.boolean("sensor_phase");
    s.finish();
  }
  if (top.has("unknowns")) c.unknowns = parse_unknowns(top.take("unknowns"), c, "unknowns");
  top.finish();
  return c;
}

ExperimentConfig load_experiment(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read experiment file '" + path + "' (missing or unreadable)");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_experiment(s.str(), path);
}

CoverLawParams cover_law_params(const ExperimentConfig& cfg) {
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
