#include "sim/render/video_encoder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "sim/render/subprocess.h"
#include "tests/sim/render/test_support.h"

namespace mrms::render {
namespace {

using testing::make_test_pattern;
using testing::ScratchDirectory;

// Lists the files in dir (to check that nothing partial is left behind).
int count_entries(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++n;
  }
  return n;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VideoEncoderTest, ReportsEncoderAvailability) {
  const ToolStatus present = VideoEncoder::check_encoder_available();
  EXPECT_TRUE(present.available) << present.message;
  EXPECT_NE(present.message.find("libx264"), std::string::npos) << present.message;

  const ToolStatus missing = VideoEncoder::check_encoder_available("mrms-no-such-ffmpeg");
  EXPECT_FALSE(missing.available);
  EXPECT_NE(missing.message.find("mrms-no-such-ffmpeg"), std::string::npos) << missing.message;
}

TEST(VideoEncoderTest, WrittenClipDecodesWithExpectedStream) {
  const ScratchDirectory dir("video");
  const std::filesystem::path clip = dir.path() / "clip.mp4";
  VideoOptions options;
  options.width_px = 320;
  options.height_px = 240;
  options.fps = 30.0;
  constexpr int kFrames = 45;
  {
    VideoEncoder encoder(clip, options);
    for (int i = 0; i < kFrames; ++i) {
      encoder.write_frame(make_test_pattern(options.width_px, options.height_px, i));
    }
    // nothing at the final path until finish()
    EXPECT_FALSE(std::filesystem::exists(clip));
    encoder.finish();
    EXPECT_EQ(encoder.frames_written(), kFrames);
  }
  ASSERT_TRUE(std::filesystem::exists(clip));
  EXPECT_EQ(count_entries(dir.path()), 1);  // the temporary file was renamed, not copied

  // independent route: ffprobe decodes every frame
  const ProcessExit probe = run_process({"ffprobe", "-v", "error", "-select_streams", "v:0",
                                         "-count_frames", "-show_streams", "-of", "json", clip.string()});
  ASSERT_TRUE(probe.succeeded()) << probe.describe() << ": " << probe.stderr_text;
  const nlohmann::json streams = nlohmann::json::parse(probe.stdout_text).at("streams");
  ASSERT_EQ(streams.size(), 1u);
  const nlohmann::json& video = streams[0];
  EXPECT_EQ(video.at("codec_name"), "h264");
  EXPECT_EQ(video.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(video.at("width"), options.width_px);
  EXPECT_EQ(video.at("height"), options.height_px);
  EXPECT_EQ(std::stoi(video.at("nb_read_frames").get<std::string>()), kFrames);
  EXPECT_EQ(video.at("r_frame_rate"), "30/1");
  // 45 frames at 30 fps last 1.5 s; the container rounds to its time base (far below a frame)
  EXPECT_NEAR(std::stod(video.at("duration").get<std::string>()), kFrames / options.fps,
              0.5 / options.fps);
}

TEST(VideoEncoderTest, RejectsOddSizesNamingTheValue) {
  const ScratchDirectory dir("video-odd");
  VideoOptions options;
  options.width_px = 640;
  options.height_px = 479;
  try {
    VideoEncoder encoder(dir.path() / "odd.mp4", options);
    FAIL() << "odd height accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("479"), std::string::npos) << error.what();
  }
  EXPECT_EQ(count_entries(dir.path()), 0);
}

TEST(VideoEncoderTest, RejectsFramesOfTheWrongSize) {
  const ScratchDirectory dir("video-size");
  VideoOptions options;
  options.width_px = 64;
  options.height_px = 48;
  VideoEncoder encoder(dir.path() / "size.mp4", options);
  EXPECT_THROW(encoder.write_frame(make_test_pattern(66, 48, 0)), std::invalid_argument);
}

TEST(VideoEncoderTest, AbandonedClipLeavesAnExistingFileUntouched) {
  const ScratchDirectory dir("video-abandon");
  const std::filesystem::path clip = dir.path() / "clip.mp4";
  { std::ofstream(clip) << "previous result"; }
  {
    VideoOptions options;
    options.width_px = 64;
    options.height_px = 48;
    VideoEncoder encoder(clip, options);
    encoder.write_frame(make_test_pattern(64, 48, 0));
    // destroyed without finish(), as when the simulation throws half-way
  }
  EXPECT_EQ(read_file(clip), "previous result");
  EXPECT_EQ(count_entries(dir.path()), 1);
}

TEST(VideoEncoderTest, DeadEncoderIsReportedNotFatal) {
  // `false` exits at once without reading: the frame (larger than a pipe buffer) hits a
  // broken pipe, which must surface as an exception, not as a SIGPIPE killing the test
  const ScratchDirectory dir("video-dead");
  VideoOptions options;
  options.width_px = 640;
  options.height_px = 480;
  options.ffmpeg = "false";
  VideoEncoder encoder(dir.path() / "dead.mp4", options);
  try {
    encoder.write_frame(make_test_pattern(640, 480, 0));
    encoder.finish();
    FAIL() << "a failing encoder went unnoticed";
  } catch (const std::runtime_error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("exit status 1"), std::string::npos) << what;
  }
  EXPECT_EQ(count_entries(dir.path()), 0);
}

TEST(VideoEncoderTest, FinishWithoutFramesFails) {
  const ScratchDirectory dir("video-empty");
  VideoOptions options;
  options.width_px = 64;
  options.height_px = 48;
  VideoEncoder encoder(dir.path() / "empty.mp4", options);
  EXPECT_THROW(encoder.finish(), std::runtime_error);
  EXPECT_EQ(count_entries(dir.path()), 0);
}

}  // namespace
}  // namespace mrms::render
