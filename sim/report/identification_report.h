#pragma once
// Report parts of the identification study, each optional and written by its own function
// so that a report (e.g. a section on why the replay differs from Table I) can include any
// of them: the tornado charts of the one-at-a-time sensitivity, the Morris ranking, and the
// candidates table of the calibration with held-out rows.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/studies/identification.h"
#include "sim/studies/sensitivity.h"
#include "sim/render/plot.h"

namespace mrms::report {

// plots/tornado_<output>.png|svg per output (bars sorted by span, the paper's value as a
// line); returns the PNG paths relative to out. Throws std::runtime_error if gnuplot fails.
std::vector<std::string> write_tornado_charts(const std::filesystem::path& out, const studies::SensitivityResult& s,
                                              const render::PlotOutputOptions& options = {});
// File stem (relative) of the tornado chart of output j.
std::string tornado_stem(const studies::SensitivityResult& s, size_t j);

// Markdown part: the reach of every output, the tornado charts (tornado_pngs may be empty),
// the Morris ranking, sample size and run times.
std::string sensitivity_report_part(const studies::SensitivityResult& s, const std::vector<std::string>& tornado_pngs);

// Markdown part: the candidates table with held-out errors and the verdict.
std::string candidates_report_part(const std::vector<studies::FitResult>& fits, const collide::ExperimentConfig& cfg,
                                   const studies::FitOptions& o);

}  // namespace mrms::report
