#include "sim/report/clip_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "src/common/errors.h"

namespace mrms::report {
namespace {

using collide::ReplayResult;
using collide::Rig;

// the close-up looks level across the motion, a little from above, with a narrow field of
// view so that the sphere and the cover's face keep their shapes (little perspective)
constexpr double kCloseUpElevationDeg = -8.0;
constexpr double kCloseUpFovyDeg = 30.0;
// vertical half-extent of the close-up around the line of the strike, in sphere radii: the
// sphere and a little of the cover above and below it
constexpr double kCloseUpHalfHeightRadii = 1.6;
// the right half's split: close-up above, trace below (8/15: 256 of 480 px)
constexpr int kCloseUpShareNum = 8;
constexpr int kCloseUpShareDen = 15;

// the trace's colours: paper dark grey, cover blue (the cover's colour in the scene), sensor orange-red
// the force axis reaches at least this factor above the largest force or the paper's mean + sd
constexpr double kTraceHeadroom = 1.25;
constexpr double kNegativeShown = 0.02;
constexpr std::array<float, 3> kPaperRgb{0.35f, 0.35f, 0.35f};
constexpr std::array<float, 3> kCoverRgb{0.10f, 0.30f, 0.80f};
constexpr std::array<float, 3> kSensorRgb{0.85f, 0.30f, 0.05f};

std::string fmt(const char* format, double x) {
  char b[64];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

// forces within half a display digit of zero print as 0.0, not -0.0
std::string newtons(double f_N) { return fmt("%.1f N", std::abs(f_N) < 0.05 ? 0.0 : f_N); }

Eigen::Vector3d world_point(const mjData* d, int body, const Eigen::Vector3d& p_B) {
  const Eigen::Map<const Eigen::Vector3d> x_W(d->xpos + 3 * body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * body);
  return x_W + R_WB * p_B;
}

// Live readouts at a frame time: full-rate values from the series (the first step at or after
// t), the 300 Hz sensor as the last sample at or before t (what a logging display shows).
struct Readout {
  double v_point_mps{0.0}, cover_force_N{0.0}, delta_m{0.0};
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
    o.delta_m = p.delta_m;
  }
  const auto after = std::upper_bound(r.samples_300hz.begin(), r.samples_300hz.end(), t_s,
                                      [](double t, const auto& s) { return t < s.t_s; });
  if (after != r.samples_300hz.begin()) o.sensor_300hz_N = std::prev(after)->force_N;
  return o;
}

}  // namespace

ClipLayout clip_layout(int width_px, int height_px) {
  MRMS_CHECK(width_px >= 320 && height_px >= 240 && width_px % 2 == 0 && height_px % 2 == 0,
             "clip_layout: frame size checked by check_clip_options");
  const int half = width_px / 2;
  const int close_up_height = height_px * kCloseUpShareNum / kCloseUpShareDen;
  ClipLayout l;
  l.wide = {0, 0, half, height_px};
  l.close_up = {half, 0, width_px - half, close_up_height};
  l.trace = {half, close_up_height, width_px - half, height_px - close_up_height};
  return l;
}

render::FreeCamera close_up_camera(const Rig& rig, const ReplayResult& r, double aspect) {
  const mjModel* m = rig.model.get();
  const int cover = mj_name2id(m, mjOBJ_GEOM, "cover");
  const int plate = mj_name2id(m, mjOBJ_GEOM, "plate");
  MRMS_CHECK(cover >= 0 && plate >= 0, "the rig has geoms named cover and plate (pendulum_rig.cc)");
  MjDataPtr d(mj_makeData(m));
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = r.states.front().qpos[i];
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = r.q_contact[i];
  mj_kinematics(m, d.get());

  const collide::CoverContactGeometry& c = rig.contact;
  const Eigen::Vector3d sphere_W = world_point(d.get(), c.impactor_body, c.sphere_centre_B);
  const Eigen::Vector3d surface_W = world_point(d.get(), c.plate_body, c.surface_point_P);
  // the plate's back face on the line of the strike: cover and plate thicknesses beyond the surface
  const double depth_m = 2.0 * (m->geom_size[3 * cover + 2] + m->geom_size[3 * plate + 2]);
  const Eigen::Vector3d back_W = surface_W + depth_m * r.u_W;
  const double R = c.sphere_radius_m;
  const Eigen::Vector3d up_W(0.0, 0.0, kCloseUpHalfHeightRadii * R);
  std::vector<render::Vec3> p_W;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(sphere_W - R * r.u_W), sphere_W, surface_W, back_W,
                                   Eigen::Vector3d(surface_W + up_W), Eigen::Vector3d(surface_W - up_W)})
    p_W.push_back({p.x(), p.y(), p.z()});
  render::FramingOptions f;
  // as replay_camera: looking along u rotated +90 deg about z puts u on the image's right
  f.azimuth_deg = std::atan2(r.u_W.y(), r.u_W.x()) * 180.0 / std::numbers::pi + 90.0;
  f.elevation_deg = kCloseUpElevationDeg;
  f.fovy_deg = kCloseUpFovyDeg;
  f.aspect = aspect;
  f.padding_m = 0.25 * R;
  f.margin_fraction = 0.08;
  f.min_distance_m = 0.05;
  return render::frame_points(p_W, f);
}

ForceTrace::ForceTrace(const ReplayResult& r, const std::optional<PaperForce>& paper, double t_begin_s,
                       double t_end_s)
    : t_contact_s_(r.t_contact_s), paper_(paper) {
  MRMS_CHECK(t_end_s > t_begin_s, "ForceTrace: an empty window");
  const auto ms = [&](double t_s) { return 1e3 * (t_s - t_contact_s_); };
  std::vector<render::PlotPoint> cover;
  double max_N = 0.0, min_N = 0.0;
  for (const auto& p : r.series) {
    if (p.t_s < t_begin_s || p.t_s > t_end_s) continue;
    cover.push_back({ms(p.t_s), p.cover_force_N});
    max_N = std::max(max_N, p.cover_force_N);
    min_N = std::min(min_N, p.cover_force_N);
  }
  cover_ms_N_ = render::decimate_keeping_extremes(cover, render::kMaxPlotLinePoints);
  std::vector<render::PlotPoint> samples;
  for (const auto& s : r.samples_300hz) {
    if (s.t_s < t_begin_s || s.t_s > t_end_s) continue;
    samples.push_back({ms(s.t_s), s.force_N});
    max_N = std::max(max_N, s.force_N);
    min_N = std::min(min_N, s.force_N);
  }
  // 300 Hz over a window of seconds is far below the line's point limit; the check is the guard
  sensor_ms_N_ = render::sample_and_hold(samples, ms(t_end_s));
  MRMS_CHECK(sensor_ms_N_.size() <= render::kMaxPlotLinePoints, "ForceTrace: too many 300 Hz samples in the window");
  if (paper) max_N = std::max(max_N, paper->mean_N + paper->sd_N);

  render::LinePlot& a = axes_;
  a.title = "force [N] over time from first contact [ms]";
  // the time axis from the window's start down to 10 ms, over a round span: ticks on round times
  const double begin_ms = 10.0 * std::floor(ms(t_begin_s) / 10.0);
  const render::AxisScale x = render::round_axis(std::max(ms(t_end_s) - begin_ms, 1.0));
  a.x_range = {begin_ms, begin_ms + x.max_value};
  a.x_ticks = x.ticks;
  // headroom above the largest value, so that the legend (top right) does not sit on it
  const render::AxisScale y = render::round_axis(std::max(kTraceHeadroom * max_N, 1.0));
  a.y_range = {0.0, y.max_value};
  a.y_ticks = y.ticks;
  // a clearly negative reading (the sensor filter's undershoot) gets intervals below zero;
  // one of a few per cent of the peak stays in the line's width at the axis
  if (min_N < -kNegativeShown * max_N) {
    const double step = y.max_value / (y.ticks - 1);
    const int below = static_cast<int>(std::ceil(-min_N / step));
    a.y_range[0] = -below * step;
    a.y_ticks = y.ticks + below;
  }
  if (paper) {
    a.lines.push_back({"paper mean " + fmt("%.1f", paper->mean_N) + " N", kPaperRgb,
                       {{a.x_range[0], paper->mean_N}, {a.x_range[1], paper->mean_N}}});
  }
  a.lines.push_back({"cover, full rate", kCoverRgb, {}});
  a.lines.push_back({"F/T sensor, 300 Hz", kSensorRgb, {}});
}

void ForceTrace::plot_at(double t_s, render::LinePlot& plot) const {
  const double now_ms = 1e3 * (t_s - t_contact_s_);
  const std::size_t n = axes_.lines.size();
  // copy the axes and the paper's line; the two live lines are filled below (storage reused)
  plot.title = axes_.title;
  plot.x_label = axes_.x_label;
  plot.x_range = axes_.x_range;
  plot.y_range = axes_.y_range;
  plot.x_ticks = axes_.x_ticks;
  plot.y_ticks = axes_.y_ticks;
  plot.x_format = axes_.x_format;
  plot.y_format = axes_.y_format;
  plot.lines.resize(n);
  for (std::size_t i = 0; i + 2 < n; ++i) plot.lines[i] = axes_.lines[i];
  render::LinePlotLine& cover = plot.lines[n - 2];
  render::LinePlotLine& sensor = plot.lines[n - 1];
  cover.name = axes_.lines[n - 2].name;
  cover.rgb = axes_.lines[n - 2].rgb;
  sensor.name = axes_.lines[n - 1].name;
  sensor.rgb = axes_.lines[n - 1].rgb;
  const auto before_now = [&](const render::PlotPoint& p) { return p[0] <= now_ms; };
  cover.xy.clear();
  for (const auto& p : cover_ms_N_) {
    if (!before_now(p)) break;
    cover.xy.push_back(p);
  }
  sensor.xy.clear();
  for (const auto& p : sensor_ms_N_) {
    if (!before_now(p)) break;
    sensor.xy.push_back(p);
  }
  // the reading held until now (a staircase point per sample and its hold: room for one more)
  if (!sensor.xy.empty() && sensor.xy.back()[0] < now_ms && sensor.xy.size() < render::kMaxPlotLinePoints)
    sensor.xy.push_back({std::min(now_ms, axes_.x_range[1]), sensor.xy.back()[1]});
}

std::vector<render::TextOverlay> wide_view_overlays(const ReplayResult& r, const ClipCaption& caption, double t_s,
                                                    const std::string& playback) {
  const Readout o = readout_at(r, t_s);
  std::vector<render::TextOverlay> ov(2);
  ov[0].corner = render::OverlayCorner::kTopLeft;
  ov[0].rows = {{"t - t_contact", fmt("%+.1f ms", 1e3 * (t_s - r.t_contact_s))},
                {"playback", playback},
                {"TCP speed", fmt("%.0f mm/s", 1e3 * o.v_point_mps)},
                {"cover force", newtons(o.cover_force_N)},
                {"F/T 300 Hz", o.sensor_300hz_N ? newtons(*o.sensor_300hz_N) : std::string("-")}};
  ov[1].corner = render::OverlayCorner::kTopRight;
  ov[1].rows = {{"Table I", caption.scenario}, {"posture", caption.posture}, {"v_r", caption.speed}};
  return ov;
}

std::vector<render::TextOverlay> close_up_overlays(const ReplayResult& r, double t_s) {
  const Readout o = readout_at(r, t_s);
  std::vector<render::TextOverlay> ov(1);
  ov[0].corner = render::OverlayCorner::kTopLeft;
  ov[0].rows = {{"close-up", "striking point, cover, plate"},
                {"compression", fmt("%.2f mm", 1e3 * std::max(0.0, o.delta_m))}};
  return ov;
}

}  // namespace mrms::report
