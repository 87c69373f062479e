#pragma once
// A replay as a clip: the logged states of a ReplayResult rendered off-screen (OSMesa) to an
// H.264 MP4 with the approach in real time and the impact in slow motion, overlaid with
// time, playback speed, TCP speed and the live contact force; plus a PNG still at the peak.
//
// Frames come from ReplayResult::states (qpos/qvel restored, mj_forward). The replay logs a
// state every sim.state_log_interval_s (0.5 ms) and at every step while the impactor is
// within 1 mm of the cover, so 20x slow motion at 30 fps (1.67 ms between frames) never
// repeats a state; finer frame spacings interpolate qpos/qvel linearly between samples
// (valid for the rig, which has only hinge joints).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/collide/rig.h"
#include "sim/collide/replay.h"
#include "sim/render/clip_timeline.h"
#include "sim/render/free_camera.h"

namespace mrms::report {

struct ClipOptions {
  int width_px{640};               // even; at most the rig's offscreen buffer (1280 x 960)
  int height_px{480};              // even
  double fps{30.0};                // [frames/s]
  double slow_motion_factor{20.0};  // video seconds per simulated second around the contact
  double contact_margin_s{0.04};   // slow motion starts/ends this long before/after contact [s]
  int crf{20};                     // x264 quality (0 lossless .. 51 worst)
};

// Throws InputError naming the option (--clip-size, --fps, --slow-motion) for bad values.
void check_clip_options(const ClipOptions& o);

// What the overlay says about the run besides the live values.
struct ClipCaption {
  std::string scenario;  // "scenario I"
  std::string posture;   // "q_min"
  std::string speed;     // "300 mm/s"
};

// First to last full-rate step with a positive cover force; nullopt without contact.
std::optional<render::ContactWindow> contact_window(const collide::ReplayResult& r);

// The frames of the clip of r: the simulated span of its state log, slow motion around
// contact_window(r). Tests use it to know the expected frame count.
std::vector<render::ClipFrame> replay_timeline(const collide::ReplayResult& r, const ClipOptions& o);

// Camera looking horizontally across the direction of motion (the robot moves to the right
// in the image), slightly from above, fitted to the robot's bodies at the contact posture,
// the robot base, the pendulum (pivot to plate) and the contact point.
render::FreeCamera replay_camera(const collide::Rig& rig, const collide::ReplayResult& r, const ClipOptions& o);

struct ClipStats {
  int frames{0};
  double t_still_s{0.0};     // simulation time shown in the still [s]
  double wall_s{0.0};        // render + encode, including context creation [s]
  render::FreeCamera camera;
};

// Renders r (replayed on rig, which must be the rig r was simulated on) to mp4 and the
// peak-force still to still_png. Both are staged and renamed into place. Throws
// std::runtime_error if rendering or ffmpeg fails.
ClipStats render_replay_clip(const collide::Rig& rig, const collide::ReplayResult& r, const ClipCaption& caption,
                             const std::filesystem::path& mp4, const std::filesystem::path& still_png,
                             const ClipOptions& o);

}  // namespace mrms::report
