#pragma once
// A replay as a clip: the logged states of a ReplayResult rendered off-screen (OSMesa) to an
// H.264 MP4 with the approach in real time and the impact in slow motion. Each frame is a
// composite (clip_frame.h): the whole rig on the left, a close-up of the contact on the
// right above the live force trace, with the time, playback speed, TCP speed and forces as
// text; plus a PNG still of the same composite at the peak force. The clips of a run are
// made side by side, one OSMesa context per worker (render_replay_clips).
//
// Frames come from ReplayResult::states (qpos/qvel restored, mj_forward). The replay logs a
// state every sim.state_log_interval_s (0.5 ms) and at every step while the impactor is
// within 1 mm of the cover, so 20x slow motion at 30 fps (1.67 ms between frames) never
// repeats a state; finer frame spacings interpolate qpos/qvel linearly between samples
// (valid for the rig, which has only hinge joints).

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/collide/rig.h"
#include "sim/collide/replay.h"
#include "sim/render/clip_timeline.h"
#include "sim/render/free_camera.h"
#include "sim/report/clip_frame.h"

namespace mrms::report {

struct ClipOptions {
  int width_px{1280};              // the composite frame: even, 320..3840
  int height_px{480};              // even, 240..2160
  double fps{30.0};                // [frames/s]
  double slow_motion_factor{20.0};  // video seconds per simulated second around the contact
  double contact_margin_s{0.04};   // slow motion starts/ends this long before/after contact [s]
  int crf{20};                     // x264 quality (0 lossless .. 51 worst)
};

// Throws InputError naming the option (--clip-size, --fps, --slow-motion) for bad values.
void check_clip_options(const ClipOptions& o);

// First to last full-rate step with a positive cover force; nullopt without contact.
std::optional<render::ContactWindow> contact_window(const collide::ReplayResult& r);

// The frames of the clip of r: the simulated span of its state log, slow motion around
// contact_window(r). Tests use it to know the expected frame count.
std::vector<render::ClipFrame> replay_timeline(const collide::ReplayResult& r, const ClipOptions& o);

// Camera of the wide view (clip_layout's wide rect, of the given aspect): looking
// horizontally across the direction of motion (the robot moves to the right in the image),
// slightly from above, fitted to the robot's bodies at the contact posture, the robot base,
// the pendulum (pivot to plate) and the contact point.
render::FreeCamera replay_camera(const collide::Rig& rig, const collide::ReplayResult& r, double aspect);

// One clip to make: r replayed on rig (the rig r was simulated on), written to mp4 with its
// peak-force still to still_png (both staged and renamed into place).
struct ClipJob {
  const collide::Rig* rig{nullptr};
  const collide::ReplayResult* run{nullptr};
  ClipCaption caption;
  std::optional<PaperForce> paper;  // the row's measured force, a line in the trace
  std::filesystem::path mp4, still_png;
};

struct ClipStats {
  int frames{0};
  double t_still_s{0.0};     // simulation time shown in the still [s]
  double wall_s{0.0};        // this clip's wall time: look-ups, rendering, overlays, encoding [s]
  render::FreeCamera wide_camera, close_up_camera;
};

// Makes every job's clip and still, on up to `threads` workers (parallel_for: each worker
// takes the next clip when it is free, with its own OSMesa context kept for all its clips;
// the first error is rethrown after every worker stopped); stats in job order. A clip's bytes do not depend on the
// thread count or on which worker made it (tested). Throws ExternalToolError if ffmpeg fails.
std::vector<ClipStats> render_replay_clips(std::span<const ClipJob> jobs, const ClipOptions& o, int threads);

}  // namespace mrms::report
