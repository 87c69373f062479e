#include "src/robot/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/text_file.h"
#include "src/common/utf8.h"
#include "src/robot/mjcf_robot.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms {
namespace {

std::string read_urdf_file(const std::string& path) { return read_text_file(path, "robot URDF", kMaxUrdfBytes); }

void check_options(const RobotOptions& o) {
  check_utf8(o.urdf_path, "robot URDF path");
  check_utf8(o.flange_link, "flange link");
  for (const std::string& d : o.drop_subtrees) {
    check_utf8(d, "dropped subtree");
    if (d.empty()) throw InputError("dropped subtree: expected a link or body name, got an empty one");
  }
  for (const JointLock& l : o.locked_joints) check_utf8(l.joint, "locked joint");
  check_armature(o.armature_kgm2, "armature_kgm2");
  if (o.tcp_offset_F && (!o.tcp_offset_F->allFinite() || o.tcp_offset_F->cwiseAbs().maxCoeff() > kMaxPointOffset_m)) {
    std::ostringstream s;
    s << "TCP offset: expected three finite numbers within +-" << kMaxPointOffset_m << " m, got "
      << o.tcp_offset_F->transpose();
    throw InputError(s.str());
  }
}

}  // namespace

std::string default_panda_urdf_path() { return data_file("models/panda/panda.urdf").string(); }

std::vector<JointLock> parse_joint_locks(std::string_view text, const std::string& what) {
  std::vector<JointLock> out;
  if (text.empty()) return out;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string_view item = text.substr(at, comma - at);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw InputError(what + ": expected JOINT=VALUE[,JOINT=VALUE...], got '" + std::string(item) + "'");
    out.push_back({std::string(item.substr(0, eq)),
                   parse_number(item.substr(eq + 1), what + " value of " + std::string(item.substr(0, eq)))});
    at = comma + 1;
  }
  return out;
}

namespace {
// the shipped Panda: the default file, or a path to the same file
bool is_shipped_panda(const std::string& given) {
  if (given.empty()) return true;
  std::string shipped;
  try {
    shipped = default_panda_urdf_path();
  } catch (const InputError&) {
    return false;  // no data folder: a file given explicitly is read without one
  }
  std::error_code ec;
  return std::filesystem::equivalent(given, shipped, ec) && !ec;
}
}  // namespace

Robot::Robot(const RobotOptions& options) : options_(options) {
  shipped_panda_ = is_shipped_panda(options_.urdf_path);
  if (options_.urdf_path.empty()) options_.urdf_path = default_panda_urdf_path();
  check_options(options_);
  MjcfOptions mo;
  mo.armature = options_.armature_kgm2;
  mo.locked_joints = options_.locked_joints;
  if (!options_.hand) {
    if (!shipped_panda_)
      throw InputError("hand = false (--no-hand) drops the Franka Hand of the shipped Panda (the subtree of panda_hand); "
                       "robot '" + options_.urdf_path + "' is another robot: name the body to drop (--drop-subtree BODY)");
    dropped_.push_back("panda_hand");
  }
  for (const std::string& d : options_.drop_subtrees)
    if (std::find(dropped_.begin(), dropped_.end(), d) == dropped_.end()) dropped_.push_back(d);
  mo.drop_links = dropped_;
  const std::string urdf = read_urdf_file(options_.urdf_path);
  // an MJCF file (root <mujoco>) takes the MJCF route (mjcf_robot.h), anything else is URDF
  const bool mjcf = looks_like_mjcf(urdf);
  mjcf_file_ = mjcf;
  if (options_.format == RobotFileFormat::kMjcf && !mjcf)
    throw RobotFormatError("'" + options_.urdf_path + "' is not an MJCF file (its root element is not <mujoco>)");
  if (options_.format == RobotFileFormat::kUrdf && mjcf)
    throw RobotFormatError("'" + options_.urdf_path + "' is an MJCF file (root element <mujoco>), expected a URDF");
  try {
    mjcf_ = mjcf ? mjcf_to_robot_mjcf(urdf, mo) : urdf_to_mjcf(urdf, mo);
    mo.form = MjcfForm::kDynamics;
    dynamics_ = mjcf ? mjcf_to_robot_mjcf(urdf, mo) : urdf_to_mjcf(urdf, mo);
  } catch (const InputError& e) {
    throw InputError(std::string(mjcf ? "robot MJCF '" : "robot URDF '") + options_.urdf_path + "': " + e.what());
  }
  // the armature option adds to the file's own: say so where the file has one, so that a
  // file's value passed again (Menagerie's 0.1) is seen counted twice
  if (options_.armature_kgm2 > 0.0) {
    int with_own = 0;
    double largest = 0.0;
    for (const JointInfo& j : mjcf_.joints)
      if (j.armature_file > 0.0) {
        ++with_own;
        largest = std::max(largest, j.armature_file);
      }
    if (with_own > 0) {
      std::ostringstream w;
      w << "armature: " << options_.armature_kgm2 << " kg m^2 is added to the file's own armature (up to " << largest
        << " on " << with_own << " of " << mjcf_.joints.size()
        << " joints): those joints carry both; leave the option out to use the file's";
      mjcf_.warnings.push_back(w.str());
    }
  }
  mjcf_text_ = standalone_mjcf(dynamics_);
  model_ = load_model_from_xml(mjcf_text_);
  const ModelSizes sizes = model_sizes(model_.get());
  if (sizes.nq != sizes.nv) throw InputError("robot has joints with nq != nv; expected 1-DoF joints only");
  if (sizes.nv == 0)
    throw InputError(std::string(mjcf ? "robot MJCF '" : "robot URDF '") + options_.urdf_path + "' has no movable joint" +
                     (options_.locked_joints.empty() ? "" : " left after locking"));
  dof_ = sizes.nv;
  MRMS_CHECK(dynamics_.joints.size() == mjcf_.joints.size(), "both forms must have the same joints");
  // no Panda default on another robot: its flange and TCP are the shipped Panda's only
  flange_link_ = !options_.flange_link.empty() ? options_.flange_link : (shipped_panda_ ? "panda_link8" : "");
  tcp_offset_F_ = options_.tcp_offset_F;
  if (!tcp_offset_F_ && shipped_panda_) tcp_offset_F_ = Eigen::Vector3d(0.0, 0.0, 0.1034);
  has_flange_ = !flange_link_.empty() && link_frame(flange_link_) != nullptr;
}

const LinkFrame* Robot::link_frame(const std::string& link) const {
  for (const LinkFrame& f : dynamics_.links) {
    if (f.link == link) return &f;
  }
  return nullptr;
}

std::string Robot::link_list() const {
  std::string s;
  for (const auto& l : dynamics_.links) s += (s.empty() ? "" : ", ") + l.link;
  return s;
}

PointOfInterest Robot::point(std::string_view spec) const {
  PointOfInterest poi;
  poi.label = std::string(spec);
  if (spec == "tcp" || spec == "flange") {
    if (flange_link_.empty()) {
      throw InputError("point '" + poi.label + "' needs the robot's flange: '" + options_.urdf_path +
                       "' is not the shipped Panda, whose panda_link8 is not assumed on another robot; name it "
                       "(--flange LINK), or name the point: one of " + link_list());
    }
    if (!has_flange_) {
      throw InputError("point '" + poi.label + "' needs the flange link '" + flange_link_ +
                       "', which this robot does not have (set the flange link, or name a link: " + link_list() + ")");
    }
    if (spec == "tcp" && !tcp_offset_F_) {
      throw InputError("point 'tcp' needs the TCP offset: '" + options_.urdf_path +
                       "' is not the shipped Panda, whose 0,0,0.1034 m (its Franka Hand's TCP) is not assumed on "
                       "another robot; give it (--tcp-offset x,y,z in the flange frame, m), or name the point: a "
                       "site or link, one of " + link_list());
    }
    poi.link = flange_link_;
    if (spec == "tcp") poi.p_L = *tcp_offset_F_;
  } else {
    const auto colon = spec.find(':');
    poi.link = std::string(spec.substr(0, colon));
    if (poi.link.empty() || !link_frame(poi.link)) {
      throw InputError("unknown point '" + poi.label + "'; expected tcp, flange, LINK or LINK:x,y,z with LINK one of: " +
                       link_list());
    }
    if (colon != std::string_view::npos) {
      const auto v = parse_number_list(spec.substr(colon + 1), "point offset of '" + poi.label + "'");
      if (v.size() != 3) {
        throw InputError("point offset of '" + poi.label + "': expected 3 comma-separated numbers (x,y,z in m), got " +
                         std::to_string(v.size()));
      }
      poi.p_L = Eigen::Vector3d(v[0], v[1], v[2]);
      if (poi.p_L.cwiseAbs().maxCoeff() > kMaxPointOffset_m) {
        std::ostringstream s;
        s << "point offset of '" << poi.label << "': expected x,y,z within +-" << kMaxPointOffset_m << " m of the link";
        throw InputError(s.str());
      }
    }
  }
  const LinkFrame& f = *link_frame(poi.link);
  poi.body_id = f.body.empty() ? 0 : body_id(model_.get(), f.body);
  MRMS_CHECK(poi.body_id >= 0, "the body carrying a link must be in the model");
  poi.T_BL = Eigen::Isometry3d::Identity();
  poi.T_BL.linear() = f.q_BL.toRotationMatrix();
  poi.T_BL.translation() = f.p_BL;
  poi.p_B = poi.T_BL * poi.p_L;
  return poi;
}

void Robot::check_posture(const Eigen::VectorXd& q, bool allow_outside_limits) const {
  if (q.size() != dof()) {
    throw InputError("posture: expected " + std::to_string(dof()) + " joint values, got " + std::to_string(q.size()));
  }
  for (int i = 0; i < dof(); ++i) {
    const JointInfo& j = mjcf_.joints[i];
    if (!std::isfinite(q[i])) throw InputError("posture: joint " + j.name + " is not a finite number");
    if (std::abs(q[i]) > kMaxJointValue) {
      std::ostringstream s;
      s << "posture: joint " << j.name << " = " << q[i] << " is outside +-" << kMaxJointValue
        << (j.prismatic ? " m" : " rad") << ", the range of any joint value";
      throw InputError(s.str());
    }
    // a 1e-9 rad margin accepts limits that were printed and read back in decimal
    constexpr double kLimitSlack = 1e-9;
    if (!allow_outside_limits && j.limited && (q[i] < j.lower - kLimitSlack || q[i] > j.upper + kLimitSlack)) {
      std::ostringstream s;
      s << "posture: joint " << j.name << " = " << q[i] << " is outside its limits [" << j.lower << ", " << j.upper
        << "] (use --allow-outside-limits to evaluate anyway)";
      throw InputError(s.str());
    }
  }
}

int Robot::last_dof(int body_id) const { return mrms::last_dof(model_.get(), body_id); }

RobotKinematics::RobotKinematics(const Robot& robot)
    : robot_(&robot),
      data_(make_data(robot.model_.get())),
      jacp_(3 * robot.dof()),
      jacr_(3 * robot.dof()),
      solved_(3 * robot.dof()) {}

void RobotKinematics::set_posture(const Eigen::VectorXd& q) {
  set_posture_and_factor_inertia(robot_->model_.get(), data_.get(), q);
}

void RobotKinematics::set_posture_kinematics(const Eigen::VectorXd& q) {
  mrms::set_posture_kinematics(robot_->model_.get(), data_.get(), q);
}

Eigen::MatrixXd RobotKinematics::mass_matrix() const { return dense_mass_matrix(robot_->model_.get(), data_.get()); }

void RobotKinematics::point_jacobian(const PointOfInterest& poi, Matrix3Xd* J_v, Matrix3Xd* J_w) const {
  // into its own buffers: this const route leaves the hot path's buffers alone
  const int n = robot_->dof();
  RowMajor3X jv(3, n), jw(3, n);
  mrms::point_jacobian(robot_->model_.get(), data_.get(), jv.data(), jw.data(), point_position_W(poi), poi.body_id);
  if (J_v) *J_v = jv;
  if (J_w) *J_w = jw;
}

Eigen::Matrix3d RobotKinematics::lambda_v_inv(const Matrix3Xd& J_v) {
  const int n = robot_->dof();
  MRMS_CHECK(J_v.cols() == n, "Jacobian size does not match the model");
  // rows of J_v as three right-hand sides of M x = J_v^T
  Eigen::Map<RowMajor3X> rhs(jacp_.data(), 3, n);
  rhs = J_v;
  solve_mass_matrix(robot_->model_.get(), data_.get(), solved_.data(), jacp_.data(), 3);
  const Eigen::Map<const RowMajor3X> X(solved_.data(), 3, n);
  const Eigen::Matrix3d L = J_v * X.transpose();
  return 0.5 * (L + L.transpose());  // symmetric up to round-off; make it exact
}

Eigen::Vector3d RobotKinematics::compute_point_jacobian(const PointOfInterest& poi) {
  const Eigen::Vector3d p_W = point_position_W(poi);
  mrms::point_jacobian(robot_->model_.get(), data_.get(), jacp_.data(), jacr_.data(), p_W, poi.body_id);
  return p_W;
}

void RobotKinematics::half_solve_point_jacobian() {
  std::copy(jacp_.begin(), jacp_.end(), solved_.begin());
  half_solve_mass_matrix(robot_->model_.get(), data_.get(), solved_.data());
}

Eigen::Vector3d RobotKinematics::point_position_W(const PointOfInterest& poi) const {
  return point_W(data_.get(), poi.body_id, poi.p_B);
}

Eigen::Isometry3d RobotKinematics::link_pose_W(const PointOfInterest& poi) const {
  return body_pose_W(poi.body_id) * poi.T_BL;
}

Eigen::Isometry3d RobotKinematics::body_pose_W(int body_id) const { return mrms::body_pose_W(data_.get(), body_id); }

ChainSnapshot RobotKinematics::chain_snapshot() const { return mrms::chain_snapshot(robot_->model_.get(), data_.get()); }

}  // namespace mrms
