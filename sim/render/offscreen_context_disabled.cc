// OffscreenContext of a build without OSMesa (-DMRMS_WITH_RENDERING=OFF): no context can
// be made; callers check offscreen_rendering_built() first and tell the user.

#include "sim/render/offscreen_context.h"

#include "src/common/errors.h"

struct osmesa_context {};

namespace mrms::render {

struct OffscreenContext::GlFunctions {};

bool offscreen_rendering_built() { return false; }

OffscreenContext::OffscreenContext(const mjModel* m, int width_px, int height_px, int font_scale)
    : m_(m), width_px_(width_px), height_px_(height_px), font_scale_(font_scale) {
  throw ExternalToolError("off-screen rendering is not built in (configured with -DMRMS_WITH_RENDERING=OFF)");
}

// never reached: the constructor always throws
OffscreenContext::~OffscreenContext() = default;
void OffscreenContext::make_current() {}
void OffscreenContext::set_model(const mjModel*) {}
void OffscreenContext::make_mjr_context(const mjModel*) {}
void OffscreenContext::paint_background(const std::array<float, 3>&, const std::array<float, 3>&) {}
void OffscreenContext::paint_background(const mjrRect&, const std::array<float, 3>&, const std::array<float, 3>&) {}

}  // namespace mrms::render
