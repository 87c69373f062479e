#pragma once
// URDF -> MJCF text. The URDF is the single source of truth of a robot; MuJoCo 2.2.2 has
// no model-editing API, so scenes are composed as MJCF text from the body tree made here.
//
// Mapping: the URDF root link becomes a static body at the world origin; each child joint
// becomes a nested <body> at the joint origin with a hinge (revolute, continuous) or slide
// (prismatic) joint, or none (fixed: welded). Link inertials become <inertial> in the link
// frame (tensor rotated from the URDF inertial frame). Collision elements (or visual
// elements, where a link has no collision) become geoms; meshes are skipped with a warning.
// Geoms carry no mass (inertiafromgeom="false").

#include <string>
#include <vector>

namespace mrms {

struct MjcfOptions {
  // Links whose whole subtree is dropped (e.g. "panda_hand" for a robot without hand).
  std::vector<std::string> drop_links;
  // Rotor inertia added to every movable joint (MuJoCo joint armature) [kg m^2] or [kg].
  double armature{0.0};
  // Collision bits of robot geoms: contype 2, conaffinity 1 collides with scene geoms of
  // contype 1, conaffinity 2 (e.g. the pendulum) but never with the robot itself.
  int contype{2};
  int conaffinity{1};
  // Name prefix for bodies, joints and geoms, to keep scene names unique (may be empty).
  std::string name_prefix;
};

struct JointInfo {
  std::string name;
  bool prismatic{false};
  bool limited{false};
  double lower{0.0}, upper{0.0};  // [rad] or [m]
  double velocity_limit{0.0};     // [rad/s] or [m/s], 0 if not given
  double effort_limit{0.0};       // [Nm] or [N], 0 if not given
};

struct RobotMjcf {
  std::string robot_name;
  std::string worldbody_xml;        // the <body> tree, for embedding in a scene's <worldbody>
  std::vector<std::string> body_names;  // in tree order (prefixed)
  std::vector<JointInfo> joints;        // movable joints in tree order (prefixed names)
  std::vector<std::string> warnings;    // e.g. skipped meshes
};

// Throws InputError for text that is not a valid URDF, for floating/planar joints, for a
// drop_links entry naming no link, or for a movable link without mass.
RobotMjcf urdf_to_mjcf(const std::string& urdf_text, const MjcfOptions& options);

// A complete MJCF document holding just the robot (fixed base, no gravity compensation),
// with the compiler settings the body tree needs.
std::string standalone_mjcf(const RobotMjcf& robot, double timestep_s = 0.001);

// The <compiler> element every scene containing a robot body tree must use.
std::string robot_compiler_xml();

}  // namespace mrms
