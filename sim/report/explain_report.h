#pragma once
// The section "Why the replay differs from Table I" of a Table I run's report: the evidence
// the suite has for why its q_max / q_min force ratios differ from the paper's, and a
// plain-language conclusion drawn from that evidence (never from fixed text).
//
// Levels (`collide --explain LEVEL`):
//   none  no section;
//   fast  (default) the eq. (16) direction map at the map's simulation point (the TCP):
//         ~16,000 directions in about a second, heat maps per scenario;
//   full  the eq. (16) maps at every point of the map file, the simulated map on its coarse
//         grid, the sensitivity of every documented unknown (one at a time with tornado
//         charts, and Morris elementary effects) and the candidate explanations of the
//         experiment file's `unknowns.candidates` (each fitted leave-one-row-out with NLopt);
//         minutes on 2 cores (the report states the times).
//
// Layout (relative to the run folder): plots/map_*.png|svg, plots/tornado_*.png|svg and
// why/ (map_eq16_<point>.csv, map_sim.csv, sensitivity_oat.csv, sensitivity_morris.csv,
// sensitivity.json, candidates.csv, candidates.json).

#include <filesystem>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/studies/identification.h"
#include "sim/report/report_writer.h"
#include "src/common/staged_output.h"
#include "src/robot/robot.h"

namespace mrms::report {

enum class ExplainLevel { kNone, kFast, kFull };

// "none", "fast", "full" (InputError naming --explain otherwise).
ExplainLevel parse_explain_level(const std::string& text);

struct ExplainOptions {
  ExplainLevel level{ExplainLevel::kFast};
  std::string map_config;  // empty: the shipped experiments/direction_map.yaml
  int threads{2};
  bool plots{true};        // heat maps and tornado charts (gnuplot)
  // full level: the unknowns varied (empty: every documented one), the Morris design and
  // the candidates' optimiser budget
  std::vector<std::string> sensitivity_params;
  int morris_trajectories{10};
  int morris_levels{4};
  std::uint64_t seed{1};
  int fit_starts{3};
  int fit_evals_per_start{40};
  bool progress{false};  // progress lines on stderr
};

// Checks the options and the inputs they name (map file, candidate sets) before any
// simulation: InputError naming what is wrong.
void check_explain_inputs(const collide::ExperimentConfig& cfg, const ExplainOptions& o);

// Relative paths of every file write_explanation creates for these options.
std::vector<std::string> explanation_output_files(const collide::ExperimentConfig& cfg, const ExplainOptions& o);

struct Explanation {
  ExplanationSection section;
  std::vector<std::string> data_files;  // relative paths of the CSV/JSON written
  std::vector<std::pair<std::string, std::string>> parameters;  // for the report's table
  std::vector<std::string> timings;     // one line per study, for the tool's output
};

// Runs the studies of o.level for cfg: the figures go into staged->root()/plots/ (each
// staged on its own), the data files of why/ into staged, committed by the caller together
// with the run's other files. Throws ExternalToolError if gnuplot fails.
Explanation write_explanation(StagedFiles* staged, const collide::ExperimentConfig& cfg, const Robot& robot,
                              const ExplainOptions& o);
// As above, committing the data files itself (for a study written on its own).
Explanation write_explanation(const std::filesystem::path& out, const collide::ExperimentConfig& cfg, const Robot& robot,
                              const ExplainOptions& o);

// The plain-language conclusion from the evidence at hand: the paper's ratios against the
// largest ratios any map, unknown or candidate reached, and whether any plausible candidate
// reproduced the held-out rows. Pure text; every argument may be absent (NaN / empty).
struct ExplanationEvidence {
  std::vector<std::string> scenarios;
  std::vector<double> paper_ratio;                // per scenario
  std::string ratio_label{"higher / lower MRM posture"};  // the pair's postures, "q_max / q_min"
  std::vector<double> eq16_max_ratio;             // per scenario, over every mapped point/direction the checks allow
  std::vector<double> sim_map_max_ratio;          // per scenario (NaN: no simulated map)
  std::vector<double> sensitivity_max_ratio;      // per scenario, over every sensitivity run (NaN: none)
  bool direction_match{false};                    // some mapped direction reproduces both ratios
  // Morris runs (combinations of every unknown within its range): how many, how many give
  // both ratios within ratio_tolerance of the paper, and of those every row within 10 %
  int sensitivity_samples{0}, sensitivity_ratio_matches{0}, sensitivity_full_matches{0};
  bool sensitivity_ran{false}, candidates_ran{false};
  std::vector<std::string> reproducing_candidates;  // plausible and within the tolerances
  std::string best_candidate;                       // smallest ratio error among the plausible ones
  std::vector<double> best_candidate_ratio;
  double ratio_tolerance{0.05};
};
std::vector<std::string> explanation_conclusion(const ExplanationEvidence& e);

}  // namespace mrms::report
