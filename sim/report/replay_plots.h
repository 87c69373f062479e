#pragma once
// Report figures of a Table I replay (drawn by gnuplot through sim/render/plot.h):
// per row, the force over time around the impact (cover force at the full simulation rate,
// F/T sensor at full rate and its 300 Hz samples) against the paper's measured peak
// (mean +- sd band) and the eq. (16) predictions (dashed lines); and the whole table as a
// grouped bar chart (paper, simulation, predictions per row).

#include <filesystem>
#include <string>

#include "sim/collide/replay.h"
#include "sim/collide/table1.h"
#include "sim/render/plot.h"

namespace mrms::report {

// Time shown around the impact: from this long before the first contact ...
inline constexpr double kPlotLeadS = 0.005;
// ... to this long after the end of the first contact episode [s] (a few 300 Hz periods)
inline constexpr double kPlotTrailS = 0.012;

// File stems, relative to the run folder ("plots/force_I_q_min"; .png and .svg are added).
std::string force_plot_stem(const collide::RowSpec& row);
std::string bar_chart_stem();

// The force-time figure of one row (r: its replay, with series and 300 Hz samples).
render::ForceTimePlot force_time_plot(const collide::ReplayResult& r, const collide::TableRow& row);
// The grouped bar chart of the table.
render::BarChart table1_bar_chart(const collide::Table1& t);

// Writes <stem>.png and <stem>.svg. Throws std::runtime_error if gnuplot fails.
void write_force_time_figure(const collide::ReplayResult& r, const collide::TableRow& row,
                             const std::filesystem::path& stem);
void write_table1_figure(const collide::Table1& t, const std::filesystem::path& stem);

}  // namespace mrms::report
