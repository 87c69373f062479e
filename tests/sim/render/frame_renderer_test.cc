#include "sim/render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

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


// The pixels of image inside rect, as an image of their own.
Image crop(const Image& image, const PixelRect& rect) {
  Image out;
  out.width = rect.width_px;
  out.height = rect.height_px;
  for (int y = rect.top_px; y < rect.top_px + rect.height_px; ++y) {
    const auto row = image.rgb.begin() + 3 * (static_cast<std::ptrdiff_t>(y) * image.width + rect.left_px);
    out.rgb.insert(out.rgb.end(), row, row + 3 * rect.width_px);
  }
  return out;
}

TEST_F(FrameRendererTest, CompositeViewsShowTheSceneInTheirOwnRects) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  // two half-width views: the same camera left, one framed on the green marker right
  std::vector<SceneView> views(2);
  views[0].rect = {0, 0, kWidth / 2, kHeight};
  views[0].camera = camera_;
  views[1].rect = {kWidth / 2, 0, kWidth / 2, kHeight};
  FramingOptions framing;
  framing.azimuth_deg = 90.0;
  framing.aspect = 0.5 * kWidth / kHeight;
  framing.padding_m = 2.0 * testing::kMarkerRadius_m;
  const Vec3 marker[] = {testing::kMarkerCenter_W_m};
  views[1].camera = frame_points(marker, framing);
  Image image;
  renderer.render_composite_into(d_.get(), views, {}, image);
  ASSERT_EQ(image.width, kWidth);

  const Image left = crop(image, views[0].rect);
  const Image right = crop(image, views[1].rect);
  // left: each object where the camera projects it into a rect of that size
  for (const auto& [name, is_member, center_W_m] :
       {std::tuple<const char*, std::function<bool(const std::uint8_t*)>, Vec3>{"red", is_red,
                                                                                  testing::kRobotBoxCenter_W_m},
        {"green", is_green, testing::kMarkerCenter_W_m}}) {
    SCOPED_TRACE(name);
    const Blob blob = find_blob(left, is_member);
    const auto expected_px = project_to_pixel(camera_, center_W_m, kWidth / 2, kHeight);
    ASSERT_TRUE(expected_px.has_value());
    EXPECT_GT(blob.count, 50);
    EXPECT_NEAR(blob.x_px, (*expected_px)[0], 12.0);
    EXPECT_NEAR(blob.y_px, (*expected_px)[1], 12.0);
  }
  // right: the framed ball (the marker's radius doubled by the padding) spans the narrow
  // side less the margins, (1 - 0.15) of the half-width, so the marker's disc has a radius of
  // half that: pi (0.5 0.85 w / 2)^2 = 14,500 px for w = 320; shading may lose a few
  const Blob close = find_blob(right, is_green);
  const double disc_radius_px = 0.5 * (1.0 - framing.margin_fraction) * 0.5 * right.width;
  EXPECT_GT(close.count, 0.9 * M_PI * disc_radius_px * disc_radius_px);
  EXPECT_LT(close.count, 1.1 * M_PI * disc_radius_px * disc_radius_px);
  EXPECT_NEAR(close.x_px, 0.5 * right.width, 0.1 * right.width);
  EXPECT_NEAR(close.y_px, 0.5 * right.height, 0.1 * right.height);
  // and the close-up's marker is bigger than the wide view's by the framing's zoom
  EXPECT_GT(close.count, 10 * find_blob(left, is_green).count);
}

TEST_F(FrameRendererTest, PlotPanelDrawsItsLinesInsideItsRectOnly) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  LinePlot plot;
  plot.title = "force [N]";
  plot.x_range = {0.0, 10.0};
  plot.y_range = {0.0, 100.0};
  // a red horizontal line at 50 across the whole range
  plot.lines.push_back({"flat", {0.9f, 0.05f, 0.05f}, {{0.0, 50.0}, {10.0, 50.0}}});
  const PlotPanel panel{{0, kHeight / 2, kWidth, kHeight / 2}, &plot};
  Image image;
  renderer.render_composite_into(d_.get(), {}, {&panel, 1}, image);

  int red_outside = 0, not_white_outside = 0;
  int red_count = 0, red_min_y = kHeight, red_max_y = 0, red_min_x = kWidth, red_max_x = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = &image.rgb[3u * (static_cast<std::size_t>(y) * kWidth + x)];
      const bool inside = y >= kHeight / 2;
      if (!inside) {
        red_outside += is_red(p);
        not_white_outside += (p[0] != 255 || p[1] != 255 || p[2] != 255);
        continue;
      }
      // the legend's name is drawn in the line's colour too: count the line's rows only
      if (is_red(p) && x < kWidth / 2) {
        ++red_count;
        red_min_y = std::min(red_min_y, y);
        red_max_y = std::max(red_max_y, y);
        red_min_x = std::min(red_min_x, x);
        red_max_x = std::max(red_max_x, x);
      }
    }
  }
  // no view: everything above the panel is the background's top colour (white)
  EXPECT_EQ(red_outside, 0);
  EXPECT_EQ(not_white_outside, 0);
  // a thin horizontal band (line width 2.5 px) across the left half of the panel
  EXPECT_GT(red_count, kWidth / 4);
  EXPECT_LE(red_max_y - red_min_y, 6);
  EXPECT_GT(red_max_x - red_min_x, kWidth / 3);
  // at the pane's middle: between a quarter and three quarters of the panel's height
  EXPECT_GT(red_min_y, kHeight / 2 + kHeight / 8);
  EXPECT_LT(red_max_y, kHeight - kHeight / 8);
}

TEST_F(FrameRendererTest, CompositeRejectsRectsOutsideTheFrame) {
  FrameRenderer renderer(m_.get(), kWidth, kHeight);
  std::vector<SceneView> views(1);
  views[0].camera = camera_;
  views[0].rect = {kWidth / 2, 0, kWidth, kHeight};
  Image image;
  try {
    renderer.render_composite_into(d_.get(), views, {}, image);
    FAIL() << "a rect beyond the frame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SceneView 0 rect"), std::string::npos) << e.what();
  }
  LinePlot plot;
  const PlotPanel empty{{0, 0, 0, 10}, &plot};
  EXPECT_THROW(renderer.render_composite_into(d_.get(), {}, {&empty, 1}, image), std::invalid_argument);
}

TEST_F(FrameRendererTest, SetModelRendersAsAFreshRendererWould) {
  // a second model: the bob recoloured green-blue, so the two models' frames differ
  ModelPtr other(mj_copyModel(nullptr, m_.get()));
  const int bob = mj_name2id(other.get(), mjOBJ_GEOM, "bob");
  ASSERT_GE(bob, 0);
  other->geom_rgba[4 * bob + 1] = 0.8f;
  DataPtr other_d(mj_makeData(other.get()));
  mj_forward(other.get(), other_d.get());

  FrameRenderer reused(m_.get(), kWidth, kHeight);
  const Image first = reused.render(d_.get(), camera_);
  reused.set_model(other.get());
  const Image switched = reused.render(other_d.get(), camera_);
  FrameRenderer fresh(other.get(), kWidth, kHeight);
  EXPECT_EQ(switched.rgb, fresh.render(other_d.get(), camera_).rgb);
  EXPECT_NE(switched.rgb, first.rgb);
  reused.set_model(m_.get());
  EXPECT_EQ(reused.render(d_.get(), camera_).rgb, first.rgb);
}

}  // namespace
}  // namespace mrms::render
