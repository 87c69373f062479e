#pragma once
// Closing the loop (beyond the paper): N postures spread along the self-motion manifold of
// the Table I task point, each replayed against the pendulum with the collide rig
// (sim/collide/replay.h), and the Spearman rank correlation of the simulated peak force
// with the MRM, with the reflected mass along the contact normal and with the GIM.

#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "src/robot/self_motion.h"

namespace mrms::workspace {

struct CorrelationOptions {
  int postures{20};          // N replays that made contact
  int q7_samples{360};       // manifold discretisation the N are picked from (0.016 rad)
  double velocity_mps{0.3};  // collision speed (Table I scenario I)
};

// One replayed posture.
struct CorrelationSample {
  Vector7d q{Vector7d::Zero()};
  int branch{0};
  double mrm_kg{0}, reflected_mass_normal_kg{0}, gim_kg32{0};
  double peak_force_300hz_N{0};  // emulated 300 Hz F/T sensor (what the paper measured)
  double peak_force_N{0};        // cover force at the full simulation rate
  bool velocity_ok{false}, posture_ok{false};
};

struct CorrelationResult {
  std::vector<CorrelationSample> samples;  // in manifold order (branch, q7)
  int candidates{0};   // configurations on the discretised manifold
  int tried{0};        // replays attempted
  std::vector<std::string> skipped;  // why a candidate was not used (no contact, path infeasible)
  // Spearman rho of the 300 Hz peak force with each metric, and of the full-rate peak
  double rho_mrm{0}, rho_mu{0}, rho_gim{0};
  double rho_mrm_full{0}, rho_mu_full{0}, rho_gim_full{0};
};

// Runs the study at the end-effector pose of q_task (the TCP pose of the posture). Picks
// candidates evenly spaced along the manifold (ordered by IK branch, then q7); a candidate
// whose replay is infeasible (InputError from run_replay) or makes no contact is skipped
// and the next one along the manifold is tried. Throws InputError if fewer than 3 remain.
CorrelationResult run_correlation_study(const collide::ExperimentConfig& cfg, const Robot& robot,
                                        const Vector7d& q_task, const CorrelationOptions& options);

}  // namespace mrms::workspace
