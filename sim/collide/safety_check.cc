#include "sim/collide/safety_check.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "sim/collide/body_region.h"
#include "sim/collide/pendulum_rig.h"
#include "sim/collide/replay.h"
#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::collide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string g17(double x) { return exact_number(x); }
std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "n/a";
  char b[40];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}
nlohmann::json num_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

ExperimentConfig with_region(const ExperimentConfig& cfg, const std::string& region, bool clamped) {
  ExperimentConfig e = cfg;
  e.target.kind = clamped ? TargetKind::kBodyRegionClamped : TargetKind::kBodyRegion;
  e.target.region = region;
  return e;
}

// MRM and m_u at the striking point along the direction of motion, from the robot alone
void strike_masses(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q, double* mrm_kg,
                   double* m_u_kg) {
  robot.check_posture(q, false);
  const StrikeFrame sf = strike_frame(cfg, robot, q);
  RobotKinematics kin(robot);
  const PostureMetrics pm = posture_metrics(kin, q, sf.poi);
  if (pm.status == MetricsStatus::kSingular) throw InputError("contact posture is singular at the striking point");
  *mrm_kg = pm.mrm_kg;
  *m_u_kg = reflected_mass(pm.Lambda_v_inv, sf.u_W);
}

// Annex A speed limit of the linear two-body model for a robot mass m: free region with the
// reduced mass, clamped with the robot's mass alone; the force is the transient limit, or
// the quasi-static one where transient contact is not permitted (clamped only)
double eq16_speed_limit_mps(const BodyRegion& br, bool clamped, double m_robot_kg) {
  if (!clamped) {
    const auto v = transient_speed_limit_mps(br, m_robot_kg);
    return v ? *v : kNaN;
  }
  const double f = br.transient_permitted ? br.f_transient_N() : br.f_quasistatic_N;
  return f / std::sqrt(m_robot_kg * br.k_N_per_m);
}

// runs job(i) for i in [0, n) on up to `threads` threads; the first exception is rethrown
template <class Job>
void parallel_for(int n, int threads, const Job& job) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

std::string target_text(bool clamped) {
  return clamped ? "clamped region (backed by a wall: transient peak and quasi-static press)"
                 : "free region (transient contact)";
}

}  // namespace

std::vector<std::string> region_keys(const std::string& spec) {
  std::vector<std::string> keys;
  if (spec == "all") {
    for (const auto& r : iso15066_body_regions()) keys.emplace_back(r.key);
    return keys;
  }
  try {
    iso15066_body_region(spec);
  } catch (const InputError& e) {
    throw InputError(std::string("--region: ") + e.what() + " (or all)");
  }
  keys.push_back(spec);
  return keys;
}

RegionCheck check_region(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region) {
  const BodyRegion& br = iso15066_body_region(region);
  const ExperimentConfig e = with_region(cfg, region, c.clamped);
  ReplayOptions o;
  o.log_series = true;  // the force at the end of the window
  o.log_states = false;
  const ReplayResult r = run_replay(e, robot, c.q_contact, c.v_mps, o);
  RegionCheck k;
  k.region_key = std::string(br.key);
  k.region_name = std::string(br.name);
  k.clamped = c.clamped;
  k.transient_permitted = br.transient_permitted;
  k.v_mps = c.v_mps;
  k.mrm_kg = r.mrm_kg;
  k.m_u_kg = r.reflected_mass_normal_kg;
  k.region_mass_kg = br.m_kg;
  k.region_k_N_per_m = br.k_N_per_m;
  k.peak_force_N = r.peak_force_N;
  k.end_force_N = r.series.empty() ? 0.0 : r.series.back().cover_force_N;
  k.impact_duration_s = r.impact_duration_s;
  k.warnings = r.warnings;
  if (c.clamped) {
    k.eq16_mu_N = body_region_peak_clamped_N(br, k.m_u_kg, c.v_mps);
    k.eq16_mrm_N = body_region_peak_clamped_N(br, k.mrm_kg, c.v_mps);
  } else {
    k.eq16_mu_N = body_region_peak_free_N(br, k.m_u_kg, c.v_mps);
    k.eq16_mrm_N = body_region_peak_free_N(br, k.mrm_kg, c.v_mps);
  }
  k.limit_quasistatic_N = br.f_quasistatic_N;
  k.limit_transient_N = br.transient_permitted ? br.f_transient_N() : kNaN;
  if (!c.clamped) {
    k.margin_N = br.transient_permitted ? k.limit_transient_N - k.peak_force_N : kNaN;
    k.pass = br.transient_permitted && k.margin_N >= 0.0;
    k.verdict = !br.transient_permitted ? "FAIL (no transient contact permitted)" : k.pass ? "PASS" : "FAIL";
  } else {
    // where no transient contact is permitted the whole clamped contact must stay below the
    // quasi-static limit
    const double peak_limit = br.transient_permitted ? k.limit_transient_N : k.limit_quasistatic_N;
    k.margin_N = std::min(peak_limit - k.peak_force_N, k.limit_quasistatic_N - k.end_force_N);
    k.pass = k.margin_N >= 0.0;
    k.verdict = k.pass ? "PASS" : "FAIL";
    if (!br.transient_permitted) k.verdict += " (no transient contact permitted: peak against the quasi-static limit)";
  }
  return k;
}

std::vector<RegionCheck> check_regions(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                       const std::vector<std::string>& regions, int threads) {
  for (const auto& r : regions) iso15066_body_region(r);
  robot.check_posture(c.q_contact, false);
  std::vector<RegionCheck> out(regions.size());
  parallel_for(static_cast<int>(regions.size()), threads, [&](int i) { out[i] = check_region(cfg, robot, c, regions[i]); });
  return out;
}

VmaxResult find_vmax(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region,
                     const VmaxOptions& options) {
  const BodyRegion& br = iso15066_body_region(region);
  VmaxResult v;
  v.region_key = std::string(br.key);
  v.region_name = std::string(br.name);
  v.clamped = c.clamped;
  v.transient_permitted = br.transient_permitted;
  strike_masses(cfg, robot, c.q_contact, &v.mrm_kg, &v.m_u_kg);
  v.v_eq16_mu_mps = eq16_speed_limit_mps(br, c.clamped, v.m_u_kg);
  v.v_eq16_mrm_mps = eq16_speed_limit_mps(br, c.clamped, v.mrm_kg);
  if (!c.clamped && !br.transient_permitted) {
    v.v_sim_mps = kNaN;
    v.notes.push_back("no transient contact permitted: no speed is safe");
    return v;
  }
  double top = options.max_speed_mps;  // lowered where the approach cannot be planned
  // verdict at speed s; an unplannable approach lowers the top of the search
  auto probe = [&](double s, double* peak) -> int {
    StrikeCase sc = c;
    sc.v_mps = s;
    ++v.replays;
    try {
      const RegionCheck k = check_region(cfg, robot, sc, region);
      *peak = k.peak_force_N;
      return k.pass ? 1 : 0;
    } catch (const InputError& e) {
      v.notes.push_back("no approach at " + fixed(s, 3) + " m/s (" + e.what() + "): searched below it");
      top = s;
      return -1;
    }
  };
  double lo = 0.0, peak_lo = 0.0, peak = 0.0;
  double hi = std::min(top, std::max(options.resolution_mps, 1.5 * v.v_eq16_mu_mps));
  int r = probe(hi, &peak);
  // widen until the speed fails (or the search reaches its top)
  while (r == 1) {
    lo = hi;
    peak_lo = peak;
    if (hi >= top) break;
    hi = std::min(top, 2.0 * hi);
    r = probe(hi, &peak);
  }
  if (r == 1) {
    v.capped = true;
  } else {
    if (r == -1) hi = top;
    while (hi - lo > options.resolution_mps) {
      const double mid = 0.5 * (lo + hi);
      const int m = probe(mid, &peak);
      if (m == 1) {
        lo = mid;
        peak_lo = peak;
      } else {
        hi = mid;
      }
    }
    if (hi >= top && top < options.max_speed_mps && lo >= top - options.resolution_mps) v.capped = true;
  }
  v.v_sim_mps = lo;
  v.peak_at_vmax_N = peak_lo;
  if (v.capped) v.notes.push_back("safe up to the top of the search (" + fixed(lo, 3) + " m/s)");
  return v;
}

std::vector<VmaxResult> find_vmax_regions(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                          const std::vector<std::string>& regions, const VmaxOptions& options,
                                          int threads) {
  for (const auto& r : regions) iso15066_body_region(r);
  robot.check_posture(c.q_contact, false);
  std::vector<VmaxResult> out(regions.size());
  parallel_for(static_cast<int>(regions.size()), threads,
               [&](int i) { out[i] = find_vmax(cfg, robot, c, regions[i], options); });
  return out;
}

// ---- result files ----

std::string check_json(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  nlohmann::json j;
  j["posture"] = c.posture;
  j["velocity_mps"] = c.v_mps;
  j["target"] = c.clamped ? "body_region_clamped" : "body_region";
  j["standard"] = "ISO/TS 15066:2016 Annex A (transient limit = 2 x quasi-static)";
  j["regions"] = nlohmann::json::array();
  for (const auto& k : rows) {
    nlohmann::json r;
    r["region"] = k.region_key;
    r["name"] = k.region_name;
    r["transient_permitted"] = k.transient_permitted;
    r["region_mass_kg"] = k.region_mass_kg;
    r["region_stiffness_N_per_m"] = k.region_k_N_per_m;
    r["mrm_kg"] = k.mrm_kg;
    r["reflected_mass_kg"] = k.m_u_kg;
    r["peak_force_N"] = k.peak_force_N;
    r["end_force_N"] = k.end_force_N;
    r["eq16_force_mu_N"] = k.eq16_mu_N;
    r["eq16_force_mrm_N"] = k.eq16_mrm_N;
    r["limit_transient_N"] = num_or_null(k.limit_transient_N);
    r["limit_quasistatic_N"] = k.limit_quasistatic_N;
    r["margin_N"] = num_or_null(k.margin_N);
    r["pass"] = k.pass;
    r["verdict"] = k.verdict;
    r["impact_duration_s"] = k.impact_duration_s;
    r["warnings"] = k.warnings;
    j["regions"].push_back(r);
  }
  return j.dump(2) + "\n";
}

std::string check_csv(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "posture,velocity_mps,clamped,region,transient_permitted,region_mass_kg,region_stiffness_N_per_m,mrm_kg,"
       "reflected_mass_kg,peak_force_N,end_force_N,eq16_force_mu_N,eq16_force_mrm_N,limit_transient_N,"
       "limit_quasistatic_N,margin_N,pass\n";
  for (const auto& k : rows) {
    s << c.posture << "," << g17(c.v_mps) << "," << (k.clamped ? 1 : 0) << "," << k.region_key << ","
      << (k.transient_permitted ? 1 : 0) << "," << g17(k.region_mass_kg) << "," << g17(k.region_k_N_per_m) << ","
      << g17(k.mrm_kg) << "," << g17(k.m_u_kg) << "," << g17(k.peak_force_N) << "," << g17(k.end_force_N) << ","
      << g17(k.eq16_mu_N) << "," << g17(k.eq16_mrm_N) << "," << (std::isnan(k.limit_transient_N) ? "" : g17(k.limit_transient_N))
      << "," << g17(k.limit_quasistatic_N) << "," << (std::isnan(k.margin_N) ? "" : g17(k.margin_N)) << ","
      << (k.pass ? 1 : 0) << "\n";
  }
  return s.str();
}

std::string check_md(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "# ISO/TS 15066 strike check\n\nPosture " << c.posture << ", " << fixed(c.v_mps, 3) << " m/s, "
    << target_text(c.clamped) << ". Limits: ISO/TS 15066:2016 Annex A (transient = 2 x quasi-static).\n\n"
    << "| region | m_H [kg] | k_H [N/mm] | m_u [kg] | MRM [kg] | sim peak [N] | eq. (16) m_u [N] | eq. (16) MRM [N] | "
    << (c.clamped ? "end force [N] | quasi-static limit [N] | " : "") << "transient limit [N] | margin [N] | verdict |\n"
    << "|---|---|---|---|---|---|---|---|" << (c.clamped ? "---|---|" : "") << "---|---|---|\n";
  for (const auto& k : rows) {
    s << "| " << k.region_name << " | " << fixed(k.region_mass_kg, 1) << " | " << fixed(1e-3 * k.region_k_N_per_m, 0) << " | "
      << fixed(k.m_u_kg, 3) << " | " << fixed(k.mrm_kg, 3) << " | " << fixed(k.peak_force_N, 1) << " | "
      << fixed(k.eq16_mu_N, 1) << " | " << fixed(k.eq16_mrm_N, 1) << " | ";
    if (c.clamped) s << fixed(k.end_force_N, 1) << " | " << fixed(k.limit_quasistatic_N, 0) << " | ";
    s << (k.transient_permitted ? fixed(k.limit_transient_N, 0) : "not permitted") << " | " << fixed(k.margin_N, 1)
      << " | " << k.verdict << " |\n";
  }
  return s.str();
}

std::string check_text(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  std::ostringstream s;
  char b[512];
  s << "posture " << c.posture << ", v = " << fixed(c.v_mps, 3) << " m/s, " << target_text(c.clamped) << "\n";
  std::snprintf(b, sizeof b, "%-16s %8s %8s %9s %9s %9s %s%11s %10s  %s\n", "region", "m_u[kg]", "peak[N]", "eq16m_u[N]",
                "eq16MRM[N]", c.clamped ? "end[N]" : "", c.clamped ? "" : "", "limit[N]", "margin[N]", "verdict");
  s << b;
  for (const auto& k : rows) {
    const std::string limit = k.transient_permitted ? fixed(k.limit_transient_N, 0) : "none";
    std::snprintf(b, sizeof b, "%-16s %8.3f %8.1f %9.1f %9.1f %9s %11s %10s  %s\n", k.region_name.c_str(), k.m_u_kg,
                  k.peak_force_N, k.eq16_mu_N, k.eq16_mrm_N, c.clamped ? fixed(k.end_force_N, 1).c_str() : "",
                  (c.clamped ? limit + "/" + fixed(k.limit_quasistatic_N, 0) : limit).c_str(), fixed(k.margin_N, 1).c_str(),
                  k.verdict.c_str());
    s << b;
  }
  return s.str();
}

std::string vmax_json(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  nlohmann::json j;
  j["posture"] = c.posture;
  j["target"] = c.clamped ? "body_region_clamped" : "body_region";
  j["regions"] = nlohmann::json::array();
  for (const auto& v : rows) {
    nlohmann::json r;
    r["region"] = v.region_key;
    r["name"] = v.region_name;
    r["transient_permitted"] = v.transient_permitted;
    r["mrm_kg"] = v.mrm_kg;
    r["reflected_mass_kg"] = v.m_u_kg;
    r["v_max_sim_mps"] = num_or_null(v.v_sim_mps);
    r["v_max_eq16_mu_mps"] = num_or_null(v.v_eq16_mu_mps);
    r["v_max_eq16_mrm_mps"] = num_or_null(v.v_eq16_mrm_mps);
    r["peak_force_at_v_max_N"] = v.peak_at_vmax_N;
    r["capped"] = v.capped;
    r["replays"] = v.replays;
    r["notes"] = v.notes;
    j["regions"].push_back(r);
  }
  return j.dump(2) + "\n";
}

std::string vmax_csv(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "posture,clamped,region,transient_permitted,mrm_kg,reflected_mass_kg,v_max_sim_mps,v_max_eq16_mu_mps,"
       "v_max_eq16_mrm_mps,peak_force_at_v_max_N,capped,replays\n";
  auto opt = [](double x) { return std::isnan(x) ? std::string() : g17(x); };
  for (const auto& v : rows) {
    s << c.posture << "," << (v.clamped ? 1 : 0) << "," << v.region_key << "," << (v.transient_permitted ? 1 : 0) << ","
      << g17(v.mrm_kg) << "," << g17(v.m_u_kg) << "," << opt(v.v_sim_mps) << "," << opt(v.v_eq16_mu_mps) << ","
      << opt(v.v_eq16_mrm_mps) << "," << g17(v.peak_at_vmax_N) << "," << (v.capped ? 1 : 0) << "," << v.replays << "\n";
  }
  return s.str();
}

std::string vmax_md(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "# Largest safe speed per body region\n\nPosture " << c.posture << ", " << target_text(c.clamped)
    << ". Simulated: bisection on the simulated verdict to 1 mm/s. eq. (16): ISO/TS 15066 Annex A v_max = F / sqrt(mu k).\n\n"
    << "| region | m_u [kg] | MRM [kg] | v_max sim [m/s] | v_max eq. (16) m_u [m/s] | v_max eq. (16) MRM [m/s] | sim / eq. (16) m_u | notes |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& v : rows) {
    std::string notes;
    for (const auto& n : v.notes) notes += (notes.empty() ? "" : "; ") + n;
    s << "| " << v.region_name << " | " << fixed(v.m_u_kg, 3) << " | " << fixed(v.mrm_kg, 3) << " | "
      << (std::isnan(v.v_sim_mps) ? std::string("not permitted") : fixed(v.v_sim_mps, 3) + (v.capped ? "+" : "")) << " | "
      << fixed(v.v_eq16_mu_mps, 3) << " | " << fixed(v.v_eq16_mrm_mps, 3) << " | " << fixed(v.v_sim_mps / v.v_eq16_mu_mps, 3)
      << " | " << notes << " |\n";
  }
  return s.str();
}

std::string vmax_text(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  std::ostringstream s;
  char b[512];
  s << "posture " << c.posture << ", " << target_text(c.clamped) << "\n";
  std::snprintf(b, sizeof b, "%-16s %8s %8s %12s %14s %14s %8s\n", "region", "m_u[kg]", "MRM[kg]", "v_sim[m/s]",
                "v_eq16_m_u[m/s]", "v_eq16_MRM[m/s]", "sim/eq16");
  s << b;
  for (const auto& v : rows) {
    const std::string vs = std::isnan(v.v_sim_mps) ? "not permitted" : fixed(v.v_sim_mps, 3) + (v.capped ? "+" : "");
    std::snprintf(b, sizeof b, "%-16s %8.3f %8.3f %12s %14s %14s %8s\n", v.region_name.c_str(), v.m_u_kg, v.mrm_kg, vs.c_str(),
                  fixed(v.v_eq16_mu_mps, 3).c_str(), fixed(v.v_eq16_mrm_mps, 3).c_str(),
                  fixed(v.v_sim_mps / v.v_eq16_mu_mps, 3).c_str());
    s << b;
  }
  return s.str();
}

}  // namespace mrms::collide
