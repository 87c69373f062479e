#include "sim/collide/approach_trajectory.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "src/common/errors.h"

namespace mrms::collide {

ApproachTrajectory::ApproachTrajectory(const Robot& robot, const PointOfInterest& poi, const Eigen::VectorXd& q_c,
                                       const Eigen::Vector3d& u_W, const ApproachParams& p)
    : p_(p) {
  MRMS_CHECK(p.v_mps > 0 && p.acceleration_time_s > 0 && p.ik_step_m > 0, "approach parameters must be positive");
  t_contact_ = p.acceleration_time_s + p.cruise_time_s;
  s0_ = -p.v_mps * (0.5 * p.acceleration_time_s + p.cruise_time_s);
  s_end_ = p.v_mps * p.after_contact_s;
  const double h = p.ik_step_m;
  const int n_back = static_cast<int>(std::ceil(-s0_ / h)), n_fwd = static_cast<int>(std::ceil(s_end_ / h)) + 2;
  n_ = n_back + n_fwd + 1;
  s0_ = -n_back * h;  // grid starts on a node; the ramp start is inside
  const int dof = robot.dof();
  RobotKinematics kin(robot);
  const Eigen::Vector3d u = u_W.normalized();
  Eigen::Matrix<double, 6, 1> xdot;
  xdot << u, Eigen::Vector3d::Zero();
  Matrix3Xd Jv, Jw;
  Eigen::MatrixXd J(6, dof);
  auto rhs = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
    kin.set_posture(q);
    kin.point_jacobian(poi, &Jv, &Jw);
    J.topRows(3) = Jv;
    J.bottomRows(3) = Jw;
    // joint-limit weighted pseudoinverse (Chan & Dubey 1995 style): joints near a limit get
    // a large weight w_i = 1 + (margin / d_i)^2, so the redundancy takes up their motion
    Eigen::VectorXd w_inv(dof);
    for (int i = 0; i < dof; ++i) {
      const JointInfo& jt = robot.joints()[i];
      const double dist = jt.limited ? std::max(std::min(q[i] - jt.lower, jt.upper - q[i]), 1e-9) : 1e9;
      w_inv[i] = 1.0 / (1.0 + std::pow(p.limit_margin_rad / dist, 2));
    }
    const Eigen::MatrixXd WJt = w_inv.asDiagonal() * J.transpose();
    const Eigen::Matrix<double, 6, 6> JWJt = J * WJt;
    Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(JWJt);
    // rank loss of J: the straight path crosses a singularity
    if (ldlt.rcond() < 1e-12) throw InputError("approach path: the 6-D Jacobian at the striking point is singular");
    const Eigen::MatrixXd Jpinv = WJt * ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
    const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(dof, dof) - Jpinv * J;
    return Jpinv * xdot + N * (p.null_gain_per_m * (q_c - q));
  };
  q_.assign(n_, Eigen::VectorXd());
  dq_.assign(n_, Eigen::VectorXd());
  q_[n_back] = q_c;
  for (int dir : {-1, 1}) {
    const double hs = dir * h;
    for (int k = n_back; dir < 0 ? k > 0 : k < n_ - 1; k += dir) {
      const Eigen::VectorXd& q = q_[k];
      const Eigen::VectorXd k1 = rhs(q), k2 = rhs(q + 0.5 * hs * k1), k3 = rhs(q + 0.5 * hs * k2), k4 = rhs(q + hs * k3);
      q_[k + dir] = q + hs / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  kin.set_posture(q_c);
  const Eigen::Vector3d p_c = kin.point_position_W(poi);
  for (int k = 0; k < n_; ++k) {
    dq_[k] = rhs(q_[k]);
    const double s = s0_ + k * h;
    max_path_error_m_ = std::max(max_path_error_m_, (kin.point_position_W(poi) - (p_c + s * u)).norm());
    for (int i = 0; i < dof; ++i) {
      const JointInfo& j = robot.joints()[i];
      if (j.limited && (q_[k][i] < j.lower || q_[k][i] > j.upper)) {
        std::ostringstream m;
        m << "approach path: joint " << j.name << " leaves its limits at s = " << s << " m (" << q_[k][i] << " rad)";
        throw InputError(m.str());
      }
    }
  }
  ddq_.assign(n_, Eigen::VectorXd::Zero(dof));
  for (int k = 0; k < n_; ++k) {
    const int a = std::max(k - 1, 0), b = std::min(k + 1, n_ - 1);
    ddq_[k] = (dq_[b] - dq_[a]) / ((b - a) * h);
  }
}

void ApproachTrajectory::path(double t, double* s, double* v, double* a) const {
  const double Ta = p_.acceleration_time_s, vr = p_.v_mps;
  const double s_start = -vr * (0.5 * Ta + p_.cruise_time_s);
  if (t <= 0.0) {
    *s = s_start, *v = 0.0, *a = 0.0;
  } else if (t < Ta) {
    const double x = t / Ta;
    *s = s_start + vr * Ta * x * x * x * x * (2.5 - 3.0 * x + x * x);
    *v = vr * x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
    *a = vr / Ta * 30.0 * x * x * (1.0 - x) * (1.0 - x);
  } else {
    *s = s_start + vr * (0.5 * Ta + (t - Ta)), *v = vr, *a = 0.0;
  }
}

void ApproachTrajectory::reference(double t, JointReference* out) const {
  t = std::clamp(t, 0.0, end_time_s());
  path(t, &out->s_m, &out->v_mps, &out->a_mps2);
  const double h = p_.ik_step_m;
  const double x = (out->s_m - s0_) / h;
  const int k = std::clamp(static_cast<int>(std::floor(x)), 0, n_ - 2);
  const double r = x - k;
  // cubic Hermite in s from q and dq/ds at the nodes
  const double h00 = (1 + 2 * r) * (1 - r) * (1 - r), h10 = r * (1 - r) * (1 - r), h01 = r * r * (3 - 2 * r),
               h11 = r * r * (r - 1);
  out->q = h00 * q_[k] + h10 * h * dq_[k] + h01 * q_[k + 1] + h11 * h * dq_[k + 1];
  const Eigen::VectorXd dq = (1 - r) * dq_[k] + r * dq_[k + 1];
  const Eigen::VectorXd ddq = (1 - r) * ddq_[k] + r * ddq_[k + 1];
  out->qd = dq * out->v_mps;
  out->qdd = ddq * out->v_mps * out->v_mps + dq * out->a_mps2;
}

}  // namespace mrms::collide
