// Tests sim/report/trajectory_plot.h: the limit drawn is the per-sample minimum over the
// regions that permit transient contact, and the shaded spans cover exactly the samples
// where any of them is exceeded (runs of samples, worked out by hand below).
#include "sim/report/trajectory_plot.h"

#include <gtest/gtest.h>

#include <string>

namespace mrms::report {
using render::ForceTimePlot;

namespace {

// five samples 0.1 s apart; speeds are not used by the limits, only drawn
TrajectoryCheck five_samples() {
  TrajectoryCheck c;
  c.t_s = {0.0, 0.1, 0.2, 0.3, 0.4};
  c.speed_mps = {0.2, 0.9, 1.1, 0.4, 1.3};
  return c;
}

RegionTrack track(const char* key, std::vector<double> limit, std::vector<char> violation) {
  RegionTrack r;
  r.region = &iso15066_body_region(key);
  r.limit_mps = std::move(limit);
  r.violation = std::move(violation);
  return r;
}

TEST(TrajectoryPlot, StrictestLimitOfThePermittedRegionsAndSpansOfAnyViolation) {
  TrajectoryCheck c = five_samples();
  c.regions.push_back(track("chest", {1.0, 1.0, 1.0, 1.0, 1.0}, {0, 0, 1, 0, 1}));
  c.regions.push_back(track("hand", {2.0, 0.5, 2.0, 2.0, 2.0}, {0, 1, 0, 0, 0}));
  // skull permits no transient contact: its (zero) limit is not drawn and not the minimum
  c.regions.push_back(track("skull", {0.0, 0.0, 0.0, 0.0, 0.0}, {1, 1, 1, 1, 1}));
  const ForceTimePlot p = trajectory_speed_plot(c, "tcp");
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].name, "speed of tcp");
  EXPECT_EQ(p.series[0].y, c.speed_mps);
  EXPECT_EQ(p.series[1].name, "strictest ISO/TS 15066 limit of the regions");
  EXPECT_EQ(p.series[1].y, (std::vector<double>{1.0, 0.5, 1.0, 1.0, 1.0}));
  // violations at samples 1 (hand), 2 (chest) and 4 (chest): spans [0.1, 0.2] and [0.4, 0.4]
  ASSERT_EQ(p.spans.size(), 2u);
  EXPECT_EQ(p.spans[0].x_begin, 0.1);
  EXPECT_EQ(p.spans[0].x_end, 0.2);
  EXPECT_EQ(p.spans[1].x_begin, 0.4);
  EXPECT_EQ(p.spans[1].x_end, 0.4);
  EXPECT_NE(p.title.find("(5 samples)"), std::string::npos) << p.title;
  EXPECT_NE(p.title.find("skull and face permit no transient contact"), std::string::npos) << p.title;
  EXPECT_EQ(p.x_label, "time [s]");
  EXPECT_EQ(p.y_label, "speed [m/s]");
}

TEST(TrajectoryPlot, OneRegionIsNamedAndNoViolationShadesNothing) {
  TrajectoryCheck c = five_samples();
  c.regions.push_back(track("chest", {2.0, 2.0, 2.0, 2.0, 2.0}, {0, 0, 0, 0, 0}));
  const ForceTimePlot p = trajectory_speed_plot(c, "flange");
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[1].name, "ISO/TS 15066 limit, " + std::string(iso15066_body_region("chest").name));
  EXPECT_TRUE(p.spans.empty());
  EXPECT_EQ(p.title.find("skull"), std::string::npos) << p.title;
}

TEST(TrajectoryPlot, OnlyRegionsWithoutTransientContactDrawNoLimit) {
  TrajectoryCheck c = five_samples();
  c.regions.push_back(track("face", {0.0, 0.0, 0.0, 0.0, 0.0}, {1, 1, 1, 1, 1}));
  const ForceTimePlot p = trajectory_speed_plot(c, "tcp");
  ASSERT_EQ(p.series.size(), 1u);
  // no permitted region, so nothing is shaded either: the verdict is in the text output
  EXPECT_TRUE(p.spans.empty());
}

}  // namespace
}  // namespace mrms::report
