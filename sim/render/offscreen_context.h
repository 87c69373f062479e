#ifndef MRMS_SIM_RENDER_OFFSCREEN_CONTEXT_H_
#define MRMS_SIM_RENDER_OFFSCREEN_CONTEXT_H_

// A software OpenGL context (Mesa OSMesa: no display, no GPU) together with MuJoCo's
// renderer state (mjrContext) for one model at a time, drawing into MuJoCo's offscreen
// framebuffer.

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <vector>

struct osmesa_context;  // from GL/osmesa.h, kept out of this header

namespace mrms::render {

// Whether this build has the off-screen renderer (CMake option MRMS_WITH_RENDERING). Without
// it the OffscreenContext constructor throws ExternalToolError.
bool offscreen_rendering_built();

// RAII owner of an OSMesa context and an mjrContext made for model m.
//
// Threading: an OpenGL context is current on one thread at a time. Create, use and
// destroy an OffscreenContext on one thread; for parallel rendering create one per
// thread. Instances are not safe to share between threads. Several instances may live on
// one thread: every entry point of the render layer calls make_current() first.
//
// All OpenGL calls of the render layer live here and go through OSMesaGetProcAddress, as
// MuJoCo's own loader does, so they reach OSMesa even if the binary also links libGL
// (whose exported gl* symbols would otherwise win and draw nothing without a GLX context).
//
// MuJoCo reports GL failures inside mjr_makeContext through mju_error, which exits the
// process unless the application installed mju_user_error.
//
// Cost: a new OSMesa context compiles its shaders (llvmpipe's JIT) on first use, about
// 0.3 s of CPU for a MuJoCo scene, while a new mjrContext in an existing context takes a
// tenth of that. Renderers that draw several models in turn (the clips of one run) keep
// one context and call set_model.
class OffscreenContext {
 public:
  // Creates a context for frames of width_px x height_px for model m (m must outlive it).
  // Throws std::invalid_argument if the size exceeds the model's offscreen buffer, which
  // MuJoCo sizes from <visual><global offwidth=".." offheight=".."/> (default 640x480):
  // scenes that want larger frames must set those attributes. Throws std::runtime_error if
  // OSMesa or MuJoCo cannot create the context. font_scale is an mjtFontScale value.
  OffscreenContext(const mjModel* m, int width_px, int height_px,
                   int font_scale = mjFONTSCALE_150);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Replaces the model: frees the mjrContext and makes one for m (m must outlive it), in the
  // same OpenGL context. Same checks as the constructor; a no-op if m is the current model.
  void set_model(const mjModel* m);

  // Makes this context current on the calling thread and selects the offscreen buffer.
  void make_current();

  // MuJoCo's render context, valid while this object lives.
  mjrContext* mjr_context() { return &mjr_context_; }
  const mjrContext* mjr_context() const { return &mjr_context_; }

  // Fills every pixel that no geometry was drawn on (depth still at the far plane) with a
  // vertical gradient from bottom_rgb to top_rgb ([0, 1] each). Call after mjr_render and
  // before mjr_readPixels; it works on the multisampled buffer, so edges blend correctly.
  void paint_background(const std::array<float, 3>& top_rgb, const std::array<float, 3>& bottom_rgb);
  // The same inside viewport only (OpenGL pixels: origin bottom left).
  void paint_background(const mjrRect& viewport, const std::array<float, 3>& top_rgb,
                        const std::array<float, 3>& bottom_rgb);

  const mjModel* model() const { return m_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  void make_mjr_context(const mjModel* m);

  const mjModel* m_;
  int width_px_;
  int height_px_;
  int font_scale_;
  osmesa_context* osmesa_{nullptr};
  std::vector<unsigned char> window_rgba_;  // OSMesa's default framebuffer (unused by us)
  mjrContext mjr_context_;
  struct GlFunctions;
  std::unique_ptr<GlFunctions> gl_;  // entry points resolved through OSMesa
};

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_OFFSCREEN_CONTEXT_H_
