#include "src/robot/posture_metrics.h"

#include <limits>

namespace mrms {

PostureMetrics posture_metrics(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi) {
  PostureMetrics out;
  kin.set_posture(q);
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(poi, &J_v, &J_w);
  out.p_W = kin.point_position_W(poi);
  out.Lambda_v_inv = kin.lambda_v_inv(J_v);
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
  out.manipulability = manipulability(J_v, J_w);
  out.coupled_manipulability = coupled_manipulability(J_v, J_w);
  return out;
}

}  // namespace mrms
