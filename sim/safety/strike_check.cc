#include "sim/safety/strike_check.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/collide/body_region.h"
#include "sim/collide/rig.h"
#include "sim/collide/replay.h"
#include "sim/safety/regions.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/result_table.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::safety {

using namespace collide;  // the rig, replay and Table I this runs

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

}  // namespace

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

std::string target_text(bool clamped) {
  return clamped ? "clamped region (backed by a wall: transient peak and quasi-static press)"
                 : "free region (transient contact)";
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
  parallel_for(static_cast<int>(regions.size()), threads,
               [&](int i, int) { out[i] = check_region(cfg, robot, c, regions[i]); });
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
}  // namespace mrms::safety
