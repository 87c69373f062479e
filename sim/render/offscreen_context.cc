#include "sim/render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace mrms::render {

namespace {

// depth and stencil bits of OSMesa's own framebuffer; MuJoCo renders into its FBO, which
// has its own depth-stencil attachment, so these only need to be valid, not large
constexpr GLint kOsmesaDepthBits = 24;
constexpr GLint kOsmesaStencilBits = 8;
constexpr GLint kOsmesaAccumBits = 0;

}  // namespace

OffscreenContext::OffscreenContext(const mjModel* m, int width_px, int height_px, int font_scale)
    : m_(m), width_px_(width_px), height_px_(height_px) {
  if (m == nullptr) {
    throw std::invalid_argument("OffscreenContext: expected a model, got nullptr");
  }
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("OffscreenContext: expected a positive frame size, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  // checked here because MuJoCo's own complaint would come through mju_error (exit)
  if (width_px > m->vis.global.offwidth || height_px > m->vis.global.offheight) {
    throw std::invalid_argument(
        "OffscreenContext: requested frame " + std::to_string(width_px) + "x" +
        std::to_string(height_px) + " px exceeds the model's offscreen buffer " +
        std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
        " px; set <visual><global offwidth=\"" + std::to_string(width_px) + "\" offheight=\"" +
        std::to_string(height_px) + "\"/></visual> (or larger) in the MJCF");
  }

  osmesa_ = OSMesaCreateContextExt(OSMESA_RGBA, kOsmesaDepthBits, kOsmesaStencilBits,
                                   kOsmesaAccumBits, nullptr);
  if (osmesa_ == nullptr) {
    throw std::runtime_error("OffscreenContext: OSMesaCreateContextExt failed");
  }
  window_rgba_.resize(4u * static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px));
  if (!OSMesaMakeCurrent(osmesa_, window_rgba_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    OSMesaDestroyContext(osmesa_);
    throw std::runtime_error("OffscreenContext: OSMesaMakeCurrent failed for " +
                             std::to_string(width_px) + "x" + std::to_string(height_px) + " px");
  }

  // MuJoCo loads its GL entry points through OSMesaGetProcAddress once a context is current
  mjr_defaultContext(&mjr_context_);
  mjr_makeContext(m, &mjr_context_, font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &mjr_context_);
  if (mjr_context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&mjr_context_);
    OSMesaDestroyContext(osmesa_);
    throw std::runtime_error("OffscreenContext: MuJoCo's offscreen framebuffer is not available");
  }
}

OffscreenContext::~OffscreenContext() {
  // GL objects must be deleted with their context current
  OSMesaMakeCurrent(osmesa_, window_rgba_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_);
  mjr_freeContext(&mjr_context_);
  OSMesaDestroyContext(osmesa_);
}

void OffscreenContext::make_current() {
  if (OSMesaGetCurrentContext() != osmesa_) {
    if (!OSMesaMakeCurrent(osmesa_, window_rgba_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_)) {
      throw std::runtime_error("OffscreenContext: OSMesaMakeCurrent failed");
    }
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &mjr_context_);
}

}  // namespace mrms::render
