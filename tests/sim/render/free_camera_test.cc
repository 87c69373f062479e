#include "sim/render/free_camera.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <vector>

#include "sim/render/frame_renderer.h"
#include "tests/sim/render/test_support.h"

namespace mrms::render {
namespace {

// MuJoCo computes its camera in float; 1e-5 is ~100 float ulps at unit scale
constexpr double kFloatTolerance = 1e-5;

TEST(FreeCameraTest, AxesAndPositionMatchMujocosFreeCamera) {
  // independent route: MuJoCo's own mjv_updateScene on the same camera parameters
  const testing::ModelPtr m = testing::load_test_scene();
  testing::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(m.get(), &scene, 100);
  mjvOption option;
  mjv_defaultOption(&option);

  const double cases[][2] = {{90.0, -20.0}, {0.0, 0.0}, {135.0, -45.0}, {-60.0, 30.0}};
  for (const auto& [azimuth_deg, elevation_deg] : cases) {
    SCOPED_TRACE("azimuth " + std::to_string(azimuth_deg) + " elevation " + std::to_string(elevation_deg));
    FreeCamera camera;
    camera.lookat_W_m = {0.3, -0.2, 0.5};
    camera.distance_m = 2.5;
    camera.azimuth_deg = azimuth_deg;
    camera.elevation_deg = elevation_deg;
    mjvCamera mjv_camera = to_mjv_camera(camera);
    mjv_updateScene(m.get(), d.get(), &option, nullptr, &mjv_camera, mjCAT_ALL, &scene);

    const CameraAxes axes = camera_axes(azimuth_deg, elevation_deg);
    const Vec3 p_WC = camera_position_W_m(camera);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(axes.forward_W[i], scene.camera[0].forward[i], kFloatTolerance);
      EXPECT_NEAR(axes.up_W[i], scene.camera[0].up[i], kFloatTolerance);
      // the two eyes sit ipd/2 either side of the head position
      const double head_i = 0.5 * (scene.camera[0].pos[i] + scene.camera[1].pos[i]);
      EXPECT_NEAR(p_WC[i], head_i, kFloatTolerance);
    }
  }
  // the frustum convention FrameRenderer overrides: top = near tan(fovy / 2), symmetric
  const double half_fovy_rad = 0.5 * m->vis.global.fovy * M_PI / 180.0;
  EXPECT_NEAR(scene.camera[0].frustum_top / scene.camera[0].frustum_near, std::tan(half_fovy_rad),
              kFloatTolerance);
  EXPECT_NEAR(scene.camera[0].frustum_bottom, -scene.camera[0].frustum_top, kFloatTolerance);
  EXPECT_EQ(scene.camera[0].frustum_center, 0.0f);
  mjv_freeScene(&scene);
}

TEST(FreeCameraTest, ProjectionOfLookatAndOffsetsIsAnalytic) {
  FreeCamera camera;
  camera.lookat_W_m = {1.0, 2.0, 0.5};
  camera.distance_m = 3.0;
  camera.azimuth_deg = 90.0;  // forward +y, right +x, up +z
  camera.elevation_deg = 0.0;
  camera.fovy_deg = 60.0;
  const int width = 640;
  const int height = 480;
  const double focal_px = 0.5 * height / std::tan(M_PI / 6.0);

  const auto center = project_to_pixel(camera, camera.lookat_W_m, width, height);
  ASSERT_TRUE(center.has_value());
  EXPECT_NEAR((*center)[0], 320.0, 1e-9);
  EXPECT_NEAR((*center)[1], 240.0, 1e-9);

  // 0.2 m to the right and 0.1 m up at the lookat depth
  const auto offset = project_to_pixel(camera, {1.2, 2.0, 0.6}, width, height);
  ASSERT_TRUE(offset.has_value());
  EXPECT_NEAR((*offset)[0], 320.0 + focal_px * 0.2 / 3.0, 1e-9);
  EXPECT_NEAR((*offset)[1], 240.0 - focal_px * 0.1 / 3.0, 1e-9);

  // behind the camera
  EXPECT_FALSE(project_to_pixel(camera, {1.0, -2.0, 0.5}, width, height).has_value());
}

TEST(FreeCameraTest, FramedPointsFillTheUsableImageExactly) {
  const std::vector<Vec3> points = {{-0.5, 0.0, 0.4}, {0.6, 0.1, 0.3}, {0.0, -0.2, 1.1}, {0.2, 0.3, 0.0}};
  FramingOptions options;
  options.azimuth_deg = 120.0;
  options.elevation_deg = -30.0;
  options.fovy_deg = 45.0;
  options.aspect = 16.0 / 9.0;
  options.margin_fraction = 0.1;
  options.min_distance_m = 0.0;
  const FreeCamera camera = frame_points(points, options);

  const int height = 900;
  const int width = 1600;
  // normalised image coordinates: |u| <= 1 - margin inside the usable area
  double largest = 0.0;
  for (const Vec3& p : points) {
    const auto px = project_to_pixel(camera, p, width, height);
    ASSERT_TRUE(px.has_value());
    const double u = std::abs((*px)[0] - 0.5 * width) / (0.5 * width);
    const double v = std::abs((*px)[1] - 0.5 * height) / (0.5 * height);
    EXPECT_LE(u, 1.0 - options.margin_fraction + 1e-12);
    EXPECT_LE(v, 1.0 - options.margin_fraction + 1e-12);
    largest = std::max({largest, u, v});
  }
  // minimal distance: some point touches the margin (closed-form bound, rounding only)
  EXPECT_NEAR(largest, 1.0 - options.margin_fraction, 1e-12);
}

TEST(FreeCameraTest, FramingRejectsBadInput) {
  EXPECT_THROW(frame_points(std::span<const Vec3>{}), std::invalid_argument);
  const Vec3 point{0.0, 0.0, 0.0};
  FramingOptions options;
  options.fovy_deg = 0.0;
  EXPECT_THROW(frame_points({&point, 1}, options), std::invalid_argument);
  options = {};
  options.elevation_deg = 90.0;
  EXPECT_THROW(frame_points({&point, 1}, options), std::invalid_argument);
}

TEST(FreeCameraTest, SinglePointKeepsTheMinimumDistance) {
  const Vec3 point{0.1, 0.2, 0.3};
  FramingOptions options;
  options.min_distance_m = 0.7;
  const FreeCamera camera = frame_points({&point, 1}, options);
  EXPECT_NEAR(camera.distance_m, 0.7, 1e-12);
  EXPECT_EQ(camera.lookat_W_m, point);
}

}  // namespace
}  // namespace mrms::render
