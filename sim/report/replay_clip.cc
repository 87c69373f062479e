#include "sim/report/replay_clip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "sim/render/frame_renderer.h"
#include "sim/render/png_writer.h"
#include "sim/render/video_encoder.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/number_format.h"

namespace mrms::report {
namespace {

using collide::ReplayResult;
using collide::Rig;

// Frame sizes: at least the layout's minimum (clip_layout), at most 4K UHD (memory per
// worker ~100 MB there; llvmpipe's renderbuffers reach 16384).
constexpr int kMinWidthPx = 320, kMinHeightPx = 240;
constexpr int kMaxWidthPx = 3840, kMaxHeightPx = 2160;
// robot links are near-white (0.90) in the MJCF, which vanishes against a light report
// background; the clip draws them mid-grey so the silhouette survives greyscale printing
constexpr float kRobotLinkRgba[4] = {0.62f, 0.65f, 0.70f, 1.0f};
constexpr int kRobotGeomGroup = 1;  // urdf_to_mjcf puts the robot's geoms in group 1
// seen from the side, 15 deg from above, turned 20 deg towards the robot's front so the
// arm's depth reads; the motion still runs left to right
constexpr double kElevationDeg = -15.0;
constexpr double kAzimuthTurnDeg = -20.0;
// The floor's grid: a plane's third size is MuJoCo's spacing of the grid it is drawn with
// (the rig's 1 cm makes a 4 m floor 160,000 quads, most of the frame's time in software
// GL); 0.25 m draws the same checker texture, which does not depend on the grid.
constexpr double kFloorGridSpacing_m = 0.25;

struct ModelCopyDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using RenderModel = std::unique_ptr<mjModel, ModelCopyDeleter>;

// The model as the clip draws it; physics untouched (only visual fields differ): the report
// palette, the floor's coarser grid, an offscreen buffer of the frame's size without
// multisampling (4x multisampling in software GL costs ~3x the frame time).
RenderModel render_model(const mjModel* m, const ClipOptions& o) {
  RenderModel copy(mj_copyModel(nullptr, m));
  MRMS_CHECK(copy != nullptr, "mj_copyModel failed");
  for (int g = 0; g < copy->ngeom; ++g) {
    float* rgba = copy->geom_rgba + 4 * g;
    // only the light links; the dark hand keeps its colour
    if (copy->geom_group[g] == kRobotGeomGroup && rgba[0] > 0.8f) std::copy(kRobotLinkRgba, kRobotLinkRgba + 4, rgba);
    if (copy->geom_type[g] == mjGEOM_PLANE) copy->geom_size[3 * g + 2] = std::max(copy->geom_size[3 * g + 2], kFloorGridSpacing_m);
  }
  copy->vis.global.offwidth = o.width_px;
  copy->vis.global.offheight = o.height_px;
  copy->vis.quality.offsamples = 0;
  // MuJoCo's 28 x 16 facets per sphere and cylinder make every geom ~900 triangles; at these
  // frame sizes 20 x 10 shade as smoothly (normals are per vertex) for half the vertices
  copy->vis.quality.numslices = std::min(copy->vis.quality.numslices, 20);
  copy->vis.quality.numstacks = std::min(copy->vis.quality.numstacks, 10);
  return copy;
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

// The look of the clips: no shadows (a second geometry pass and a shadow map per frame in
// software GL, ~2x the frame time), MuJoCo's smaller font, which suits the halves of the frame.
render::RenderStyle clip_style() {
  render::RenderStyle s;
  s.shadows = false;
  s.font_scale = mjFONTSCALE_100;
  return s;
}

// One clip and its still with renderer (made for the first job of its worker; set_model here).
ClipStats render_one(render::FrameRenderer& renderer, const RenderModel& model, const ClipJob& job,
                     const ClipOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Rig& rig = *job.rig;
  const ReplayResult& r = *job.run;
  ClipStats stats;
  const std::vector<render::ClipFrame> frames = replay_timeline(r, o);
  std::vector<double> t_log, t_frame;
  for (const auto& s : r.states) t_log.push_back(s.t_s);
  for (const auto& f : frames) t_frame.push_back(f.t_sim_s);
  const std::vector<render::LoggedSampleLookup> lookups = render::lookup_logged_samples(t_log, t_frame);

  const mjModel* m = model.get();
  MRMS_CHECK(static_cast<int>(r.states.front().qpos.size()) == m->nq, "state log does not match the rig");
  const bool blend = only_hinge_or_slide(m);
  MjDataPtr d(mj_makeData(m));
  renderer.set_model(m);

  const ClipLayout layout = clip_layout(o.width_px, o.height_px);
  const auto aspect = [](const render::PixelRect& rect) { return static_cast<double>(rect.width_px) / rect.height_px; };
  std::vector<render::SceneView> views(2);
  views[0].rect = layout.wide;
  views[0].camera = stats.wide_camera = replay_camera(rig, r, aspect(layout.wide));
  views[1].rect = layout.close_up;
  views[1].camera = stats.close_up_camera = close_up_camera(rig, r, aspect(layout.close_up));
  // the hand surrounds the striking sphere: seen through, the contact stays in view
  views[1].translucent_geom_groups = {kRobotGeomGroup};
  const auto window = contact_window(r);
  const double t_begin_s = window ? std::max(r.states.front().t_s, window->t_begin_s - o.contact_margin_s) : r.states.front().t_s;
  const double t_end_s = window ? std::min(r.states.back().t_s, window->t_end_s + o.contact_margin_s) : r.states.back().t_s;
  const ForceTrace trace(r, job.paper, t_begin_s, std::max(t_end_s, t_begin_s + 1e-3));
  render::LinePlot plot;
  const render::PlotPanel panel{layout.trace, &plot};

  const auto draw = [&](double t_s, const std::string& playback, render::Image& image) {
    views[0].overlays = wide_view_overlays(r, job.caption, t_s, playback);
    views[1].overlays = close_up_overlays(r, t_s);
    trace.plot_at(t_s, plot);
    renderer.render_composite_into(d.get(), views, {&panel, 1}, image);
  };

  render::VideoOptions vo;
  vo.width_px = o.width_px;
  vo.height_px = o.height_px;
  vo.fps = o.fps;
  vo.crf = o.crf;
  render::VideoEncoder clip(job.mp4, vo);
  render::Image image;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    restore_state(m, d.get(), r, lookups[i], blend);
    draw(frames[i].t_sim_s, frames[i].label, image);
    clip.write_frame(image);
  }
  clip.finish();
  stats.frames = clip.frames_written();

  // the still: the logged state nearest the full-rate force peak (logged at every step there)
  const auto peak = render::lookup_logged_samples(t_log, std::vector<double>{r.t_peak_s}).front();
  restore_state(m, d.get(), r, peak, false);
  stats.t_still_s = d->time;
  draw(stats.t_still_s, "peak force (still)", image);
  render::write_png(image, job.still_png);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return stats;
}

}  // namespace

void check_clip_options(const ClipOptions& o) {
  if (o.width_px < kMinWidthPx || o.height_px < kMinHeightPx || o.width_px % 2 || o.height_px % 2 ||
      o.width_px > kMaxWidthPx || o.height_px > kMaxHeightPx)
    throw InputError("--clip-size: expected an even WIDTHxHEIGHT from " + std::to_string(kMinWidthPx) + "x" +
                     std::to_string(kMinHeightPx) + " to " + std::to_string(kMaxWidthPx) + "x" +
                     std::to_string(kMaxHeightPx) + ", got " + std::to_string(o.width_px) + "x" +
                     std::to_string(o.height_px));
  if (!(o.fps > 0.0 && o.fps <= 240.0)) throw InputError("--fps: expected a frame rate in (0, 240], got " + significant(o.fps, 6));
  if (!(o.slow_motion_factor >= 1.0 && o.slow_motion_factor <= 1000.0))
    throw InputError("--slow-motion: expected a factor in [1, 1000], got " + significant(o.slow_motion_factor, 6));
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

render::FreeCamera replay_camera(const Rig& rig, const ReplayResult& r, double aspect) {
  const mjModel* m = rig.model.get();
  MjDataPtr d(mj_makeData(m));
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
  f.aspect = aspect;
  f.padding_m = 0.06;       // link bodies' origins sit inside their geoms
  f.margin_fraction = 0.12;
  return render::frame_points(p_W, f);
}

std::vector<ClipStats> render_replay_clips(std::span<const ClipJob> jobs, const ClipOptions& o, int threads) {
  check_clip_options(o);
  for (const ClipJob& j : jobs) MRMS_CHECK(j.rig != nullptr && j.run != nullptr, "ClipJob without rig or run");
  std::vector<ClipStats> stats(jobs.size());
  // one renderer (OSMesa context) per worker, made for its first job's model and switched
  // with set_model, so its shaders compile once; the models outlive the renderer that drew
  // them. Which worker draws which clip does not change the bytes (the tests compare
  // --threads 1 and 2).
  struct Worker {
    std::vector<RenderModel> models;
    std::unique_ptr<render::FrameRenderer> renderer;
  };
  const int n = static_cast<int>(jobs.size());
  std::vector<Worker> workers(static_cast<std::size_t>(parallel_workers(n, threads)));
  ParallelHooks hooks;
  // the context is current on its worker's thread: released there, renderer before models
  hooks.worker_end = [&](int w) {
    workers[w].renderer.reset();
    workers[w].models.clear();
  };
  parallel_for(
      n, threads,
      [&](int i, int w) {
        Worker& k = workers[w];
        k.models.push_back(render_model(jobs[i].rig->model.get(), o));
        if (!k.renderer)
          k.renderer = std::make_unique<render::FrameRenderer>(k.models.back().get(), o.width_px, o.height_px, clip_style());
        stats[i] = render_one(*k.renderer, k.models.back(), jobs[i], o);
      },
      hooks);
  return stats;
}

}  // namespace mrms::report
