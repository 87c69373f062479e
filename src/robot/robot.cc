#include "src/robot/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/text_file.h"
#include "src/common/utf8.h"
#include "src/robot/mjcf_robot.h"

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

std::string default_panda_urdf_path() {
  if (const char* dir = std::getenv("MRMS_MODELS_DIR"); dir && *dir) return std::string(dir) + "/panda/panda.urdf";
  return std::string(MRMS_SOURCE_DIR) + "/models/panda/panda.urdf";
}

Robot::Robot(const RobotOptions& options) : options_(options) {
  if (options_.urdf_path.empty()) options_.urdf_path = default_panda_urdf_path();
  check_options(options_);
  MjcfOptions mo;
  mo.armature = options_.armature_kgm2;
  if (!options_.hand) mo.drop_links.push_back(options_.hand_link);
  const std::string urdf = read_urdf_file(options_.urdf_path);
  // an MJCF file (root <mujoco>) takes the MJCF route (mjcf_robot.h), anything else is URDF
  const bool mjcf = looks_like_mjcf(urdf);
  try {
    mjcf_ = mjcf ? mjcf_to_robot_mjcf(urdf, mo) : urdf_to_mjcf(urdf, mo);
    mo.form = MjcfForm::kDynamics;
    dynamics_ = mjcf ? mjcf_to_robot_mjcf(urdf, mo) : urdf_to_mjcf(urdf, mo);
  } catch (const InputError& e) {
    throw InputError(std::string(mjcf ? "robot MJCF '" : "robot URDF '") + options_.urdf_path + "': " + e.what());
  }
  mjcf_text_ = standalone_mjcf(dynamics_);
  model_ = load_model_from_xml(mjcf_text_);
  if (model_->nq != model_->nv) throw InputError("robot has joints with nq != nv; expected 1-DoF joints only");
  if (model_->nv == 0) throw InputError("robot URDF '" + options_.urdf_path + "' has no movable joint");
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
  poi.body_id = f.body.empty() ? 0 : mj_name2id(model_.get(), mjOBJ_BODY, f.body.c_str());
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

int Robot::last_dof(int body_id) const {
  const mjModel* m = model_.get();
  for (int b = body_id; b > 0; b = m->body_parentid[b]) {
    if (m->body_dofnum[b] > 0) return m->body_dofadr[b] + m->body_dofnum[b] - 1;
  }
  return -1;
}

RobotKinematics::RobotKinematics(const Robot& robot)
    : robot_(&robot),
      data_(make_data(robot.model())),
      jacp_(3 * robot.dof()),
      jacr_(3 * robot.dof()),
      solved_(3 * robot.dof()) {}

void RobotKinematics::set_posture(const Eigen::VectorXd& q) {
  const mjModel* m = robot_->model();
  MRMS_CHECK(q.size() == m->nq, "posture size does not match the model");
  mjData* d = data_.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
}

Eigen::MatrixXd RobotKinematics::mass_matrix() const {
  const mjModel* m = robot_->model();
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  mj_fullM(m, M.data(), data_->qM);
  return M;
}

void RobotKinematics::point_jacobian(const PointOfInterest& poi, Matrix3Xd* J_v, Matrix3Xd* J_w) const {
  const mjModel* m = robot_->model();
  const Eigen::Vector3d p_W = point_position_W(poi);
  // mj_jac only reads data; the buffers are scratch owned by this workspace
  auto* self = const_cast<RobotKinematics*>(this);
  mj_jac(m, data_.get(), self->jacp_.data(), self->jacr_.data(), p_W.data(), poi.body_id);
  const int n = m->nv;
  using RowMajor3X = Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>;
  if (J_v) *J_v = Eigen::Map<const RowMajor3X>(jacp_.data(), 3, n);
  if (J_w) *J_w = Eigen::Map<const RowMajor3X>(jacr_.data(), 3, n);
}

Eigen::Matrix3d RobotKinematics::lambda_v_inv(const Matrix3Xd& J_v) {
  const mjModel* m = robot_->model();
  const int n = m->nv;
  MRMS_CHECK(J_v.cols() == n, "Jacobian size does not match the model");
  // rows of J_v as three right-hand sides of M x = J_v^T
  using RowMajor3X = Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor3X> rhs(jacp_.data(), 3, n);
  rhs = J_v;
  mj_solveM(m, data_.get(), solved_.data(), jacp_.data(), 3);
  const Eigen::Map<const RowMajor3X> X(solved_.data(), 3, n);
  const Eigen::Matrix3d L = J_v * X.transpose();
  return 0.5 * (L + L.transpose());  // symmetric up to round-off; make it exact
}

Eigen::Vector3d RobotKinematics::compute_point_jacobian(const PointOfInterest& poi) {
  const Eigen::Vector3d p_W = point_position_W(poi);
  mj_jac(robot_->model(), data_.get(), jacp_.data(), jacr_.data(), p_W.data(), poi.body_id);
  return p_W;
}

void RobotKinematics::half_solve_point_jacobian() {
  // What mj_solveM2 computes, for three right-hand sides at once and without its general
  // sparse helpers (half its time on the Panda; equal to it bit for bit: robot_test).
  // MuJoCo's factor (mjdata.h: qLD "L'*D*L factorization of M (sparse)"): row i of L holds
  // its off-diagonal entries at qLD[dof_Madr[i] + 1 ...], one per ancestor dof j =
  // dof_parentid[i], dof_parentid[j], ...; qLDiagSqrtInv = 1 / sqrt(diag(D)).
  const mjModel* m = robot_->model();
  const mjData* d = data_.get();
  const int n = m->nv;
  double* x0 = solved_.data();
  double* x1 = x0 + n;
  double* x2 = x1 + n;
  std::copy(jacp_.begin(), jacp_.end(), solved_.begin());
  // x <- L^-T x: eliminate from the leaves towards the root
  for (int i = n - 1; i >= 0; --i) {
    const double a = x0[i], b = x1[i], c = x2[i];
    int adr = m->dof_Madr[i] + 1;
    for (int j = m->dof_parentid[i]; j >= 0; j = m->dof_parentid[j], ++adr) {
      const double l = d->qLD[adr];
      x0[j] -= l * a;
      x1[j] -= l * b;
      x2[j] -= l * c;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double s = d->qLDiagSqrtInv[i];
    x0[i] *= s;
    x1[i] *= s;
    x2[i] *= s;
  }
}

Eigen::Vector3d RobotKinematics::point_position_W(const PointOfInterest& poi) const {
  const mjData* d = data_.get();
  const int b = poi.body_id;
  const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * b);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  return x + R * poi.p_B;
}

Eigen::Isometry3d RobotKinematics::link_pose_W(const PointOfInterest& poi) const {
  return body_pose_W(poi.body_id) * poi.T_BL;
}

Eigen::Isometry3d RobotKinematics::body_pose_W(int body_id) const {
  const mjData* d = data_.get();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body_id);
  T.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body_id);
  return T;
}

ChainSnapshot RobotKinematics::chain_snapshot() const {
  const mjModel* m = robot_->model();
  const mjData* d = data_.get();
  ChainSnapshot c;
  c.dofs.resize(m->nv);
  for (int j = 0; j < m->nv; ++j) {
    const int jnt = m->dof_jntid[j];
    MRMS_CHECK(m->jnt_type[jnt] == mjJNT_HINGE || m->jnt_type[jnt] == mjJNT_SLIDE, "chain joints must be hinges or slides");
    auto& dof = c.dofs[j];
    dof.axis_W = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * jnt);
    dof.anchor_W = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * jnt);
    dof.prismatic = m->jnt_type[jnt] == mjJNT_SLIDE;
    dof.parent = m->dof_parentid[j];
    dof.armature = m->dof_armature[j];
  }
  for (int b = 1; b < m->nbody; ++b) {
    ChainSnapshot::Body body;
    body.last_dof = robot_->last_dof(b);
    body.mass_kg = m->body_mass[b];
    if (body.last_dof < 0 || !(body.mass_kg > 0.0)) continue;
    body.com_W = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Map<const Eigen::Vector3d> I(m->body_inertia + 3 * b);
    body.inertia_W = R * I.asDiagonal() * R.transpose();
    c.bodies.push_back(body);
  }
  return c;
}

}  // namespace mrms
