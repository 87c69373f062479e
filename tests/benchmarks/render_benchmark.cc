// Throughput of the render layer: renders N frames of the render test scene (restoring a
// state and calling mj_forward per frame, as the collide tool does) and encodes them to
// H.264 MP4, then prints frames per second and where the time went. Not a test: no
// assertions. --layout single: one 640x480 view; composite (default): the layout of
// collide's clips, 1280x480 with a wide view, a close-up and a live line plot.
//
// usage: render_bench [--frames N] [--layout single|composite] [--output clip.mp4] [--still still.png]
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
  bool composite{true};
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
  std::string frames{"300"}, output, still, layout{"composite"};
  app.add_option("--frames", frames, "frames to render (default 300)");
  app.add_option("--layout", layout, "single (one 640x480 view) or composite (1280x480: two views and a plot)");
  app.add_option("--output", output, "keep the clip at this path (default: a temporary file)");
  app.add_option("--still", still, "also write the last frame as PNG");
  return tool.run(argc, argv, [&] {
    BenchOptions options;
    options.frames = static_cast<int>(mrms::parse_integer(frames, "--frames", 1, kMaxFrames));
    if (layout != "single" && layout != "composite")
      throw mrms::InputError("--layout: expected single or composite, got '" + layout + "'");
    options.composite = layout == "composite";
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
  using mrms::render::PixelRect;
  using mrms::render::SceneView;
  using mrms::render::TextOverlay;
  using mrms::render::VideoEncoder;
  using Clock = std::chrono::steady_clock;

  const mrms::render::ToolStatus encoder = VideoEncoder::check_encoder_available();
  if (!encoder.available) throw mrms::ExternalToolError(encoder.message);

  // the clip layout of sim/report/replay_clip.cc: wide view left, close-up and plot right
  const int width = options.composite ? 1280 : 640;
  const int height = 480;
  constexpr double kFps = 30.0;
  auto m = mrms::render::testing::load_test_scene();
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  const mrms::render::testing::DataPtr d(mj_makeData(m.get()));
  mrms::render::RenderStyle style;
  style.font_scale = options.composite ? mjFONTSCALE_100 : mjFONTSCALE_150;
  FrameRenderer renderer(m.get(), width, height, style);
  std::vector<SceneView> views(options.composite ? 2 : 1);
  views[0].rect = PixelRect{0, 0, 640, 480};
  const mrms::render::Vec3 points[] = {mrms::render::testing::kRobotBoxCenter_W_m,
                                       mrms::render::testing::kBobCenter_W_m,
                                       mrms::render::testing::kMarkerCenter_W_m};
  mrms::render::FramingOptions framing;
  framing.azimuth_deg = 110.0;
  framing.elevation_deg = -15.0;
  framing.aspect = 640.0 / 480.0;
  framing.padding_m = 0.3;
  views[0].camera = mrms::render::frame_points(points, framing);
  mrms::render::LinePlot plot;
  std::vector<mrms::render::PlotPanel> panels;
  if (options.composite) {
    views[1].rect = PixelRect{640, 0, 640, 256};
    framing.aspect = 640.0 / 256.0;
    framing.padding_m = 0.05;
    const mrms::render::Vec3 close[] = {mrms::render::testing::kMarkerCenter_W_m};
    views[1].camera = mrms::render::frame_points(close, framing);
    plot.title = "pendulum angle [deg] over t [s]";
    plot.x_range = {0.0, options.frames / kFps};
    plot.y_range = {-40.0, 40.0};
    plot.lines.push_back({"angle [deg]", {0.8f, 0.1f, 0.1f}, {}});
    panels.push_back({PixelRect{640, 256, 640, 224}, &plot});
  }

  const bool temporary = options.output.empty();
  const std::filesystem::path output =
      // per process: two runs at once (parallel ctest of two build trees) must not share it
      temporary ? std::filesystem::temp_directory_path() / ("mrms-render-bench-" + std::to_string(::getpid()) + ".mp4")
                : options.output;
  mrms::render::VideoOptions video;
  video.width_px = width;
  video.height_px = height;
  video.fps = kFps;

  mrms::render::Image frame;
  double render_s = 0.0;
  double encode_s = 0.0;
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
      for (SceneView& view : views) {
        view.overlays.resize(1);
        view.overlays[0].corner = mrms::render::OverlayCorner::kTopLeft;
        view.overlays[0].rows = {{"time", time_text}, {"speed", "real time"}, {"pendulum", angle_text}};
      }
      if (options.composite) {
        plot.lines[0].xy.push_back({t_s, d->qpos[1] * 180.0 / M_PI});
        plot.lines[0].xy = mrms::render::decimate_keeping_extremes(plot.lines[0].xy, mrms::render::kMaxPlotLinePoints);
      }

      const Clock::time_point render_start = Clock::now();
      renderer.render_composite_into(d.get(), views, panels, frame);
      const Clock::time_point encode_start = Clock::now();
      render_s += std::chrono::duration<double>(encode_start - render_start).count();
      if (i == options.frames - 1 && !options.still.empty()) {
        mrms::render::write_png(frame, options.still);
      }
      clip.write_frame(frame);
      encode_s += std::chrono::duration<double>(Clock::now() - encode_start).count();
    }
    const Clock::time_point finish_start = Clock::now();
    clip.finish();
    encode_s += std::chrono::duration<double>(Clock::now() - finish_start).count();
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("%d frames %dx%d (%s): render %.2f s (%.1f frames/s), writing to ffmpeg and its finish %.2f s, "
              "render+encode %.2f s (%.1f frames/s)\n",
              options.frames, width, height, options.composite ? "composite" : "single", render_s,
              options.frames / render_s, encode_s, total_s, options.frames / total_s);
  if (temporary) {
    std::filesystem::remove(output);
  } else {
    std::printf("clip: %s\n", output.c_str());
  }
  return 0;
}

}  // namespace
