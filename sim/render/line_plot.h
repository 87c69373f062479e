#ifndef MRMS_SIM_RENDER_LINE_PLOT_H_
#define MRMS_SIM_RENDER_LINE_PLOT_H_

// A 2-D line plot for a panel of a rendered frame (a live force trace in a clip): lines of
// (x, y) points over fixed axis ranges. Plain
// data and the helpers that prepare it; FrameRenderer draws it with MuJoCo's mjr_figure,
// whose limits (kMaxPlotLines lines of kMaxPlotLinePoints points) check_line_plot enforces.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace mrms::render {

// mjMAXLINE and mjMAXLINEPNT of MuJoCo 2.2 (static_assert in line_plot.cc).
inline constexpr std::size_t kMaxPlotLines = 100;
inline constexpr std::size_t kMaxPlotLinePoints = 1000;

using PlotPoint = std::array<double, 2>;  // (x, y) in data units

struct LinePlotLine {
  std::string name;                    // legend entry (at most 99 bytes)
  std::array<float, 3> rgb{0.0f, 0.0f, 0.0f};  // [0, 1]
  std::vector<PlotPoint> xy;           // drawn as a polyline in this order
};

struct LinePlot {
  std::string title;    // above the plot (at most 999 bytes)
  std::string x_label;  // below the x axis (at most 99 bytes)
  std::array<double, 2> x_range{0.0, 1.0};  // fixed axis ranges, min < max
  std::array<double, 2> y_range{0.0, 1.0};
  int x_ticks{5};  // labelled grid lines along x, both ends included (2..20)
  int y_ticks{5};
  std::string x_format{"%.0f"};  // printf formats of the tick labels (at most 19 bytes)
  std::string y_format{"%.0f"};
  std::vector<LinePlotLine> lines;     // drawn in order, legend in order
};

// Throws std::invalid_argument naming the field for empty or inverted ranges, non-finite
// values, tick counts outside 2..20, texts longer than MuJoCo's fields, more than
// kMaxPlotLines lines or a line of more than kMaxPlotLinePoints points.
void check_line_plot(const LinePlot& plot);

// At most max_points (>= 2, even) of xy, keeping every extreme: xy (sorted by x) is cut into
// max_points / 2 buckets of consecutive points and each keeps its lowest and its highest
// point, in x order. A peak survives decimation, so a plotted force never looks smaller than
// it was. Returns xy unchanged if it has at most max_points points.
std::vector<PlotPoint> decimate_keeping_extremes(std::span<const PlotPoint> xy, std::size_t max_points);

// Samples (sorted by x) as a staircase: each value held until the next sample, the last
// one until x_end (what a logging display of a sampled sensor shows). 2 points per sample.
std::vector<PlotPoint> sample_and_hold(std::span<const PlotPoint> samples, double x_end);

// An axis from 0 to max_value with ticks labelled grid lines (both ends included).
struct AxisScale {
  double max_value{1.0};
  int ticks{2};
};

// The smallest axis maximum >= value_max (> 0) over 3..6 equal intervals that are a round
// step (1, 2, 2.5 or 5 times a power of ten): 153 N -> 0..200 in steps of 50, 56 N -> 0..60
// in steps of 20. Ties keep the fewer intervals.
AxisScale round_axis(double value_max);

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_LINE_PLOT_H_
