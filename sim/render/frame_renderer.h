#ifndef MRMS_SIM_RENDER_FRAME_RENDERER_H_
#define MRMS_SIM_RENDER_FRAME_RENDERER_H_

// Rendering one simulation state (mjModel + mjData) seen from one or several free cameras
// into an RGB image, styled for printed reports: light background, even lighting, text
// overlays, and line plots (MuJoCo's mjr_figure) in panels of the same frame.

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sim/render/free_camera.h"
#include "sim/render/image.h"
#include "sim/render/line_plot.h"
#include "sim/render/offscreen_context.h"

namespace mrms::render {

// MuJoCo's free camera with the pose of camera (its field of view is not part of
// mjvCamera in MuJoCo 2.2: FrameRenderer sets the frustum itself).
mjvCamera to_mjv_camera(const FreeCamera& camera);

// Corner of the frame a text overlay is drawn in.
enum class OverlayCorner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

// MuJoCo's overlay fonts.
enum class OverlayFont { kNormal, kShadow, kBig };

// A two-column text box (label, value per row), drawn with mjr_overlay.
struct TextOverlay {
  std::vector<std::pair<std::string, std::string>> rows;  // e.g. {"time", "12.0 ms"}
  OverlayCorner corner{OverlayCorner::kTopLeft};
  OverlayFont font{OverlayFont::kNormal};
};

// A rectangle of the frame in pixels, top-left origin (as Image rows): columns
// [left_px, left_px + width_px), rows [top_px, top_px + height_px).
struct PixelRect {
  int left_px{0};
  int top_px{0};
  int width_px{0};
  int height_px{0};
};

// One camera's view of the state, drawn into rect of the frame with its own overlays (their
// corners are the rect's). The camera's aspect is the rect's: frame it with
// FramingOptions::aspect = width / height of the rect.
struct SceneView {
  PixelRect rect;
  FreeCamera camera;
  std::vector<TextOverlay> overlays;
  // geoms of these groups are drawn with this alpha (a close-up sees through what would
  // hide the contact); empty: all opaque as the model says
  std::vector<int> translucent_geom_groups;
  float translucent_alpha{0.3f};
};

// A line plot drawn into rect of the frame.
struct PlotPanel {
  PixelRect rect;
  const LinePlot* plot{nullptr};
};

// Look of the rendered frames. The defaults aim at a printed report: MuJoCo's default
// black background wastes toner and hides dark geoms, so the model's skybox is turned off
// and a light vertical gradient is painted behind the scene instead; the headlight is
// raised so that shaded faces stay readable in greyscale.
struct RenderStyle {
  bool light_background{true};                              // paint the gradient below
  std::array<float, 3> background_top_rgb{1.0f, 1.0f, 1.0f};  // [0, 1]
  std::array<float, 3> background_bottom_rgb{0.84f, 0.87f, 0.91f};
  bool override_headlight{true};                             // replace the model's headlight
  std::array<float, 3> headlight_ambient_rgb{0.35f, 0.35f, 0.35f};
  std::array<float, 3> headlight_diffuse_rgb{0.55f, 0.55f, 0.55f};
  std::array<float, 3> headlight_specular_rgb{0.15f, 0.15f, 0.15f};
  bool shadows{true};
  bool reflections{false};  // floor reflections clutter a printed still
  int max_geoms{4000};      // capacity of the abstract scene
  int font_scale{mjFONTSCALE_150};  // mjtFontScale; 150 reads well at 640x480
};

// A copy of a model in the report palette: the robot's near-white links (geom group 1, where
// urdf_to_mjcf puts the robot's geoms) drawn mid grey, which survives the light background
// and greyscale printing; the dark hand keeps its colour and the physics is untouched (only
// geom_rgba differs).
struct ModelCopyDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelCopy = std::unique_ptr<mjModel, ModelCopyDeleter>;
ModelCopy report_palette_copy(const mjModel* m);

// Renders states of one model into images of a fixed, even size. Owns its OpenGL
// context, so the threading rules of OffscreenContext apply: one renderer per thread.
class FrameRenderer {
 public:
  // Throws std::invalid_argument for odd or non-positive sizes (naming the value) or a size
  // beyond the model's offscreen buffer (see OffscreenContext); m must outlive the renderer.
  FrameRenderer(const mjModel* m, int width_px, int height_px, const RenderStyle& style = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders the state in d (the caller has run mj_forward or mj_kinematics on it) seen from
  // camera, with the overlays drawn on top. MuJoCo's mjv_updateScene takes a non-const
  // mjData but only reads the state. The image is top-row-first.
  Image render(mjData* d, const FreeCamera& camera, std::span<const TextOverlay> overlays = {});

  // As render(), reusing image's storage (no allocation once it has the right size).
  void render_into(mjData* d, const FreeCamera& camera, std::span<const TextOverlay> overlays,
                   Image& image);

  // A composite frame: every view of the state in d, then every plot panel, read back once.
  // Pixels covered by no view or panel are the background gradient's top colour. Throws
  // std::invalid_argument for a rect outside the frame or empty, a plot beyond MuJoCo's
  // figure limits (line_plot.h), or a bad camera, naming the item.
  void render_composite_into(mjData* d, std::span<const SceneView> views,
                             std::span<const PlotPanel> plots, Image& image);

  // Renders states of m from now on (same frame size; m must outlive the renderer), keeping
  // the OpenGL context and so its compiled shaders (OffscreenContext::set_model).
  void set_model(const mjModel* m);

  // MuJoCo visualisation options (which groups, contact points/forces, frames to show).
  mjvOption& visual_options() { return option_; }

  int width_px() const { return context_.width_px(); }
  int height_px() const { return context_.height_px(); }

 private:
  void apply_headlight();
  void draw_view(mjData* d, const SceneView& view);
  void draw_overlays(const mjrRect& viewport, std::span<const TextOverlay> overlays);
  void draw_plot(const PlotPanel& panel);
  mjrRect to_viewport(const PixelRect& rect, const std::string& what) const;
  void read_frame(Image& image);

  const mjModel* m_;
  RenderStyle style_;
  OffscreenContext context_;
  mjvScene scene_;
  mjvOption option_;
  std::vector<unsigned char> rgb_bottom_first_;  // what mjr_readPixels returns
  std::string overlay_labels_;                   // reused text buffers
  std::string overlay_values_;
  std::unique_ptr<mjvFigure> figure_;            // ~800 kB: made once, filled per plot
  std::vector<SceneView> single_view_;           // render_into's one full-frame view
};

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_FRAME_RENDERER_H_
