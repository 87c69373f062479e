#pragma once
// Sensitivity of the Table I outputs (the 300 Hz peak of every paper row and the q_max /
// q_min ratio per scenario) to the documented unknowns (sim/studies/unknowns.h):
//
// - one-at-a-time: each parameter at the low and at the high end of its range, all others
//   at the file's values (a tornado chart per output);
// - Morris elementary effects (Morris 1991; mu* of Campolongo et al. 2007): r seeded random
//   trajectories on a p-level grid of the unit cube, step Delta = p / (2 (p - 1)); each
//   trajectory changes one parameter at a time, so r (k + 1) model runs for k parameters.
//   Effects are reported in output units per full range (the finite difference divided by
//   Delta); for a boolean parameter the effect is that of the switch itself. A run in
//   which some row has no cover contact gives NaN outputs; effects across it are left out
//   (mu* then averages fewer effects; the count is reported).

#include <cstdint>
#include <string>
#include <vector>

#include "sim/studies/peak_model.h"

namespace mrms::studies {

struct SensitivityOptions {
  std::vector<std::string> params;  // empty: every documented unknown, in registry order
  bool oat{true};
  bool morris{true};
  int morris_trajectories{10};  // r
  int morris_levels{4};         // p (even)
  std::uint64_t seed{1};
  int threads{2};
};

struct OatEntry {
  std::string param;
  double nominal{0}, low{0}, high{0};
  std::vector<double> y_low, y_high;  // outputs with the parameter at low / high
};

struct MorrisEntry {
  std::string param;
  std::vector<double> mu, mu_star, sigma;  // per output
};

struct SensitivityResult {
  std::vector<std::string> outputs;  // "I:q_min", ..., "ratio I", "ratio II"
  std::string ratio_label{"higher / lower MRM posture"};  // "q_max / q_min": ratio_label of posture_pairs
  std::vector<double> y_nominal, y_paper;
  std::vector<std::string> params;
  std::vector<OatEntry> oat;
  std::vector<MorrisEntry> morris;
  int morris_trajectories{0}, morris_levels{0};
  // every Morris run: the parameters' values (own units, in params order) and the outputs
  struct Sample {
    std::vector<double> values, y;
  };
  std::vector<Sample> morris_runs;
  std::vector<double> y_min, y_max;  // over every run (OAT and Morris)
  int runs{0};                       // model evaluations (each = all paper rows)
  int runs_without_contact{0};       // of which some row did not strike as the experiment says (NaN outputs;
                                     // collide::strike_outcome; the name is the JSON key's)
  double oat_wall_s{0}, morris_wall_s{0};
  std::uint64_t seed{0};
};

// Throws InputError when the file documents no unknowns, a parameter is unknown, or the
// options are out of range (r >= 1, p even >= 2, threads >= 1).
SensitivityResult run_sensitivity(const collide::ExperimentConfig& cfg, const PeakModel& model, const SensitivityOptions& o);

// The Morris design itself (unit cube), for tests: r trajectories of k + 1 points each.
std::vector<std::vector<double>> morris_design(int k, int r, int levels, std::uint64_t seed);

std::string sensitivity_oat_csv(const SensitivityResult& s);
std::string sensitivity_morris_csv(const SensitivityResult& s);
// One line per Morris run: the parameters' values and the outputs.
std::string sensitivity_runs_csv(const SensitivityResult& s);
std::string sensitivity_json(const SensitivityResult& s, const collide::ExperimentConfig& cfg);
std::string sensitivity_md(const SensitivityResult& s);

}  // namespace mrms::studies
