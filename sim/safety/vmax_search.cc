#include "sim/safety/vmax_search.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/safety/regions.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/result_table.h"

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
               [&](int i, int) { out[i] = find_vmax(cfg, robot, c, regions[i], options); });
  return out;
}

namespace {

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

}  // namespace mrms::safety

