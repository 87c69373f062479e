#include "sim/report/replay_clip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sim/render/frame_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/render/video_encoder.h"
#include "src/common/errors.h"

namespace mrms::report {
namespace {

using collide::ReplayResult;
using collide::Rig;

// The rig's offscreen buffer (pendulum_rig.cc: <global offwidth="1280" offheight="960">).
constexpr int kMaxWidthPx = 1280;
constexpr int kMaxHeightPx = 960;
// seen from the side, 15 deg from above, turned 20 deg towards the robot's front so the
// arm's depth reads; the motion still runs left to right
constexpr double kElevationDeg = -15.0;
constexpr double kAzimuthTurnDeg = -20.0;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::string fmt(const char* format, double x) {
  char b[64];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

bool only_hinge_or_slide(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) return false;
  return true;
}

// Restores the logged state at lookup l (linear blend: hinge/slide joints only).
void restore_state(const mjModel* m, mjData* d, const ReplayResult& r, const render::LoggedSampleLookup& l,
                   bool blend) {
  const auto& a = r.states[l.index_before];
  const auto& b = r.states[l.index_after];
  const double w = blend ? l.weight_after : (l.nearest() == l.index_after ? 1.0 : 0.0);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = (1.0 - w) * a.qpos[i] + w * b.qpos[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = (1.0 - w) * a.qvel[i] + w * b.qvel[i];
  d->time = (1.0 - w) * a.t_s + w * b.t_s;
  mj_forward(m, d);
}

// Live readouts at a frame time: full-rate values from the series (nearest step), the
// 300 Hz sensor as the last sample at or before t (what a logging display would show).
struct Readout {
  double v_point_mps{0.0}, cover_force_N{0.0};
  std::optional<double> sensor_300hz_N;
};
Readout readout_at(const ReplayResult& r, double t_s) {
  Readout o;
  if (!r.series.empty()) {
    const auto it = std::lower_bound(r.series.begin(), r.series.end(), t_s,
                                     [](const collide::SeriesPoint& p, double t) { return p.t_s < t; });
    const auto& p = (it == r.series.end()) ? r.series.back() : *it;
    o.v_point_mps = p.v_point_mps;
    o.cover_force_N = p.cover_force_N;
  }
  for (const auto& s : r.samples_300hz) {
    if (s.t_s > t_s) break;
    o.sensor_300hz_N = s.force_N;
  }
  return o;
}

// forces within half a display digit of zero print as 0.0, not -0.0
std::string newtons(double f_N) { return fmt("%.1f N", std::abs(f_N) < 0.05 ? 0.0 : f_N); }

// top left: the live values; top right (above the empty floor): which run this is
std::vector<render::TextOverlay> overlays_for(const ReplayResult& r, const ClipCaption& caption, double t_s,
                                              const std::string& speed_label, const Readout& o) {
  std::vector<render::TextOverlay> ov(2);
  ov[0].corner = render::OverlayCorner::kTopLeft;
  ov[0].rows = {{"t - t_contact", fmt("%+.1f ms", 1e3 * (t_s - r.t_contact_s))},
                {"playback", speed_label},
                {"TCP speed", fmt("%.0f mm/s", 1e3 * o.v_point_mps)},
                {"cover force", newtons(o.cover_force_N)},
                {"F/T 300 Hz", o.sensor_300hz_N ? newtons(*o.sensor_300hz_N) : std::string("-")}};
  ov[1].corner = render::OverlayCorner::kTopRight;
  ov[1].rows = {{"Table I", caption.scenario}, {"posture", caption.posture}, {"v_r", caption.speed}};
  return ov;
}

}  // namespace

void check_clip_options(const ClipOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0 || o.width_px % 2 || o.height_px % 2 || o.width_px > kMaxWidthPx ||
      o.height_px > kMaxHeightPx)
    throw InputError("--clip-size: expected an even WIDTHxHEIGHT up to " + std::to_string(kMaxWidthPx) + "x" +
                     std::to_string(kMaxHeightPx) + ", got " + std::to_string(o.width_px) + "x" +
                     std::to_string(o.height_px));
  if (!(o.fps > 0.0 && o.fps <= 240.0)) throw InputError("--fps: expected a frame rate in (0, 240], got " + fmt("%g", o.fps));
  if (!(o.slow_motion_factor >= 1.0 && o.slow_motion_factor <= 1000.0))
    throw InputError("--slow-motion: expected a factor in [1, 1000], got " + fmt("%g", o.slow_motion_factor));
}

std::optional<render::ContactWindow> contact_window(const ReplayResult& r) {
  std::optional<render::ContactWindow> w;
  for (const auto& p : r.series) {
    if (p.cover_force_N <= 0.0) continue;
    if (!w) w = render::ContactWindow{p.t_s, p.t_s};
    w->t_end_s = p.t_s;
  }
  return w;
}

std::vector<render::ClipFrame> replay_timeline(const ReplayResult& r, const ClipOptions& o) {
  MRMS_CHECK(!r.states.empty(), "replay has no state log (ReplayOptions::log_states)");
  render::ClipTimelineOptions to;
  to.fps = o.fps;
  to.slow_motion_factor = o.slow_motion_factor;
  to.contact_margin_s = o.contact_margin_s;
  return render::make_clip_timeline(r.states.front().t_s, r.states.back().t_s, contact_window(r), to);
}

render::FreeCamera replay_camera(const Rig& rig, const ReplayResult& r, const ClipOptions& o) {
  const mjModel* m = rig.model.get();
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m));
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = r.states.front().qpos[i];
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = r.q_contact[i];
  mj_kinematics(m, d.get());
  std::vector<render::Vec3> p_W;
  for (int b = 1; b < m->nbody; ++b) p_W.push_back({d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]});
  p_W.push_back({0.0, 0.0, 0.0});  // robot base on the floor
  p_W.push_back({rig.pivot_W.x(), rig.pivot_W.y(), rig.pivot_W.z()});
  p_W.push_back({r.p_contact_W.x(), r.p_contact_W.y(), r.p_contact_W.z()});
  render::FramingOptions f;
  // looking along u rotated +90 deg about z puts u on the image's right (free_camera.h)
  f.azimuth_deg = std::atan2(rig.u_W.y(), rig.u_W.x()) * 180.0 / std::numbers::pi + 90.0 + kAzimuthTurnDeg;
  f.elevation_deg = kElevationDeg;
  f.aspect = static_cast<double>(o.width_px) / o.height_px;
  f.padding_m = 0.06;       // link bodies' origins sit inside their geoms
  f.margin_fraction = 0.12;
  return render::frame_points(p_W, f);
}

ClipStats render_replay_clip(const Rig& rig, const ReplayResult& r, const ClipCaption& caption,
                             const std::filesystem::path& mp4, const std::filesystem::path& still_png,
                             const ClipOptions& o) {
  check_clip_options(o);
  const auto wall0 = std::chrono::steady_clock::now();
  ClipStats stats;
  const std::vector<render::ClipFrame> frames = replay_timeline(r, o);
  std::vector<double> t_log, t_frame;
  for (const auto& s : r.states) t_log.push_back(s.t_s);
  for (const auto& f : frames) t_frame.push_back(f.t_sim_s);
  const std::vector<render::LoggedSampleLookup> lookups = render::lookup_logged_samples(t_log, t_frame);

  const render::ModelCopy model = render::report_palette_copy(rig.model.get());
  const mjModel* m = model.get();
  MRMS_CHECK(static_cast<int>(r.states.front().qpos.size()) == m->nq, "state log does not match the rig");
  const bool blend = only_hinge_or_slide(m);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m));
  render::FrameRenderer renderer(m, o.width_px, o.height_px);
  stats.camera = replay_camera(rig, r, o);

  render::VideoOptions vo;
  vo.width_px = o.width_px;
  vo.height_px = o.height_px;
  vo.fps = o.fps;
  vo.crf = o.crf;
  render::VideoEncoder clip(mp4, vo);
  render::Image image;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    restore_state(m, d.get(), r, lookups[i], blend);
    const auto ov = overlays_for(r, caption, frames[i].t_sim_s, frames[i].label, readout_at(r, frames[i].t_sim_s));
    renderer.render_into(d.get(), stats.camera, ov, image);
    clip.write_frame(image);
  }
  clip.finish();
  stats.frames = clip.frames_written();

  // the still: the logged state nearest the full-rate force peak (logged at every step there)
  const auto peak = render::lookup_logged_samples(t_log, std::vector<double>{r.t_peak_s}).front();
  restore_state(m, d.get(), r, peak, false);
  stats.t_still_s = d->time;
  auto ov = overlays_for(r, caption, stats.t_still_s, "peak force (still)", readout_at(r, stats.t_still_s));
  renderer.render_into(d.get(), stats.camera, ov, image);
  render::write_png(image, still_png);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return stats;
}

}  // namespace mrms::report
