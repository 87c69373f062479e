#pragma once
// Line and scatter plots of the workspace study drawn by gnuplot from a generated script
// (PNG via pngcairo and SVG). The script and data file are kept next to the images so a
// figure can be restyled by hand.

#include <filesystem>
#include <string>
#include <vector>

namespace mrms::workspace {

struct PlotCurve {
  std::string title;      // legend entry
  std::vector<double> x;  // same length as y
  std::vector<double> y;
};

struct XyPlot {
  std::string title;
  std::string x_label, y_label;
  std::vector<PlotCurve> curves;
  bool scatter{false};  // points only (else lines with points)
};

// Writes <stem>.dat, <stem>.gp, <stem>.png and <stem>.svg. Throws std::runtime_error if
// gnuplot fails (with its exit status).
void write_xy_plot(const XyPlot& plot, const std::filesystem::path& stem, const std::string& gnuplot = "gnuplot");

// True if `gnuplot` runs and has the pngcairo and svg terminals.
bool gnuplot_available(const std::string& gnuplot = "gnuplot");

}  // namespace mrms::workspace
