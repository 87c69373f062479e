#pragma once
// Honest calibration: fits only the cover parameters declared free (rig.cover.free) on the
// named rows of Table I, and reports the held-out rows separately.
//
// The fit is identification's (identification.h, fit_unknowns): the objective is the sum
// over the fit rows of log(F_sim_300Hz / F_paper)^2 (the paper's force is a 300 Hz sensor
// peak), each parameter searched within its documented range (unknowns.ranges of the
// experiment file, `cover.<name>`) from seeded starts, by Brent's method in one dimension
// and Nelder-Mead in two. One fitter serves both routes of `collide calibrate`.

#include <string>
#include <vector>

#include "sim/collide/table1.h"
#include "sim/studies/identification.h"

namespace mrms::studies {

struct CalibrationResult {
  std::vector<std::string> free;   // as rig.cover.free names them (modulus_scale, damping_s_per_m)
  std::vector<double> values;      // fitted values, in the order of free
  std::vector<bool> at_bound;      // within kAtBoundUnit of a range end: the fit wanted to leave it
  std::vector<collide::RowSpec> fit_rows, held_out_rows;
  collide::Table1 fit_table, held_out_table;  // evaluated with the fitted parameters
  collide::ExperimentConfig fitted;           // the config with the fitted values and fitted_on set
  int evaluations{0};  // objective evaluations (each = one replay per fit row)
};

// Fits with cfg.robot (the caller puts the robot flags there). Throws InputError when no
// parameter is free, a free parameter has no documented range, a row is unknown or named
// twice, or the options are bad.
CalibrationResult calibrate(const collide::ExperimentConfig& cfg, const std::vector<collide::RowSpec>& fit_rows,
                            const FitOptions& options = {});

// The cover section of the fitted config as YAML text (to paste into an experiment file).
std::string fitted_cover_yaml(const CalibrationResult& c);

}  // namespace mrms::studies
