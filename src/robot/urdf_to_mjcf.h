#pragma once
// URDF -> MJCF. The URDF is the single source of truth of a robot; MuJoCo 2.2.2 has no
// model-editing API, so scenes are composed from the body tree made here as elements
// (mjcf_element.h) and written out as text once.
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

#include "src/robot/mjcf_element.h"

namespace mrms {

enum class MjcfForm { kScene, kDynamics };

// A joint held rigid at a value (Pinocchio's buildReducedModel): the joint is removed and
// the link it moved welded to its parent at that value [rad] or [m].
struct JointLock {
  std::string joint;
  double value{0.0};
};

struct MjcfOptions {
  // Links whose whole subtree is dropped (e.g. "panda_hand" for a robot without hand).
  std::vector<std::string> drop_links;
  // Rotor inertia added to every movable joint's own (an MJCF file's armature; a URDF has
  // none) [kg m^2] or [kg].
  double armature{0.0};
  // Joints locked at a value: each must be a movable joint of the file (hinge, slide;
  // revolute, continuous, prismatic), named once, its value inside the joint's limits (a
  // joint without limits: within +-kMaxJointValue).
  std::vector<JointLock> locked_joints;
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
  // Rotor inertia on the joint's diagonal of M [kg m^2] or [kg]: the file's own (an MJCF
  // joint's armature; a URDF has none) plus the armature option's.
  double armature_file{0.0};
  double armature_added{0.0};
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
  std::vector<MjcfElement> bodies;  // the <body> tree (its roots), for a scene's <worldbody>
  std::string worldbody_xml;        // the same bodies as text (write_mjcf at depth 2)
  std::vector<std::string> body_names;  // MJCF bodies in tree order (prefixed)
  std::vector<LinkFrame> links;         // every kept URDF link, in tree order
  double total_mass_kg{0.0};            // all kept links, those welded to the base included
  std::vector<JointInfo> joints;        // movable joints in tree order (prefixed names)
  std::vector<std::string> warnings;    // e.g. skipped meshes, urdfdom's warnings
};

// What a URDF must satisfy (else InputError naming the link or joint and the attribute):
//   - well-formed XML nested at most 100 elements deep (tinyxml2's limit, the parser MuJoCo
//     uses; a URDF needs about 6), and no error from urdfdom: urdfdom logs a broken
//     <inertial>, <visual> or <collision> and carries on with the element zeroed, which
//     would make a link silently massless, so its log is captured during the parse (its
//     warnings go to RobotMjcf::warnings);
//   - a tree: every link the child of at most one joint, every link reachable from the one
//     root (so no joint loops), at most kMaxChainDepth links from the root to any leaf;
//   - names non-empty UTF-8 without control characters (they are written into MJCF and
//     JSON);
//   - every <inertial> present physically possible: mass finite, > 0 and at most
//     kMaxLinkMass_kg (a massless link has no <inertial> element: then it carries no mass,
//     and a link moved by a joint must carry mass itself or through welded children);
//     centre of mass within kMaxLength_m; inertia tensor finite with principal moments
//     (I1, I2, I3) >= 0 satisfying the triangle inequalities I1 + I2 >= I3 (and
//     permutations) to a relative tolerance kInertiaTolerance of their sum. Zero moments
//     (a point mass, a thin rod) are the physical limits and accepted;
//   - joints: origins finite and within kMaxLength_m; revolute and prismatic joints with
//     finite limits lower < upper (an inverted or empty range is an error, never a
//     silently unlimited joint); effort and velocity limits >= 0; axes finite, non-zero;
//     revolute, continuous, prismatic or fixed only;
//   - primitive geometry sizes finite, > 0 and within kMaxLength_m.
// Also throws InputError for a drop_links entry naming no link or the root, an armature
// outside [0, kMaxArmature], and locks check_joint_locks refuses (or in a dropped subtree).
// A locked joint becomes a fixed one at its value (its link welded to the parent, merged
// into the moving body that carries it in the dynamics form). Joints coupled by <mimic>
// move independently in the metrics: they are named in a warning.
RobotMjcf urdf_to_mjcf(const std::string& urdf_text, const MjcfOptions& options);

// Bounds of the URDF check above. Beyond them a value is a typo or a unit error (not a
// robot), and products of such values overflow in the metrics.
// Links from the root to the deepest leaf, root included. MuJoCo 2.2.2 reads MJCF with
// tinyxml2, which stops at 100 nested elements; a body tree sits under <mujoco> and
// <worldbody> and its deepest body holds an <inertial>, so at most 97 nested bodies load.
// 64 leaves room for scenes that mount the robot in bodies of their own and is far above
// any serial arm (the Panda with its hand: 11).
inline constexpr int kMaxChainDepth = 64;
// Any length or position [m]: the longest robot arms (space manipulators) are ~17 m long.
inline constexpr double kMaxLength_m = 100.0;
// One link [kg]: the heaviest industrial arms weigh under 5 t in all.
inline constexpr double kMaxLinkMass_kg = 1e5;
// Triangle inequality and non-negativity of principal moments, relative to their sum:
// inertias printed to 6 significant digits (a common exporter default) carry an error of
// up to 5e-7 relative per entry, which moves each principal moment by at most the
// Frobenius norm of the error (Weyl), 3 * 5e-7 of the sum, and a sum of three moments by
// 4.5e-6: 1e-5 accepts rounded data and rejects every tensor that is wrong by more.
inline constexpr double kInertiaTolerance = 1e-5;
// Rotor inertia added to a joint [kg m^2] (or [kg] on a prismatic joint): reflected rotor
// inertias are J_rotor N^2, ~0.1-1 kg m^2 on a cobot and up to a few hundred on the
// largest industrial drives (J_rotor ~1e-2 kg m^2, N ~ 200); 1000 bounds them all.
inline constexpr double kMaxArmature = 1e3;
// Joint values [rad] or [m], also where the limits are not enforced (continuous joints,
// --allow-outside-limits): 100 rad is 16 turns, beyond which an angle means nothing new,
// and 100 m of a prismatic joint is beyond any robot.
inline constexpr double kMaxJointValue = 100.0;

// Checks an armature value (the robot option, an experiment's, a flag's): finite in [0,
// kMaxArmature]. Throws InputError "WHAT: expected a rotor inertia in [0, 1000] kg m^2, got X".
void check_armature(double armature, const std::string& what);

// Checks locks against the movable joints of the file (all of them, before locking):
// InputError naming the joint for an unknown, repeated or out-of-range one.
void check_joint_locks(const std::vector<JointLock>& locks, const std::vector<JointInfo>& joints);

// A complete MJCF document holding just the robot (fixed base, no gravity compensation),
// with the compiler settings the body tree needs.
std::string standalone_mjcf(const RobotMjcf& robot, double timestep_s = 0.001);

// The <compiler> element every scene containing a robot body tree must use.
MjcfElement robot_compiler_element();
// robot_compiler_element() as MJCF text at depth 1.
std::string robot_compiler_xml();

}  // namespace mrms
