#pragma once
// The quantity every identification study compares with the paper: the emulated 300 Hz
// sensor peak of named Table I rows for a given experiment config, and the q_max / q_min
// ratios built from them. A PeakModel is a function so that studies can be tested on
// analytic models, and so that a fit can be shown to ask only for its fit rows.

#include <functional>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/posture_pair.h"
#include "sim/collide/table1.h"

namespace mrms::studies {

// 300 Hz peak [N] of each row, in the order given; NaN for a run that is not the experiment
// (collide::strike_outcome: it did not strike as the experiment says).
using PeakModel = std::function<std::vector<double>(const collide::ExperimentConfig&, const std::vector<collide::RowSpec>&)>;

// The replay (NaN where it did not strike as the experiment says): builds the robot from
// cfg.robot (armature and TCP may differ between configs) and runs run_replay per row
// without logs. Safe to call from several threads at once.
PeakModel replay_peak_model();

// Every paper row in file order, and the scenarios that have a posture pair (posture_pairs).
std::vector<collide::RowSpec> all_paper_rows(const collide::ExperimentConfig& cfg);
std::vector<std::string> ratio_scenarios(const collide::ExperimentConfig& cfg);

// high / low MRM posture (q_max / q_min) per scenario of ratio_scenarios, from peaks in
// all_paper_rows order.
std::vector<double> high_low_ratios(const collide::ExperimentConfig& cfg, const std::vector<double>& peaks_all_rows);
// The same with the pairs found once (posture_pairs may build the robot): for loops over runs.
std::vector<double> high_low_ratios(const collide::ExperimentConfig& cfg, const std::vector<collide::PosturePair>& pairs,
                                    const std::vector<double>& peaks_all_rows);
// The same from the paper's forces.
std::vector<double> paper_ratios(const collide::ExperimentConfig& cfg);

}  // namespace mrms::studies
