#include "src/robot/mujoco_adapter.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "src/common/errors.h"

// The layout this adapter reads (qLD, dof_Madr, the order of mj_fullM's arguments) is that
// of 2.2.x, and the Eigen maps of the robot layer take MuJoCo's numbers as double.
static_assert(mjVERSION_HEADER >= 220 && mjVERSION_HEADER < 230, "mrm_suite's MuJoCo adapter is written for MuJoCo 2.2.x");
static_assert(sizeof(mjtNum) == sizeof(double), "mrm_suite needs MuJoCo built with double precision (mjUSEDOUBLE)");

namespace mrms {
namespace {

void on_mujoco_error(const char* msg) {
  std::fprintf(stderr, "mujoco error: %s\n", msg);
  std::fflush(stderr);
  std::_Exit(3);
}

void on_mujoco_warning(const char* msg) { std::fprintf(stderr, "mujoco warning: %s\n", msg); }

constexpr const char* kVfsName = "model.xml";

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
}

MjModelPtr load_model_from_xml(const std::string& mjcf_text) {
  // mjVFS holds fixed arrays of file slots: too large for the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVfsName, static_cast<int>(mjcf_text.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError("MuJoCo could not allocate its virtual file for the model");
  }
  const int slot = mj_findFileVFS(vfs.get(), kVfsName);
  std::memcpy(vfs->filedata[slot], mjcf_text.data(), mjcf_text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kVfsName, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(std::string("MuJoCo rejected the model: ") + error);
  return MjModelPtr(m);
}

namespace {
std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}
template <std::size_t N, class T>
std::array<T, N> copy_of(const T* x) {
  std::array<T, N> a;
  std::copy(x, x + N, a.begin());
  return a;
}
}  // namespace

CompiledTree compile_tree(const std::string& mjcf_text) {
  const MjModelPtr model = load_model_from_xml(mjcf_text);
  const mjModel* m = model.get();
  CompiledTree t;
  t.joints.resize(m->njnt);
  for (int j = 0; j < m->njnt; ++j) {
    CompiledJoint& c = t.joints[j];
    c.type = m->jnt_type[j] == mjJNT_HINGE   ? CompiledJoint::Type::kHinge
             : m->jnt_type[j] == mjJNT_SLIDE ? CompiledJoint::Type::kSlide
                                             : CompiledJoint::Type::kOther;
    c.name = name_of(m, mjOBJ_JOINT, j);
    c.body = m->jnt_bodyid[j];
    c.limited = m->jnt_limited[j] != 0;
    c.range = copy_of<2>(m->jnt_range + 2 * j);
    c.pos = copy_of<3>(m->jnt_pos + 3 * j);
    c.axis = copy_of<3>(m->jnt_axis + 3 * j);
    c.armature = m->dof_armature[m->jnt_dofadr[j]];
    c.qpos0 = m->qpos0[m->jnt_qposadr[j]];
  }
  t.sites.resize(m->nsite);
  for (int s = 0; s < m->nsite; ++s) {
    CompiledSite& c = t.sites[s];
    c.name = name_of(m, mjOBJ_SITE, s);
    c.body = m->site_bodyid[s];
    c.pos = copy_of<3>(m->site_pos + 3 * s);
    c.quat = copy_of<4>(m->site_quat + 4 * s);
  }
  t.bodies.resize(m->nbody);
  for (int b = 0; b < m->nbody; ++b) {
    CompiledBody& c = t.bodies[b];
    c.name = name_of(m, mjOBJ_BODY, b);
    c.parent = m->body_parentid[b];
    c.pos = copy_of<3>(m->body_pos + 3 * b);
    c.quat = copy_of<4>(m->body_quat + 4 * b);
    c.mass = m->body_mass[b];
    c.ipos = copy_of<3>(m->body_ipos + 3 * b);
    c.iquat = copy_of<4>(m->body_iquat + 4 * b);
    c.inertia = copy_of<3>(m->body_inertia + 3 * b);
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) c.joints.push_back(j);
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      CompiledGeom geom;
      switch (m->geom_type[g]) {
        case mjGEOM_SPHERE: geom.type = CompiledGeom::Type::kSphere; break;
        case mjGEOM_CAPSULE: geom.type = CompiledGeom::Type::kCapsule; break;
        case mjGEOM_ELLIPSOID: geom.type = CompiledGeom::Type::kEllipsoid; break;
        case mjGEOM_CYLINDER: geom.type = CompiledGeom::Type::kCylinder; break;
        case mjGEOM_BOX: geom.type = CompiledGeom::Type::kBox; break;
        default: geom.type = CompiledGeom::Type::kOther;
      }
      geom.size = copy_of<3>(m->geom_size + 3 * g);
      geom.pos = copy_of<3>(m->geom_pos + 3 * g);
      geom.quat = copy_of<4>(m->geom_quat + 4 * g);
      geom.rgba = copy_of<4>(m->geom_rgba + 4 * g);
      c.geoms.push_back(geom);
    }
  }
  return t;
}

MjDataPtr make_data(const mjModel* m) {
  mjData* d = mj_makeData(m);
  MRMS_CHECK(d != nullptr, "mj_makeData failed");
  return MjDataPtr(d);
}

void MjModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MjDataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

ModelSizes model_sizes(const mjModel* m) { return {m->nq, m->nv, m->nbody}; }

int body_id(const mjModel* m, const std::string& name) { return mj_name2id(m, mjOBJ_BODY, name.c_str()); }

int last_dof(const mjModel* m, int b) {
  for (; b > 0; b = m->body_parentid[b]) {
    if (m->body_dofnum[b] > 0) return m->body_dofadr[b] + m->body_dofnum[b] - 1;
  }
  return -1;
}

void set_posture_and_factor_inertia(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  MRMS_CHECK(q.size() == m->nq, "posture size does not match the model");
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
}

void set_posture_kinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  MRMS_CHECK(q.size() == m->nq, "posture size does not match the model");
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

Eigen::MatrixXd dense_mass_matrix(const mjModel* m, const mjData* d) {
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  mj_fullM(m, M.data(), d->qM);
  return M;
}

void point_jacobian(const mjModel* m, const mjData* d, double* jacp, double* jacr, const Eigen::Vector3d& p_W, int b) {
  mj_jac(m, d, jacp, jacr, p_W.data(), b);
}

void solve_mass_matrix(const mjModel* m, mjData* d, double* x, const double* y, int n_rhs) {
  mj_solveM(m, d, x, y, n_rhs);
}

void half_solve_mass_matrix(const mjModel* m, const mjData* d, double* x) {
  // What mj_solveM2 computes, for three right-hand sides at once and without its general
  // sparse helpers. MuJoCo's factor (mjdata.h: qLD "L'*D*L factorization of M (sparse)"):
  // row i of L holds its off-diagonal entries at qLD[dof_Madr[i] + 1 ...], one per ancestor
  // dof j = dof_parentid[i], dof_parentid[j], ...; qLDiagSqrtInv = 1 / sqrt(diag(D)).
  const int n = m->nv;
  double* x0 = x;
  double* x1 = x0 + n;
  double* x2 = x1 + n;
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

Eigen::Isometry3d body_pose_W(const mjData* d, int b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
  T.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
  return T;
}

Eigen::Vector3d point_W(const mjData* d, int b, const Eigen::Vector3d& p_B) {
  const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * b);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  return x + R * p_B;
}

ChainSnapshot chain_snapshot(const mjModel* m, const mjData* d) {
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
    body.last_dof = last_dof(m, b);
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
