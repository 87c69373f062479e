#pragma once
// Configuration of the workspace study (paper Figs. 6 and 7): the ISO 9283 cube, its grid,
// the tool orientation, the self-motion discretisation and the body region struck.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/robot/self_motion.h"

namespace mrms::workspace {

struct CubeConfig {
  // ISO 9283 reference cube of the Panda (paper Sec. V)
  Eigen::Vector3d centre_m{0.515, 0.0, 0.226};  // cube centre, base frame [m]
  double side_m{0.4};                           // edge length [m]
  int grid_points{9};                           // points per axis (>= 1; 1 = the centre only)
  // Tool orientation: the flange z axis points along -z0 (down, towards the floor the cube
  // sits above: at z = 0.026..0.426 m a tool pointing up would put the flange below the
  // TCP, down to 0.026 - 0.10 m, inside the table). The flange frame is Rx(pi) Rz(tool_yaw);
  // pi/4 aligns the hand frame (flange rotated by -pi/4) with the base x axis, as at the
  // Panda's ready posture.
  double tool_yaw_rad{0.7853981633974483};
  // task definition: "fixed_yaw" (the full flange pose above, 1-D self-motion) or
  // "tool_axis" (TCP position and tool axis down, yaw free: 2-D self-motion, tool_yaw_rad
  // unused; about kTaskYawSamples times the cost)
  std::string task{"fixed_yaw"};
  int q7_samples{72};            // self-motion samples (q7 grid) per point
  std::string point{"tcp"};      // point of interest for the metrics (Robot::point syntax)
  // body region struck: "paper_head" (M_H 4.5 kg, K_H 1000 N/mm, paper Sec. IV) or an
  // ISO/TS 15066 key (iso15066.h)
  std::string region{"paper_head"};
  double velocity_mps{1.0};      // relative speed for eq. (16) [m/s]
  double force_rel_tol{1e-8};    // quadrature tolerance of the mean collision force
  double radial_bin_m{0.025};    // bin width for the averages over the radial distance [m]
};

// Reads a YAML mapping whose keys are the field names above (centre_m as a list of 3);
// missing keys keep their defaults. Throws InputError naming the file and the key for an
// unknown or duplicate key, a wrong type or a value out of range. The ranges, and why:
//   centre_m      each |x| <= 2 m (the Panda reaches 0.855 m: farther points are all
//                 unreachable); side_m [0, 2] m
//   grid_points   1..1000 per axis; q7_samples 2..100000 (the q7 range of 5.9 rad at
//                 0.06 mrad: far below the IK's resolution)
//   tool_yaw_rad  [-2 pi, 2 pi] rad
//   velocity_mps  [0, 5] m/s (eq. (16) is linear in v; ISO/TS 15066 speeds stay below 2 m/s)
//   force_rel_tol [1e-13, 1e-2) (the quadrature cannot resolve below ~100 eps)
//   radial_bin_m  [1e-4, 1] m
CubeConfig load_cube_config(const std::string& path);

// Checks value ranges (throws InputError naming the field).
void validate(const CubeConfig& config);

// Body-region constants for eq. (16).
struct StruckBody {
  std::string key;
  double m_kg{0.0};
  double k_N_per_m{0.0};
};
StruckBody struck_body(const CubeConfig& config);

// Flange orientation of the study.
Eigen::Matrix3d tool_orientation_W(double tool_yaw_rad);

// Grid point i (0 <= i < grid_points^3), index order x slowest, z fastest.
Eigen::Vector3d grid_point_W(const CubeConfig& config, int index);
int grid_size(const CubeConfig& config);

// Inverse of to_json_line (for merging parts); throws InputError.
CubeConfig cube_config_from_json_line(const std::string& json_line);

// One-line JSON of all fields (recorded in result files; shards must agree on it).
std::string to_json_line(const CubeConfig& config);

}  // namespace mrms::workspace
