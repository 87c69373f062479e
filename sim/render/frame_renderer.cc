#include "sim/render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace mrms::render {

ModelCopy report_palette_copy(const mjModel* m) {
  constexpr float kRobotLinkRgba[4] = {0.62f, 0.65f, 0.70f, 1.0f};
  constexpr int kRobotGeomGroup = 1;
  ModelCopy copy(mj_copyModel(nullptr, m));
  if (!copy) throw std::runtime_error("mj_copyModel failed");
  for (int g = 0; g < copy->ngeom; ++g) {
    float* rgba = copy->geom_rgba + 4 * g;
    if (copy->geom_group[g] == kRobotGeomGroup && rgba[0] > 0.8f) std::copy(kRobotLinkRgba, kRobotLinkRgba + 4, rgba);
  }
  return copy;
}

namespace {

// OffscreenContext's constructor runs before ours, so odd sizes are rejected first
int checked_width(int width_px, int height_px) {
  check_even_frame_size(width_px, height_px);
  return width_px;
}

int to_mjt_grid(OverlayCorner corner) {
  switch (corner) {
    case OverlayCorner::kTopLeft:
      return mjGRID_TOPLEFT;
    case OverlayCorner::kTopRight:
      return mjGRID_TOPRIGHT;
    case OverlayCorner::kBottomLeft:
      return mjGRID_BOTTOMLEFT;
    case OverlayCorner::kBottomRight:
      return mjGRID_BOTTOMRIGHT;
  }
  return mjGRID_TOPLEFT;
}

int to_mjt_font(OverlayFont font) {
  switch (font) {
    case OverlayFont::kNormal:
      return mjFONT_NORMAL;
    case OverlayFont::kShadow:
      return mjFONT_SHADOW;
    case OverlayFont::kBig:
      return mjFONT_BIG;
  }
  return mjFONT_NORMAL;
}

void copy_rgb(const std::array<float, 3>& from, float* to) {
  std::memcpy(to, from.data(), 3 * sizeof(float));
}

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, int width_px, int height_px, const RenderStyle& style)
    : m_(m),
      style_(style),
      context_(m, checked_width(width_px, height_px), height_px, style.font_scale) {
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, style.max_geoms);
  mjv_defaultOption(&option_);
  scene_.flags[mjRND_SHADOW] = style.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = style.reflections ? 1 : 0;
  if (style.light_background) {
    // the skybox would cover the painted background; haze only shows on the skybox
    scene_.flags[mjRND_SKYBOX] = 0;
    scene_.flags[mjRND_HAZE] = 0;
  }
  rgb_bottom_first_.resize(3u * static_cast<std::size_t>(width_px) *
                           static_cast<std::size_t>(height_px));
}

FrameRenderer::~FrameRenderer() {
  mjv_freeScene(&scene_);
}

mjvCamera to_mjv_camera(const FreeCamera& camera) {
  mjvCamera mjv_camera;
  mjv_defaultCamera(&mjv_camera);
  mjv_camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) {
    mjv_camera.lookat[i] = camera.lookat_W_m[i];
  }
  mjv_camera.distance = camera.distance_m;
  mjv_camera.azimuth = camera.azimuth_deg;
  mjv_camera.elevation = camera.elevation_deg;
  return mjv_camera;
}

Image FrameRenderer::render(mjData* d, const FreeCamera& camera,
                            std::span<const TextOverlay> overlays) {
  Image image;
  render_into(d, camera, overlays, image);
  return image;
}

void FrameRenderer::render_into(mjData* d, const FreeCamera& camera,
                                std::span<const TextOverlay> overlays, Image& image) {
  single_view_.resize(1);
  SceneView& view = single_view_.front();
  view.rect = {0, 0, context_.width_px(), context_.height_px()};
  view.camera = camera;
  view.overlays.assign(overlays.begin(), overlays.end());
  render_composite_into(d, single_view_, {}, image);
}

void FrameRenderer::set_model(const mjModel* m) {
  if (m == m_) {
    return;
  }
  context_.set_model(m);
  mjv_freeScene(&scene_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, style_.max_geoms);
  scene_.flags[mjRND_SHADOW] = style_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = style_.reflections ? 1 : 0;
  if (style_.light_background) {
    scene_.flags[mjRND_SKYBOX] = 0;
    scene_.flags[mjRND_HAZE] = 0;
  }
  m_ = m;
}

mjrRect FrameRenderer::to_viewport(const PixelRect& rect, const std::string& what) const {
  const int width = context_.width_px();
  const int height = context_.height_px();
  if (rect.width_px <= 0 || rect.height_px <= 0 || rect.left_px < 0 || rect.top_px < 0 ||
      rect.left_px + rect.width_px > width || rect.top_px + rect.height_px > height) {
    throw std::invalid_argument(what + ": expected a non-empty rect inside the " + std::to_string(width) + "x" +
                                std::to_string(height) + " frame, got " + std::to_string(rect.width_px) + "x" +
                                std::to_string(rect.height_px) + " at (" + std::to_string(rect.left_px) + ", " +
                                std::to_string(rect.top_px) + ")");
  }
  // OpenGL counts rows from the bottom
  return {rect.left_px, height - rect.top_px - rect.height_px, rect.width_px, rect.height_px};
}

void FrameRenderer::render_composite_into(mjData* d, std::span<const SceneView> views,
                                          std::span<const PlotPanel> plots, Image& image) {
  if (d == nullptr) {
    throw std::invalid_argument("FrameRenderer::render: expected mjData, got nullptr");
  }
  for (std::size_t i = 0; i < views.size(); ++i) {
    const double fovy_deg = views[i].camera.fovy_deg;
    if (!(fovy_deg > 0.0 && fovy_deg < 180.0)) {
      throw std::invalid_argument("FreeCamera.fovy_deg: expected a value in (0, 180), got " +
                                  std::to_string(fovy_deg));
    }
    to_viewport(views[i].rect, "SceneView " + std::to_string(i) + " rect");
  }
  for (std::size_t i = 0; i < plots.size(); ++i) {
    to_viewport(plots[i].rect, "PlotPanel " + std::to_string(i) + " rect");
    if (plots[i].plot == nullptr) {
      throw std::invalid_argument("PlotPanel " + std::to_string(i) + ": expected a plot, got nullptr");
    }
    check_line_plot(*plots[i].plot);
  }
  context_.make_current();

  // parts of the frame no view or panel covers keep the background's top colour
  const mjrRect frame{0, 0, context_.width_px(), context_.height_px()};
  const std::array<float, 3>& fill = style_.background_top_rgb;
  mjr_rectangle(frame, fill[0], fill[1], fill[2], 1.0f);
  for (const SceneView& view : views) {
    draw_view(d, view);
  }
  for (const PlotPanel& panel : plots) {
    draw_plot(panel);
  }
  read_frame(image);
}

void FrameRenderer::draw_view(mjData* d, const SceneView& view) {
  mjvCamera mjv_camera = to_mjv_camera(view.camera);
  mjv_updateScene(m_, d, &option_, nullptr, &mjv_camera, mjCAT_ALL, &scene_);
  if (!view.translucent_geom_groups.empty()) {
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.objid < 0 || g.objid >= m_->ngeom) continue;
      const int group = m_->geom_group[g.objid];
      for (const int translucent : view.translucent_geom_groups) {
        if (group == translucent) g.rgba[3] = std::min(g.rgba[3], view.translucent_alpha);
      }
    }
  }

  // mjvCamera has no field of view in MuJoCo 2.2 (the free camera uses the model's
  // vis.global.fovy), so set the symmetric vertical frustum at the near plane ourselves
  const double half_fovy_rad = 0.5 * view.camera.fovy_deg * std::numbers::pi / 180.0;
  for (mjvGLCamera& gl_camera : scene_.camera) {
    gl_camera.frustum_top = gl_camera.frustum_near * static_cast<float>(std::tan(half_fovy_rad));
    gl_camera.frustum_bottom = -gl_camera.frustum_top;
    gl_camera.frustum_center = 0.0f;
  }
  if (style_.override_headlight) {
    apply_headlight();
  }

  const mjrRect viewport = to_viewport(view.rect, "SceneView rect");
  mjr_render(viewport, &scene_, context_.mjr_context());
  if (style_.light_background) {
    context_.paint_background(viewport, style_.background_top_rgb, style_.background_bottom_rgb);
  }
  draw_overlays(viewport, view.overlays);
}

void FrameRenderer::draw_plot(const PlotPanel& panel) {
  const LinePlot& plot = *panel.plot;
  if (!figure_) {
    figure_ = std::make_unique<mjvFigure>();
  }
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  // the report's palette: white pane, light grid, dark text (MuJoCo's default is dark)
  const std::array<float, 3>& paper = style_.background_top_rgb;
  for (int i = 0; i < 3; ++i) {
    f.figurergba[i] = paper[i];
    f.panergba[i] = paper[i];
    f.legendrgba[i] = paper[i];
    f.textrgb[i] = 0.1f;
    f.gridrgb[i] = 0.8f;
  }
  f.figurergba[3] = 1.0f;
  f.panergba[3] = 1.0f;
  f.legendrgba[3] = 0.85f;
  f.linewidth = 2.5f;
  f.gridwidth = 1.0f;
  f.flg_legend = 1;
  f.flg_ticklabel[0] = 1;
  f.flg_ticklabel[1] = 1;
  f.flg_extend = 0;
  f.flg_selection = 0;
  f.gridsize[0] = plot.x_ticks;
  f.gridsize[1] = plot.y_ticks;
  f.range[0][0] = static_cast<float>(plot.x_range[0]);
  f.range[0][1] = static_cast<float>(plot.x_range[1]);
  f.range[1][0] = static_cast<float>(plot.y_range[0]);
  f.range[1][1] = static_cast<float>(plot.y_range[1]);
  // lengths were checked by check_line_plot, so the copies below are terminated
  std::snprintf(f.title, sizeof(f.title), "%s", plot.title.c_str());
  std::snprintf(f.xlabel, sizeof(f.xlabel), "%s", plot.x_label.c_str());
  std::snprintf(f.xformat, sizeof(f.xformat), "%s", plot.x_format.c_str());
  std::snprintf(f.yformat, sizeof(f.yformat), "%s", plot.y_format.c_str());
  for (std::size_t l = 0; l < kMaxPlotLines; ++l) {
    f.linepnt[l] = 0;
  }
  for (std::size_t l = 0; l < plot.lines.size(); ++l) {
    const LinePlotLine& line = plot.lines[l];
    std::snprintf(f.linename[l], sizeof(f.linename[l]), "%s", line.name.c_str());
    for (int i = 0; i < 3; ++i) {
      f.linergb[l][i] = line.rgb[i];
    }
    f.linepnt[l] = static_cast<int>(line.xy.size());
    for (std::size_t k = 0; k < line.xy.size(); ++k) {
      f.linedata[l][2 * k] = static_cast<float>(line.xy[k][0]);
      f.linedata[l][2 * k + 1] = static_cast<float>(line.xy[k][1]);
    }
  }
  mjr_figure(to_viewport(panel.rect, "PlotPanel rect"), &f, context_.mjr_context());
}

void FrameRenderer::read_frame(Image& image) {
  const int width = context_.width_px();
  const int height = context_.height_px();
  const mjrRect frame{0, 0, width, height};
  mjr_readPixels(rgb_bottom_first_.data(), nullptr, frame, context_.mjr_context());

  // OpenGL rows run bottom-up; images are stored top-row-first
  const std::size_t row_bytes = 3u * static_cast<std::size_t>(width);
  image.width = width;
  image.height = height;
  image.rgb.resize(row_bytes * static_cast<std::size_t>(height));
  for (int row = 0; row < height; ++row) {
    std::memcpy(image.rgb.data() + row_bytes * static_cast<std::size_t>(row),
                rgb_bottom_first_.data() + row_bytes * static_cast<std::size_t>(height - 1 - row),
                row_bytes);
  }
}

void FrameRenderer::apply_headlight() {
  for (int i = 0; i < scene_.nlight; ++i) {
    mjvLight& light = scene_.lights[i];
    if (light.headlight) {
      copy_rgb(style_.headlight_ambient_rgb, light.ambient);
      copy_rgb(style_.headlight_diffuse_rgb, light.diffuse);
      copy_rgb(style_.headlight_specular_rgb, light.specular);
      return;
    }
  }
  // the model turned its headlight off: add one so that unlit scenes stay visible
  if (scene_.nlight >= mjMAXLIGHT) {
    return;
  }
  mjvLight& light = scene_.lights[scene_.nlight++];
  std::memset(&light, 0, sizeof(light));
  for (int i = 0; i < 3; ++i) {
    light.pos[i] = 0.5f * (scene_.camera[0].pos[i] + scene_.camera[1].pos[i]);
    light.dir[i] = 0.5f * (scene_.camera[0].forward[i] + scene_.camera[1].forward[i]);
  }
  light.attenuation[0] = 1.0f;
  light.cutoff = 180.0f;
  copy_rgb(style_.headlight_ambient_rgb, light.ambient);
  copy_rgb(style_.headlight_diffuse_rgb, light.diffuse);
  copy_rgb(style_.headlight_specular_rgb, light.specular);
  light.headlight = 1;
  light.directional = 1;
  light.castshadow = 0;
}

void FrameRenderer::draw_overlays(const mjrRect& viewport, std::span<const TextOverlay> overlays) {
  for (const TextOverlay& overlay : overlays) {
    overlay_labels_.clear();
    overlay_values_.clear();
    for (std::size_t i = 0; i < overlay.rows.size(); ++i) {
      if (i > 0) {
        overlay_labels_ += '\n';
        overlay_values_ += '\n';
      }
      overlay_labels_ += overlay.rows[i].first;
      overlay_values_ += overlay.rows[i].second;
    }
    if (!overlay.rows.empty()) {
      mjr_overlay(to_mjt_font(overlay.font), to_mjt_grid(overlay.corner), viewport,
                  overlay_labels_.c_str(), overlay_values_.c_str(), context_.mjr_context());
    }
  }
}

}  // namespace mrms::render
