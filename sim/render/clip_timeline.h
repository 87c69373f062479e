#ifndef MRMS_SIM_RENDER_CLIP_TIMELINE_H_
#define MRMS_SIM_RENDER_CLIP_TIMELINE_H_

// Which simulation instants a clip shows: real time away from the impact and slow motion
// around it, plus the lookup of logged states for those instants. Pure logic, no GL.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mrms::render {

// Time interval in which the contact force exceeds its threshold [s].
struct ContactWindow {
  double t_begin_s{0.0};
  double t_end_s{0.0};
};

// Clip pacing. Slow motion covers [t_begin - margin, t_end + margin] of the contact.
struct ClipTimelineOptions {
  double fps{30.0};                // output frame rate [frames/s]
  double slow_motion_factor{20.0};  // video seconds per simulated second in slow motion
  double contact_margin_s{0.02};   // slow-motion margin around the contact window [s]
  std::size_t max_frames{20000};   // guard against a runaway factor or span
};

// One frame of the clip.
struct ClipFrame {
  double t_sim_s;         // simulation time shown [s]
  double playback_speed;  // simulated seconds per video second: 1 real time, 1/20 slow
  std::string label;      // "real time" or "20x slow motion", for the overlay
};

// Frames for the simulated span [t0_s, t1_s]. Outside the slow-motion window the frames
// are 1/fps apart in simulated time, inside 1/(fps * factor). Segments are laid out by
// index from their start (t0, window start, window end), so no rounding drifts: the real-
// time part before the window has ceil((ws - t0) fps) frames, the window
// ceil((we - ws) fps factor) frames, and the part after it floor((t1 - we) fps) + 1 frames,
// the last one at most 1/fps before t1. Without contact the whole span is real time.
// Throws std::invalid_argument for bad options or spans (naming the field), including more
// than max_frames frames.
std::vector<ClipFrame> make_clip_timeline(double t0_s, double t1_s,
                                          const std::optional<ContactWindow>& contact,
                                          const ClipTimelineOptions& options = {});

// A frame time placed among logged sample times: the state to show is the sample
// index_before blended towards index_after by weight_after in [0, 1].
struct LoggedSampleLookup {
  std::size_t index_before;
  std::size_t index_after;
  double weight_after;
  std::size_t nearest() const { return weight_after < 0.5 ? index_before : index_after; }
};

// For each time in t_frame_s, the bracketing samples in t_log_s (sorted, non-decreasing,
// non-empty). Times outside the log clamp to its first or last sample (weight 0).
// Interpolate positions with mj_integratePos/mj_differentiatePos, not linearly, if the
// model has quaternions (free or ball joints); nearest() avoids the question when the
// log is much finer than the frame spacing. Throws std::invalid_argument for an empty or
// unsorted log.
std::vector<LoggedSampleLookup> lookup_logged_samples(std::span<const double> t_log_s,
                                                      std::span<const double> t_frame_s);

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_CLIP_TIMELINE_H_
