#include "sim/render/clip_timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mrms::render {
namespace {

// times are sums of a start and k * dt with k < 1e4: a few ulps of 1 s
constexpr double kTimeTolerance_s = 1e-12;

TEST(ClipTimelineTest, RealTimeAroundSlowMotionAtTheContact) {
  ClipTimelineOptions options;
  options.fps = 30.0;
  options.slow_motion_factor = 20.0;
  options.contact_margin_s = 0.02;
  const ContactWindow contact{0.50, 0.51};
  const std::vector<ClipFrame> frames = make_clip_timeline(0.0, 1.0, contact, options);

  // slow window [0.48, 0.53]: before it ceil(0.48 * 30) = 15 frames, inside it
  // 0.05 s * 600 frames/s = 30 frames, after it floor(0.47 * 30) + 1 = 15 frames
  ASSERT_EQ(frames.size(), 15u + 30u + 15u);
  for (std::size_t k = 0; k < 15; ++k) {
    EXPECT_NEAR(frames[k].t_sim_s, k / 30.0, kTimeTolerance_s);
    EXPECT_EQ(frames[k].playback_speed, 1.0);
    EXPECT_EQ(frames[k].label, "real time");
  }
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_NEAR(frames[15 + k].t_sim_s, 0.48 + k / 600.0, kTimeTolerance_s);
    EXPECT_DOUBLE_EQ(frames[15 + k].playback_speed, 1.0 / 20.0);
    EXPECT_EQ(frames[15 + k].label, "20x slow motion");
  }
  for (std::size_t k = 0; k < 15; ++k) {
    EXPECT_NEAR(frames[45 + k].t_sim_s, 0.53 + k / 30.0, kTimeTolerance_s);
    EXPECT_EQ(frames[45 + k].playback_speed, 1.0);
  }
  for (std::size_t k = 1; k < frames.size(); ++k) {
    EXPECT_GT(frames[k].t_sim_s, frames[k - 1].t_sim_s);
  }
  EXPECT_LE(frames.back().t_sim_s, 1.0 + kTimeTolerance_s);
}

TEST(ClipTimelineTest, NoContactIsAllRealTime) {
  const std::vector<ClipFrame> frames = make_clip_timeline(0.2, 1.2, std::nullopt);
  // closed span of 1 s at 30 fps: frames at 0.2 + k/30, k = 0..30
  ASSERT_EQ(frames.size(), 31u);
  EXPECT_NEAR(frames.front().t_sim_s, 0.2, kTimeTolerance_s);
  EXPECT_NEAR(frames.back().t_sim_s, 1.2, kTimeTolerance_s);
  for (const ClipFrame& frame : frames) {
    EXPECT_EQ(frame.playback_speed, 1.0);
  }
}

TEST(ClipTimelineTest, SlowWindowIsClippedToTheSpan) {
  ClipTimelineOptions options;
  options.fps = 25.0;
  options.slow_motion_factor = 10.0;
  options.contact_margin_s = 0.05;
  // contact starts right at t0: the window [-0.05, 0.07] is clipped to [0, 0.07]
  const std::vector<ClipFrame> frames = make_clip_timeline(0.0, 0.5, ContactWindow{0.0, 0.02}, options);
  // 0.07 s * 250 frames/s = 17.5 -> 18 slow frames, then floor(0.43 * 25) + 1 = 11
  ASSERT_EQ(frames.size(), 18u + 11u);
  EXPECT_NEAR(frames[0].t_sim_s, 0.0, kTimeTolerance_s);
  EXPECT_DOUBLE_EQ(frames[0].playback_speed, 0.1);
  EXPECT_NEAR(frames[18].t_sim_s, 0.07, kTimeTolerance_s);
  EXPECT_EQ(frames[18].playback_speed, 1.0);
}

TEST(ClipTimelineTest, ClipDurationFollowsFromTheFrameCount) {
  // at fps playback, n frames last n / fps seconds of video: real-time parts keep their
  // length, the slow window is stretched by the factor
  ClipTimelineOptions options;
  const std::vector<ClipFrame> frames = make_clip_timeline(0.0, 2.0, ContactWindow{1.0, 1.06}, options);
  const double slow_s = 0.06 + 2 * options.contact_margin_s;
  const double expected_video_s = (2.0 - slow_s) + slow_s * options.slow_motion_factor;
  // each segment rounds to whole frames, one frame at most per segment boundary
  EXPECT_NEAR(frames.size() / options.fps, expected_video_s, 3.0 / options.fps);
}

TEST(ClipTimelineTest, RejectsBadInputNamingTheField) {
  ClipTimelineOptions options;
  options.fps = 0.0;
  try {
    make_clip_timeline(0.0, 1.0, std::nullopt, options);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fps"), std::string::npos);
  }
  EXPECT_THROW(make_clip_timeline(1.0, 0.0, std::nullopt), std::invalid_argument);
  EXPECT_THROW(make_clip_timeline(0.0, 1.0, ContactWindow{0.6, 0.5}), std::invalid_argument);
  options = {};
  options.slow_motion_factor = 1e6;  // 0.04 s window at 3e7 frames/s
  EXPECT_THROW(make_clip_timeline(0.0, 1.0, ContactWindow{0.5, 0.5}, options), std::invalid_argument);
}

TEST(ClipTimelineTest, BracketsInterpolatesAndClamps) {
  const std::vector<double> t_log = {0.0, 0.001, 0.002, 0.004};
  const std::vector<double> t_frames = {-1.0, 0.0, 0.0005, 0.00175, 0.003, 0.004, 5.0};
  const std::vector<LoggedSampleLookup> lookups = lookup_logged_samples(t_log, t_frames);
  ASSERT_EQ(lookups.size(), t_frames.size());
  // before the log: first sample
  EXPECT_EQ(lookups[0].index_before, 0u);
  EXPECT_EQ(lookups[0].weight_after, 0.0);
  EXPECT_EQ(lookups[1].nearest(), 0u);
  // half-way between samples 0 and 1
  EXPECT_EQ(lookups[2].index_before, 0u);
  EXPECT_EQ(lookups[2].index_after, 1u);
  EXPECT_NEAR(lookups[2].weight_after, 0.5, 1e-12);
  // 3/4 of the way from sample 1 to sample 2: nearest is 2
  EXPECT_EQ(lookups[3].index_before, 1u);
  EXPECT_NEAR(lookups[3].weight_after, 0.75, 1e-12);
  EXPECT_EQ(lookups[3].nearest(), 2u);
  // uneven spacing: 0.003 is half-way in [0.002, 0.004]
  EXPECT_EQ(lookups[4].index_before, 2u);
  EXPECT_EQ(lookups[4].index_after, 3u);
  EXPECT_NEAR(lookups[4].weight_after, 0.5, 1e-12);
  // at and after the end: last sample
  EXPECT_EQ(lookups[5].nearest(), 3u);
  EXPECT_EQ(lookups[6].index_before, 3u);
  EXPECT_EQ(lookups[6].weight_after, 0.0);
}

TEST(ClipTimelineTest, RejectsEmptyOrUnsortedLogs) {
  const std::vector<double> t_frames = {0.0};
  EXPECT_THROW(lookup_logged_samples({}, t_frames), std::invalid_argument);
  const std::vector<double> unsorted = {0.0, 0.2, 0.1};
  EXPECT_THROW(lookup_logged_samples(unsorted, t_frames), std::invalid_argument);
}

}  // namespace
}  // namespace mrms::render
