#pragma once
// The clip of an executed motion (motion_execution.h): its logged states rendered off-screen
// (OSMesa, sim/render/frame_renderer.h) to an H.264 MP4 (sim/render/video_encoder.h) played
// slower than real time, each frame overlaid with the time, the strategy and the first point
// of interest's executed speed against its ISO/TS 15066 limit and the region it is set by;
// and a PNG still at the executed motion's tightest margin.

#include <filesystem>
#include <string>

#include "sim/motion/motion_execution.h"
#include "sim/motion/motion_planner.h"
#include "sim/render/free_camera.h"

namespace mrms::motion {

struct MotionClipOptions {
  int width_px{640};          // even, at most the scene's off-screen buffer (1280 x 960)
  int height_px{480};
  double fps{30.0};           // [frames/s]
  double slow_motion{2.0};    // video seconds per simulated second (a 1 s motion plays 2 s)
  int crf{20};                // x264 quality
};

struct MotionClipStats {
  int frames{0};
  double t_still_s{0.0};
  render::FreeCamera camera;
};

// Renders the clip to mp4 and the still to still_png (both staged, renamed into place when
// complete). Throws std::runtime_error if rendering or ffmpeg fails.
MotionClipStats render_motion_clip(const MotionPlan& plan, const StrategyPlan& sp, const ExecutionResult& executed,
                                   const std::filesystem::path& mp4, const std::filesystem::path& still_png,
                                   const MotionClipOptions& options = {});

}  // namespace mrms::motion
