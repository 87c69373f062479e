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
  const auto J_v = kin.jacobian_v();
  const auto J_w = kin.jacobian_w();
  const Eigen::Matrix3d vv = J_v.lazyProduct(J_v.transpose());
  const Eigen::Matrix3d vw = J_v.lazyProduct(J_w.transpose());
  const Eigen::Matrix3d ww = J_w.lazyProduct(J_w.transpose());
  out.manipulability = manipulability_from_gram(vv, vw, ww);
  out.coupled_manipulability = coupled_manipulability_from_gram(vv, vw);
  return out;
}

}  // namespace mrms
