#pragma once
// The Table I comparison: paper vs simulation vs eq. (16) prediction, per scenario and
// posture; q_max/q_min force ratios; writers for JSON, CSV and Markdown.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/replay.h"
#include "src/robot/robot.h"

namespace mrms::collide {

// A row of Table I to run: scenario name + posture name.
struct RowSpec {
  std::string scenario, configuration;
  std::string name() const { return scenario + ":" + configuration; }
};

// Rows of a scenario ("I", "II", ... or "all"), in the paper's order. Throws InputError
// naming the valid scenarios.
std::vector<RowSpec> scenario_rows(const ExperimentConfig& cfg, const std::string& scenario);
// Parses "I:q_min" (throws InputError listing the valid rows).
RowSpec parse_row(const ExperimentConfig& cfg, const std::string& text);
const PaperRow& paper_row(const ExperimentConfig& cfg, const RowSpec& row);
// The row a calibration fits on when none is named: the experiment's first paper row
// (I:q_min in experiments/table1.yaml).
RowSpec default_fit_row(const ExperimentConfig& cfg);

// A row of Table I; the first repetition's masses at the striking point and impact duration,
// and every repetition's warnings, from ReplayRowFacts.
struct TableRow : ReplayRowFacts {
  std::string scenario, configuration;
  double velocity_mps{0}, pendulum_effective_mass_kg{0};
  double paper_force_N{0}, paper_sd_N{0};
  double paper_mrm_kg{0};  // the paper's stated MRM of the posture (its point and model); NaN: not given
  double sim_peak_force_N{0}, sim_peak_force_300hz_N{0}, sim_peak_sensor_full_N{0};
  double sim_peak_force_sd_N{0}, sim_peak_force_300hz_sd_N{0};  // over repeats
  double predicted_force_mrm_N{0}, predicted_force_mu_N{0};
  double stiffness_mrm_N_per_m{0}, stiffness_mu_N_per_m{0};
  double max_penetration_m{0};
  double v_contact_mps{0}, posture_error_rad{0};
  bool velocity_ok{false}, posture_ok{false};
  int repeats{1};
  double rel(double x) const { return (x - paper_force_N) / paper_force_N; }
};

struct Ratio {
  std::string scenario;
  double paper{0}, sim{0}, sim_300hz{0}, predicted_mrm{0}, predicted_mu{0};
  double paper_mrm{0}, mrm{0};  // MRM ratios q_max / q_min: the paper's stated (NaN: not given), ours
  std::string low, high;        // the postures (ratio_pair): high / low, "q_max" / "q_min"
};

struct Table1 {
  std::vector<TableRow> rows;
  std::vector<Ratio> ratios;            // high / low MRM posture (ratio_pair) per scenario that has both
  std::vector<std::string> fitted_on;   // rows the cover was fitted on (empty: none)
  std::string cover_summary;
};

struct RunOptions {
  int repeat{1};
  bool perturb{false};
  std::uint64_t seed{1};
};

// The two rows of a scenario whose force ratio Table I compares: the postures the experiment
// declares (its paper rows) with the lowest and the highest MRM - q_min and q_max in
// experiments/table1.yaml. The MRM is the paper's stated one (paper rows' mrm_kg) when every
// row of the scenario states it, else ours at the striking point. Both null when the
// scenario has fewer than two rows or no MRM difference.
struct RatioPair {
  const TableRow* low{nullptr};
  const TableRow* high{nullptr};
};
RatioPair ratio_pair(const std::vector<TableRow>& rows, const std::string& scenario);

// A config with the uncertain parameters drawn for run index `run` (deterministic from
// seed); v_scale receives the factor on the collision speed.
ExperimentConfig perturbed_config(const ExperimentConfig& cfg, std::uint64_t seed, int run, double* v_scale);

// Runs the rows (each repeat times) and assembles the table. runs (optional) receives the
// replay of the first repetition of each row.
Table1 run_table1(const ExperimentConfig& cfg, const Robot& robot, const std::vector<RowSpec>& rows,
                  const RunOptions& options, std::vector<ReplayResult>* runs = nullptr);

std::string table1_json(const Table1& t, const ExperimentConfig& cfg);
std::string table1_csv(const Table1& t);
std::string table1_md(const Table1& t);
std::string table1_text(const Table1& t);  // the console table

// Per-run files: time series CSV (SI units in the headers) and JSON summary.
std::string run_series_csv(const ReplayResult& r);
std::string run_samples_csv(const ReplayResult& r);
std::string run_summary_json(const ReplayResult& r, const std::string& row_name);

}  // namespace mrms::collide
