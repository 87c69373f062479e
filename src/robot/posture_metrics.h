#pragma once
// The posture pipeline: from q to every reflected-mass metric at a point of interest.

#include <Eigen/Core>

#include "src/metrics/reflected_mass.h"
#include "src/robot/robot.h"

namespace mrms {

struct PostureMetrics {
  MetricsStatus status{MetricsStatus::kOk};
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};  // POI position in the base frame [m]
  Eigen::Matrix3d Lambda_v_inv{Eigen::Matrix3d::Zero()};  // J_v M^-1 J_v^T, base frame [1/kg]
  PrincipalMasses principal;   // ascending masses [kg], axes in the base frame
  double mrm_kg{0.0};          // closed form; +inf where singular
  double gim_kg32{0.0};        // eq. (6) [kg^(3/2)]; +inf where singular
  double manipulability{0.0};  // eq. (14)
  double coupled_manipulability{0.0};  // eq. (15), signed root
};

// Evaluates all metrics at q (sets the posture in kin). q is not range-checked here:
// callers validate user input with Robot::check_posture.
PostureMetrics posture_metrics(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi);

}  // namespace mrms
