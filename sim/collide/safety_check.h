#pragma once
// "Is this strike safe for a person?": the robot strikes an ISO/TS 15066 body region
// (body_region.h) in the Table I replay (same controller, approach and robot physics), and
// the simulated peak force is compared with the region's permissible force; the largest
// safe speed is found by bisection on the simulated peak and set next to the eq. (16)
// limits of Annex A.
//
// Limits (ISO/TS 15066:2016 Annex A, src/metrics/iso15066.h): a free region (transient
// contact) passes when its peak force is at most the transient limit 2 F_qs; skull/forehead
// and face permit no transient contact and never pass. A clamped region passes when its
// peak is at most 2 F_qs and the pressing force at the end of the simulated window (the
// quasi-static contact: the approach commands the motion approach.after_contact_s beyond
// first contact, as in the Table I replay) at most F_qs.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/replay.h"
#include "src/metrics/iso15066.h"
#include "src/robot/robot.h"

namespace mrms::collide {

struct StrikeCase {
  std::string posture;       // label (name in the experiment's postures)
  Eigen::VectorXd q_contact;  // contact posture (checked against the joint limits)
  double v_mps{0.3};         // commanded speed of the striking point along u
  bool clamped{false};       // region backed by a wall
};

// One strike of one region; the replay's masses at the striking point, impact duration and
// warnings from ReplayRowFacts.
struct RegionCheck : ReplayRowFacts {
  std::string region_key, region_name;
  bool clamped{false}, transient_permitted{true};
  double v_mps{0.0};
  double region_mass_kg{0.0}, region_k_N_per_m{0.0};
  double peak_force_N{0.0};           // simulated peak of the region's spring force
  double end_force_N{0.0};            // at the end of the simulated window (clamped: quasi-static)
  double eq16_mu_N{0.0}, eq16_mrm_N{0.0};  // Annex A two-body peak with m_u / with the MRM
  double limit_transient_N{0.0}, limit_quasistatic_N{0.0};
  double margin_N{0.0};   // binding limit minus the force it binds (< 0: fails)
  bool pass{false};
  std::string verdict;    // PASS, FAIL or "FAIL (no transient contact permitted)"
};

// Simulates the strike of the region key (cfg's target is replaced) at the case's posture
// and speed. Throws InputError for an unknown region or a bad posture/speed.
RegionCheck check_region(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region);

// The regions to run: "all" (the twelve) or one key; InputError naming --region otherwise.
std::vector<std::string> region_keys(const std::string& spec);

// Several regions on `threads` threads (results in the order of `regions`).
std::vector<RegionCheck> check_regions(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                       const std::vector<std::string>& regions, int threads);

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
VmaxResult find_vmax(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region,
                     const VmaxOptions& options = {});
std::vector<VmaxResult> find_vmax_regions(const ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                          const std::vector<std::string>& regions, const VmaxOptions& options,
                                          int threads);

// Result files (numbers %.17g in JSON/CSV, rounded in the Markdown and text tables).
std::string check_json(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_csv(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_md(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_text(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string vmax_json(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_csv(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_md(const std::vector<VmaxResult>& rows, const StrikeCase& c);
std::string vmax_text(const std::vector<VmaxResult>& rows, const StrikeCase& c);

}  // namespace mrms::collide
