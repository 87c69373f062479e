#pragma once
// What one frame of a replay's clip shows, besides the rendering itself: the layout of the
// composite (the wide view of the rig on the left; on the right a close-up of the contact
// above the live force trace), the close-up's camera, and the trace at an instant: the cover
// force at full rate and the 300 Hz F/T samples up to that instant, with the paper's mean as
// a line. Pure logic on a ReplayResult and the rig, no GL.

#include <optional>
#include <string>
#include <vector>

#include "sim/collide/pendulum_rig.h"
#include "sim/collide/replay.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/free_camera.h"
#include "sim/render/line_plot.h"

namespace mrms::report {

// Where the three parts of a clip's frame go.
struct ClipLayout {
  render::PixelRect wide;      // the whole rig, left half, full height
  render::PixelRect close_up;  // the contact, right half, upper part
  render::PixelRect trace;     // the force trace, right half, below the close-up
};

// The layout of a width_px x height_px frame (even sizes of at least 320 x 240): the
// halves split at width / 2, the close-up takes 8/15 of the right half's height.
ClipLayout clip_layout(int width_px, int height_px);

// Camera of the close-up: across the direction of motion as the wide view (the robot strikes
// from the left), level with it, framed at the contact posture on the striking sphere, the
// cover's surface and the plate's back face along the line of the strike, so that a cover
// compression of 1 mm is several pixels (the plate's and cover's edges run out of the view
// above and below). Throws InputError if the rig has no geom named impactor or cover.
render::FreeCamera close_up_camera(const collide::Rig& rig, const collide::ReplayResult& r, double aspect);

// The paper's force for the row, drawn as a line in the trace; absent when none is known.
struct PaperForce {
  double mean_N{0.0};
  double sd_N{0.0};
};

// The force trace of a replay over the slow-motion window [t_begin_s, t_end_s] (time axis in
// ms from first contact; force axis from 0 to a round value above the largest of the peaks
// and the paper's mean + sd, fixed for the whole clip so that nothing jumps).
class ForceTrace {
 public:
  ForceTrace(const collide::ReplayResult& r, const std::optional<PaperForce>& paper, double t_begin_s,
             double t_end_s);

  // The plot at simulation time t_s: the lines up to t_s (nothing of them before the window).
  // Reuses plot's storage.
  void plot_at(double t_s, render::LinePlot& plot) const;

 private:
  double t_contact_s_;
  std::vector<render::PlotPoint> cover_ms_N_;   // decimated full-rate cover force
  std::vector<render::PlotPoint> sensor_ms_N_;  // 300 Hz samples as a staircase
  std::optional<PaperForce> paper_;
  render::LinePlot axes_;  // title, ranges, ticks, the paper's line
};

// The text boxes of the views at simulation time t_s: the wide view's live values and which
// run it is; the close-up's compression and force.
struct ClipCaption {
  std::string scenario;  // "scenario I"
  std::string posture;   // "q_min"
  std::string speed;     // "300 mm/s"
};
std::vector<render::TextOverlay> wide_view_overlays(const collide::ReplayResult& r, const ClipCaption& caption,
                                                    double t_s, const std::string& playback);
std::vector<render::TextOverlay> close_up_overlays(const collide::ReplayResult& r, double t_s);

}  // namespace mrms::report
