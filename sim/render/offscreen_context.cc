#include "sim/render/offscreen_context.h"

#include <GL/osmesa.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace mrms::render {

bool offscreen_rendering_built() { return true; }

namespace {

// depth and stencil bits of OSMesa's own framebuffer; MuJoCo renders into its FBO, which
// has its own depth-stencil attachment, so these only need to be valid, not large
constexpr GLint kOsmesaDepthBits = 24;
constexpr GLint kOsmesaStencilBits = 8;
constexpr GLint kOsmesaAccumBits = 0;

// Resolves a GL entry point of the current OSMesa context; throws if it is missing.
template <typename Function>
void resolve(Function& function, const char* name) {
  function = reinterpret_cast<Function>(OSMesaGetProcAddress(name));
  if (function == nullptr) {
    throw std::runtime_error(std::string("OffscreenContext: OSMesa lacks ") + name);
  }
}

}  // namespace

// The fixed-function calls paint_background needs (MuJoCo 2.2 renders with the
// compatibility profile, so they are available).
struct OffscreenContext::GlFunctions {
  void (*PushAttrib)(GLbitfield);
  void (*PopAttrib)();
  void (*MatrixMode)(GLenum);
  void (*PushMatrix)();
  void (*PopMatrix)();
  void (*LoadIdentity)();
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*Disable)(GLenum);
  void (*Enable)(GLenum);
  void (*DepthFunc)(GLenum);
  void (*DepthMask)(GLboolean);
  void (*ShadeModel)(GLenum);
  void (*Begin)(GLenum);
  void (*End)();
  void (*Color3fv)(const GLfloat*);
  void (*Vertex3f)(GLfloat, GLfloat, GLfloat);

  GlFunctions() {
    resolve(PushAttrib, "glPushAttrib");
    resolve(PopAttrib, "glPopAttrib");
    resolve(MatrixMode, "glMatrixMode");
    resolve(PushMatrix, "glPushMatrix");
    resolve(PopMatrix, "glPopMatrix");
    resolve(LoadIdentity, "glLoadIdentity");
    resolve(Viewport, "glViewport");
    resolve(Disable, "glDisable");
    resolve(Enable, "glEnable");
    resolve(DepthFunc, "glDepthFunc");
    resolve(DepthMask, "glDepthMask");
    resolve(ShadeModel, "glShadeModel");
    resolve(Begin, "glBegin");
    resolve(End, "glEnd");
    resolve(Color3fv, "glColor3fv");
    resolve(Vertex3f, "glVertex3f");
  }
};

namespace {

// Checked before MuJoCo sees the model, because its own complaint would come through
// mju_error (exit).
void check_fits_offscreen_buffer(const mjModel* m, int width_px, int height_px) {
  if (m == nullptr) {
    throw std::invalid_argument("OffscreenContext: expected a model, got nullptr");
  }
  if (width_px > m->vis.global.offwidth || height_px > m->vis.global.offheight) {
    throw std::invalid_argument(
        "OffscreenContext: requested frame " + std::to_string(width_px) + "x" +
        std::to_string(height_px) + " px exceeds the model's offscreen buffer " +
        std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
        " px; set <visual><global offwidth=\"" + std::to_string(width_px) + "\" offheight=\"" +
        std::to_string(height_px) + "\"/></visual> (or larger) in the MJCF");
  }
}

// mjr_makeContext reloads MuJoCo's process-wide table of GL entry points (its GL loader);
// contexts made on several threads at once would write that table concurrently. The
// entries are the same for every OSMesa context, so rendering itself needs no lock.
std::mutex& mjr_context_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

OffscreenContext::OffscreenContext(const mjModel* m, int width_px, int height_px, int font_scale)
    : m_(nullptr), width_px_(width_px), height_px_(height_px), font_scale_(font_scale) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("OffscreenContext: expected a positive frame size, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  check_fits_offscreen_buffer(m, width_px, height_px);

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

  try {
    gl_ = std::make_unique<GlFunctions>();
  } catch (const std::runtime_error&) {
    OSMesaDestroyContext(osmesa_);
    throw;
  }

  mjr_defaultContext(&mjr_context_);
  try {
    make_mjr_context(m);
  } catch (const std::runtime_error&) {
    OSMesaDestroyContext(osmesa_);
    throw;
  }
}

void OffscreenContext::make_mjr_context(const mjModel* m) {
  // MuJoCo loads its GL entry points through OSMesaGetProcAddress once a context is current
  {
    const std::lock_guard<std::mutex> lock(mjr_context_mutex());
    mjr_makeContext(m, &mjr_context_, font_scale_);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &mjr_context_);
  if (mjr_context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&mjr_context_);
    throw std::runtime_error("OffscreenContext: MuJoCo's offscreen framebuffer is not available");
  }
  m_ = m;
}

void OffscreenContext::set_model(const mjModel* m) {
  if (m == m_) {
    return;
  }
  check_fits_offscreen_buffer(m, width_px_, height_px_);
  make_current();
  mjr_freeContext(&mjr_context_);
  mjr_defaultContext(&mjr_context_);
  m_ = nullptr;
  make_mjr_context(m);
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

namespace mrms::render {

void OffscreenContext::paint_background(const std::array<float, 3>& top_rgb,
                                        const std::array<float, 3>& bottom_rgb) {
  paint_background(mjrRect{0, 0, width_px_, height_px_}, top_rgb, bottom_rgb);
}

void OffscreenContext::paint_background(const mjrRect& viewport, const std::array<float, 3>& top_rgb,
                                        const std::array<float, 3>& bottom_rgb) {
  make_current();
  // mjr_render clears to black and offers no clear colour, so draw a full-viewport quad on
  // the far plane with depth test LEQUAL: it lands exactly on the samples nothing was drawn
  // on (depth still 1.0), before multisample resolve
  const GlFunctions& gl = *gl_;
  gl.PushAttrib(GL_ALL_ATTRIB_BITS);
  gl.MatrixMode(GL_PROJECTION);
  gl.PushMatrix();
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.PushMatrix();
  gl.LoadIdentity();
  gl.Viewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  for (const GLenum capability : {GL_LIGHTING, GL_TEXTURE_2D, GL_BLEND, GL_FOG, GL_CULL_FACE,
                                  GL_STENCIL_TEST, GL_SCISSOR_TEST}) {
    gl.Disable(capability);
  }
  gl.Enable(GL_DEPTH_TEST);
  // keeps the quad at z = 1 from being clipped by the far plane it lies on
  gl.Enable(GL_DEPTH_CLAMP);
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_FALSE);
  gl.ShadeModel(GL_SMOOTH);
  gl.Begin(GL_QUADS);
  gl.Color3fv(bottom_rgb.data());
  gl.Vertex3f(-1.0f, -1.0f, 1.0f);
  gl.Vertex3f(1.0f, -1.0f, 1.0f);
  gl.Color3fv(top_rgb.data());
  gl.Vertex3f(1.0f, 1.0f, 1.0f);
  gl.Vertex3f(-1.0f, 1.0f, 1.0f);
  gl.End();
  gl.MatrixMode(GL_MODELVIEW);
  gl.PopMatrix();
  gl.MatrixMode(GL_PROJECTION);
  gl.PopMatrix();
  gl.PopAttrib();
}

}  // namespace mrms::render
