#pragma once
// The thin adapter around MuJoCo 2.2.2 (target mrms_mujoco): the only place of src/ that
// calls mj_* or reads MuJoCo's data layout. MuJoCo's C API drifts between versions (even
// mj_fullM's arguments changed upstream, and the layout of the sparse factor qLD read by
// half_solve_mass_matrix is an internal detail), so everything above this layer uses these
// wrappers; the top-level CMakeLists.txt accepts MuJoCo 2.2.x only. Arguments follow
// MuJoCo's order: model, data, outputs, inputs.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "src/metrics/chain_dynamics.h"
#include "src/robot/mujoco_handles.h"

namespace mrms {

// Installs MuJoCo error and warning handlers: MuJoCo's default error handler waits for Enter
// on stdin, which would hang a batch run or CI. Errors print "mujoco error: ..." to stderr
// and exit with status 3 (a MuJoCo error cannot be unwound through its C frames); warnings
// print "mujoco warning: ..." to stderr. Idempotent and thread-safe. Process-wide, so only
// programs call it (every tool through ToolMain::run, sim/tools/tool_main.h), never library code; tests
// install their own (tests/support/mujoco_test_guard.h).
void install_mujoco_handlers();

// Compiles MJCF text held in memory (through MuJoCo's virtual file system). Throws
// InputError with MuJoCo's message when the model is rejected.
MjModelPtr load_model_from_xml(const std::string& mjcf_text);

// Allocates an mjData for the model (one per thread).
MjDataPtr make_data(const mjModel* m);

// ---- evaluating a compiled model (what src/robot/robot.cc needs) ----------------------

struct ModelSizes {
  int nq{0}, nv{0}, nbody{0};  // position coordinates, dofs, bodies (world included)
};
ModelSizes model_sizes(const mjModel* m);

// Id of the named body, -1 if there is none.
int body_id(const mjModel* m, const std::string& name);

// Innermost dof that moves body b (-1 for bodies fixed to the world).
int last_dof(const mjModel* m, int b);

// Sets qpos = q (nq values, checked: MRMS_CHECK) and computes what the metrics need:
// positions (mj_kinematics, mj_comPos), the composite-rigid-body inertia M(q) (mj_crb)
// and its factorisation M = L^T D L (mj_factorM).
void set_posture_and_factor_inertia(const mjModel* m, mjData* d, const Eigen::VectorXd& q);

// Sets qpos = q and computes positions only (mj_kinematics, mj_comPos): what poses and point
// Jacobians need, without the inertia (about a third of set_posture_and_factor_inertia's cost).
void set_posture_kinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& q);

// Dense M(q) (nv x nv) [kg m^2, kg], armature included, after set_posture_and_factor_inertia.
Eigen::MatrixXd dense_mass_matrix(const mjModel* m, const mjData* d);

// Jacobians of the point p_W fixed in body b: jacp (translation) and jacr (rotation), each
// 3 x nv row-major, world frame.
void point_jacobian(const mjModel* m, const mjData* d, double* jacp, double* jacr, const Eigen::Vector3d& p_W, int b);

// x = M^-1 y for n_rhs right-hand sides (each nv long, stored one after the other) with
// the factorisation (mj_solveM; d is MuJoCo's scratch space).
void solve_mass_matrix(const mjModel* m, mjData* d, double* x, const double* y, int n_rhs);

// In place, x <- D^-1/2 L^-T x for three right-hand sides (3 x nv row-major, e.g. a point
// Jacobian J_v): the half solve of mj_solveM2, so that afterwards x x^T = J_v M^-1 J_v^T.
// Bit for bit what mj_solveM2 computes (mujoco_adapter_test), in half its time on the Panda.
void half_solve_mass_matrix(const mjModel* m, const mjData* d, double* x);

// Pose of body b in the world frame at the current posture, and a point p_B of it there.
Eigen::Isometry3d body_pose_W(const mjData* d, int b);
Eigen::Vector3d point_W(const mjData* d, int b, const Eigen::Vector3d& p_B);

// The tree at the current posture (axes, anchors, bodies' mass, com and inertia in W), for
// chain_dynamics.h: hinge and slide joints only (checked: MRMS_CHECK).
ChainSnapshot chain_snapshot(const mjModel* m, const mjData* d);

// ---- a compiled model's body tree as plain data (what src/robot/mjcf_robot.cc reads) ----

// Values are MuJoCo's compiled ones, bit for bit (positions and quaternions relative to the
// parent body, principal inertias in the inertial frame, ranges in radians or metres).
struct CompiledGeom {
  enum class Type { kSphere, kCapsule, kEllipsoid, kCylinder, kBox, kOther } type{Type::kOther};
  std::array<double, 3> size{}, pos{};
  std::array<double, 4> quat{};
  std::array<float, 4> rgba{};  // MuJoCo stores colours as float
};
struct CompiledJoint {
  enum class Type { kHinge, kSlide, kOther } type{Type::kOther};  // kOther: free or ball
  std::string name;  // empty when unnamed
  int body{0};
  bool limited{false};
  std::array<double, 2> range{};
  std::array<double, 3> pos{}, axis{};
  double armature{0.0};  // of the joint's (first) dof
  double qpos0{0.0};     // the joint value of the model's pose (MJCF ref) [rad] or [m]
};
struct CompiledSite {
  std::string name;  // empty when unnamed
  int body{0};
  std::array<double, 3> pos{};   // in the body frame
  std::array<double, 4> quat{};
};
struct CompiledBody {
  std::string name;  // empty when unnamed
  int parent{0};     // parents come before children; body 0 is the world
  std::array<double, 3> pos{}, ipos{}, inertia{};
  std::array<double, 4> quat{}, iquat{};
  double mass{0.0};
  std::vector<int> joints;  // ids into CompiledTree::joints, in the model's order
  std::vector<CompiledGeom> geoms;
};
struct CompiledTree {
  std::vector<CompiledBody> bodies;  // [0] is the world body
  std::vector<CompiledJoint> joints;
  std::vector<CompiledSite> sites;
};

// Compiles MJCF text (as load_model_from_xml: InputError with MuJoCo's message when it is
// rejected) and returns its body tree.
CompiledTree compile_tree(const std::string& mjcf_text);

}  // namespace mrms
