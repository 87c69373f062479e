#pragma once
// A robot loaded from URDF into MuJoCo, and the per-thread kinematics workspace that
// evaluates it at a posture: joint-space inertia M(q), point Jacobians, poses.
//
// Frames: W is the robot base frame (URDF root link at the MuJoCo world origin); B a body
// (link) frame; F the flange frame.
//
// MuJoCo stays behind src/robot/mujoco_adapter.h: this header holds its model and data
// as opaque owners; a scene or a test that needs a MuJoCo model compiles mjcf_text() (the
// same bodies and ids) or mjcf() (the scene form) itself.

#include <cstddef>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/common/errors.h"
#include "src/metrics/chain_dynamics.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/mujoco_handles.h"
#include "src/robot/urdf_to_mjcf.h"

namespace mrms {

// Offsets of the TCP and of named points from their link [m], per component: a tool or a
// point on the robot lies within a few metres of the link it is fixed in; 10 m keeps the
// lever arms in the metrics (J ~ offset, Lambda_v^-1 ~ offset^2) far from overflow.
inline constexpr double kMaxPointOffset_m = 10.0;

// Robot model options; the defaults describe the shipped Panda as in Gaz et al. 2019 and
// franka_description (see models/panda/README.md). Robot checks them (InputError naming the
// field): strings UTF-8 (they are written into results), the numbers within the ranges
// given.
// Which kind the robot file must be. kAny picks the route by the root element (<mujoco>:
// MJCF, mjcf_robot.h; else URDF), as the tools do; kUrdf / kMjcf refuse the other kind with
// RobotFormatError, so a caller that named the kind (Python's from_urdf / from_mjcf) reads
// the file once.
enum class RobotFileFormat { kAny, kUrdf, kMjcf };

// A robot file of the other kind than RobotOptions::format asks for.
class RobotFormatError : public InputError {
 public:
  using InputError::InputError;
};

struct RobotOptions {
  std::string urdf_path;                  // empty: the shipped models/panda/panda.urdf
  RobotFileFormat format{RobotFileFormat::kAny};
  // false: without the Franka Hand, the shipped Panda's shorthand for drop_subtrees =
  // {"panda_hand"}; refused on any other robot (name the body in drop_subtrees there)
  bool hand{true};
  std::vector<std::string> drop_subtrees;  // links (URDF) or bodies (MJCF) whose whole subtree is removed
  std::vector<JointLock> locked_joints;    // joints held rigid at a value (urdf_to_mjcf.h); --q gives the others
  // Rotor inertia ADDED to every joint's own, [0, kMaxArmature] kg m^2 (kg on a slide): a
  // URDF's joints have none, an MJCF file's joints have their armature attribute (Menagerie:
  // 0.1 on most), which is used as it is. 0 as Gaz et al.
  double armature_kgm2{0.0};
  // Frame F of the "flange" and "tcp" points, a link or body (or an MJCF site). Empty: the
  // robot's own, which only the shipped Panda has (panda_link8); another robot names it.
  std::string flange_link;
  // TCP in F [m], |x|,|y|,|z| <= kMaxPointOffset_m. Unset: the robot's own, which only the
  // shipped Panda has (0, 0, 0.1034: its Franka Hand's TCP, franka_description hand_tcp);
  // on another robot the point "tcp" needs it (or name a site or link as the point).
  std::optional<Eigen::Vector3d> tcp_offset_F;
};

// Parses "JOINT=VALUE[,JOINT=VALUE...]" (values [rad] or [m]). Throws InputError naming
// `what` (e.g. "--lock") for an empty name, a missing '=' or a value that is not a number.
std::vector<JointLock> parse_joint_locks(std::string_view text, const std::string& what);

// Largest URDF file read [bytes]: URDFs are kilobytes (the Panda's: 9 kB; meshes are
// separate files); the bound keeps a device or a wrong file from being read without end.
inline constexpr std::size_t kMaxUrdfBytes = std::size_t{64} << 20;

// Path of the shipped Panda URDF: models/panda/panda.urdf of the data folder
// (src/common/data_path.h: MRMS_DATA_DIR, else the installed or build tree's share folder).
std::string default_panda_urdf_path();

// A point of interest: a point fixed in a link, given in that link's frame L. The metrics
// model carries the link in body B (welded links are merged into the moving body that
// carries them, see urdf_to_mjcf.h), so the point is also held in B's frame.
struct PointOfInterest {
  std::string label;                             // as the user named it, e.g. "tcp"
  std::string link;                              // the link it is fixed in, e.g. panda_link8
  Eigen::Vector3d p_L{Eigen::Vector3d::Zero()};  // offset in the link frame [m]
  int body_id{-1};                               // metrics-model body carrying the link (0: the base)
  Eigen::Isometry3d T_BL{Eigen::Isometry3d::Identity()};  // link frame in the body frame
  Eigen::Vector3d p_B{Eigen::Vector3d::Zero()};  // the point in the body frame [m] (= T_BL p_L)
};

class Robot {
 public:
  // Reads the URDF, converts it (both forms) and compiles the dynamics form. Throws
  // InputError for a missing, unreadable or bad file (a directory, more than
  // kMaxUrdfBytes, what urdf_to_mjcf rejects: the message names the file), a bad option,
  // or a model MuJoCo rejects.
  explicit Robot(const RobotOptions& options);

  const RobotOptions& options() const { return options_; }
  // "urdf" or "mjcf": the kind of the robot file
  const char* file_kind() const { return mjcf_file_ ? "mjcf" : "urdf"; }
  // True for the shipped models/panda/panda.urdf (the default path, or a path to that file)
  bool shipped_panda() const { return shipped_panda_; }
  // The subtrees removed (drop_subtrees, and panda_hand for hand = false), in order
  const std::vector<std::string>& dropped_subtrees() const { return dropped_; }
  // The flange frame (options' flange_link, else the shipped Panda's panda_link8; empty:
  // none) and the TCP offset in it (options', else the shipped Panda's; unset: none).
  const std::string& flange_link() const { return flange_link_; }
  const std::optional<Eigen::Vector3d>& tcp_offset_F() const { return tcp_offset_F_; }
  const RobotMjcf& mjcf() const { return mjcf_; }       // scene form: body tree for scenes
  // Standalone document of the metrics model: the dynamics form (welded links merged, no
  // geoms; its body ids, those of PointOfInterest::body_id, are NOT those of a scene built
  // from mjcf()).
  const std::string& mjcf_text() const { return mjcf_text_; }
  // Mass of every kept link, links welded to the base included [kg].
  double total_mass_kg() const { return mjcf_.total_mass_kg; }
  int dof() const { return dof_; }
  const std::vector<JointInfo>& joints() const { return mjcf_.joints; }

  // Resolves "tcp", "flange", "LINK" or "LINK:x,y,z" (a URDF link, an MJCF body or site;
  // offset in its frame, m, each within kMaxPointOffset_m). Throws InputError naming the
  // valid choices; "flange" and "tcp" on a robot that is not the shipped Panda need the
  // flange named, "tcp" the TCP offset too (no Panda default reaches another robot).
  PointOfInterest point(std::string_view spec) const;

  // Checks a posture: n finite values within +-kMaxJointValue, inside the joint limits
  // unless allowed. Throws InputError naming the joint, its value and its range.
  void check_posture(const Eigen::VectorXd& q, bool allow_outside_limits) const;

  // Names of all links (for messages).
  std::string link_list() const;

  // Innermost dof that moves a body (-1 for bodies fixed to the base).
  int last_dof(int body_id) const;

 private:
  RobotOptions options_;
  RobotMjcf mjcf_, dynamics_;
  std::string mjcf_text_;
  MjModelPtr model_;  // compiled from mjcf_text_
  int dof_{0};
  bool has_flange_{false};
  bool mjcf_file_{false};
  bool shipped_panda_{false};
  std::string flange_link_;
  std::optional<Eigen::Vector3d> tcp_offset_F_;
  std::vector<std::string> dropped_;

  friend class RobotKinematics;  // evaluates model_

  const LinkFrame* link_frame(const std::string& link) const;
};

// Per-thread evaluation workspace (owns an mjData). Not thread-safe; make one per thread.
class RobotKinematics {
 public:
  explicit RobotKinematics(const Robot& robot);

  const Robot& robot() const { return *robot_; }

  // Position kinematics and the factorised inertia at q (mj_kinematics, mj_comPos, mj_crb,
  // mj_factorM). q must have dof() entries (checked: MRMS_CHECK).
  void set_posture(const Eigen::VectorXd& q);
  // Positions only (poses, point Jacobians), no inertia: mass_matrix() and the half solve are
  // stale after it until the next set_posture.
  void set_posture_kinematics(const Eigen::VectorXd& q);

  // Dense joint-space inertia M(q) (n x n) [kg m^2, kg], armature included.
  Eigen::MatrixXd mass_matrix() const;

  // Point Jacobian: v_W = J_v qdot, omega_W = J_w qdot (3 x n each, world frame).
  void point_jacobian(const PointOfInterest& poi, Matrix3Xd* J_v, Matrix3Xd* J_w) const;

  // Lambda_v_inv = J_v M^-1 J_v^T [1/kg] from MuJoCo's sparse factorisation of M.
  Eigen::Matrix3d lambda_v_inv(const Matrix3Xd& J_v);

  // Allocation-free route for the hot path: the point Jacobian into internal buffers,
  // then products with it.
  using RowMajor3X = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Vector3d compute_point_jacobian(const PointOfInterest& poi);  // fills jacobian_v/w; returns p_W
  Eigen::Map<const RowMajor3X> jacobian_v() const { return {jacp_.data(), 3, robot_->dof()}; }
  Eigen::Map<const RowMajor3X> jacobian_w() const { return {jacr_.data(), 3, robot_->dof()}; }
  // Half solve with MuJoCo's factorisation M = L^T D L (after compute_point_jacobian):
  // H = (D^-1/2 L^-T J_v^T)^T, 3 x n row-major, so that Lambda_v_inv = J_v M^-1 J_v^T = H H^T
  // (symmetric positive semi-definite by construction, half the work of a full solve).
  void half_solve_point_jacobian();
  Eigen::Map<const RowMajor3X> half_solved_jacobian_v() const { return {solved_.data(), 3, robot_->dof()}; }

  Eigen::Vector3d point_position_W(const PointOfInterest& poi) const;
  Eigen::Isometry3d body_pose_W(int body_id) const;
  // Pose of the frame of the link the point is fixed in (e.g. the flange frame for "tcp").
  Eigen::Isometry3d link_pose_W(const PointOfInterest& poi) const;

  // The tree at the current posture (axes, anchors, bodies' mass, com and inertia in W),
  // for chain_dynamics.h: derivatives of M and J, and the independent route to them.
  ChainSnapshot chain_snapshot() const;

 private:
  const Robot* robot_;
  MjDataPtr data_;
  std::vector<double> jacp_, jacr_, solved_;  // 3 x nv row-major buffers, allocated once
};

}  // namespace mrms
