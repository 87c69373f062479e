#include "sim/render/plot.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "src/common/number_format.h"
#include "src/common/staged_output.h"
#include "src/common/errors.h"

namespace mrms::render {

namespace {

// Okabe & Ito (2008) colour-blind-safe palette, ordered for contrast on white; yellow last
// because it is barely visible as a thin line
constexpr std::array<const char*, 8> kSeriesColors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                      "#E69F00", "#56B4E9", "#000000", "#F0E442"};
// bands are shaded areas, so lighter members of the same palette, grey first
constexpr std::array<const char*, 4> kBandColors = {"#888888", "#56B4E9", "#E69F00", "#CC79A7"};
// reference lines are dashed and dark so they read over the bands
constexpr std::array<const char*, 4> kLineColors = {"#000000", "#D55E00", "#0072B2", "#009E73"};
// opacity of bands: light enough to see curves and grid through them
constexpr double kBandOpacity = 0.25;
// width of an error bar's caps as a fraction of the bar width
constexpr double kErrorCapFraction = 0.4;

// Temporary directory for the script and data files, removed with its contents.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "mrms-plot-XXXXXX").string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) {
      throw OutputError(std::string("plot: cannot create a temporary directory: ") +
                               std::strerror(errno));
    }
    path_ = name.data();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};


void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    throw OutputError("plot: cannot write " + path.string());
  }
}

std::string font_spec(const std::string& font, int size_pt) {
  return gnuplot_quote(font + "," + std::to_string(size_pt));
}

// Common look: grid, borders, legend below the plot so it never hides data.
std::string preamble(const std::string& title, const std::string& x_label, const std::string& y_label) {
  std::ostringstream gp;
  gp << "set encoding utf8\n"
     << "set title " << gnuplot_quote(title) << "\n"
     << "set xlabel " << gnuplot_quote(x_label) << "\n"
     << "set ylabel " << gnuplot_quote(y_label) << "\n"
     << "set border 3 lw 1.2\n"
     << "set tics nomirror out\n"
     << "set grid ytics lc rgb '#dddddd' lw 1 dt 1\n"
     << "set key outside below center horizontal samplen 3 spacing 1.2 width 1\n";
  return gp.str();
}

// The script drawing the figure once per terminal into png_out and svg_out.
std::string terminal_script(const std::string& png_body, const std::string& svg_body, const std::string& png_out,
                            const std::string& svg_out, const PlotOutputOptions& options) {
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size " << options.png_width_px << ","
     << options.png_height_px << " font " << font_spec(options.font, options.png_font_pt)
     << " linewidth 1.5 background rgb 'white'\n"
     << "set output " << gnuplot_quote(png_out) << "\n"
     << png_body << "\n"
     << "set output\n"
     << "set terminal svg noenhanced size " << options.svg_width << "," << options.svg_height
     << " font " << font_spec(options.font, options.svg_font_pt)
     << " linewidth 1.2 background rgb 'white'\n"
     << "set output " << gnuplot_quote(svg_out) << "\n"
     << svg_body << "\n"
     << "set output\n";
  return gp.str();
}

// Draws the figure once per terminal, PNG then SVG; the bodies differ only where a font
// size is given explicitly (pngcairo and svg scale fonts differently). The script goes
// into scratch, next to the bodies' data files.
void run_gnuplot(const std::string& png_body, const std::string& svg_body,
                 const std::filesystem::path& output_stem, const PlotOutputOptions& options,
                 const ScratchDir& scratch) {
  if (options.png_width_px <= 0 || options.png_height_px <= 0 || options.svg_width <= 0 ||
      options.svg_height <= 0) {
    throw std::invalid_argument("PlotOutputOptions: expected positive sizes");
  }
  const std::filesystem::path gnuplot = find_executable(options.gnuplot);
  if (gnuplot.empty()) {
    throw ExternalToolError("plot: '" + options.gnuplot +
                             "' not found on PATH; install the Debian package gnuplot-nox");
  }
  std::filesystem::path png_path = output_stem;
  png_path += ".png";
  std::filesystem::path svg_path = output_stem;
  svg_path += ".svg";
  StagedFile png(png_path, ".png");
  StagedFile svg(svg_path, ".svg");

  const std::filesystem::path script = scratch.path() / "plot.gp";
  write_text_file(script, terminal_script(png_body, svg_body, png.partial().string(), svg.partial().string(), options));

  const ProcessExit result = run_process({gnuplot.string(), script.string()});
  if (!result.succeeded()) {
    throw ExternalToolError("plot: gnuplot failed for " + output_stem.string() + " (" +
                             result.describe() + "): " + result.stderr_text);
  }
  png.commit();
  svg.commit();
}

// Writes a data file into the scratch directory; returns its path quoted for the script.
std::string data_file(const std::filesystem::path& dir, const std::string& name, const std::string& rows) {
  const std::filesystem::path path = dir / name;
  write_text_file(path, rows);
  return gnuplot_quote(path.string());
}

}  // namespace

std::string gnuplot_quote(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "''";  // the only escape inside single quotes
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      quoted += ' ';  // a newline would end the command
    } else {
      quoted += c;
    }
  }
  quoted += "'";
  return quoted;
}

ToolStatus check_plotter_available(const std::string& gnuplot) {
  ToolStatus status;
  const std::filesystem::path found = find_executable(gnuplot);
  if (found.empty()) {
    status.message = "'" + gnuplot + "' not found on PATH; install the Debian package gnuplot-nox";
    return status;
  }
  const ProcessExit result =
      run_process({found.string(), "-e", "set terminal pngcairo; set terminal svg"});
  if (!result.succeeded() || !result.stderr_text.empty()) {
    status.message = found.string() + " lacks the pngcairo or svg terminal (" + result.describe() +
                     "): " + result.stderr_text;
    return status;
  }
  status.available = true;
  status.message = found.string() + " with pngcairo and svg";
  return status;
}

namespace {

// the plot command of the given items, one per continued line
std::string plot_command(const std::vector<std::string>& items) {
  std::string cmd = "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) cmd += (i > 0 ? ", \\\n     " : "") + items[i];
  return cmd + "\n";
}

// The data's span: x over the finite points (a unit range around a single x), and the lowest
// y of the points, bands and lines
struct ForceTimeRange {
  double x_min{INFINITY}, x_max{-INFINITY}, y_min{INFINITY};
};
ForceTimeRange force_time_range(const ForceTimePlot& plot) {
  ForceTimeRange r;
  for (const PlotSeries& series : plot.series) {
    if (series.x.size() != series.y.size()) {
      throw std::invalid_argument("ForceTimePlot series '" + series.name + "': expected x and y of equal length, got " +
                                  std::to_string(series.x.size()) + " and " + std::to_string(series.y.size()));
    }
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (std::isfinite(series.x[i])) {
        r.x_min = std::min(r.x_min, series.x[i]);
        r.x_max = std::max(r.x_max, series.x[i]);
      }
      if (std::isfinite(series.y[i])) {
        r.y_min = std::min(r.y_min, series.y[i]);
      }
    }
  }
  for (const PlotBand& band : plot.bands) {
    r.y_min = std::min(r.y_min, band.center - band.half_width);
  }
  for (const PlotLine& line : plot.lines) {
    r.y_min = std::min(r.y_min, line.y);
  }
  if (!(r.x_max > r.x_min)) {
    // no data to span: a unit range around whatever single x there is
    r.x_min = std::isfinite(r.x_min) ? r.x_min - 0.5 : 0.0;
    r.x_max = r.x_min + 1.0;
  }
  return r;
}

// The plot items: the spans' key entry, the bands, the series and the horizontal lines
std::vector<std::string> force_time_items(const ForceTimePlot& plot, const ForceTimeRange& r, const ScratchDir& data) {
  std::vector<std::string> items;
  if (!plot.spans.empty()) {
    items.push_back("keyentry with boxes fc rgb '#D55E00' fs transparent solid 0.2 title " + gnuplot_quote(plot.spans_label));
  }
  for (std::size_t i = 0; i < plot.bands.size(); ++i) {
    const PlotBand& band = plot.bands[i];
    const std::string lo = exact_number(band.center - band.half_width);
    const std::string hi = exact_number(band.center + band.half_width);
    const std::string file = data_file(data.path(), "band" + std::to_string(i) + ".dat",
                                       exact_number(r.x_min) + " " + lo + " " + hi + "\n" + exact_number(r.x_max) +
                                           " " + lo + " " + hi + "\n");
    std::ostringstream item;
    item << file << " using 1:2:3 with filledcurves fc rgb '" << kBandColors[i % kBandColors.size()]
         << "' fs transparent solid " << kBandOpacity << " noborder title " << gnuplot_quote(band.label);
    items.push_back(item.str());
  }
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& series = plot.series[i];
    std::string rows;
    for (std::size_t k = 0; k < series.x.size(); ++k) {
      rows += exact_number(series.x[k]) + " " + exact_number(series.y[k]) + "\n";
    }
    const std::string file = data_file(data.path(), "series" + std::to_string(i) + ".dat", rows);
    std::ostringstream item;
    item << file << " using 1:2 with lines lw 2 lc rgb '" << kSeriesColors[i % kSeriesColors.size()]
         << "' title " << gnuplot_quote(series.name);
    items.push_back(item.str());
  }
  for (std::size_t i = 0; i < plot.lines.size(); ++i) {
    const PlotLine& line = plot.lines[i];
    std::ostringstream item;
    // dash patterns 2.. differ from the solid curves and from each other
    item << exact_number(line.y) << " with lines lw 2 dt " << (2 + i % 4) << " lc rgb '"
         << kLineColors[i % kLineColors.size()] << "' title " << gnuplot_quote(line.label);
    items.push_back(item.str());
  }
  return items;
}

}  // namespace

void write_force_time_plot(const ForceTimePlot& plot, const std::filesystem::path& output_stem,
                           const PlotOutputOptions& options) {
  const ForceTimeRange r = force_time_range(plot);
  ScratchDir data;
  std::ostringstream gp;
  gp << preamble(plot.title, plot.x_label, plot.y_label);
  gp << "set xrange [" << exact_number(r.x_min) << ":" << exact_number(r.x_max) << "]\n";
  // forces are non-negative: anchor the axis at zero so magnitudes compare by eye
  gp << (r.y_min >= 0.0 ? "set yrange [0:*]\n" : "set yrange [*:*]\n");
  gp << "set offsets 0, 0, graph 0.05, 0\n";
  // spans behind the curves; a span of zero width still shows as a thin line
  for (std::size_t i = 0; i < plot.spans.size(); ++i) {
    gp << "set object " << (i + 1) << " rect from " << exact_number(plot.spans[i].x_begin) << ", graph 0 to "
       << exact_number(plot.spans[i].x_end) << ", graph 1 behind fc rgb '#D55E00' fs transparent solid 0.2 border lc rgb '#D55E00'\n";
  }
  const std::vector<std::string> items = force_time_items(plot, r, data);
  if (items.empty()) {
    throw std::invalid_argument("ForceTimePlot '" + plot.title + "': expected at least one series, band or line");
  }
  gp << plot_command(items);
  run_gnuplot(gp.str(), gp.str(), output_stem, options, data);
}

namespace {

void check_bar_chart(const BarChart& chart) {
  const std::size_t n_groups = chart.groups.size();
  const std::size_t n_series = chart.series.size();
  if (n_groups == 0 || n_series == 0) {
    throw std::invalid_argument("BarChart '" + chart.title + "': expected at least one group and one series, got " +
                                std::to_string(n_groups) + " and " + std::to_string(n_series));
  }
  for (const BarSeries& series : chart.series) {
    if (series.values.size() != n_groups) {
      throw std::invalid_argument("BarChart series '" + series.name + "': expected " + std::to_string(n_groups) +
                                  " values (one per group), got " + std::to_string(series.values.size()));
    }
    if (!series.sd.empty() && series.sd.size() != n_groups) {
      throw std::invalid_argument("BarChart series '" + series.name + "': expected 0 or " +
                                  std::to_string(n_groups) + " standard deviations, got " +
                                  std::to_string(series.sd.size()));
    }
  }
}

// The axes: groups at x = 0, 1, ... named on the x axis, bars from zero
std::string bar_chart_axes(const BarChart& chart, double bar_width) {
  const std::size_t n_groups = chart.groups.size();
  std::ostringstream gp;
  gp << preamble(chart.title, "", chart.y_label);
  gp << "set xrange [-0.5:" << exact_number(static_cast<double>(n_groups) - 0.5) << "]\n"
     << "set yrange [0:*]\n"
     << "set offsets 0, 0, graph 0.1, 0\n"
     << "set boxwidth " << exact_number(bar_width) << " absolute\n"
     << "set style fill solid 0.9 border lc rgb '#333333'\n"
     << "set grid noxtics\n"
     << "set xtics scale 0 (";
  for (std::size_t g = 0; g < n_groups; ++g) {
    gp << (g > 0 ? ", " : "") << gnuplot_quote(chart.groups[g]) << " " << g;
  }
  gp << ")\n";
  return gp.str();
}

// Series s: its bars, its error bars (only where an sd is given) and its value labels' file
void add_bar_series(const BarChart& chart, std::size_t s, double bar_width, const ScratchDir& data,
                    std::vector<std::string>* bar_items, std::vector<std::string>* label_files) {
  const std::size_t n_groups = chart.groups.size();
  const std::size_t n_series = chart.series.size();
  const BarSeries& series = chart.series[s];
  std::string bar_rows;    // x, value
  std::string error_rows;  // x, value, sd
  std::string label_rows;  // x, label height, text
  for (std::size_t g = 0; g < n_groups; ++g) {
    const double offset = static_cast<double>(s) - 0.5 * static_cast<double>(n_series - 1);
    const double x = static_cast<double>(g) + offset * bar_width;
    const double value = series.values[g];
    const double sd = series.sd.empty() ? NAN : series.sd[g];
    bar_rows += exact_number(x) + " " + exact_number(value) + "\n";
    if (std::isfinite(value) && std::isfinite(sd)) {
      error_rows += exact_number(x) + " " + exact_number(value) + " " + exact_number(sd) + "\n";
    }
    if (std::isfinite(value)) {
      char text[32];
      std::snprintf(text, sizeof(text), "%.0f", value);
      label_rows += exact_number(x) + " " + exact_number(value + (std::isfinite(sd) ? sd : 0.0)) + " " + text + "\n";
    }
  }
  const std::string tag = std::to_string(s) + ".dat";
  const char* color = kSeriesColors[s % kSeriesColors.size()];
  bar_items->push_back(data_file(data.path(), "bars" + tag, bar_rows) + " using 1:2 with boxes lc rgb '" + color +
                       "' title " + gnuplot_quote(series.name));
  if (!error_rows.empty()) {
    // drawn as vectors: gnuplot's yerrorbars leave a white gap around the (hidden) point
    const std::string file = data_file(data.path(), "errors" + tag, error_rows);
    const std::string cap = exact_number(0.5 * kErrorCapFraction * bar_width);
    bar_items->push_back(file + " using 1:($2-$3):(0):(2*$3) with vectors nohead lc rgb '#000000' lw 1.5 notitle");
    for (const char* end : {"($2-$3)", "($2+$3)"}) {
      bar_items->push_back(file + " using ($1-" + cap + "):" + end + ":(2*" + cap +
                           "):(0) with vectors nohead lc rgb '#000000' lw 1.5 notitle");
    }
  }
  if (chart.show_values && !label_rows.empty()) {
    label_files->push_back(data_file(data.path(), "labels" + tag, label_rows));
  }
}

}  // namespace

void write_bar_chart(const BarChart& chart, const std::filesystem::path& output_stem,
                     const PlotOutputOptions& options) {
  check_bar_chart(chart);
  // the bars of a group fill 80 % of the unit spacing
  const double bar_width = 0.8 / static_cast<double>(chart.series.size());
  ScratchDir data;
  const std::string axes = bar_chart_axes(chart, bar_width);
  std::vector<std::string> bar_items;
  std::vector<std::string> label_files;
  for (std::size_t s = 0; s < chart.series.size(); ++s) add_bar_series(chart, s, bar_width, data, &bar_items, &label_files);
  // value labels a little smaller than the axis font, so neighbouring bars' labels fit
  const auto body = [&](int font_pt) {
    std::vector<std::string> items = bar_items;
    for (const std::string& file : label_files) {
      items.push_back(file + " using 1:2:3 with labels center offset 0,0.7 font " +
                      font_spec(options.font, std::max(6, font_pt * 17 / 20)) + " notitle");
    }
    return axes + plot_command(items);
  };
  run_gnuplot(body(options.png_font_pt), body(options.svg_font_pt), output_stem, options, data);
}

namespace {

void check_heat_map(const HeatMap& map) {
  const std::size_t nx = map.x.size(), ny = map.y.size();
  if (nx < 2 || ny < 2) throw std::invalid_argument("HeatMap '" + map.title + "': expected at least 2 x 2 cells");
  if (map.values.size() != nx * ny) {
    throw std::invalid_argument("HeatMap '" + map.title + "': expected " + std::to_string(nx * ny) + " values, got " +
                                std::to_string(map.values.size()));
  }
  if (!map.dimmed.empty() && map.dimmed.size() != nx * ny) {
    throw std::invalid_argument("HeatMap '" + map.title + "': expected 0 or " + std::to_string(nx * ny) + " dimmed flags");
  }
  if (map.contour_labels.size() != map.contour_levels.size()) {
    throw std::invalid_argument("HeatMap '" + map.title + "': expected one label per contour level");
  }
}

// The colour range: the map's own, else the finite values' span (a unit range if flat)
std::pair<double, double> colour_range(const HeatMap& map) {
  double lo = map.value_min, hi = map.value_max;
  if (!(hi > lo)) {
    lo = INFINITY;
    hi = -INFINITY;
    for (const double v : map.values) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (!(hi > lo)) {
      lo = std::isfinite(lo) ? lo - 0.5 : 0.0;
      hi = lo + 1.0;
    }
  }
  return {lo, hi};
}

// The cells in gnuplot's grid format (a blank line after each row), for the image and the
// contours, and the white veil over the dimmed cells (empty: none dimmed)
void heat_map_cells(const HeatMap& map, std::string* cells, std::string* fade) {
  const std::size_t nx = map.x.size(), ny = map.y.size();
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = j * nx + i;
      *cells += exact_number(map.x[i]) + " " + exact_number(map.y[j]) + " " + exact_number(map.values[k]) + "\n";
      if (!map.dimmed.empty()) {
        *fade += exact_number(map.x[i]) + " " + exact_number(map.y[j]) + " 255 255 255 " + (map.dimmed[k] ? "170" : "0") + "\n";
      }
    }
    *cells += "\n";
    if (!fade->empty()) *fade += "\n";
  }
}

}  // namespace

void write_heat_map(const HeatMap& map, const std::filesystem::path& output_stem, const PlotOutputOptions& options) {
  check_heat_map(map);
  const std::size_t nx = map.x.size(), ny = map.y.size();
  const auto [lo, hi] = colour_range(map);
  ScratchDir data;
  std::string cells, fade;
  heat_map_cells(map, &cells, &fade);
  const std::string cells_file = data_file(data.path(), "cells.dat", cells);
  const double dx = (map.x.back() - map.x.front()) / static_cast<double>(nx - 1);
  const double dy = (map.y.back() - map.y.front()) / static_cast<double>(ny - 1);
  std::ostringstream gp;
  gp << preamble(map.title, map.x_label, map.y_label);
  gp << "set grid noytics\n"
     << "set xrange [" << exact_number(map.x.front() - 0.5 * dx) << ":" << exact_number(map.x.back() + 0.5 * dx) << "]\n"
     << "set yrange [" << exact_number(map.y.front() - 0.5 * dy) << ":" << exact_number(map.y.back() + 0.5 * dy) << "]\n"
     << "set cbrange [" << exact_number(lo) << ":" << exact_number(hi) << "]\n"
     << "set cblabel " << gnuplot_quote(map.value_label) << "\n"
     // a perceptually ordered, colour-blind-safe sequential palette (viridis-like)
     << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n";
  // contour lines: gnuplot computes them from the same grid into a table, drawn as lines
  std::vector<std::string> contour_files;
  for (std::size_t c = 0; c < map.contour_levels.size(); ++c) {
    const std::filesystem::path table = data.path() / ("contour" + std::to_string(c) + ".dat");
    gp << "set contour base\nunset surface\nset cntrparam levels discrete " << exact_number(map.contour_levels[c]) << "\n"
       << "set table " << gnuplot_quote(table.string()) << "\n"
       << "splot " << cells_file << " using 1:2:3 with lines notitle\n"
       << "unset table\nunset contour\nset surface\n";
    contour_files.push_back(gnuplot_quote(table.string()));
  }
  std::vector<std::string> items;
  items.push_back(cells_file + " using 1:2:3 with image notitle");
  if (!fade.empty()) items.push_back(data_file(data.path(), "fade.dat", fade) + " using 1:2:3:4:5:6 with rgbalpha notitle");
  for (std::size_t c = 0; c < contour_files.size(); ++c) {
    items.push_back(contour_files[c] + " using 1:2 with lines lw 2.5 dt " + std::to_string(1 + c % 4) +
                    " lc rgb '#000000' title " + gnuplot_quote(map.contour_labels[c]));
  }
  for (std::size_t m = 0; m < map.markers.size(); ++m) {
    const PlotMarker& mk = map.markers[m];
    const std::string file =
        data_file(data.path(), "marker" + std::to_string(m) + ".dat", exact_number(mk.x) + " " + exact_number(mk.y) + "\n");
    // open symbols in colours that read on both ends of the palette
    items.push_back(file + " using 1:2 with points pt " + std::to_string(m % 2 ? 6 : 4) + " ps 2.5 lw 3 lc rgb '" +
                    (m % 2 ? "#D55E00" : "#FF00FF") + "' title " + gnuplot_quote(mk.label));
  }
  gp << plot_command(items);
  run_gnuplot(gp.str(), gp.str(), output_stem, options, data);
}

void write_tornado_chart(const TornadoChart& chart, const std::filesystem::path& output_stem,
                         const PlotOutputOptions& options) {
  const std::size_t n = chart.bars.size();
  if (n == 0) {
    throw std::invalid_argument("TornadoChart '" + chart.title + "': expected at least one bar");
  }
  double x_min = chart.nominal;
  double x_max = chart.nominal;
  for (const TornadoBar& bar : chart.bars) {
    for (const double v : {bar.at_low, bar.at_high}) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("TornadoChart bar '" + bar.label + "': expected finite values");
      }
      x_min = std::min(x_min, v);
      x_max = std::max(x_max, v);
    }
  }
  for (const PlotLine& line : chart.lines) {
    x_min = std::min(x_min, line.y);
    x_max = std::max(x_max, line.y);
  }
  const double pad = x_max > x_min ? 0.05 * (x_max - x_min) : 0.5;
  const std::string y_lo = "-0.7";
  const std::string y_hi = exact_number(static_cast<double>(n) - 0.3);
  ScratchDir data;
  std::ostringstream gp;
  gp << preamble(chart.title, chart.x_label, "");
  // bar i at y = n - 1 - i: the first bar on top
  gp << "set xrange [" << exact_number(x_min - pad) << ":" << exact_number(x_max + pad) << "]\n"
     << "set yrange [" << y_lo << ":" << y_hi << "]\n"
     << "set grid noytics xtics\n"
     << "set style fill solid 0.85 border lc rgb '#333333'\n"
     << "set ytics scale 0 (";
  for (std::size_t i = 0; i < n; ++i) {
    gp << (i > 0 ? ", " : "") << gnuplot_quote(chart.bars[i].label) << " " << (n - 1 - i);
  }
  gp << ")\n";
  // rows "x y xlow xhigh ylow yhigh" for boxxyerror: nominal -> each end's value
  constexpr double kHalfHeight = 0.35;
  std::string low_rows;
  std::string high_rows;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = static_cast<double>(n - 1 - i);
    auto row = [&](double end) {
      return exact_number(0.5 * (chart.nominal + end)) + " " + exact_number(y) + " " + exact_number(std::min(chart.nominal, end)) + " " +
             exact_number(std::max(chart.nominal, end)) + " " + exact_number(y - kHalfHeight) + " " + exact_number(y + kHalfHeight) + "\n";
    };
    low_rows += row(chart.bars[i].at_low);
    high_rows += row(chart.bars[i].at_high);
  }
  std::vector<std::string> items;
  items.push_back(data_file(data.path(), "low.dat", low_rows) + " using 1:2:3:4:5:6 with boxxyerror fc rgb '" +
                  kSeriesColors[0] + "' title " + gnuplot_quote(chart.low_label));
  // the high end drawn translucent over the low end: overlapping bars stay readable
  items.push_back(data_file(data.path(), "high.dat", high_rows) + " using 1:2:3:4:5:6 with boxxyerror fc rgb '" +
                  kSeriesColors[1] + "' fs transparent solid 0.6 title " + gnuplot_quote(chart.high_label));
  for (std::size_t i = 0; i < chart.lines.size(); ++i) {
    const PlotLine& line = chart.lines[i];
    const std::string rows = exact_number(line.y) + " " + y_lo + "\n" + exact_number(line.y) + " " + y_hi + "\n";
    items.push_back(data_file(data.path(), "vline" + std::to_string(i) + ".dat", rows) + " using 1:2 with lines lw 2 dt " +
                    std::to_string(2 + i % 4) + " lc rgb '" + kLineColors[i % kLineColors.size()] + "' title " +
                    gnuplot_quote(line.label));
  }
  const std::string nominal_rows = exact_number(chart.nominal) + " " + y_lo + "\n" + exact_number(chart.nominal) + " " + y_hi + "\n";
  items.push_back(data_file(data.path(), "nominal.dat", nominal_rows) +
                  " using 1:2 with lines lw 1.5 lc rgb '#444444' title 'nominal'");
  gp << plot_command(items);
  run_gnuplot(gp.str(), gp.str(), output_stem, options, data);
}

void write_xy_plot(const XyPlot& plot, const std::filesystem::path& stem, const PlotOutputOptions& options) {
  std::ostringstream dat;
  for (const XyCurve& c : plot.curves) {
    if (c.x.size() != c.y.size()) {
      throw std::invalid_argument("XyPlot curve '" + c.title + "': expected x and y of equal length, got " +
                                  std::to_string(c.x.size()) + " and " + std::to_string(c.y.size()));
    }
    dat << "# " << c.title << "\n";
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "%.10g %.10g\n", c.x[i], c.y[i]);
      dat << buf;
    }
    dat << "\n\n";
  }
  const std::string name = stem.filename().string();
  std::filesystem::path dat_path = stem;
  dat_path += ".dat";
  // one gnuplot index per curve; dash types tell the curves apart in grey print too
  const auto body = [&](const std::string& data) {
    std::string b = preamble(plot.title, plot.x_label, plot.y_label) + "plot ";
    for (std::size_t c = 0; c < plot.curves.size(); ++c) {
      b += (c ? ", " : "") + data + " index " + std::to_string(c) + " using 1:2 with " +
           (plot.scatter ? "points pt 7 ps 1.2" : "linespoints lw 2 pt 7 ps 0.8") + " dt " + std::to_string(c % 4 + 1) +
           " lc rgb '" + kSeriesColors[c % kSeriesColors.size()] + "' title " + gnuplot_quote(plot.curves[c].title);
    }
    return b;
  };
  write_text_file_atomically(dat_path, dat.str());
  ScratchDir scratch;
  const std::string drawn = body(gnuplot_quote(std::filesystem::absolute(dat_path).string()));
  run_gnuplot(drawn, drawn, stem, options, scratch);
  // the script kept beside the figure names its files relative to its folder
  const std::string kept = body(gnuplot_quote(name + ".dat"));
  std::filesystem::path gp_path = stem;
  gp_path += ".gp";
  write_text_file_atomically(gp_path, "# generated by mrms; run in this folder: gnuplot " + name + ".gp\n" +
                                          terminal_script(kept, kept, name + ".png", name + ".svg", options));
}

}  // namespace mrms::render
