#pragma once
// Analytic gradient of the MRM with respect to the joint angles, dMRM/dq.
//
// MRM(q) = f(A(q)) with A = J_v M^-1 J_v^T. f depends on the eigenvalues of A only, so
// dMRM/dA = V diag(dMRM/dmu_i) V^T (mu_i = 1/m_i, closed-form derivative through Carlson's
// R_D), and dA/dq_k = dJ_v M^-1 J_v^T + J_v M^-1 dJ_v^T - J_v M^-1 (dM/dq_k) M^-1 J_v^T.
// dM/dq_k and dJ_v/dq_k come from the chain's joint axes and anchors (chain_derivatives.h).

#include <Eigen/Core>

#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"

namespace mrms {

struct MrmGradient {
  PostureMetrics metrics;       // all metrics at q
  Eigen::VectorXd dmrm_dq;      // [kg/rad] (or kg/m for prismatic joints); empty unless status kOk/kNearSingular
};

// Metrics and gradient at q (sets the posture in kin). Joints must be hinges or slides.
MrmGradient mrm_gradient(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi);

// dMRM/dq . v for each column v of V (n x d), the same analytic derivative along d
// directions only, with dM and dJ_v differentiated along each direction in one pass
// (chain_dynamics.h) instead of along every joint: what a null-space descent needs (V a
// basis of the null space; d = 1 for a 7-joint arm on a 6-D task) at a fraction of
// mrm_gradient's cost. Empty unless the status is kOk/kNearSingular (sets the posture).
Eigen::VectorXd mrm_directional_derivatives(RobotKinematics& kin, const Eigen::VectorXd& q, const PointOfInterest& poi,
                                            const Eigen::MatrixXd& V, PostureMetrics* metrics = nullptr);

}  // namespace mrms
