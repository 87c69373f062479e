#include "sim/render/frame_renderer.h"

#include <algorithm>
#include <cmath>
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
  if (d == nullptr) {
    throw std::invalid_argument("FrameRenderer::render: expected mjData, got nullptr");
  }
  if (!(camera.fovy_deg > 0.0 && camera.fovy_deg < 180.0)) {
    throw std::invalid_argument("FreeCamera.fovy_deg: expected a value in (0, 180), got " +
                                std::to_string(camera.fovy_deg));
  }
  context_.make_current();

  mjvCamera mjv_camera = to_mjv_camera(camera);
  mjv_updateScene(m_, d, &option_, nullptr, &mjv_camera, mjCAT_ALL, &scene_);

  // mjvCamera has no field of view in MuJoCo 2.2 (the free camera uses the model's
  // vis.global.fovy), so set the symmetric vertical frustum at the near plane ourselves
  const double half_fovy_rad = 0.5 * camera.fovy_deg * std::numbers::pi / 180.0;
  for (mjvGLCamera& gl_camera : scene_.camera) {
    gl_camera.frustum_top = gl_camera.frustum_near * static_cast<float>(std::tan(half_fovy_rad));
    gl_camera.frustum_bottom = -gl_camera.frustum_top;
    gl_camera.frustum_center = 0.0f;
  }
  if (style_.override_headlight) {
    apply_headlight();
  }

  const mjrRect viewport{0, 0, context_.width_px(), context_.height_px()};
  mjr_render(viewport, &scene_, context_.mjr_context());
  if (style_.light_background) {
    context_.paint_background(style_.background_top_rgb, style_.background_bottom_rgb);
  }
  draw_overlays(overlays);
  mjr_readPixels(rgb_bottom_first_.data(), nullptr, viewport, context_.mjr_context());

  // OpenGL rows run bottom-up; images are stored top-row-first
  const int width = context_.width_px();
  const int height = context_.height_px();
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

void FrameRenderer::draw_overlays(std::span<const TextOverlay> overlays) {
  const mjrRect viewport{0, 0, context_.width_px(), context_.height_px()};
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
