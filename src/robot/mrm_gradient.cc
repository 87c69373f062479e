#include "src/robot/mrm_gradient.h"

#include <Eigen/Cholesky>

namespace mrms {

MrmGradient mrm_gradient(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  MrmGradient out;
  out.metrics = posture_metrics(kin, q, poi);
  if (out.metrics.status == MetricsStatus::kSingular) return out;

  // dMRM/dA = sum_i (dMRM/dmu_i) a_i a_i^T with mu_i = 1/m_i, so dMRM/dmu_i = -m_i^2 dMRM/dm_i
  const PrincipalMasses& pm = out.metrics.principal;
  const Eigen::Vector3d dm = mrm_closed_form_gradient(pm.masses_kg);
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    G -= pm.masses_kg[i] * pm.masses_kg[i] * dm[i] * pm.axes.col(i) * pm.axes.col(i).transpose();
  }

  const ChainSnapshot chain = kin.chain_snapshot();
  const int n = kin.robot().dof();
  const int last = kin.robot().last_dof(poi.body_id);
  Matrix3Xd J_v, J_w, dJ_v, dJ_w;
  kin.point_jacobian(poi, &J_v, &J_w);
  const Eigen::MatrixXd M = kin.mass_matrix();
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const Eigen::MatrixXd W = llt.solve(J_v.transpose());  // M^-1 J_v^T (n x 3)
  const Eigen::Matrix3Xd GWt = G * W.transpose();        // 3 x n

  // <G, dA> = 2 tr(G dJ_v W) - tr(G W^T dM W)
  out.dmrm_dq.resize(n);
  for (int k = 0; k < n; ++k) {
    chain_point_jacobian_derivative(chain, last, out.metrics.p_W, k, &dJ_v, &dJ_w);
    const Eigen::MatrixXd dM = chain_mass_matrix_derivative(chain, k);
    out.dmrm_dq[k] = 2.0 * (G * dJ_v * W).trace() - (GWt * dM * W).trace();
  }
  return out;
}

}  // namespace mrms
