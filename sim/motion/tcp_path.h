#pragma once
// The geometric TCP path of a task (motion_task.h): straight segments between the
// waypoints, each interior corner rounded by a circular arc tangent to both segments (the
// arc starts and ends blend_m from the waypoint), parametrised by the TCP's arc length s [m].
// A corner without a blend is a stop: the path splits there into stretches that the speed
// scaling traverses from rest to rest.
//
// Orientation: between consecutive waypoints k, k+1 (at path coordinates w_k, w_k+1; a
// blended waypoint's w is its arc's midpoint) the flange orientation turns from R_k to R_k+1
// about one fixed axis (slerp) with the quintic smoothstep sigma(tau) = 10 tau^3 - 15 tau^4
// + 6 tau^5, tau = (s - w_k) / (w_k+1 - w_k): the angular rate and acceleration per metre
// vanish at every waypoint, so the joint path stays twice differentiable where the TCP path
// is. In tool-axis tasks the same holds for the tool axis (the rotation about it is free).
//
// Frames: W the robot base; F the flange. Derivatives are with respect to s: dp/ds is the
// unit tangent, omega_W the angular velocity per metre of path [rad/m].

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/motion/motion_task.h"

namespace mrms::motion {

// The path at one s.
struct PathPoint {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};      // TCP [m]
  Eigen::Vector3d dp_ds{Eigen::Vector3d::Zero()};    // unit tangent
  Eigen::Vector3d d2p_ds2{Eigen::Vector3d::Zero()};  // curvature vector [1/m]
  Eigen::Matrix3d R_WF{Eigen::Matrix3d::Identity()};  // flange orientation (tool-axis tasks: a representative)
  Eigen::Vector3d tool_axis_W{0.0, 0.0, -1.0};        // flange z (unit)
  Eigen::Vector3d omega_W{Eigen::Vector3d::Zero()};   // angular velocity per metre [rad/m]
  Eigen::Vector3d domega_W{Eigen::Vector3d::Zero()};  // its derivative [rad/m^2]
};

// Shortest segment between waypoints [m]: a pure reorientation (or a repeated waypoint)
// has no TCP arc length to parametrise; 1 mm is below any pick-and-place's travel.
inline constexpr double kMinSegment_m = 1e-3;

class TcpPath {
 public:
  // Builds the path. Throws InputError naming the waypoints for a segment shorter than
  // kMinSegment_m, blends that do not fit their segments (blend_m of two neighbours must not
  // exceed the segment between them), a blended reversal, or an orientation change of pi
  // about an undefined axis (tool axes pointing opposite ways).
  explicit TcpPath(const MotionTask& task);

  double length_m() const { return cumulative_.back(); }
  OrientationMode orientation() const { return orientation_; }
  PathPoint at(double s) const;
  // Path coordinates where the motion stops (0, the unblended corners, the end), ascending.
  const std::vector<double>& stops_m() const { return stops_; }
  // Path coordinate of waypoint k (a blended corner: its arc's midpoint).
  double waypoint_s(int k) const { return waypoint_s_[static_cast<size_t>(k)]; }
  int waypoints() const { return static_cast<int>(waypoint_s_.size()); }
  // "s = 0.123 m, between waypoints 1 and 2" for messages.
  std::string where(double s) const;

 private:
  struct Piece {
    bool arc{false};
    Eigen::Vector3d a{Eigen::Vector3d::Zero()};       // line: start; arc: centre
    Eigen::Vector3d e1{Eigen::Vector3d::Zero()}, e2{Eigen::Vector3d::Zero()};  // line: e1 = direction; arc: plane axes
    double radius_m{0.0};
    double length_m{0.0};
  };
  // the orientation between waypoints k and k+1: R = R_k * AngleAxis(sigma angle, axis_F)
  struct Turn {
    Eigen::Quaterniond q_k{Eigen::Quaterniond::Identity()};
    Eigen::Vector3d axis_W{Eigen::Vector3d::UnitZ()};  // fixed during the turn
    double angle_rad{0.0};
  };
  OrientationMode orientation_;
  std::vector<Piece> pieces_;
  std::vector<double> cumulative_;  // s at the start of each piece, then the total length
  std::vector<double> stops_;
  std::vector<double> waypoint_s_;
  std::vector<Turn> turns_;         // one per pair of consecutive waypoints
  Eigen::Matrix3d R_first_{Eigen::Matrix3d::Identity()};
};

}  // namespace mrms::motion
