#include "src/robot/mrm_gradient.h"

#include <Eigen/Cholesky>

namespace mrms {

namespace {

// What every derivative of the MRM at q shares: dMRM/dA = G (3 x 3), W = M^-1 J_v^T, the
// chain at q. False where the posture is singular at the point (no derivative).
struct MrmDerivativeParts {
  Eigen::Matrix3d G;
  ChainSnapshot chain;
  int last{-1};
  Matrix3Xd J_v, J_w;
  Eigen::MatrixXd W;       // n x 3
  Eigen::Matrix3Xd GWt;    // 3 x n

  bool compute(RobotKinematics& kin, const PointOfInterest& poi, const PostureMetrics& m) {
    if (m.status == MetricsStatus::kSingular) return false;
    // dMRM/dA = sum_i (dMRM/dmu_i) a_i a_i^T with mu_i = 1/m_i, so dMRM/dmu_i = -m_i^2 dMRM/dm_i
    const PrincipalMasses& pm = m.principal;
    const Eigen::Vector3d dm = mrm_closed_form_gradient(pm.masses_kg);
    G.setZero();
    for (int i = 0; i < 3; ++i) G -= pm.masses_kg[i] * pm.masses_kg[i] * dm[i] * pm.axes.col(i) * pm.axes.col(i).transpose();
    chain = kin.chain_snapshot();
    last = kin.robot().last_dof(poi.body_id);
    kin.point_jacobian(poi, &J_v, &J_w);
    const Eigen::LLT<Eigen::MatrixXd> llt(kin.mass_matrix());
    W = llt.solve(J_v.transpose());  // M^-1 J_v^T (n x 3)
    GWt = G * W.transpose();         // 3 x n
    return true;
  }
  // <G, dA> = 2 tr(G dJ_v W) - tr(G W^T dM W)
  double along(const Matrix3Xd& dJ_v, const Eigen::MatrixXd& dM) const {
    return 2.0 * (G * dJ_v * W).trace() - (GWt * dM * W).trace();
  }
  // the same with W^T dM W (3 x 3) given
  double along_projected(const Matrix3Xd& dJ_v, const Eigen::Matrix3d& WtdMW) const {
    return 2.0 * (G * dJ_v * W).trace() - (G * WtdMW).trace();
  }
};

}  // namespace

MrmGradient mrm_gradient(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  MrmGradient out;
  out.metrics = posture_metrics(kin, q, poi);
  MrmDerivativeParts d;
  if (!d.compute(kin, poi, out.metrics)) return out;
  const int n = kin.robot().dof();
  Matrix3Xd dJ_v, dJ_w;
  out.dmrm_dq.resize(n);
  for (int k = 0; k < n; ++k) {
    chain_point_jacobian_derivative(d.chain, d.last, out.metrics.p_W, k, &dJ_v, &dJ_w);
    out.dmrm_dq[k] = d.along(dJ_v, chain_mass_matrix_derivative(d.chain, k));
  }
  return out;
}

Eigen::VectorXd mrm_directional_derivatives(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi,
                                            const Eigen::MatrixXd& V, PostureMetrics* metrics) {
  const PostureMetrics m = posture_metrics(kin, q, poi);
  if (metrics) *metrics = m;
  MrmDerivativeParts d;
  if (!d.compute(kin, poi, m)) return {};
  Eigen::VectorXd out(V.cols());
  Matrix3Xd dJ_v, dJ_w;
  for (Eigen::Index c = 0; c < V.cols(); ++c) {
    const Eigen::VectorXd v = V.col(c);
    chain_point_jacobian_directional_derivative(d.chain, d.last, m.p_W, v, &dJ_v, &dJ_w);
    out[c] = d.along_projected(dJ_v, chain_mass_matrix_directional_derivative(d.chain, v, d.W));
  }
  return out;
}

}  // namespace mrms
