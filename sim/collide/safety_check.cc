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
#include "src/common/result_table.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::collide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "%.*f" as printf writes it (NaN as "nan"), for the console's numbers
std::string printed(double x, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}
std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "n/a";
  return printed(x, digits);
}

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
  k.set_replay_facts(r);
  k.region_key = std::string(br.key);
  k.region_name = std::string(br.name);
  k.clamped = c.clamped;
  k.transient_permitted = br.transient_permitted;
  k.v_mps = c.v_mps;
  k.region_mass_kg = br.m_kg;
  k.region_k_N_per_m = br.k_N_per_m;
  k.peak_force_N = r.peak_force_N;
  k.end_force_N = r.series.empty() ? 0.0 : r.series.back().cover_force_N;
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

namespace {

// The columns of a strike check, declared once for its CSV, JSON records, Markdown table
// and console table. The Markdown orders m_u before the MRM and, for a clamped region,
// shows the end force and the quasi-static limit before the transient limit: those have
// their own Markdown (and console) columns at that place.
ResultTable<RegionCheck> check_table(const StrikeCase& c) {
  using K = RegionCheck;
  const bool clamped = c.clamped;
  return ResultTable<K>({
      {.key = "posture", .value = [p = c.posture](const K&) { return Cell::text(p); }, .in = CellIn::kCsv},
      {.key = "velocity_mps", .value = [v = c.v_mps](const K&) { return Cell::number(v); }, .in = CellIn::kCsv},
      {.key = "clamped", .value = [](const K& k) { return Cell::flag(k.clamped); }, .in = CellIn::kCsv},
      {.key = "region", .value = [](const K& k) { return Cell::text(k.region_key); }},
      {.key = "name",
       .value = [](const K& k) { return Cell::text(k.region_name); },
       .in = CellIn::kJson,
       .heading = "region",
       .markdown = [](const K& k) { return k.region_name; },
       .label = "region",
       .width = -16,
       .text = [](const K& k) { return k.region_name; }},
      {.key = "transient_permitted", .value = [](const K& k) { return Cell::flag(k.transient_permitted); }},
      {.key = "region_mass_kg",
       .value = number_of(&K::region_mass_kg),
       .heading = "m_H",
       .unit = "kg",
       .markdown = [](const K& k) { return fixed(k.region_mass_kg, 1); }},
      {.key = "region_stiffness_N_per_m",
       .value = number_of(&K::region_k_N_per_m),
       .heading = "k_H",
       .unit = "N/mm",
       .markdown = [](const K& k) { return fixed(1e-3 * k.region_k_N_per_m, 0); }},
      {.key = "mrm_kg", .value = number_of(&K::mrm_kg)},
      {.key = "reflected_mass_kg",
       .value = number_of(&K::m_u_kg),
       .heading = "m_u",
       .unit = "kg",
       .markdown = [](const K& k) { return fixed(k.m_u_kg, 3); },
       .label = "m_u[kg]",
       .width = 8,
       .text = [](const K& k) { return printed(k.m_u_kg, 3); }},
      {.heading = "MRM", .unit = "kg", .markdown = [](const K& k) { return fixed(k.mrm_kg, 3); }},
      {.key = "peak_force_N",
       .value = number_of(&K::peak_force_N),
       .heading = "sim peak",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.peak_force_N, 1); },
       .label = "peak[N]",
       .width = 8,
       .text = [](const K& k) { return printed(k.peak_force_N, 1); }},
      {.key = "end_force_N", .value = number_of(&K::end_force_N)},
      {.key = "eq16_force_mu_N",
       .value = number_of(&K::eq16_mu_N),
       .heading = "eq. (16) m_u",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.eq16_mu_N, 1); },
       .label = "eq16m_u[N]",
       .width = 9,
       .text = [](const K& k) { return printed(k.eq16_mu_N, 1); }},
      {.key = "eq16_force_mrm_N",
       .value = number_of(&K::eq16_mrm_N),
       .heading = "eq. (16) MRM",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.eq16_mrm_N, 1); },
       .label = "eq16MRM[N]",
       .width = 9,
       .text = [](const K& k) { return printed(k.eq16_mrm_N, 1); }},
      {.heading = clamped ? "end force" : "",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.end_force_N, 1); },
       .label = clamped ? "end[N]" : "",
       .width = 9,
       .text = [clamped](const K& k) { return clamped ? fixed(k.end_force_N, 1) : ""; }},
      {.key = "limit_transient_N", .value = [](const K& k) { return Cell::number_or_empty(k.limit_transient_N); }},
      {.key = "limit_quasistatic_N",
       .value = number_of(&K::limit_quasistatic_N),
       .heading = clamped ? "quasi-static limit" : "",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.limit_quasistatic_N, 0); }},
      {.heading = "transient limit",
       .unit = "N",
       .markdown = [](const K& k) { return k.transient_permitted ? fixed(k.limit_transient_N, 0) : "not permitted"; },
       .label = "limit[N]",
       .width = 11,
       .text =
           [clamped](const K& k) {
             const std::string limit = k.transient_permitted ? fixed(k.limit_transient_N, 0) : "none";
             return clamped ? limit + "/" + fixed(k.limit_quasistatic_N, 0) : limit;
           }},
      {.key = "margin_N",
       .value = [](const K& k) { return Cell::number_or_empty(k.margin_N); },
       .heading = "margin",
       .unit = "N",
       .markdown = [](const K& k) { return fixed(k.margin_N, 1); },
       .label = "margin[N]",
       .width = 10,
       .text = [](const K& k) { return fixed(k.margin_N, 1); }},
      {.key = "pass", .value = [](const K& k) { return Cell::flag(k.pass); }},
      {.key = "verdict",
       .value = [](const K& k) { return Cell::text(k.verdict); },
       .in = CellIn::kJson,
       .heading = "verdict",
       .markdown = [](const K& k) { return k.verdict; },
       .label = "verdict",
       .text = [](const K& k) { return k.verdict; },
       .gap = "  "},
      {.key = "impact_duration_s", .value = number_of(&K::impact_duration_s), .in = CellIn::kJson},
      {.key = "warnings", .value = [](const K& k) { return Cell::texts(k.warnings); }, .in = CellIn::kJson},
  });
}

// The columns of the largest safe speeds (CSV, JSON, Markdown, console); the Markdown and
// the console order m_u before the MRM and add the ratio of the simulated to the eq. (16)
// speed.
ResultTable<VmaxResult> vmax_table(const StrikeCase& c) {
  using V = VmaxResult;
  const auto v_sim = [](const V& v) {
    return std::isnan(v.v_sim_mps) ? std::string("not permitted") : fixed(v.v_sim_mps, 3) + (v.capped ? "+" : "");
  };
  const auto ratio = [](const V& v) { return fixed(v.v_sim_mps / v.v_eq16_mu_mps, 3); };
  return ResultTable<V>({
      {.key = "posture", .value = [p = c.posture](const V&) { return Cell::text(p); }, .in = CellIn::kCsv},
      {.key = "clamped", .value = [](const V& v) { return Cell::flag(v.clamped); }, .in = CellIn::kCsv},
      {.key = "region", .value = [](const V& v) { return Cell::text(v.region_key); }},
      {.key = "name",
       .value = [](const V& v) { return Cell::text(v.region_name); },
       .in = CellIn::kJson,
       .heading = "region",
       .markdown = [](const V& v) { return v.region_name; },
       .label = "region",
       .width = -16,
       .text = [](const V& v) { return v.region_name; }},
      {.key = "transient_permitted", .value = [](const V& v) { return Cell::flag(v.transient_permitted); }},
      {.key = "mrm_kg", .value = number_of(&V::mrm_kg)},
      {.key = "reflected_mass_kg",
       .value = number_of(&V::m_u_kg),
       .heading = "m_u",
       .unit = "kg",
       .markdown = [](const V& v) { return fixed(v.m_u_kg, 3); },
       .label = "m_u[kg]",
       .width = 8,
       .text = [](const V& v) { return printed(v.m_u_kg, 3); }},
      {.heading = "MRM",
       .unit = "kg",
       .markdown = [](const V& v) { return fixed(v.mrm_kg, 3); },
       .label = "MRM[kg]",
       .width = 8,
       .text = [](const V& v) { return printed(v.mrm_kg, 3); }},
      {.key = "v_max_sim_mps",
       .value = [](const V& v) { return Cell::number_or_empty(v.v_sim_mps); },
       .heading = "v_max sim",
       .unit = "m/s",
       .markdown = v_sim,
       .label = "v_sim[m/s]",
       .width = 12,
       .text = v_sim},
      {.key = "v_max_eq16_mu_mps",
       .value = [](const V& v) { return Cell::number_or_empty(v.v_eq16_mu_mps); },
       .heading = "v_max eq. (16) m_u",
       .unit = "m/s",
       .markdown = [](const V& v) { return fixed(v.v_eq16_mu_mps, 3); },
       .label = "v_eq16_m_u[m/s]",
       .width = 14,
       .text = [](const V& v) { return fixed(v.v_eq16_mu_mps, 3); }},
      {.key = "v_max_eq16_mrm_mps",
       .value = [](const V& v) { return Cell::number_or_empty(v.v_eq16_mrm_mps); },
       .heading = "v_max eq. (16) MRM",
       .unit = "m/s",
       .markdown = [](const V& v) { return fixed(v.v_eq16_mrm_mps, 3); },
       .label = "v_eq16_MRM[m/s]",
       .width = 14,
       .text = [](const V& v) { return fixed(v.v_eq16_mrm_mps, 3); }},
      {.heading = "sim / eq. (16) m_u",
       .markdown = ratio,
       .label = "sim/eq16",
       .width = 8,
       .text = ratio},
      {.key = "peak_force_at_v_max_N", .value = number_of(&V::peak_at_vmax_N)},
      {.key = "capped", .value = [](const V& v) { return Cell::flag(v.capped); }},
      {.key = "replays", .value = [](const V& v) { return Cell::integer(v.replays); }},
      {.key = "notes",
       .value = [](const V& v) { return Cell::texts(v.notes); },
       .in = CellIn::kJson,
       .heading = "notes",
       .markdown =
           [](const V& v) {
             std::string notes;
             for (const auto& n : v.notes) notes += (notes.empty() ? "" : "; ") + n;
             return notes;
           }},
  });
}

}  // namespace

std::string check_json(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  nlohmann::json j;
  j["posture"] = c.posture;
  j["velocity_mps"] = c.v_mps;
  j["target"] = c.clamped ? "body_region_clamped" : "body_region";
  j["standard"] = "ISO/TS 15066:2016 Annex A (transient limit = 2 x quasi-static)";
  j["regions"] = check_table(c).json<nlohmann::json>(rows);
  return j.dump(2) + "\n";
}

std::string check_csv(const std::vector<RegionCheck>& rows, const StrikeCase& c) { return check_table(c).csv(rows); }

std::string check_md(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "# ISO/TS 15066 strike check\n\nPosture " << c.posture << ", " << fixed(c.v_mps, 3) << " m/s, "
    << target_text(c.clamped) << ". Limits: ISO/TS 15066:2016 Annex A (transient = 2 x quasi-static).\n\n"
    << check_table(c).markdown(rows);
  return s.str();
}

std::string check_text(const std::vector<RegionCheck>& rows, const StrikeCase& c) {
  return "posture " + c.posture + ", v = " + fixed(c.v_mps, 3) + " m/s, " + target_text(c.clamped) + "\n" +
         check_table(c).text(rows);
}

std::string vmax_json(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  nlohmann::json j;
  j["posture"] = c.posture;
  j["target"] = c.clamped ? "body_region_clamped" : "body_region";
  j["regions"] = vmax_table(c).json<nlohmann::json>(rows);
  return j.dump(2) + "\n";
}

std::string vmax_csv(const std::vector<VmaxResult>& rows, const StrikeCase& c) { return vmax_table(c).csv(rows); }

std::string vmax_md(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  std::ostringstream s;
  s << "# Largest safe speed per body region\n\nPosture " << c.posture << ", " << target_text(c.clamped)
    << ". Simulated: bisection on the simulated verdict to 1 mm/s. eq. (16): ISO/TS 15066 Annex A v_max = F / sqrt(mu k).\n\n"
    << vmax_table(c).markdown(rows);
  return s.str();
}

std::string vmax_text(const std::vector<VmaxResult>& rows, const StrikeCase& c) {
  return "posture " + c.posture + ", " + target_text(c.clamped) + "\n" + vmax_table(c).text(rows);
}

}  // namespace mrms::collide
