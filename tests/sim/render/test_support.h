#ifndef MRMS_TESTS_SIM_RENDER_TEST_SUPPORT_H_
#define MRMS_TESTS_SIM_RENDER_TEST_SUPPORT_H_

// Shared by the render tests and the render benchmark: a small self-made scene and a
// scratch directory for output files.

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/image.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms::render::testing {

// A red box standing in for the robot (slide joint along x), a blue pendulum bob on a
// hinge, a small green marker where contact would happen, on a grey floor. At qpos = 0
// the geom centres are at the positions below; heights differ so that an image flipped
// upside down is detected.
inline constexpr std::array<double, 3> kRobotBoxCenter_W_m{-0.45, 0.0, 0.55};
inline constexpr double kRobotBoxHalfSize_m = 0.15;
inline constexpr std::array<double, 3> kBobCenter_W_m{0.45, 0.0, 0.25};
inline constexpr double kBobRadius_m = 0.12;
inline constexpr std::array<double, 3> kMarkerCenter_W_m{0.0, 0.0, 0.85};
inline constexpr double kMarkerRadius_m = 0.06;

inline constexpr const char* kTestSceneXml = R"(
<mujoco model="render_test_scene">
  <visual>
    <global offwidth="640" offheight="480" fovy="45"/>
  </visual>
  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1" directional="true" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.72 0.72 0.72 1"/>
    <body name="robot" pos="-0.45 0 0.55">
      <joint name="robot_x" type="slide" axis="1 0 0"/>
      <geom name="robot_box" type="box" size="0.15 0.15 0.15" rgba="0.85 0.1 0.1 1" mass="5"/>
    </body>
    <body name="pendulum" pos="0.45 0 0.85">
      <joint name="pendulum_hinge" type="hinge" axis="0 1 0" damping="0.01"/>
      <geom name="rod" type="capsule" fromto="0 0 0 0 0 -0.48" size="0.01" rgba="0.4 0.4 0.4 1" mass="0.05"/>
      <geom name="bob" type="sphere" pos="0 0 -0.6" size="0.12" rgba="0.1 0.2 0.9 1" mass="1"/>
    </body>
    <geom name="contact_marker" type="sphere" pos="0 0 0.85" size="0.06" rgba="0.1 0.75 0.15 1"
          contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
)";

using ModelPtr = MjModelPtr;
using DataPtr = MjDataPtr;

inline ModelPtr load_test_scene() {
  return load_model_from_xml(kTestSceneXml);
}

// Scratch directory removed at the end, unless MRMS_KEEP_TEST_OUTPUT is set (then its
// path is printed so the files can be inspected).
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& tag) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("mrms-" + tag + "-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error("mkdtemp failed for " + pattern);
    }
    path_ = name.data();
    keep_ = std::getenv("MRMS_KEEP_TEST_OUTPUT") != nullptr;
    if (keep_) {
      std::cout << "test output kept in " << path_ << "\n";
    }
  }
  ~ScratchDirectory() {
    if (!keep_) {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
    }
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool keep_{false};
};

// A synthetic frame: a soft gradient with a dark square whose position depends on index,
// so consecutive frames differ (the encoder cannot collapse them).
inline Image make_test_pattern(int width_px, int height_px, int index) {
  Image image{width_px, height_px, std::vector<std::uint8_t>(3u * width_px * height_px)};
  const int square_px = height_px / 4;
  const int x0 = (index * 7) % (width_px - square_px);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      std::uint8_t* p = &image.rgb[3u * (static_cast<std::size_t>(y) * width_px + x)];
      const bool in_square = x >= x0 && x < x0 + square_px && y >= square_px && y < 2 * square_px;
      p[0] = in_square ? 20 : static_cast<std::uint8_t>(255 * x / width_px);
      p[1] = in_square ? 20 : static_cast<std::uint8_t>(255 * y / height_px);
      p[2] = in_square ? 20 : 160;
    }
  }
  return image;
}

}  // namespace mrms::render::testing

#endif  // MRMS_TESTS_SIM_RENDER_TEST_SUPPORT_H_
