#pragma once
// Honest calibration: fits only the cover parameters declared free (rig.cover.free) on the
// named rows of Table I, and reports the held-out rows separately.
//
// Objective: sum over the fit rows of log(F_sim_300Hz / F_paper)^2 (the paper's force is a
// 300 Hz sensor peak). Each free parameter is searched by golden section in log space over
// [1/20, 20] x its configured value (two alternating rounds when there are two).

#include <string>
#include <vector>

#include "sim/collide/table1.h"

namespace mrms::studies {

struct CalibrationResult {
  std::vector<std::string> free;
  std::vector<double> values;      // fitted values, in the order of free
  std::vector<collide::RowSpec> fit_rows, held_out_rows;
  collide::Table1 fit_table, held_out_table;  // evaluated with the fitted parameters
  collide::ExperimentConfig fitted;           // the config with the fitted values and fitted_on set
  int evaluations{0};
};

// Throws InputError when no parameter is free or a row is named twice.
CalibrationResult calibrate(const collide::ExperimentConfig& cfg, const Robot& robot, const std::vector<collide::RowSpec>& fit_rows);

// The cover section of the fitted config as YAML text (to paste into an experiment file).
std::string fitted_cover_yaml(const CalibrationResult& c);

}  // namespace mrms::studies
