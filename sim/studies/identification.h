#pragma once
// Identification with honest cross-validation: fits any subset of the documented unknowns
// (sim/studies/unknowns.h) on named Table I rows and judges the fit on the rows it was not
// fitted on.
//
// Objective: sum over the fit rows of log(F_sim_300Hz / F_paper)^2, as calibrate.h. The
// free parameters are searched in their unit cube (log-scaled ranges in log space), bounded
// to the documented ranges, by a seeded multi-start Nelder-Mead (NLopt LN_NELDERMEAD): the
// 300 Hz peak is not smooth in the parameters (the peak moves against fixed sample times),
// so a derivative-free simplex from several starts rather than one model-based local
// search. Start 0 is the file's value, the others uniform in the cube (splitmix64 from the
// seed); starts run in parallel threads.
//
// The fit asks the model only for its fit rows; the held-out rows are evaluated once, with
// the fitted values, after the search.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/studies/peak_model.h"

namespace mrms::studies {

struct FitOptions {
  int starts{6};
  int max_evals_per_start{60};
  double xtol_unit{2e-3};  // simplex size in the unit cube at which a start stops
  std::uint64_t seed{1};
  int threads{2};
};

// A value within this distance of a range end (in the unit cube) is flagged "at bound":
// the search wanted to leave the documented range.
constexpr double kAtBoundUnit = 0.01;
// What "reproduces Table I" means here: every held-out row within
// 10 % and both ratios within 0.05 of the paper.
constexpr double kHeldOutTolerance = 0.10;
constexpr double kRatioTolerance = 0.05;

struct FitResult {
  std::string set_name;            // the parameter set's name ("prior" when nothing is free)
  std::vector<std::string> free;   // fitted parameters
  std::vector<double> values, unit;  // fitted values (own units; unit-cube coordinates)
  std::vector<bool> at_bound;
  std::vector<collide::RowSpec> fit_rows, held_out_rows;
  std::vector<collide::RowSpec> rows;       // every paper row, file order
  std::vector<double> peak_N, paper_N, rel_error;  // per row, at the fitted values
  std::vector<bool> fitted_row;    // per row
  std::vector<std::string> ratio_scenarios;
  std::vector<double> ratio, ratio_paper;
  double objective{0};
  int evaluations{0};  // objective evaluations (each = all fit rows)
  double wall_s{0};

  double max_abs_held_out_error() const;  // 0 when nothing is held out
  double max_abs_ratio_error() const;
  bool any_at_bound() const;
  // plausible: every fitted value strictly inside its documented range
  bool plausible() const { return !any_at_bound(); }
  // plausible, and held-out rows and both ratios within the tolerances above
  bool reproduces() const;
};

// Fits free on fit_rows (the prior when free is empty: nothing fitted, every row held out).
// Throws InputError for an undocumented or boolean parameter, a parameter or row named
// twice, or bad options.
FitResult fit_unknowns(const collide::ExperimentConfig& cfg, const std::string& set_name, const std::vector<std::string>& free,
                       const std::vector<collide::RowSpec>& fit_rows, const PeakModel& model, const FitOptions& o);

// A named group of unknowns fitted together (one candidate explanation).
using ParameterSet = std::pair<std::string, std::vector<std::string>>;
// Told after each fit of a set (not the prior): the set's name, the number of fit rows, the fit.
using FitProgress = std::function<void(const std::string& set_name, size_t fit_rows, const FitResult& fit)>;

// The prior (fitted on nothing, every row held out), then every set fitted on every row set,
// sets in order and row sets within a set in order. progress may be empty.
std::vector<FitResult> fit_parameter_sets(const collide::ExperimentConfig& cfg, const std::vector<ParameterSet>& sets,
                                          const std::vector<std::vector<collide::RowSpec>>& row_sets, const PeakModel& model,
                                          const FitOptions& o, const FitProgress& progress = {});

// cfg with every paper row's force replaced by model's at cfg with the unknowns names set to
// values (a recovery test: a fit of those unknowns should find the values again).
collide::ExperimentConfig with_synthetic_rows(const collide::ExperimentConfig& cfg, const std::vector<std::string>& names,
                                     const std::vector<double>& values, const PeakModel& model);

// Leave-one-row-out: one fit per paper row, on all the others.
std::vector<std::vector<collide::RowSpec>> leave_one_out_row_sets(const collide::ExperimentConfig& cfg);

// The config with a fit's values applied (fitted_on is not a config field for every
// parameter; the caller states it).
collide::ExperimentConfig fitted_config(const collide::ExperimentConfig& cfg, const FitResult& f);

// The candidates table: one line per fit.
std::string candidates_csv(const std::vector<FitResult>& fits);
std::string candidates_json(const std::vector<FitResult>& fits, const collide::ExperimentConfig& cfg, const FitOptions& o);
std::string candidates_md(const std::vector<FitResult>& fits, const collide::ExperimentConfig& cfg);
// One line: "no plausible set fits" or which sets reproduce the held-out rows.
std::string candidates_verdict(const std::vector<FitResult>& fits);

}  // namespace mrms::studies
