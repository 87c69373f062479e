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

namespace mrms::safety {

struct StrikeCase {
  std::string posture;       // label (name in the experiment's postures)
  Eigen::VectorXd q_contact;  // contact posture (checked against the joint limits)
  double v_mps{0.3};         // commanded speed of the striking point along u
  bool clamped{false};       // region backed by a wall
};

// One strike of one region; the replay's masses at the striking point, impact duration and
// warnings from collide::ReplayRowFacts.
struct RegionCheck : collide::ReplayRowFacts {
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
RegionCheck check_region(const collide::ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c, const std::string& region);

// Several regions on `threads` threads (results in the order of `regions`).
std::vector<RegionCheck> check_regions(const collide::ExperimentConfig& cfg, const Robot& robot, const StrikeCase& c,
                                       const std::vector<std::string>& regions, int threads);

// MRM and m_u at the striking point along the direction of motion [kg], from the robot
// alone (InputError at a singular contact posture).
void strike_masses(const collide::ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q, double* mrm_kg,
                   double* m_u_kg);

// A line naming the target for the result files: free region or clamped.
std::string target_text(bool clamped);

// Result files (numbers %.17g in JSON/CSV, rounded in the Markdown and text tables).
std::string check_json(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_csv(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_md(const std::vector<RegionCheck>& rows, const StrikeCase& c);
std::string check_text(const std::vector<RegionCheck>& rows, const StrikeCase& c);

}  // namespace mrms::safety
