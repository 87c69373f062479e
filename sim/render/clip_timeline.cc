#include "sim/render/clip_timeline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrms::render {

namespace {

// Relative slack when counting frames in a segment: a span that is an exact multiple of
// the spacing in decimal (0.1 s at 30 fps) is rarely one in binary, and must not gain or
// lose a frame. 1e-9 of a frame is far above double rounding (~1e-16 relative) and far
// below any meaningful time step.
constexpr double kFrameCountSlack = 1e-9;

void require_positive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(field) + ": expected a positive finite value, got " +
                                std::to_string(value));
  }
}

// Frames at t_begin + k dt for k = 0.. with t < t_end (half-open segment).
std::size_t count_half_open(double span_s, double dt_s) {
  if (span_s <= 0.0) {
    return 0;
  }
  return static_cast<std::size_t>(std::ceil(span_s / dt_s - kFrameCountSlack));
}

// Frames at t_begin + k dt for k = 0.. with t <= t_end (closed segment).
std::size_t count_closed(double span_s, double dt_s) {
  if (span_s < 0.0) {
    return 0;
  }
  return static_cast<std::size_t>(std::floor(span_s / dt_s + kFrameCountSlack)) + 1;
}

std::string slow_motion_label(double factor) {
  std::ostringstream out;
  out.precision(6);
  out << factor << "x slow motion";
  return out.str();
}

}  // namespace

std::vector<ClipFrame> make_clip_timeline(double t0_s, double t1_s,
                                          const std::optional<ContactWindow>& contact,
                                          const ClipTimelineOptions& options) {
  require_positive("ClipTimelineOptions.fps", options.fps);
  require_positive("ClipTimelineOptions.slow_motion_factor", options.slow_motion_factor);
  if (!(options.contact_margin_s >= 0.0)) {
    throw std::invalid_argument("ClipTimelineOptions.contact_margin_s: expected >= 0, got " +
                                std::to_string(options.contact_margin_s));
  }
  if (!(t1_s >= t0_s) || !std::isfinite(t0_s) || !std::isfinite(t1_s)) {
    throw std::invalid_argument("clip span: expected finite t0 <= t1, got [" + std::to_string(t0_s) +
                                ", " + std::to_string(t1_s) + "] s");
  }
  if (contact && !(contact->t_end_s >= contact->t_begin_s)) {
    throw std::invalid_argument("ContactWindow: expected t_begin_s <= t_end_s, got [" +
                                std::to_string(contact->t_begin_s) + ", " +
                                std::to_string(contact->t_end_s) + "] s");
  }

  const double dt_real_s = 1.0 / options.fps;
  const double dt_slow_s = 1.0 / (options.fps * options.slow_motion_factor);

  // slow-motion window clipped to the span; empty without contact
  double window_begin_s = t1_s;
  double window_end_s = t1_s;
  if (contact) {
    window_begin_s = std::clamp(contact->t_begin_s - options.contact_margin_s, t0_s, t1_s);
    window_end_s = std::clamp(contact->t_end_s + options.contact_margin_s, t0_s, t1_s);
  }

  const std::size_t n_before = count_half_open(window_begin_s - t0_s, dt_real_s);
  const std::size_t n_window = count_half_open(window_end_s - window_begin_s, dt_slow_s);
  const std::size_t n_after = count_closed(t1_s - window_end_s, dt_real_s);
  const std::size_t n_total = n_before + n_window + n_after;
  if (n_total > options.max_frames) {
    throw std::invalid_argument("clip timeline: " + std::to_string(n_total) +
                                " frames exceed ClipTimelineOptions.max_frames = " +
                                std::to_string(options.max_frames) +
                                "; shorten the span or lower slow_motion_factor");
  }

  std::vector<ClipFrame> frames;
  frames.reserve(n_total);
  const std::string real_label = "real time";
  const std::string slow_label = slow_motion_label(options.slow_motion_factor);
  const double slow_speed = 1.0 / options.slow_motion_factor;
  for (std::size_t k = 0; k < n_before; ++k) {
    frames.push_back({t0_s + static_cast<double>(k) * dt_real_s, 1.0, real_label});
  }
  for (std::size_t k = 0; k < n_window; ++k) {
    frames.push_back({window_begin_s + static_cast<double>(k) * dt_slow_s, slow_speed, slow_label});
  }
  for (std::size_t k = 0; k < n_after; ++k) {
    frames.push_back({window_end_s + static_cast<double>(k) * dt_real_s, 1.0, real_label});
  }
  return frames;
}

std::vector<LoggedSampleLookup> lookup_logged_samples(std::span<const double> t_log_s,
                                                      std::span<const double> t_frame_s) {
  if (t_log_s.empty()) {
    throw std::invalid_argument("lookup_logged_samples: expected logged times, got none");
  }
  for (std::size_t i = 1; i < t_log_s.size(); ++i) {
    if (!(t_log_s[i] >= t_log_s[i - 1])) {
      throw std::invalid_argument("lookup_logged_samples: logged times must be non-decreasing; t[" +
                                  std::to_string(i) + "] = " + std::to_string(t_log_s[i]) +
                                  " s < t[" + std::to_string(i - 1) + "] = " +
                                  std::to_string(t_log_s[i - 1]) + " s");
    }
  }
  const std::size_t last = t_log_s.size() - 1;
  std::vector<LoggedSampleLookup> lookups;
  lookups.reserve(t_frame_s.size());
  for (const double t_s : t_frame_s) {
    if (t_s <= t_log_s.front()) {
      lookups.push_back({0, 0, 0.0});
      continue;
    }
    if (t_s >= t_log_s.back()) {
      lookups.push_back({last, last, 0.0});
      continue;
    }
    // first sample strictly after t; its predecessor is at or before t
    const auto after = std::upper_bound(t_log_s.begin(), t_log_s.end(), t_s);
    const std::size_t i_after = static_cast<std::size_t>(after - t_log_s.begin());
    const std::size_t i_before = i_after - 1;
    const double span_s = t_log_s[i_after] - t_log_s[i_before];
    const double weight = span_s > 0.0 ? (t_s - t_log_s[i_before]) / span_s : 0.0;
    lookups.push_back({i_before, i_after, weight});
  }
  return lookups;
}

}  // namespace mrms::render
