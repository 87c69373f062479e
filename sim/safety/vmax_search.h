#pragma once
// The largest safe speed of a strike: bisection on the simulated verdict of the strike
// check (strike_check.h) to a resolution, set next to the eq. (16) limits of Annex A with
// the reflected mass along the direction and with the MRM; its result files.

#include <string>
#include <vector>

#include "sim/safety/strike_check.h"

namespace mrms::safety {

struct VmaxOptions {
  double resolution_mps{1e-3};  // bisection stops at this bracket width
  double max_speed_mps{2.0};    // the experiment's largest speed; vmax above it is reported as >= it
};

struct VmaxResult {
  std::string region_key, region_name;
  bool clamped{false}, transient_permitted{true};
  double mrm_kg{0.0}, m_u_kg{0.0};
  double v_sim_mps{0.0};        // largest speed that passes, to resolution (0: none; NaN: not permitted)
  double v_eq16_mu_mps{0.0};    // Annex A limit with m_u (clamped: mu = m_u)
  double v_eq16_mrm_mps{0.0};   // ... with the MRM
  double peak_at_vmax_N{0.0};   // simulated peak at v_sim
  bool capped{false};           // v_sim reached max_speed_mps (or the reachable approach)
  int replays{0};
  std::vector<std::string> notes;
};

// Bisection on the simulated verdict (check_region) for one region.
VmaxResult find_vmax(const collide::ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region,
                     const VmaxOptions& options = {});
std::vector<VmaxResult> find_vmax_regions(const collide::ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                          const std::vector<std::string>& regions, const VmaxOptions& options,
                                          int threads);

// Result files (numbers %.17g in JSON/CSV, rounded in the Markdown and text tables).
std::string vmax_json(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_csv(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_md(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_text(const std::vector<VmaxResult>& rows, const StrikeCase& c);

}  // namespace mrms::safety
