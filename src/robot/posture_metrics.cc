#include "src/robot/posture_metrics.h"

#include <cmath>
#include <limits>

namespace mrms {

PostureMetrics posture_metrics(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  PostureMetrics out;
  kin.set_posture(q);
  // allocation-free: Jacobians stay in the workspace's buffers
  out.p_W = kin.compute_point_jacobian(poi);
  kin.half_solve_point_jacobian();
  // one pass over the columns of J_v, J_w and H (Lambda_v_inv = H H^T) for Lambda_v_inv and
  // the blocks of J J^T (Eigen's products of dynamic-size row-major maps cost ~4x more)
  const int n = kin.robot().dof();
  const double* Jv = kin.jacobian_v().data();
  const double* Jw = kin.jacobian_w().data();
  const double* H = kin.half_solved_jacobian_v().data();
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero(), vv = Eigen::Matrix3d::Zero(), vw = Eigen::Matrix3d::Zero(),
                  ww = Eigen::Matrix3d::Zero();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d a(Jv[j], Jv[n + j], Jv[2 * n + j]);
    const Eigen::Vector3d b(Jw[j], Jw[n + j], Jw[2 * n + j]);
    const Eigen::Vector3d h(H[j], H[n + j], H[2 * n + j]);
    vw.noalias() += a * b.transpose();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) {
        L(r, c) += h[r] * h[c];
        vv(r, c) += a[r] * a[c];
        ww(r, c) += b[r] * b[c];
      }
    }
  }
  L.triangularView<Eigen::StrictlyUpper>() = L.transpose();
  vv.triangularView<Eigen::StrictlyUpper>() = vv.transpose();
  ww.triangularView<Eigen::StrictlyUpper>() = ww.transpose();
  out.Lambda_v_inv = L;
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
