#ifndef MRMS_SIM_RENDER_FREE_CAMERA_H_
#define MRMS_SIM_RENDER_FREE_CAMERA_H_

// A MuJoCo-style free camera (orbiting a lookat point) and the geometry around it:
// its axes, pinhole projection to pixels, and framing a set of world points.
// Pure math, no OpenGL, so it can be tested and used without a rendering context.

#include <array>
#include <optional>
#include <span>

namespace mrms::render {

using Vec3 = std::array<double, 3>;

// Free camera looking at lookat_W_m from distance_m, with MuJoCo's conventions:
// azimuth about world z (0 deg looks along +x, 90 deg along +y), elevation about the
// camera's horizontal axis (negative looks down), vertical field of view fovy_deg.
struct FreeCamera {
  Vec3 lookat_W_m{0.0, 0.0, 0.0};  // point the camera looks at, in world W [m]
  double distance_m{2.0};          // camera-to-lookat distance [m]
  double azimuth_deg{90.0};        // [deg]
  double elevation_deg{-20.0};     // [deg], in (-90, 90)
  double fovy_deg{45.0};           // vertical field of view [deg], in (0, 180)
};

// Orthonormal camera axes expressed in world W; right = forward x up.
struct CameraAxes {
  Vec3 forward_W;  // viewing direction
  Vec3 up_W;       // image up
  Vec3 right_W;    // image right
};

// Axes of a free camera with the given azimuth and elevation [deg], as mjv_updateCamera
// computes them (forward = (cos e cos a, cos e sin a, sin e)).
CameraAxes camera_axes(double azimuth_deg, double elevation_deg);

// Camera centre p_WC = lookat - distance * forward, in world W [m].
Vec3 camera_position_W_m(const FreeCamera& camera);

// Pinhole projection of p_W_m to pixel coordinates (x to the right from the left edge,
// y downwards from the top edge, pixel i spans [i, i+1)) in a width_px x height_px image.
// Horizontal and vertical pixel scales are equal, as MuJoCo matches the horizontal
// frustum to the aspect ratio. nullopt if the point is not in front of the camera.
std::optional<std::array<double, 2>> project_to_pixel(const FreeCamera& camera, const Vec3& p_W_m,
                                                       int width_px, int height_px);

// How frame_points places the camera.
struct FramingOptions {
  double azimuth_deg{90.0};      // viewing direction kept fixed [deg]
  double elevation_deg{-20.0};   // [deg]
  double fovy_deg{45.0};         // [deg]
  double aspect{4.0 / 3.0};      // image width / height
  double margin_fraction{0.15};  // fraction of the half-image kept free at each border
  double padding_m{0.0};         // treat each point as a ball of this radius [m]
  double min_distance_m{0.3};    // every point at least this far in front of the camera [m]
};

// Free camera with the given direction and field of view that looks at the centre of the
// points' bounding box from the smallest distance at which every point (with padding)
// projects inside the image minus the margins. Throws std::invalid_argument for an empty
// point set or out-of-range options, naming the field.
FreeCamera frame_points(std::span<const Vec3> p_W_m, const FramingOptions& options = {});

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_FREE_CAMERA_H_
