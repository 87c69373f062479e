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
  check_utf8(o.hand_link, "hand link");
  if (!std::isfinite(o.armature_kgm2) || o.armature_kgm2 < 0.0 || o.armature_kgm2 > kMaxArmature) {
    std::ostringstream s;
    s << "armature_kgm2: expected a value in [0, " << kMaxArmature << "] kg m^2, got " << o.armature_kgm2;
    throw InputError(s.str());
  }
  if (!o.tcp_offset_F.allFinite() || o.tcp_offset_F.cwiseAbs().maxCoeff() > kMaxPointOffset_m) {
    std::ostringstream s;
    s << "TCP offset: expected three finite numbers within +-" << kMaxPointOffset_m << " m, got "
      << o.tcp_offset_F.transpose();
    throw InputError(s.str());
  }
}

}  // namespace

std::string default_panda_urdf_path() { return data_file("models/panda/panda.urdf").string(); }

Robot::Robot(const RobotOptions& options) : options_(options) {
  if (options_.urdf_path.empty()) options_.urdf_path = default_panda_urdf_path();
  check_options(options_);
  MjcfOptions mo;
  mo.armature = options_.armature_kgm2;
  if (!options_.hand) mo.drop_links.push_back(options_.hand_link);
  const std::string urdf = read_urdf_file(options_.urdf_path);
  // an MJCF file (root <mujoco>) takes the MJCF route (mjcf_robot.h), anything else is URDF
  const bool mjcf = looks_like_mjcf(urdf);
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
  mjcf_text_ = standalone_mjcf(dynamics_);
  model_ = load_model_from_xml(mjcf_text_);
  const ModelSizes sizes = model_sizes(model_.get());
  if (sizes.nq != sizes.nv) throw InputError("robot has joints with nq != nv; expected 1-DoF joints only");
  if (sizes.nv == 0) throw InputError("robot URDF '" + options_.urdf_path + "' has no movable joint");
  dof_ = sizes.nv;
  MRMS_CHECK(dynamics_.joints.size() == mjcf_.joints.size(), "both forms must have the same joints");
  has_flange_ = link_frame(options_.flange_link) != nullptr;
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
    if (!has_flange_) {
      throw InputError("point '" + poi.label + "' needs the flange link '" + options_.flange_link +
                       "', which this robot does not have (set the flange link, or name a link: " + link_list() + ")");
    }
    poi.link = options_.flange_link;
    if (spec == "tcp") poi.p_L = options_.tcp_offset_F;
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
