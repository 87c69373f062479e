#include "sim/render/free_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mrms::render {

namespace {

double deg_to_rad(double angle_deg) {
  return angle_deg * std::numbers::pi / 180.0;
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 subtract(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

void require_in_open_range(const char* field, double value, double lo, double hi) {
  if (!(value > lo && value < hi)) {
    throw std::invalid_argument(std::string(field) + ": expected a value in (" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "), got " + std::to_string(value));
  }
}

}  // namespace

CameraAxes camera_axes(double azimuth_deg, double elevation_deg) {
  const double ca = std::cos(deg_to_rad(azimuth_deg));
  const double sa = std::sin(deg_to_rad(azimuth_deg));
  const double ce = std::cos(deg_to_rad(elevation_deg));
  const double se = std::sin(deg_to_rad(elevation_deg));
  CameraAxes axes;
  axes.forward_W = {ce * ca, ce * sa, se};
  axes.up_W = {-se * ca, -se * sa, ce};
  axes.right_W = cross(axes.forward_W, axes.up_W);
  return axes;
}

Vec3 camera_position_W_m(const FreeCamera& camera) {
  const CameraAxes axes = camera_axes(camera.azimuth_deg, camera.elevation_deg);
  Vec3 p_WC;
  for (int i = 0; i < 3; ++i) {
    p_WC[i] = camera.lookat_W_m[i] - camera.distance_m * axes.forward_W[i];
  }
  return p_WC;
}

std::optional<std::array<double, 2>> project_to_pixel(const FreeCamera& camera, const Vec3& p_W_m,
                                                       int width_px, int height_px) {
  const CameraAxes axes = camera_axes(camera.azimuth_deg, camera.elevation_deg);
  const Vec3 p_CP_W = subtract(p_W_m, camera_position_W_m(camera));
  const double depth_m = dot(p_CP_W, axes.forward_W);
  if (depth_m <= 0.0) {
    return std::nullopt;
  }
  // focal length in pixels from the vertical field of view
  const double focal_px = 0.5 * height_px / std::tan(0.5 * deg_to_rad(camera.fovy_deg));
  const double x_px = 0.5 * width_px + focal_px * dot(p_CP_W, axes.right_W) / depth_m;
  const double y_px = 0.5 * height_px - focal_px * dot(p_CP_W, axes.up_W) / depth_m;
  return std::array<double, 2>{x_px, y_px};
}

FreeCamera frame_points(std::span<const Vec3> p_W_m, const FramingOptions& options) {
  if (p_W_m.empty()) {
    throw std::invalid_argument("frame_points: expected at least one point, got none");
  }
  require_in_open_range("FramingOptions.elevation_deg", options.elevation_deg, -90.0, 90.0);
  require_in_open_range("FramingOptions.fovy_deg", options.fovy_deg, 0.0, 180.0);
  require_in_open_range("FramingOptions.aspect", options.aspect, 0.0, 1e6);
  require_in_open_range("FramingOptions.margin_fraction", options.margin_fraction, -1e-12, 1.0);

  // look at the bounding-box centre so the points are spread symmetrically
  Vec3 lo = p_W_m[0];
  Vec3 hi = p_W_m[0];
  for (const Vec3& p : p_W_m) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  FreeCamera camera;
  camera.azimuth_deg = options.azimuth_deg;
  camera.elevation_deg = options.elevation_deg;
  camera.fovy_deg = options.fovy_deg;
  for (int i = 0; i < 3; ++i) {
    camera.lookat_W_m[i] = 0.5 * (lo[i] + hi[i]);
  }

  // A point q (relative to lookat) sits at depth d + q.f; it is inside the usable image if
  // |q.r| <= tan_h (d + q.f) and |q.u| <= tan_v (d + q.f), which is linear in d, so the
  // smallest valid distance is the largest per-point bound.
  const CameraAxes axes = camera_axes(options.azimuth_deg, options.elevation_deg);
  const double tan_v = std::tan(0.5 * deg_to_rad(options.fovy_deg)) * (1.0 - options.margin_fraction);
  const double tan_h = tan_v * options.aspect;
  double distance_m = 0.0;
  for (const Vec3& p : p_W_m) {
    const Vec3 q = subtract(p, camera.lookat_W_m);
    const double along_m = dot(q, axes.forward_W);
    const double right_m = std::abs(dot(q, axes.right_W)) + options.padding_m;
    const double up_m = std::abs(dot(q, axes.up_W)) + options.padding_m;
    distance_m = std::max({distance_m, right_m / tan_h - along_m, up_m / tan_v - along_m,
                           options.min_distance_m + options.padding_m - along_m});
  }
  camera.distance_m = distance_m;
  return camera;
}

}  // namespace mrms::render
