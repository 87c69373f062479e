#include "sim/render/line_plot.h"

#include <mujoco/mjvisualize.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrms::render {

static_assert(kMaxPlotLines == mjMAXLINE, "MuJoCo's mjMAXLINE changed");
static_assert(kMaxPlotLinePoints == mjMAXLINEPNT, "MuJoCo's mjMAXLINEPNT changed");

namespace {

// sizes of mjvFigure's text fields, terminating zero included
constexpr std::size_t kTitleBytes = sizeof(mjvFigure::title);
constexpr std::size_t kLabelBytes = sizeof(mjvFigure::xlabel);
constexpr std::size_t kFormatBytes = sizeof(mjvFigure::xformat);
constexpr std::size_t kLineNameBytes = sizeof(mjvFigure::linename[0]);
constexpr int kMaxTicks = 20;

void check_text(const std::string& text, std::size_t bytes, const std::string& field) {
  if (text.size() >= bytes) {
    throw std::invalid_argument("LinePlot." + field + ": expected at most " + std::to_string(bytes - 1) +
                                " bytes, got " + std::to_string(text.size()));
  }
}

void check_range(const std::array<double, 2>& range, const std::string& field) {
  if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1])) {
    throw std::invalid_argument("LinePlot." + field + ": expected finite min < max, got [" +
                                std::to_string(range[0]) + ", " + std::to_string(range[1]) + "]");
  }
}

void check_ticks(int ticks, const std::string& field) {
  if (ticks < 2 || ticks > kMaxTicks) {
    throw std::invalid_argument("LinePlot." + field + ": expected 2.." + std::to_string(kMaxTicks) + ", got " +
                                std::to_string(ticks));
  }
}

}  // namespace

void check_line_plot(const LinePlot& plot) {
  check_text(plot.title, kTitleBytes, "title");
  check_text(plot.x_label, kLabelBytes, "x_label");
  check_text(plot.x_format, kFormatBytes, "x_format");
  check_text(plot.y_format, kFormatBytes, "y_format");
  check_range(plot.x_range, "x_range");
  check_range(plot.y_range, "y_range");
  check_ticks(plot.x_ticks, "x_ticks");
  check_ticks(plot.y_ticks, "y_ticks");
  if (plot.lines.size() > kMaxPlotLines) {
    throw std::invalid_argument("LinePlot.lines: expected at most " + std::to_string(kMaxPlotLines) + " lines, got " +
                                std::to_string(plot.lines.size()));
  }
  for (std::size_t i = 0; i < plot.lines.size(); ++i) {
    const LinePlotLine& line = plot.lines[i];
    const std::string field = "LinePlot.lines[" + std::to_string(i) + "] '" + line.name + "'";
    check_text(line.name, kLineNameBytes, "lines[" + std::to_string(i) + "].name");
    if (line.xy.size() > kMaxPlotLinePoints) {
      throw std::invalid_argument(field + ": expected at most " + std::to_string(kMaxPlotLinePoints) +
                                  " points (decimate_keeping_extremes), got " + std::to_string(line.xy.size()));
    }
    for (const PlotPoint& p : line.xy) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
        throw std::invalid_argument(field + ": expected finite points");
      }
    }
  }
}

std::vector<PlotPoint> decimate_keeping_extremes(std::span<const PlotPoint> xy, std::size_t max_points) {
  if (max_points < 2 || max_points % 2 != 0) {
    throw std::invalid_argument("decimate_keeping_extremes: expected an even max_points >= 2, got " +
                                std::to_string(max_points));
  }
  if (xy.size() <= max_points) {
    return {xy.begin(), xy.end()};
  }
  const std::size_t buckets = max_points / 2;
  std::vector<PlotPoint> out;
  out.reserve(max_points);
  for (std::size_t b = 0; b < buckets; ++b) {
    // bucket b holds points [begin, end): sizes differ by at most one
    const std::size_t begin = b * xy.size() / buckets;
    const std::size_t end = (b + 1) * xy.size() / buckets;
    std::size_t low = begin;
    std::size_t high = begin;
    for (std::size_t i = begin; i < end; ++i) {
      if (xy[i][1] < xy[low][1]) low = i;
      if (xy[i][1] > xy[high][1]) high = i;
    }
    out.push_back(xy[std::min(low, high)]);
    out.push_back(xy[std::max(low, high)]);
  }
  return out;
}

std::vector<PlotPoint> sample_and_hold(std::span<const PlotPoint> samples, double x_end) {
  std::vector<PlotPoint> out;
  out.reserve(2 * samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double x_next = i + 1 < samples.size() ? samples[i + 1][0] : std::max(x_end, samples[i][0]);
    out.push_back(samples[i]);
    out.push_back({x_next, samples[i][1]});
  }
  return out;
}

AxisScale round_axis(double value_max) {
  if (!(value_max > 0.0) || !std::isfinite(value_max)) {
    throw std::invalid_argument("round_axis: expected a positive finite maximum, got " + std::to_string(value_max));
  }
  AxisScale best{0.0, 0};
  for (int intervals = 3; intervals <= 6; ++intervals) {
    const double raw_step = value_max / intervals;
    const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
    for (const double factor : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      // relative slack: a maximum that is already round in decimal keeps its value
      const double step = factor * decade;
      if (step * (1.0 + 1e-12) >= raw_step) {
        if (best.ticks == 0 || step * intervals < best.max_value * (1.0 - 1e-12)) best = {step * intervals, intervals + 1};
        break;
      }
    }
  }
  return best;
}

}  // namespace mrms::render
