// Throughput of the render layer: renders N frames of the render test scene at 640x480
// (restoring a state and calling mj_forward per frame, as the collide tool does) and
// encodes them to H.264 MP4, then prints frames per second. Not a test: no assertions.
//
// usage: render_bench [--frames N] [--output clip.mp4] [--still still.png]
// Exit status and --version as every tool (sim/tools/tool_main.h).

#include <CLI/CLI.hpp>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "sim/render/frame_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/render/video_encoder.h"
#include "sim/tools/tool_main.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "tests/sim/render/test_support.h"

namespace {

struct BenchOptions {
  int frames{300};
  std::filesystem::path output;  // empty: a temporary file, removed afterwards
  std::filesystem::path still;   // empty: no still
};

// 100000 frames is ~40 min of rendering at ~46 frames/s: beyond, it is a typo
constexpr long long kMaxFrames = 100000;

int run(const BenchOptions& options);

}  // namespace

int main(int argc, char** argv) {
  mrms::tools::ToolMain tool("render_bench", "render_bench: render and encode a test scene, print frames per second");
  CLI::App& app = tool.app();
  std::string frames{"300"}, output, still;
  app.add_option("--frames", frames, "frames to render (default 300)");
  app.add_option("--output", output, "keep the clip at this path (default: a temporary file)");
  app.add_option("--still", still, "also write the first frame as PNG");
  return tool.run(argc, argv, [&] {
    BenchOptions options;
    options.frames = static_cast<int>(mrms::parse_integer(frames, "--frames", 1, kMaxFrames));
    options.output = output;
    options.still = still;
    // refuse a missing folder before rendering anything
    for (const auto& [flag, path] : {std::pair{"--output", options.output}, std::pair{"--still", options.still}}) {
      const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
      if (!path.empty() && !std::filesystem::is_directory(dir))
        throw mrms::OutputError(std::string(flag) + ": folder '" + dir.string() + "' does not exist");
    }
    return run(options);
  });
}

namespace {

int run(const BenchOptions& options) {
  using mrms::render::FrameRenderer;
  using mrms::render::TextOverlay;
  using mrms::render::VideoEncoder;
  using Clock = std::chrono::steady_clock;

  const mrms::render::ToolStatus encoder = VideoEncoder::check_encoder_available();
  if (!encoder.available) throw mrms::ExternalToolError(encoder.message);

  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  constexpr double kFps = 30.0;
  const auto m = mrms::render::testing::load_test_scene();
  const mrms::render::testing::DataPtr d(mj_makeData(m.get()));
  FrameRenderer renderer(m.get(), kWidth, kHeight);
  const mrms::render::Vec3 points[] = {mrms::render::testing::kRobotBoxCenter_W_m,
                                       mrms::render::testing::kBobCenter_W_m,
                                       mrms::render::testing::kMarkerCenter_W_m};
  mrms::render::FramingOptions framing;
  framing.azimuth_deg = 110.0;
  framing.elevation_deg = -15.0;
  framing.aspect = static_cast<double>(kWidth) / kHeight;
  framing.padding_m = 0.3;
  const mrms::render::FreeCamera camera = mrms::render::frame_points(points, framing);

  const bool temporary = options.output.empty();
  const std::filesystem::path output =
      // per process: two runs at once (parallel ctest of two build trees) must not share it
      temporary ? std::filesystem::temp_directory_path() / ("mrms-render-bench-" + std::to_string(::getpid()) + ".mp4")
                : options.output;
  mrms::render::VideoOptions video;
  video.width_px = kWidth;
  video.height_px = kHeight;
  video.fps = kFps;

  mrms::render::Image frame;
  std::vector<TextOverlay> overlays(1);
  overlays[0].corner = mrms::render::OverlayCorner::kTopLeft;
  double render_s = 0.0;
  const Clock::time_point start = Clock::now();
  {
    VideoEncoder clip(output, video);
    for (int i = 0; i < options.frames; ++i) {
      // a kinematic replay: the robot slides in, the pendulum swings
      const double t_s = i / kFps;
      d->qpos[0] = 0.15 * std::sin(0.8 * t_s);
      d->qpos[1] = 0.5 * std::sin(2.5 * t_s);
      mj_forward(m.get(), d.get());
      char time_text[32];
      char angle_text[32];
      std::snprintf(time_text, sizeof(time_text), "%.3f s", t_s);
      std::snprintf(angle_text, sizeof(angle_text), "%.1f deg", d->qpos[1] * 180.0 / M_PI);
      overlays[0].rows = {{"time", time_text}, {"speed", "real time"}, {"pendulum", angle_text}};

      const Clock::time_point render_start = Clock::now();
      renderer.render_into(d.get(), camera, overlays, frame);
      render_s += std::chrono::duration<double>(Clock::now() - render_start).count();
      if (i == 0 && !options.still.empty()) {
        mrms::render::write_png(frame, options.still);
      }
      clip.write_frame(frame);
    }
    clip.finish();
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("%d frames %dx%d: render %.2f s (%.1f frames/s), render+encode %.2f s (%.1f frames/s)\n",
              options.frames, kWidth, kHeight, render_s, options.frames / render_s, total_s,
              options.frames / total_s);
  if (temporary) {
    std::filesystem::remove(output);
  } else {
    std::printf("clip: %s\n", output.c_str());
  }
  return 0;
}

}  // namespace
