#include "sim/motion/motion_clip.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "sim/render/clip_timeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/render/video_encoder.h"
#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "src/common/number_format.h"

namespace mrms::motion {
namespace {

// the camera: across the TCP's main horizontal direction of travel, framing the robot over
// the whole motion
render::FreeCamera motion_camera(const mjModel* m, mjData* d, const ExecutionResult& ex, const MotionClipOptions& o) {
  std::vector<render::Vec3> p_W{{0.0, 0.0, 0.0}};
  const size_t step = std::max<size_t>(1, ex.qpos.size() / 20);
  for (size_t k = 0; k < ex.qpos.size(); k += step) {
    std::copy(ex.qpos[k].begin(), ex.qpos[k].end(), d->qpos);
    mj_kinematics(m, d);
    for (int b = 1; b < m->nbody; ++b)
      p_W.push_back({d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]});
  }
  // the direction of travel: first to last end-effector body position, horizontally
  const int ee = m->nbody - 1;
  std::copy(ex.qpos.front().begin(), ex.qpos.front().end(), d->qpos);
  mj_kinematics(m, d);
  double x0 = d->xpos[3 * ee], y0 = d->xpos[3 * ee + 1];
  std::copy(ex.qpos.back().begin(), ex.qpos.back().end(), d->qpos);
  mj_kinematics(m, d);
  const double dx = d->xpos[3 * ee] - x0, dy = d->xpos[3 * ee + 1] - y0;
  render::FramingOptions f;
  // across the travel (it runs left to right); a vertical motion is seen from the robot's side
  f.azimuth_deg = std::hypot(dx, dy) > 0.05 ? std::atan2(dy, dx) * 180.0 / std::numbers::pi + 90.0 : 90.0;
  f.elevation_deg = -15.0;
  f.aspect = static_cast<double>(o.width_px) / o.height_px;
  f.padding_m = 0.08;
  f.margin_fraction = 0.1;
  return render::frame_points(p_W, f);
}

}  // namespace

MotionClipStats render_motion_clip(const MotionPlan& plan, const StrategyPlan& sp, const ExecutionResult& ex,
                                   const std::filesystem::path& mp4, const std::filesystem::path& still_png,
                                   const MotionClipOptions& o) {
  MRMS_CHECK(!ex.t_s.empty(), "render_motion_clip: nothing executed");
  const MjModelPtr scene = load_model_from_xml(ex.scene_mjcf);
  const render::ModelCopy model = render::report_palette_copy(scene.get());
  mjModel* m = model.get();
  MjDataPtr data = make_data(m);
  mjData* d = data.get();
  MotionClipStats stats;
  stats.camera = motion_camera(m, d, ex, o);

  // the whole motion at slow_motion (clip_timeline's slow-motion window spans all of it)
  render::ClipTimelineOptions to;
  to.fps = o.fps;
  to.slow_motion_factor = o.slow_motion;
  to.contact_margin_s = 0.0;
  const double t0 = ex.t_s.front(), t1 = ex.t_s.back();
  const std::vector<render::ClipFrame> frames =
      render::make_clip_timeline(t0, t1, render::ContactWindow{t0, t1}, to);
  std::vector<double> t_frame;
  for (const auto& f : frames) t_frame.push_back(f.t_sim_s);
  const std::vector<render::LoggedSampleLookup> at = render::lookup_logged_samples(ex.t_s, t_frame);

  const ExecutedPoint& p0 = ex.points.front();
  const std::string label0 = plan.point_labels.front() == "tcp" ? "TCP" : plan.point_labels.front();
  const auto overlays = [&](size_t k, double t, const std::string& playback) {
    std::vector<render::TextOverlay> ov(2);
    ov[0].corner = render::OverlayCorner::kBottomLeft;
    const double limit = p0.limit_mps[k];
    const std::string region =
        p0.region[k] >= 0 ? std::string(plan.limits.regions[static_cast<size_t>(p0.region[k])]->name) : "-";
    ov[0].rows = {{"t", formatted("%.3f s", t)},
                  {"playback", playback},
                  {label0 + " speed", formatted("%.0f mm/s", 1e3 * p0.speed_mps[k])},
                  {"limit", std::isfinite(limit) ? formatted("%.0f mm/s", 1e3 * limit) : std::string("- (at rest)")},
                  {"set by", region}};
    ov[1].corner = render::OverlayCorner::kBottomRight;
    ov[1].rows = {{"task", plan.task.name},
                  {"strategy", to_string(sp.strategy)},
                  {"mass", to_string(plan.limits.mass)},
                  {"cycle time", formatted("%.3f s", sp.timed.cycle_time_s())}};
    return ov;
  };
  render::FrameRenderer renderer(m, o.width_px, o.height_px);
  render::VideoOptions vo;
  vo.width_px = o.width_px;
  vo.height_px = o.height_px;
  vo.fps = o.fps;
  vo.crf = o.crf;
  render::VideoEncoder clip(mp4, vo);
  render::Image image;
  const auto show = [&](size_t k) {
    std::copy(ex.qpos[k].begin(), ex.qpos[k].end(), d->qpos);
    mj_forward(m, d);
  };
  for (size_t i = 0; i < frames.size(); ++i) {
    const size_t k = at[i].nearest();
    show(k);
    renderer.render_into(d, stats.camera, overlays(k, ex.t_s[k], formatted("%gx slow motion", o.slow_motion)), image);
    clip.write_frame(image);
  }
  clip.finish();
  stats.frames = clip.frames_written();
  // the still: the tightest margin of the first point
  size_t worst = 0;
  double ratio = -1.0;
  for (size_t k = 0; k < ex.t_s.size(); ++k) {
    if (!std::isfinite(p0.limit_mps[k]) || !(p0.limit_mps[k] > 0.0)) continue;
    if (p0.speed_mps[k] / p0.limit_mps[k] > ratio) ratio = p0.speed_mps[k] / p0.limit_mps[k], worst = k;
  }
  show(worst);
  stats.t_still_s = ex.t_s[worst];
  const render::Image still = renderer.render(d, stats.camera, overlays(worst, ex.t_s[worst], "still (tightest margin)"));
  StagedFile staged(still_png, ".png");
  render::write_png(still, staged.partial());
  staged.commit();
  return stats;
}

}  // namespace mrms::motion
