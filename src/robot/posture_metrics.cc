#include "src/robot/posture_metrics.h"

#include <cmath>
#include <limits>

namespace mrms {

PostureMetrics posture_metrics(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  PostureMetrics out;
  kin.set_posture(q);
  // allocation-free: Jacobians stay in the workspace's buffers
  kin.compute_point_jacobian(poi);
  out.p_W = kin.point_position_W(poi);
  out.Lambda_v_inv = kin.lambda_v_inv_of_buffers();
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
  // the blocks of J J^T in one pass over the columns (Eigen's products of dynamic-size
  // row-major maps cost ~4x more here)
  const auto J_v = kin.jacobian_v();
  const auto J_w = kin.jacobian_w();
  Eigen::Matrix3d vv = Eigen::Matrix3d::Zero(), vw = Eigen::Matrix3d::Zero(), ww = Eigen::Matrix3d::Zero();
  for (Eigen::Index j = 0; j < J_v.cols(); ++j) {
    const Eigen::Vector3d a = J_v.col(j), b = J_w.col(j);
    vv.noalias() += a * a.transpose();
    vw.noalias() += a * b.transpose();
    ww.noalias() += b * b.transpose();
  }
  out.manipulability = manipulability_from_gram(vv, vw, ww);
  out.coupled_manipulability = coupled_manipulability_from_gram(vv, vw);
  return out;
}

}  // namespace mrms
