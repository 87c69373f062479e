#include "sim/tools/mrm_command.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/utf8.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"

namespace mrms::tools {
namespace {

using nlohmann::json;

// Relative speed of a strike [m/s]: the fastest robots (delta pickers) move their TCP at
// ~10 m/s, cobots at under 2 m/s; 20 m/s bounds them all.
constexpr double kMaxVelocity_mps = 20.0;

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// The last check before anything is printed: no number may be inf or NaN (the JSON writer
// would print a NaN as null, the text form as "nan"), and only a singular posture may
// leave its unbounded values null. A failure here is a bug (an input range that lets an
// overflow through), not bad input: it is reported as an internal error, never printed.
void check_output(const json& j, const std::string& path = "") {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw std::runtime_error("internal error: mrm computed a non-finite " + path + "; nothing printed");
  }
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) check_output(value, path + "/" + key);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) check_output(j[i], path + "/" + std::to_string(i));
  }
}

void check_bounded_when_regular(const json& j) {
  if (j["status"] == "singular") return;
  std::vector<json> values = {j["mrm_kg"], j["gim"]};
  for (const json& m : j["principal_masses_kg"]) values.push_back(m);
  if (j.contains("reflected_mass_kg")) values.push_back(j["reflected_mass_kg"]);
  for (const json& v : values) {
    if (v.is_null()) {
      throw std::runtime_error("internal error: mrm computed an unbounded mass at a posture that is not singular; "
                               "nothing printed");
    }
  }
}

// Unit vector along v, any finite non-zero v. Where the squared norm would overflow (1e200)
// or underflow (1e-200), v is scaled by its largest component first; otherwise it is
// normalised as it always was (the same bits).
Eigen::Vector3d unit_direction(const Eigen::Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) throw InputError("--direction: expected a non-zero vector, got 0,0,0");
  const double n = v.norm();
  if (std::isfinite(n) && n > 1e-100) return v.normalized();
  const Eigen::Vector3d s = v / scale;
  return s / s.norm();
}

// q from --q or a named posture, and where it came from
Eigen::VectorXd posture_of(const MrmArgs& a, std::string* source) {
  if (a.q_text.empty() == a.posture.empty()) throw InputError("give exactly one of --q and --posture");
  if (!a.q_text.empty()) {
    const auto v = parse_number_list(a.q_text, "--q");
    *source = "--q";
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  const std::string file = experiment_or_default(a.postures_file);
  *source = a.posture + " (" + file + ")";
  return load_named_posture(file, a.posture);
}

json region_json(const MrmResult& r) {
  const BodyRegion& region = *r.region;
  const PostureMetrics& pm = r.metrics;
  json j = {{"key", region.key}, {"name", region.name}, {"k_N_per_m", region.k_N_per_m},
            {"m_kg", region.m_kg}, {"f_transient_N", region.f_transient_N()},
            {"transient_permitted", region.transient_permitted}};
  const double m_ref = r.u_W ? r.reflected_mass_kg : pm.mrm_kg;
  const auto vmax = transient_speed_limit_mps(region, m_ref);
  j["speed_limit_basis"] = r.u_W ? "reflected_mass" : "mrm";
  j["transient_speed_limit_mps"] = vmax ? json(*vmax) : json(nullptr);
  if (r.velocity_mps) {
    const double v = *r.velocity_mps;
    j["velocity_mps"] = v;
    if (pm.status != MetricsStatus::kSingular) {
      j["mean_collision_force_N"] = mean_collision_force_N(pm.principal.masses_kg, region.m_kg, region.k_N_per_m, v);
      j["collision_force_mrm_N"] = collision_force_N(pm.mrm_kg, region.m_kg, region.k_N_per_m, v);
    }
    if (r.u_W) j["collision_force_N"] = collision_force_N(r.reflected_mass_kg, region.m_kg, region.k_N_per_m, v);
  }
  return j;
}

json result_json(const MrmResult& r, const Eigen::VectorXd& q, const Robot& robot) {
  const PostureMetrics& pm = r.metrics;
  const PointOfInterest& poi = r.poi;
  json j;
  j["posture"] = {{"source", r.q_source}, {"q_rad", std::vector<double>(q.data(), q.data() + q.size())}};
  j["point"] = {{"name", poi.label},
                {"body", poi.link},  // the URDF link (a body of the scene form)
                {"offset_m", {poi.p_L[0], poi.p_L[1], poi.p_L[2]}},
                {"position_m", {pm.p_W[0], pm.p_W[1], pm.p_W[2]}}};
  j["robot"] = robot_json(robot);
  j["status"] = to_string(pm.status);
  j["mrm_kg"] = number_or_null(pm.mrm_kg);
  j["principal_masses_kg"] = {number_or_null(pm.principal.masses_kg[0]), number_or_null(pm.principal.masses_kg[1]),
                              number_or_null(pm.principal.masses_kg[2])};
  json axes = json::array();
  for (int i = 0; i < 3; ++i) axes.push_back({pm.principal.axes(0, i), pm.principal.axes(1, i), pm.principal.axes(2, i)});
  j["principal_axes"] = axes;
  j["gim"] = number_or_null(pm.gim_kg32);
  j["manipulability"] = pm.manipulability;
  j["coupled_manipulability"] = pm.coupled_manipulability;
  if (r.u_W) {
    j["direction"] = {(*r.u_W)[0], (*r.u_W)[1], (*r.u_W)[2]};
    j["reflected_mass_kg"] = number_or_null(r.reflected_mass_kg);
  }
  if (r.region) j["region"] = region_json(r);
  return j;
}

// printf into a string
void appendf(std::string* s, const char* format, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string* s, const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  MRMS_CHECK(n >= 0 && n < static_cast<int>(sizeof buf), "mrm text line too long");
  *s += buf;
}

}  // namespace

MrmResult compute_mrm(const MrmArgs& a) {
  // all of these are written into the JSON result
  check_utf8(a.posture, "--posture");
  check_utf8(a.postures_file, "--postures");
  check_utf8(a.point, "--point");
  const Robot robot(robot_options(a.robot));
  print_robot_warnings("mrm", robot);
  MrmResult r;
  const Eigen::VectorXd q = posture_of(a, &r.q_source);
  robot.check_posture(q, a.allow_outside_limits);
  r.poi = robot.point(a.point);
  if (!a.direction_text.empty()) {
    const auto v = parse_number_list(a.direction_text, "--direction");
    if (v.size() != 3) throw InputError("--direction: expected 3 comma-separated numbers (x,y,z), got " + std::to_string(v.size()));
    r.u_W = unit_direction(Eigen::Vector3d(v[0], v[1], v[2]));
  }
  r.region = a.region.empty() ? nullptr : &iso15066_body_region(a.region);
  if (!a.velocity_text.empty()) {
    r.velocity_mps = parse_number(a.velocity_text, "--velocity");
    if (*r.velocity_mps < 0.0 || *r.velocity_mps > kMaxVelocity_mps) {
      throw InputError("--velocity: expected a speed in [0, " + std::to_string(static_cast<int>(kMaxVelocity_mps)) +
                       "] m/s, got " + a.velocity_text);
    }
    if (!r.region) throw InputError("--velocity needs --region (the body part struck)");
  }

  RobotKinematics kin(robot);
  r.metrics = posture_metrics(kin, q, r.poi);
  r.reflected_mass_kg = r.u_W ? reflected_mass(r.metrics.Lambda_v_inv, *r.u_W) : std::nan("");
  r.json = result_json(r, q, robot);
  check_output(r.json);
  check_bounded_when_regular(r.json);
  return r;
}

std::string mrm_text(const MrmResult& r) {
  const PostureMetrics& pm = r.metrics;
  const auto& u_W = r.u_W;
  std::string s;
  appendf(&s, "posture          %s\n", r.q_source.c_str());
  appendf(&s, "point            %s at (%.5f, %.5f, %.5f) m in the base frame\n", r.poi.label.c_str(), pm.p_W[0], pm.p_W[1],
          pm.p_W[2]);
  appendf(&s, "status           %s\n", to_string(pm.status));
  appendf(&s, "MRM              %.6g kg\n", pm.mrm_kg);
  appendf(&s, "principal masses %.6g, %.6g, %.6g kg\n", pm.principal.masses_kg[0], pm.principal.masses_kg[1],
          pm.principal.masses_kg[2]);
  for (int i = 0; i < 3; ++i) {
    appendf(&s, "  axis %d         (%+.4f, %+.4f, %+.4f)\n", i + 1, pm.principal.axes(0, i), pm.principal.axes(1, i),
            pm.principal.axes(2, i));
  }
  appendf(&s, "GIM              %.6g kg^1.5\n", pm.gim_kg32);
  appendf(&s, "manipulability   %.6g (eq. 14), %.6g (eq. 15)\n", pm.manipulability, pm.coupled_manipulability);
  if (u_W)
    appendf(&s, "reflected mass   %.6g kg along (%.4f, %.4f, %.4f)\n", r.reflected_mass_kg, (*u_W)[0], (*u_W)[1], (*u_W)[2]);
  if (r.region) {
    const json& j = r.json["region"];
    appendf(&s, "body region      %s (ISO/TS 15066: k = %.0f N/mm, m = %.1f kg, F_transient = %.0f N)\n",
            std::string(r.region->name).c_str(), r.region->k_N_per_m / 1e3, r.region->m_kg, r.region->f_transient_N());
    if (j["transient_speed_limit_mps"].is_null()) {
      appendf(&s, "speed limit      transient contact not permitted for this region\n");
    } else {
      appendf(&s, "speed limit      %.4g m/s (from the %s)\n", j["transient_speed_limit_mps"].get<double>(),
              u_W ? "reflected mass along the direction" : "MRM");
    }
    if (j.contains("mean_collision_force_N"))
      appendf(&s, "mean coll. force %.4g N at %.3g m/s (F at MRM: %.4g N)\n", j["mean_collision_force_N"].get<double>(),
              *r.velocity_mps, j["collision_force_mrm_N"].get<double>());
    if (j.contains("collision_force_N"))
      appendf(&s, "collision force  %.4g N along the direction\n", j["collision_force_N"].get<double>());
  }
  if (pm.status != MetricsStatus::kOk) {
    appendf(&s, "warning          posture is %s: principal-mass ratio %.3g\n", to_string(pm.status),
            pm.principal.mass_ratio);
  }
  return s;
}

}  // namespace mrms::tools
