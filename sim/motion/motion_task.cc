#include "sim/motion/motion_task.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "sim/motion/tcp_path.h"
#include "sim/workspace/cube_config.h"
#include "src/common/errors.h"
#include "src/common/text_file.h"
#include "src/io/yaml_file.h"
#include "src/io/yaml_section.h"
#include "src/robot/robot.h"

namespace mrms::motion {
namespace {

using io::Section;

// value ranges (motion_task.h gives the reasons)
constexpr double kMaxPosition_m = 2.0;
constexpr double kMaxBlend_m = 0.5;
constexpr double kMaxHumanSpeed_mps = 2.0;
constexpr int kMinSamples = 10, kMaxSamples = 100000;
constexpr double kMaxVelocity_rad_s = 100.0;
constexpr double kMaxAcceleration_rad_s2 = 1e4;
constexpr size_t kMaxJoints = 64;

std::string resolve_beside(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).string();
}

Eigen::VectorXd vector_of(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }

// one list of per-joint values with its source: {values: [...], source: TEXT}
Eigen::VectorXd read_rate_limits(Section& top, const std::string& key, size_t n, double max, const std::string& unit,
                                 std::string* source) {
  Section s = top.sub(key);
  const std::vector<double> v = s.numbers("values", n);
  for (size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0 && v[i] <= max))
      s.fail(s.key("values") + "[" + std::to_string(i) + "]",
             "expected a value in (0, " + Section::fmt(max) + "] " + unit + ", got " + Section::fmt(v[i]));
  }
  *source = s.text("source");
  s.finish();
  return vector_of(v);
}

JointLimits read_limits(const YAML::Node& node, const std::string& path, const std::string& source) {
  JointLimits l;
  Section s(node, path, source);
  l.joints = s.strings("joints");
  if (l.joints.empty() || l.joints.size() > kMaxJoints)
    s.fail(s.key("joints"), "expected 1.." + std::to_string(kMaxJoints) + " joint names");
  const size_t n = l.joints.size();
  Section pos = s.sub("position_rad");
  const std::vector<double> lo = pos.numbers("lower", n), hi = pos.numbers("upper", n);
  for (size_t i = 0; i < n; ++i) {
    if (!(std::abs(lo[i]) <= kMaxJointValue && std::abs(hi[i]) <= kMaxJointValue && lo[i] < hi[i]))
      pos.fail(pos.key("lower") + "[" + std::to_string(i) + "]",
               "expected lower < upper, both within +-" + Section::fmt(kMaxJointValue) + ", got " +
                   Section::fmt(lo[i]) + ", " + Section::fmt(hi[i]));
  }
  l.position_source = pos.text("source");
  pos.finish();
  l.lower_rad = vector_of(lo);
  l.upper_rad = vector_of(hi);
  l.velocity_rad_s = read_rate_limits(s, "velocity_rad_s", n, kMaxVelocity_rad_s, "rad/s", &l.velocity_source);
  l.acceleration_rad_s2 =
      read_rate_limits(s, "acceleration_rad_s2", n, kMaxAcceleration_rad_s2, "rad/s^2", &l.acceleration_source);
  s.finish();
  return l;
}

// a 3-vector of the waypoint, each component within +-limit, optionally of unit length after
// normalising (a direction)
Eigen::Vector3d read_vector(Section& s, const std::string& key, double limit, bool direction) {
  const std::vector<double> v = s.numbers(key, 3);
  Eigen::Vector3d x(v[0], v[1], v[2]);
  if (direction) {
    if (!(x.norm() > 1e-9) || !x.allFinite()) s.fail(s.key(key), "expected a non-zero direction");
    return x.normalized();
  }
  for (int i = 0; i < 3; ++i) s.check(key, x[i], -limit, limit, "m");
  return x;
}

void read_waypoints(Section& top, MotionTask& t, double default_blend_m) {
  const YAML::Node list = top.take("waypoints");
  const std::string key = top.key("waypoints");
  if (!list.IsSequence() || list.size() < 2) top.fail(key, "expected a list of at least 2 waypoints");
  for (size_t i = 0; i < list.size(); ++i) {
    Section w(list[i], key + "[" + std::to_string(i) + "]", t.source);
    Waypoint wp;
    wp.p_tcp_W = read_vector(w, "position_m", kMaxPosition_m, false);
    const bool yaw = w.has("tool_down_yaw_rad"), rpy = w.has("rpy_rad"), axis = w.has("tool_axis");
    if (int(yaw) + int(rpy) + int(axis) > 1)
      w.fail(w.key("tool_down_yaw_rad"), "give one of tool_down_yaw_rad, rpy_rad and tool_axis, not several");
    if (t.orientation == OrientationMode::kFixed && axis)
      w.fail(w.key("tool_axis"), "tool_axis needs `orientation: tool_axis` (this task holds the full orientation: "
                                 "give tool_down_yaw_rad or rpy_rad)");
    if (t.orientation == OrientationMode::kToolAxis && (yaw || rpy))
      w.fail(w.key(yaw ? "tool_down_yaw_rad" : "rpy_rad"),
             "this task holds the tool axis only (`orientation: tool_axis`): give tool_axis");
    if (i == 0 && !(yaw || rpy || axis))
      w.fail(w.key("position_m"), std::string("the first waypoint needs an orientation (") +
                                      (t.orientation == OrientationMode::kFixed ? "tool_down_yaw_rad or rpy_rad"
                                                                                 : "tool_axis") +
                                      "); later ones inherit the one before");
    if (yaw) {
      wp.R_WF = workspace::tool_orientation_W(w.in_range("tool_down_yaw_rad", -2.0 * M_PI, 2.0 * M_PI, "rad"));
    } else if (rpy) {
      const std::vector<double> a = w.numbers("rpy_rad", 3);
      for (int k = 0; k < 3; ++k) w.check("rpy_rad", a[static_cast<size_t>(k)], -2.0 * M_PI, 2.0 * M_PI, "rad");
      wp.R_WF = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                    .toRotationMatrix();
    } else if (axis) {
      wp.tool_axis_W = read_vector(w, "tool_axis", 0.0, true);
    } else {
      wp.R_WF = t.waypoints.back().R_WF;
      wp.tool_axis_W = t.waypoints.back().tool_axis_W;
    }
    if (t.orientation == OrientationMode::kFixed) wp.tool_axis_W = wp.R_WF.col(2);
    wp.blend_m = w.has("blend_m") ? w.in_range("blend_m", 0.0, kMaxBlend_m, "m") : default_blend_m;
    w.finish();
    t.waypoints.push_back(wp);
  }
}

void read_redundancy(Section& top, RedundancyOptions& r) {
  if (!top.has("redundancy")) return;
  Section s = top.sub("redundancy");
  // each gain (0, 1e4]: beyond it one metre of path would hold 1e4 rad of self-motion
  const auto gain = [&](const char* k, double* v, double lo) {
    if (s.has(k)) *v = s.in_range(k, lo, 1e4, "");
  };
  gain("local_gain", &r.local_gain, 0.0);
  gain("database_gain_per_m", &r.database_gain_per_m, 0.0);
  gain("limit_gain_per_m", &r.limit_gain_per_m, 0.0);
  gain("max_null_rate_rad_per_m", &r.max_null_rate_rad_per_m, 1e-3);
  if (s.has("database_knot_spacing_m"))
    r.database_knot_spacing_m = s.in_range("database_knot_spacing_m", 1e-3, 1.0, "m");
  if (s.has("database_switch_fraction"))
    r.database_switch_fraction = s.in_range("database_switch_fraction", 0.0, 1.0, "");
  if (s.has("limit_margin_rad")) r.limit_margin_rad = s.in_range("limit_margin_rad", 0.0, 1.0, "rad");
  s.finish();
}

}  // namespace

const char* to_string(OrientationMode m) { return m == OrientationMode::kFixed ? "fixed" : "tool_axis"; }

const char* to_string(MassMode m) {
  switch (m) {
    case MassMode::kDirectional: return "directional";
    case MassMode::kMrm: return "mrm";
    case MassMode::kMax: return "max";
  }
  return "?";
}

MassMode parse_mass_mode(const std::string& text, const std::string& what) {
  if (text == "directional") return MassMode::kDirectional;
  if (text == "mrm") return MassMode::kMrm;
  if (text == "max") return MassMode::kMax;
  throw InputError(what + ": expected directional, mrm or max, got '" + text + "'");
}

std::vector<const BodyRegion*> parse_region_set(const std::string& spec, const std::string& what) {
  std::vector<const BodyRegion*> out;
  if (spec == "all") {
    for (const BodyRegion& r : iso15066_body_regions())
      if (r.transient_permitted) out.push_back(&r);
    return out;
  }
  std::stringstream ss(spec);
  std::string key;
  while (std::getline(ss, key, ',')) {
    const BodyRegion* r = nullptr;
    try {
      r = &iso15066_body_region(key);
    } catch (const InputError& e) {
      throw InputError(what + ": " + e.what() + " (or all)");
    }
    if (!r->transient_permitted)
      throw InputError(what + ": '" + key + "' (" + std::string(r->name) +
                       "): ISO/TS 15066 permits no transient contact with it, so no robot speed is safe there; choose "
                       "other regions (all: every region where transient contact is permitted)");
    for (const BodyRegion* o : out)
      if (o == r) throw InputError(what + ": '" + key + "' is given twice");
    out.push_back(r);
  }
  if (out.empty()) throw InputError(what + ": expected all, a region key or keys separated by commas");
  return out;
}

MotionTask parse_motion_task(const std::string& text, const std::string& source) {
  const YAML::Node root = io::parse_yaml_text(text, source);
  MotionTask t;
  t.source = source;
  Section s(root, "", source);
  t.name = s.has("name") ? s.text("name") : std::filesystem::path(source).stem().string();
  if (s.has("description")) t.description = s.text("description");
  if (s.has("orientation")) {
    t.orientation = s.choice("orientation", {"fixed", "tool_axis"}) == "fixed" ? OrientationMode::kFixed
                                                                                : OrientationMode::kToolAxis;
  }
  const double blend = s.has("blend_m") ? s.in_range("blend_m", 0.0, kMaxBlend_m, "m") : 0.0;
  read_waypoints(s, t, blend);
  if (s.has("regions")) {
    const YAML::Node r = s.take("regions");
    if (r.IsScalar()) {
      t.regions_spec = r.Scalar();
    } else if (r.IsSequence() && r.size() > 0) {
      t.regions_spec.clear();
      for (size_t i = 0; i < r.size(); ++i) {
        if (!r[i].IsScalar()) s.fail(s.key("regions") + "[" + std::to_string(i) + "]", "expected a region key");
        t.regions_spec += (i ? "," : "") + r[i].Scalar();
      }
    } else {
      s.fail(s.key("regions"), "expected all, a region key or a list of keys");
    }
  }
  t.regions = parse_region_set(t.regions_spec, source + ": regions");
  if (s.has("points")) {
    t.points = s.strings("points");
    if (t.points.empty()) s.fail(s.key("points"), "expected at least one point (e.g. tcp)");
  }
  if (s.has("mass")) t.mass = parse_mass_mode(s.text("mass"), source + ": mass");
  if (s.has("human_speed_mps")) t.human_speed_mps = s.in_range("human_speed_mps", 0.0, kMaxHumanSpeed_mps, "m/s");
  if (s.has("samples")) {
    t.samples = s.integer("samples");
    if (t.samples < kMinSamples || t.samples > kMaxSamples)
      s.fail(s.key("samples"), "expected an integer in [" + std::to_string(kMinSamples) + ", " +
                                   std::to_string(kMaxSamples) + "], got " + std::to_string(t.samples));
  }
  if (s.has("start_posture")) {
    const std::vector<double> q = s.numbers("start_posture", 0);
    if (q.empty() || q.size() > kMaxJoints) s.fail(s.key("start_posture"), "expected one angle per joint");
    for (size_t i = 0; i < q.size(); ++i) s.check("start_posture", q[i], -kMaxJointValue, kMaxJointValue, "rad");
    t.start_posture = vector_of(q);
  }
  read_redundancy(s, t.redundancy);
  // the limits: a file beside the task (read strictly as well) or the mapping itself
  const YAML::Node lim = s.take("limits");
  if (lim.IsScalar()) {
    const std::string file = resolve_beside(source, lim.Scalar());
    const YAML::Node doc = io::load_yaml_file(file, "limits file");
    t.limits = read_limits(doc, "", file);
    t.limits.file = file;
  } else {
    t.limits = read_limits(lim, "limits", source);
  }
  s.finish();
  // the path's geometry (zero-length segments, blends that do not fit, reversals)
  TcpPath path(t);
  return t;
}

MotionTask load_motion_task(const std::string& path) { return parse_motion_task(read_text_file(path, "task file"), path); }

}  // namespace mrms::motion
