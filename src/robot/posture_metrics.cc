#include "src/robot/posture_metrics.h"

#include <cmath>
#include <limits>

namespace mrms {
namespace {

// H H^T, J_v J_v^T, J_v J_w^T, J_w J_w^T from the workspace's 3 x n row-major buffers.
// Fixed-size maps for the common 6- and 7-dof arms (Eigen unrolls and vectorises those
// products: ~8x faster than the general loop below, which serves any other n).
template <int N>
void gram_blocks_fixed(const RobotKinematics& kin, Eigen::Matrix3d* L, Eigen::Matrix3d* vv, Eigen::Matrix3d* vw,
                       Eigen::Matrix3d* ww) {
  using Rows = Eigen::Map<const Eigen::Matrix<double, 3, N, Eigen::RowMajor>>;
  const Rows Jv(kin.jacobian_v().data()), Jw(kin.jacobian_w().data()), H(kin.half_solved_jacobian_v().data());
  L->noalias() = H * H.transpose();
  vv->noalias() = Jv * Jv.transpose();
  vw->noalias() = Jv * Jw.transpose();
  ww->noalias() = Jw * Jw.transpose();
  L->triangularView<Eigen::StrictlyUpper>() = L->transpose();  // exactly symmetric
}

void gram_blocks(const RobotKinematics& kin, Eigen::Matrix3d* L, Eigen::Matrix3d* vv, Eigen::Matrix3d* vw,
                 Eigen::Matrix3d* ww) {
  const int n = kin.robot().dof();
  if (n == 7) return gram_blocks_fixed<7>(kin, L, vv, vw, ww);
  if (n == 6) return gram_blocks_fixed<6>(kin, L, vv, vw, ww);
  // any other n: one pass over the columns (Eigen's products of dynamic-size row-major
  // maps cost ~4x more)
  const double* Jv = kin.jacobian_v().data();
  const double* Jw = kin.jacobian_w().data();
  const double* H = kin.half_solved_jacobian_v().data();
  L->setZero();
  vv->setZero();
  vw->setZero();
  ww->setZero();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d a(Jv[j], Jv[n + j], Jv[2 * n + j]);
    const Eigen::Vector3d b(Jw[j], Jw[n + j], Jw[2 * n + j]);
    const Eigen::Vector3d h(H[j], H[n + j], H[2 * n + j]);
    L->noalias() += h * h.transpose();
    vv->noalias() += a * a.transpose();
    vw->noalias() += a * b.transpose();
    ww->noalias() += b * b.transpose();
  }
}

}  // namespace

PostureMetrics posture_metrics(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  PostureMetrics out;
  kin.set_posture(q);
  // allocation-free: Jacobians stay in the workspace's buffers
  out.p_W = kin.compute_point_jacobian(poi);
  kin.half_solve_point_jacobian();
  // Lambda_v_inv = H H^T and the blocks of J J^T
  Eigen::Matrix3d vv, vw, ww;
  gram_blocks(kin, &out.Lambda_v_inv, &vv, &vw, &ww);
  out.principal = principal_masses(out.Lambda_v_inv);
  out.status = out.principal.status;
  const Eigen::Vector3d& m = out.principal.masses_kg;
  if (out.status == MetricsStatus::kSingular) {
    out.mrm_kg = std::numeric_limits<double>::infinity();
    out.gim_kg32 = std::numeric_limits<double>::infinity();
  } else {
    out.mrm_kg = mrm_closed_form(m[0], m[1], m[2]);
    out.gim_kg32 = std::sqrt(m[0] * m[1] * m[2]);
  }
  out.manipulability = manipulability_from_gram(vv, vw, ww);
  out.coupled_manipulability = coupled_manipulability_from_gram(vv, vw);
  return out;
}

}  // namespace mrms
