// The line plot's data helpers: decimation that keeps every extreme (a plotted peak force is
// never lowered), the sample-and-hold staircase of a sampled sensor, round axis scales, and
// the checks against MuJoCo's figure limits.
#include "sim/render/line_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrms::render {
namespace {

TEST(LinePlotTest, DecimationKeepsEveryExtremeAndTheOrder) {
  // a smooth curve with one narrow spike up and one down, 10000 points
  std::vector<PlotPoint> xy;
  for (int i = 0; i < 10000; ++i) xy.push_back({1e-4 * i, std::sin(1e-3 * i)});
  xy[7777][1] = 5.0;
  xy[1234][1] = -3.0;
  const std::vector<PlotPoint> d = decimate_keeping_extremes(xy, 1000);
  ASSERT_EQ(d.size(), 1000u);
  double max_y = -1e9, min_y = 1e9;
  for (std::size_t i = 0; i < d.size(); ++i) {
    max_y = std::max(max_y, d[i][1]);
    min_y = std::min(min_y, d[i][1]);
    if (i > 0) {
      EXPECT_GE(d[i][0], d[i - 1][0]) << i;
    }
    // every kept point is a point of the input
    const auto it = std::find(xy.begin(), xy.end(), d[i]);
    EXPECT_NE(it, xy.end()) << i;
  }
  EXPECT_EQ(max_y, 5.0);
  EXPECT_EQ(min_y, -3.0);
  // the first and last buckets keep the curve's ends in reach: x spans the input
  EXPECT_LT(d.front()[0], 0.0101);
  EXPECT_GT(d.back()[0], 0.9899);
}

TEST(LinePlotTest, ShortLinesAreLeftAsTheyAre) {
  const std::vector<PlotPoint> xy = {{0, 1}, {1, 2}, {2, 0}};
  EXPECT_EQ(decimate_keeping_extremes(xy, 4), xy);
  EXPECT_THROW(decimate_keeping_extremes(xy, 3), std::invalid_argument);
  EXPECT_THROW(decimate_keeping_extremes(xy, 0), std::invalid_argument);
}

TEST(LinePlotTest, SampleAndHoldIsAStaircaseToTheEnd) {
  const std::vector<PlotPoint> samples = {{0.0, 1.0}, {1.0, 3.0}};
  const std::vector<PlotPoint> expected = {{0.0, 1.0}, {1.0, 1.0}, {1.0, 3.0}, {2.5, 3.0}};
  EXPECT_EQ(sample_and_hold(samples, 2.5), expected);
  // an end before the last sample holds nothing beyond it
  const std::vector<PlotPoint> clipped = {{0.0, 1.0}, {1.0, 1.0}, {1.0, 3.0}, {1.0, 3.0}};
  EXPECT_EQ(sample_and_hold(samples, 0.5), clipped);
  EXPECT_TRUE(sample_and_hold({}, 1.0).empty());
}

TEST(LinePlotTest, RoundAxesAreTheSmallestRoundScaleAboveTheMaximum) {
  // worked by hand: 153 over 4 intervals needs a step >= 38.25 -> 50 -> 200; 3, 5, 6 give 300, 250, 300
  const AxisScale a = round_axis(153.0);
  EXPECT_DOUBLE_EQ(a.max_value, 200.0);
  EXPECT_EQ(a.ticks, 5);
  // 56 over 3 intervals: step >= 18.7 -> 20 -> 60 (4 and 5 give 80 and 100, 6 ties at 60)
  const AxisScale b = round_axis(56.0);
  EXPECT_DOUBLE_EQ(b.max_value, 60.0);
  EXPECT_EQ(b.ticks, 4);
  // a round maximum stays: 100 = 4 x 25 (5 x 20 ties, fewer intervals kept)
  const AxisScale c = round_axis(100.0);
  EXPECT_DOUBLE_EQ(c.max_value, 100.0);
  EXPECT_EQ(c.ticks, 5);
  for (const double v : {0.013, 0.7, 1.0, 9.99, 42.0, 121.84, 149.05, 3.3e4}) {
    const AxisScale s = round_axis(v);
    EXPECT_GE(s.max_value, v) << v;
    EXPECT_LT(s.max_value, 2.0 * v) << v;  // never more than twice the data
    EXPECT_GE(s.ticks, 4) << v;
    EXPECT_LE(s.ticks, 7) << v;
  }
  EXPECT_THROW(round_axis(0.0), std::invalid_argument);
  EXPECT_THROW(round_axis(NAN), std::invalid_argument);
}

LinePlot valid_plot() {
  LinePlot p;
  p.title = "cover force [N]";
  p.lines.push_back({"cover", {1.0f, 0.0f, 0.0f}, {{0.0, 0.0}, {1.0, 1.0}}});
  return p;
}

void expect_rejected(const LinePlot& p, const std::string& names) {
  try {
    check_line_plot(p);
    FAIL() << "accepted; expected a complaint about " << names;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
  }
}

TEST(LinePlotTest, PlotsBeyondMujocosFigureLimitsAreRefusedNamingTheField) {
  EXPECT_NO_THROW(check_line_plot(valid_plot()));
  LinePlot p = valid_plot();
  p.title = std::string(1000, 'x');
  expect_rejected(p, "title");
  p = valid_plot();
  p.y_range = {1.0, 1.0};
  expect_rejected(p, "y_range");
  p = valid_plot();
  p.x_ticks = 1;
  expect_rejected(p, "x_ticks");
  p = valid_plot();
  p.lines[0].xy.assign(kMaxPlotLinePoints + 1, {0.0, 0.0});
  expect_rejected(p, "'cover'");
  p = valid_plot();
  p.lines[0].xy[1][1] = INFINITY;
  expect_rejected(p, "finite");
  p = valid_plot();
  p.lines.resize(kMaxPlotLines + 1);
  expect_rejected(p, "lines");
}

}  // namespace
}  // namespace mrms::render
