#include "sim/render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

#include "sim/render/free_camera.h"
#include "tests/sim/render/test_support.h"

namespace mrms::render {
namespace {

using testing::DataPtr;
using testing::load_test_scene;
using testing::ModelPtr;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// Colour classes of the test scene's geoms. The thresholds separate a saturated geom colour,
// shaded anywhere between 30 % and 100 % brightness, from the grey floor, the grey rod
// and the near-white background, whose channels differ by less than 10 %.
bool is_red(const std::uint8_t* p) { return p[0] > 60 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
bool is_blue(const std::uint8_t* p) { return p[2] > 60 && p[2] > 2 * p[0] && p[2] > p[1] + p[1] / 2; }
bool is_green(const std::uint8_t* p) { return p[1] > 60 && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }

struct Blob {
  int count{0};
  double x_px{0.0};  // centroid, same pixel convention as project_to_pixel
  double y_px{0.0};
  bool touches_border{false};
};

Blob find_blob(const Image& image, const std::function<bool(const std::uint8_t*)>& is_member) {
  Blob blob;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (is_member(&image.rgb[3u * (static_cast<std::size_t>(y) * image.width + x)])) {
        ++blob.count;
        blob.x_px += x + 0.5;
        blob.y_px += y + 0.5;
        if (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1) {
          blob.touches_border = true;
        }
      }
    }
  }
  if (blob.count > 0) {
    blob.x_px /= blob.count;
    blob.y_px /= blob.count;
  }
  return blob;
}

// Radius in pixels of a ball of radius r at p seen from camera (small-angle approximation).
double projected_radius_px(const FreeCamera& camera, const Vec3& p_W_m, double radius_m, int height_px) {
  const Vec3 p_WC = camera_position_W_m(camera);
  const double range_m = std::hypot(p_W_m[0] - p_WC[0], p_W_m[1] - p_WC[1], p_W_m[2] - p_WC[2]);
  const double focal_px = 0.5 * height_px / std::tan(0.5 * camera.fovy_deg * M_PI / 180.0);
  return focal_px * radius_m / range_m;
}

class FrameRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // the whole point of OSMesa: no X server, even if the developer has one
    ::unsetenv("DISPLAY");
    m_ = load_test_scene();
    d_ = DataPtr(mj_makeData(m_.get()));
    mj_forward(m_.get(), d_.get());
    camera_.lookat_W_m = {0.0, 0.0, 0.5};
    camera_.distance_m = 2.6;
    camera_.azimuth_deg = 90.0;  // looking along +y: world x to the right, z up
    camera_.elevation_deg = -12.0;
    camera_.fovy_deg = 45.0;
  }

  ModelPtr m_;
  DataPtr d_;
  FreeCamera camera_;
};

TEST_F(FrameRendererTest, RendersWithoutDisplayAndIsNotBlank) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  const Image image = renderer.render(d_.get(), camera_);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgb.size(), 3u * kWidth * kHeight);

  double sum = 0.0;
  double sum_sq = 0.0;
  for (const std::uint8_t v : image.rgb) {
    sum += v;
    sum_sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(image.rgb.size());
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  // a blank (single colour) frame has sd 0; floor, background and three coloured geoms
  // give tens of levels
  EXPECT_GT(sd, 20.0);
  // light background: the top-left corner is above the horizon and near white
  const std::uint8_t* corner = &image.rgb[0];
  EXPECT_GT(corner[0], 230);
  EXPECT_GT(corner[1], 230);
  EXPECT_GT(corner[2], 230);
}

TEST_F(FrameRendererTest, ObjectsAppearWhereTheCameraProjectsThem) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  const Image image = renderer.render(d_.get(), camera_);

  struct Expected {
    const char* name;
    std::function<bool(const std::uint8_t*)> is_member;
    Vec3 center_W_m;
    double radius_m;
  };
  const Expected objects[] = {
      {"red robot box", is_red, testing::kRobotBoxCenter_W_m, testing::kRobotBoxHalfSize_m},
      {"blue pendulum bob", is_blue, testing::kBobCenter_W_m, testing::kBobRadius_m},
      {"green contact marker", is_green, testing::kMarkerCenter_W_m, testing::kMarkerRadius_m},
  };
  for (const Expected& object : objects) {
    SCOPED_TRACE(object.name);
    const Blob blob = find_blob(image, object.is_member);
    const auto expected_px = project_to_pixel(camera_, object.center_W_m, kWidth, kHeight);
    ASSERT_TRUE(expected_px.has_value());
    const double radius_px = projected_radius_px(camera_, object.center_W_m, object.radius_m, kHeight);
    // the object covers roughly a disc of its projected radius; shading and perspective
    // move the classified area's centroid by a fraction of that radius
    EXPECT_GT(blob.count, 0.5 * M_PI * radius_px * radius_px);
    const double tolerance_px = 0.35 * radius_px + 2.0;
    EXPECT_NEAR(blob.x_px, (*expected_px)[0], tolerance_px);
    EXPECT_NEAR(blob.y_px, (*expected_px)[1], tolerance_px);
    EXPECT_FALSE(blob.touches_border);
  }
}

TEST_F(FrameRendererTest, FramedPointsAreAllInView) {
  // a camera from an unusual direction framed on the three objects must show all of them
  const Vec3 points[] = {testing::kRobotBoxCenter_W_m, testing::kBobCenter_W_m,
                         testing::kMarkerCenter_W_m};
  FramingOptions framing;
  framing.azimuth_deg = 130.0;
  framing.elevation_deg = -25.0;
  framing.fovy_deg = 40.0;
  framing.aspect = static_cast<double>(kWidth) / kHeight;
  framing.padding_m = testing::kRobotBoxHalfSize_m * std::sqrt(3.0);  // box corners
  const FreeCamera camera = frame_points(points, framing);

  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  const Image image = renderer.render(d_.get(), camera);
  for (const auto& [name, is_member] :
       {std::pair<const char*, std::function<bool(const std::uint8_t*)>>{"red", is_red},
        {"blue", is_blue},
        {"green", is_green}}) {
    SCOPED_TRACE(name);
    const Blob blob = find_blob(image, is_member);
    EXPECT_GT(blob.count, 100);
    EXPECT_FALSE(blob.touches_border);
  }
}

TEST_F(FrameRendererTest, OverlayDrawsOnlyInItsCorner) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  const Image plain = renderer.render(d_.get(), camera_);
  const TextOverlay overlay{{{"time", "12.5 ms"}, {"speed", "20x slow motion"}, {"force", "153 N"}},
                            OverlayCorner::kTopRight,
                            OverlayFont::kNormal};
  const Image annotated = renderer.render(d_.get(), camera_, {&overlay, 1});

  // count changed pixels per image quadrant
  int changed[2][2] = {{0, 0}, {0, 0}};
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = 3u * (static_cast<std::size_t>(y) * kWidth + x);
      if (plain.rgb[i] != annotated.rgb[i] || plain.rgb[i + 1] != annotated.rgb[i + 1] ||
          plain.rgb[i + 2] != annotated.rgb[i + 2]) {
        ++changed[y < kHeight / 2 ? 0 : 1][x < kWidth / 2 ? 0 : 1];
      }
    }
  }
  EXPECT_GT(changed[0][1], 500);  // top right: the text box
  EXPECT_EQ(changed[0][0], 0);
  EXPECT_EQ(changed[1][0], 0);
  EXPECT_EQ(changed[1][1], 0);
}

TEST_F(FrameRendererTest, SameStateRendersSameBytes) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  const Image first = renderer.render(d_.get(), camera_);
  const Image second = renderer.render(d_.get(), camera_);
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST_F(FrameRendererTest, RejectsOddSizesNamingTheValue) {
  try {
    FrameRenderer renderer(m_.get(), 641, 480);
    FAIL() << "odd width accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("641"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("width"), std::string::npos) << error.what();
  }
  try {
    FrameRenderer renderer(m_.get(), 640, 479);
    FAIL() << "odd height accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("479"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("height"), std::string::npos) << error.what();
  }
}

TEST_F(FrameRendererTest, RejectsSizeBeyondTheModelsOffscreenBuffer) {
  try {
    FrameRenderer renderer(m_.get(), 800, 600);
    FAIL() << "800x600 accepted with offwidth 640";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("offwidth"), std::string::npos) << error.what();
  }
}

TEST_F(FrameRendererTest, TwoRenderersOnOneThreadDoNotInterfere) {
  FrameRenderer small(m_.get(), 320, 240);
  FrameRenderer large(m_.get(), kWidth, kHeight);
  const Image before = small.render(d_.get(), camera_);
  (void)large.render(d_.get(), camera_);
  const Image after = small.render(d_.get(), camera_);
  EXPECT_EQ(after.width, 320);
  EXPECT_EQ(before.rgb, after.rgb);
}

}  // namespace
}  // namespace mrms::render
