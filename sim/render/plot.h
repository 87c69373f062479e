#ifndef MRMS_SIM_RENDER_PLOT_H_
#define MRMS_SIM_RENDER_PLOT_H_

// Report figures drawn by gnuplot (run as a child process on a generated script and data
// files), five kinds: force-time curves with reference bands, lines and spans; grouped bar
// charts; heat maps (latitude-longitude direction maps); line or scatter plots over a common
// x axis; tornado charts (one-at-a-time sensitivities). Every figure is written as PNG
// (pngcairo) and SVG. Numbers go to gnuplot as exact_number writes them (NaN as "nan":
// gnuplot skips it as an invalid point).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/render/subprocess.h"

namespace mrms::render {

// A named curve; x and y have equal length.
struct PlotSeries {
  std::string name;       // legend entry, e.g. "q_min full rate"
  std::vector<double> x;  // e.g. time [ms]
  std::vector<double> y;  // e.g. force [N]
};

// Shaded horizontal band center +- half_width, e.g. a measured peak force mean +- sd.
struct PlotBand {
  std::string label;
  double center;
  double half_width;
};

// Horizontal reference line, e.g. a predicted peak force.
struct PlotLine {
  std::string label;
  double y;
};

// Shaded vertical interval [x_begin, x_end], e.g. where a limit is exceeded.
struct PlotSpan {
  double x_begin;
  double x_end;
};

// Force over time: curves on top of bands, with dashed reference lines; spans (if any)
// shaded behind everything, with one legend entry spans_label.
struct ForceTimePlot {
  std::string title;
  std::string x_label{"time [ms]"};
  std::string y_label{"contact force [N]"};
  std::vector<PlotSeries> series;
  std::vector<PlotBand> bands;
  std::vector<PlotLine> lines;
  std::vector<PlotSpan> spans;
  std::string spans_label;
};

// One series of a grouped bar chart: one value per group. NaN marks a missing bar.
// sd is empty (no error bars) or one standard deviation per group (NaN: none for it).
struct BarSeries {
  std::string name;            // legend entry, e.g. "paper", "sim 300 Hz"
  std::vector<double> values;  // per group
  std::vector<double> sd;      // per group, or empty
};

// Groups along x (e.g. "I q_min", "II q_max"), series side by side inside each group.
struct BarChart {
  std::string title;
  std::string y_label{"peak force [N]"};
  std::vector<std::string> groups;
  std::vector<BarSeries> series;
  bool show_values{true};  // print each bar's value above it
};

// One bar of a tornado chart: the output with one parameter at the low and at the high end
// of its range, all others nominal.
struct TornadoBar {
  std::string label;      // the parameter, e.g. "pendulum.length_m"
  double at_low{0.0};     // output value with the parameter at its low end
  double at_high{0.0};    // ... at its high end
};

// Horizontal bars from the nominal output to each end's value, one row per parameter, in
// the order given (top first); vertical reference lines (e.g. the paper's value).
struct TornadoChart {
  std::string title;
  std::string x_label;
  double nominal{0.0};
  std::vector<TornadoBar> bars;
  std::vector<PlotLine> lines;  // drawn vertically at x = y
  std::string low_label{"parameter at low end"}, high_label{"parameter at high end"};
};

// Output sizes and fonts. The PNG is sized for a report column at ~150 dpi.
struct PlotOutputOptions {
  int png_width_px{1200};
  int png_height_px{750};
  int svg_width{900};   // SVG user units (~px)
  int svg_height{560};
  std::string font{"Sans"};
  int png_font_pt{18};  // pngcairo scales fonts with the canvas, hence larger than for SVG
  int svg_font_pt{13};
  std::string gnuplot{"gnuplot"};  // program name (searched on PATH) or path
};

// A labelled point drawn on a heat map, e.g. a default direction.
struct PlotMarker {
  std::string label;
  double x, y;
};

// A regular grid of values drawn as coloured cells, e.g. a ratio over latitude and longitude.
// x and y are the cell centres (ascending, equally spaced); values holds y.size() rows of
// x.size() values (row-major, y outer). NaN cells are left blank; dimmed (empty or one flag
// per cell) fades cells, e.g. directions that are not physically possible. Each contour level
// is drawn as a black line over the cells, with its label in the legend.
struct HeatMap {
  std::string title;
  std::string x_label, y_label, value_label;
  std::vector<double> x, y;
  std::vector<double> values;
  std::vector<bool> dimmed;
  std::vector<double> contour_levels;
  std::vector<std::string> contour_labels;  // one per level
  std::vector<PlotMarker> markers;
  double value_min{0.0}, value_max{0.0};  // colour range; equal: the data's range
};

// A named curve of a line or scatter plot; x and y have equal length.
struct XyCurve {
  std::string title;  // legend entry
  std::vector<double> x, y;
};

// Curves over a common x axis, e.g. the cube's radial averages (paper Figs. 6, 7).
struct XyPlot {
  std::string title;
  std::string x_label, y_label;
  std::vector<XyCurve> curves;
  bool scatter{false};  // points only (else lines with points)
};

// Checks that gnuplot is on PATH and has the pngcairo and svg terminals.
ToolStatus check_plotter_available(const std::string& gnuplot = "gnuplot");

// Writes <output_stem>.png and <output_stem>.svg (each replaced only when complete).
// Throws std::invalid_argument for inconsistent input (naming the series) and
// std::runtime_error if gnuplot is missing or fails, with its error output.
void write_force_time_plot(const ForceTimePlot& plot, const std::filesystem::path& output_stem,
                           const PlotOutputOptions& options = {});

// As write_force_time_plot, for a grouped bar chart.
void write_bar_chart(const BarChart& chart, const std::filesystem::path& output_stem,
                     const PlotOutputOptions& options = {});

// As write_force_time_plot, for a heat map (throws std::invalid_argument for inconsistent sizes).
void write_heat_map(const HeatMap& map, const std::filesystem::path& output_stem, const PlotOutputOptions& options = {});
// As write_force_time_plot, for a line or scatter plot; also keeps <stem>.dat (the curves,
// one gnuplot index each) and <stem>.gp (redraws the figure when run in stem's folder) next
// to the images, so a figure can be restyled by hand.
void write_xy_plot(const XyPlot& plot, const std::filesystem::path& stem, const PlotOutputOptions& options = {});
// As write_force_time_plot, for a tornado chart.
void write_tornado_chart(const TornadoChart& chart, const std::filesystem::path& output_stem,
                         const PlotOutputOptions& options = {});

// text as a gnuplot single-quoted string literal: quotes doubled, control characters
// replaced by spaces. Labels are drawn with enhanced text off, so '_' and '^' stay literal.
std::string gnuplot_quote(std::string_view text);

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_PLOT_H_
