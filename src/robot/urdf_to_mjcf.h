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
//
// Two forms of the same robot:
//   - scene form: every link its own body, with its geoms (for simulation and rendering);
//   - dynamics form: each welded (fixed-joint) link merged into the moving body that
//     carries it, their inertias combined exactly here, no geoms, and links welded to the
//     base left out (they move nothing). The same M(q) and point Jacobians with fewer
//     bodies: this is the model the metrics evaluate (13 -> 8 bodies on the Panda with
//     hand, ~30 % less MuJoCo work per posture). Every link of the URDF keeps a frame
//     (LinkFrame) in the body that carries it, so points can name any link in either form.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace mrms {

enum class MjcfForm { kScene, kDynamics };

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
  // Scene form (every link a body, geoms) or dynamics form (welded links merged, no geoms).
  MjcfForm form{MjcfForm::kScene};
};

struct JointInfo {
  std::string name;
  bool prismatic{false};
  bool limited{false};
  double lower{0.0}, upper{0.0};  // [rad] or [m]
  double velocity_limit{0.0};     // [rad/s] or [m/s], 0 if not given
  double effort_limit{0.0};       // [Nm] or [N], 0 if not given
};

// Where a URDF link's frame L sits: in the frame of the MJCF body that carries it.
struct LinkFrame {
  std::string link;  // URDF link name (prefixed)
  std::string body;  // carrying MJCF body (prefixed); empty: welded to the base (the world)
  Eigen::Vector3d p_BL{Eigen::Vector3d::Zero()};  // origin of L in the body frame [m]
  Eigen::Quaterniond q_BL{Eigen::Quaterniond::Identity()};  // orientation of L in the body frame
};

struct RobotMjcf {
  MjcfForm form{MjcfForm::kScene};
  std::string robot_name;
  std::string worldbody_xml;        // the <body> tree, for embedding in a scene's <worldbody>
  std::vector<std::string> body_names;  // MJCF bodies in tree order (prefixed)
  std::vector<LinkFrame> links;         // every kept URDF link, in tree order
  double total_mass_kg{0.0};            // all kept links, those welded to the base included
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
