// mrm: reflected-mass metrics of a robot posture at a point of interest.
//
//   mrm --q 1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27 --point tcp --json
//   mrm --posture q_max --direction 1,0,0 --region chest --velocity 0.3
//
// Exit status: 0 ok, 2 bad input (message on stderr, nothing on stdout), 3 MuJoCo error.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "sim/tools/tool_common.h"
#include "sim/tools/trajectory_command.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/utf8.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/iso15066.h"
#include "src/robot/mjcf_robot.h"
#include "src/robot/posture_metrics.h"

namespace {

using mrms::InputError;
using nlohmann::json;

struct Args {
  std::string q_text, posture, postures_file, point{"tcp"}, direction_text, region;
  std::string velocity_text;
  bool json_out{false}, allow_outside_limits{false};
  mrms::tools::RobotArgs robot;
  mrms::tools::TrajectoryArgs trajectory;
  std::string save_mjcf;  // --save-mjcf FILE: the robot (scene form) as a standalone MJCF file
};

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

int run(const Args& a, int argc, char** argv) {
  // all of these are written into the JSON result
  mrms::check_utf8(a.posture, "--posture");
  mrms::check_utf8(a.postures_file, "--postures");
  mrms::check_utf8(a.point, "--point");
  const mrms::Robot robot(mrms::tools::robot_options(a.robot));
  if (!a.save_mjcf.empty()) {
    const std::filesystem::path p(a.save_mjcf);
    mrms::tools::write_output_files(p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path(),
                                    {{p.filename().string(), mrms::export_robot_mjcf(robot.mjcf())}}, a.trajectory.force);
    return 0;
  }
  if (!a.trajectory.trajectory.empty()) {
    if (!a.q_text.empty() || !a.posture.empty() || !a.direction_text.empty() || !a.velocity_text.empty() || a.json_out)
      throw InputError("--trajectory takes its postures and velocities from the file: drop --q, --posture, --direction, --velocity, --json");
    mrms::tools::TrajectoryArgs t = a.trajectory;
    t.region = a.region;
    t.allow_outside_limits = a.allow_outside_limits;
    return mrms::tools::run_trajectory_command(t, robot, a.point, argc, argv);
  }
  if (!a.trajectory.out.empty() || a.trajectory.force || a.trajectory.no_plots || a.trajectory.quiet)
    throw InputError("--out, --force, --no-plots and --quiet belong to --trajectory (--force also to --save-mjcf)");
  if (a.q_text.empty() == a.posture.empty()) throw InputError("give exactly one of --q and --posture");
  Eigen::VectorXd q;
  std::string q_source;
  if (!a.q_text.empty()) {
    const auto v = mrms::parse_number_list(a.q_text, "--q");
    q = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    q_source = "--q";
  } else {
    const std::string file = a.postures_file.empty() ? mrms::tools::default_experiment_path() : a.postures_file;
    q = mrms::tools::load_named_posture(file, a.posture);
    q_source = a.posture + " (" + file + ")";
  }
  robot.check_posture(q, a.allow_outside_limits);
  const mrms::PointOfInterest poi = robot.point(a.point);

  std::optional<Eigen::Vector3d> u_W;
  if (!a.direction_text.empty()) {
    const auto v = mrms::parse_number_list(a.direction_text, "--direction");
    if (v.size() != 3) throw InputError("--direction: expected 3 comma-separated numbers (x,y,z), got " + std::to_string(v.size()));
    u_W = unit_direction(Eigen::Vector3d(v[0], v[1], v[2]));
  }
  const mrms::BodyRegion* region = a.region.empty() ? nullptr : &mrms::iso15066_body_region(a.region);
  std::optional<double> velocity_mps;
  if (!a.velocity_text.empty()) {
    velocity_mps = mrms::parse_number(a.velocity_text, "--velocity");
    if (*velocity_mps < 0.0 || *velocity_mps > kMaxVelocity_mps) {
      throw InputError("--velocity: expected a speed in [0, " + std::to_string(static_cast<int>(kMaxVelocity_mps)) +
                       "] m/s, got " + a.velocity_text);
    }
    if (!region) throw InputError("--velocity needs --region (the body part struck)");
  }

  mrms::RobotKinematics kin(robot);
  const mrms::PostureMetrics pm = mrms::posture_metrics(kin, q, poi);
  const bool singular = pm.status == mrms::MetricsStatus::kSingular;
  const double m_u = u_W ? mrms::reflected_mass(pm.Lambda_v_inv, *u_W) : std::nan("");

  json j;
  j["posture"] = {{"source", q_source}, {"q_rad", std::vector<double>(q.data(), q.data() + q.size())}};
  j["point"] = {{"name", poi.label},
                {"body", poi.link},  // the URDF link (a body of the scene form)
                {"offset_m", {poi.p_L[0], poi.p_L[1], poi.p_L[2]}},
                {"position_m", {pm.p_W[0], pm.p_W[1], pm.p_W[2]}}};
  j["robot"] = mrms::tools::robot_json(robot);
  j["status"] = mrms::to_string(pm.status);
  j["mrm_kg"] = number_or_null(pm.mrm_kg);
  j["principal_masses_kg"] = {number_or_null(pm.principal.masses_kg[0]), number_or_null(pm.principal.masses_kg[1]),
                              number_or_null(pm.principal.masses_kg[2])};
  json axes = json::array();
  for (int i = 0; i < 3; ++i) axes.push_back({pm.principal.axes(0, i), pm.principal.axes(1, i), pm.principal.axes(2, i)});
  j["principal_axes"] = axes;
  j["gim"] = number_or_null(pm.gim_kg32);
  j["manipulability"] = pm.manipulability;
  j["coupled_manipulability"] = pm.coupled_manipulability;
  if (u_W) {
    j["direction"] = {(*u_W)[0], (*u_W)[1], (*u_W)[2]};
    j["reflected_mass_kg"] = number_or_null(m_u);
  }
  if (region) {
    json r = {{"key", region->key}, {"name", region->name}, {"k_N_per_m", region->k_N_per_m},
              {"m_kg", region->m_kg}, {"f_transient_N", region->f_transient_N()},
              {"transient_permitted", region->transient_permitted}};
    const double m_ref = u_W ? m_u : pm.mrm_kg;
    const auto vmax = mrms::transient_speed_limit_mps(*region, m_ref);
    r["speed_limit_basis"] = u_W ? "reflected_mass" : "mrm";
    r["transient_speed_limit_mps"] = vmax ? json(*vmax) : json(nullptr);
    if (velocity_mps) {
      const double v = *velocity_mps;
      r["velocity_mps"] = v;
      if (!singular) {
        r["mean_collision_force_N"] =
            mrms::mean_collision_force_N(pm.principal.masses_kg, region->m_kg, region->k_N_per_m, v);
        r["collision_force_mrm_N"] = mrms::collision_force_N(pm.mrm_kg, region->m_kg, region->k_N_per_m, v);
      }
      if (u_W) r["collision_force_N"] = mrms::collision_force_N(m_u, region->m_kg, region->k_N_per_m, v);
    }
    j["region"] = r;
  }

  check_output(j);
  check_bounded_when_regular(j);
  if (a.json_out) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("posture          %s\n", q_source.c_str());
    std::printf("point            %s at (%.5f, %.5f, %.5f) m in the base frame\n", poi.label.c_str(), pm.p_W[0],
                pm.p_W[1], pm.p_W[2]);
    std::printf("status           %s\n", mrms::to_string(pm.status));
    std::printf("MRM              %.6g kg\n", pm.mrm_kg);
    std::printf("principal masses %.6g, %.6g, %.6g kg\n", pm.principal.masses_kg[0], pm.principal.masses_kg[1],
                pm.principal.masses_kg[2]);
    for (int i = 0; i < 3; ++i) {
      std::printf("  axis %d         (%+.4f, %+.4f, %+.4f)\n", i + 1, pm.principal.axes(0, i), pm.principal.axes(1, i),
                  pm.principal.axes(2, i));
    }
    std::printf("GIM              %.6g kg^1.5\n", pm.gim_kg32);
    std::printf("manipulability   %.6g (eq. 14), %.6g (eq. 15)\n", pm.manipulability, pm.coupled_manipulability);
    if (u_W) std::printf("reflected mass   %.6g kg along (%.4f, %.4f, %.4f)\n", m_u, (*u_W)[0], (*u_W)[1], (*u_W)[2]);
    if (region) {
      const json& r = j["region"];
      std::printf("body region      %s (ISO/TS 15066: k = %.0f N/mm, m = %.1f kg, F_transient = %.0f N)\n",
                  std::string(region->name).c_str(), region->k_N_per_m / 1e3, region->m_kg, region->f_transient_N());
      if (r["transient_speed_limit_mps"].is_null()) {
        std::printf("speed limit      transient contact not permitted for this region\n");
      } else {
        std::printf("speed limit      %.4g m/s (from the %s)\n", r["transient_speed_limit_mps"].get<double>(),
                    u_W ? "reflected mass along the direction" : "MRM");
      }
      if (r.contains("mean_collision_force_N"))
        std::printf("mean coll. force %.4g N at %.3g m/s (F at MRM: %.4g N)\n", r["mean_collision_force_N"].get<double>(),
                    *velocity_mps, r["collision_force_mrm_N"].get<double>());
      if (r.contains("collision_force_N"))
        std::printf("collision force  %.4g N along the direction\n", r["collision_force_N"].get<double>());
    }
    if (pm.status != mrms::MetricsStatus::kOk) {
      std::printf("warning          posture is %s: principal-mass ratio %.3g\n", mrms::to_string(pm.status),
                  pm.principal.mass_ratio);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mrm: reflected-mass metrics (MRM, principal masses, GIM, manipulability) of a robot posture"};
  Args a;
  app.add_option("--q", a.q_text, "joint angles, comma-separated [rad] (e.g. --q=-1.8,0.3,...), each within the joint's limits and +-100");
  app.add_option("--posture", a.posture, "a named posture from --postures (e.g. q_min, q_max)");
  app.add_option("--postures", a.postures_file, "YAML file with a 'postures' mapping (default: experiments/table1.yaml)");
  app.add_option("--point", a.point, "point of interest: tcp, flange, LINK or LINK:x,y,z (a URDF link; offset in the link frame, m, each within +-10)");
  app.add_option("--direction", a.direction_text, "direction x,y,z in the base frame for the reflected mass (any finite non-zero vector; normalised)");
  app.add_option("--region", a.region, "ISO/TS 15066 body region struck: " + mrms::iso15066_region_keys() + " (with --trajectory also all, the default)");
  app.add_option("--velocity", a.velocity_text, "relative speed for the collision force [m/s], 0..20 (needs --region)");
  app.add_flag("--json", a.json_out, "print one JSON object");
  app.add_flag("--allow-outside-limits", a.allow_outside_limits, "evaluate postures outside the joint limits");
  mrms::tools::add_robot_options(app, &a.robot);
  app.add_option("--trajectory", a.trajectory.trajectory, "check a joint trajectory (CSV: time,JOINT,...; or YAML) against the ISO/TS 15066 speed limits of --region (default all)");
  app.add_option("--save-mjcf", a.save_mjcf, "write the robot as a standalone MJCF file (every link a body, with its geoms; effort limits as force-limited motors) and exit");
  app.add_option("--out", a.trajectory.out, "output folder of --trajectory (default results/trajectory)");
  app.add_flag("--force", a.trajectory.force, "overwrite existing output files (--trajectory, --save-mjcf)");
  app.add_flag("--no-plots", a.trajectory.no_plots, "do not draw the speed plot (--trajectory)");
  app.add_flag("--quiet", a.trajectory.quiet, "print nothing on success (--trajectory)");
  return mrms::tools::run_tool(app, argc, argv, [&] { return run(a, argc, argv); });
}
