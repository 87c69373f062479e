#include "sim/motion/redundancy.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/motion/database_attractor.h"
#include "src/common/errors.h"
#include "src/robot/mrm_gradient.h"
#include "src/common/number_format.h"

namespace mrms::motion {
namespace {

// Newton's tolerance along the path [m, rad]: round-off of the forward kinematics is
// ~1e-16 of the 0.5-1 m lever arms, so 1e-11 is reached in one or two steps and leaves the
// finite differences of q (step ~0.4 mm) a relative error below 1e-7
constexpr double kNewtonTol = 1e-11;
constexpr int kNewtonSteps = 8;

// an orthonormal pair across the unit axis z (for the tool-axis task rows)
void across(const Eigen::Vector3d& z, Eigen::Vector3d* b1, Eigen::Vector3d* b2) {
  const Eigen::Vector3d ref = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *b1 = z.cross(ref).normalized();
  *b2 = z.cross(*b1);
}

// The task at q against the path point: error e (target minus actual), Jacobian J and the
// task's rate per metre xi.
struct Task {
  Eigen::VectorXd e, xi;
  Eigen::MatrixXd J;
  Matrix3Xd J_v, J_w;

  void evaluate(RobotKinematics& kin, const ResolutionSetup& su, const PathPoint& pt, const Eigen::VectorXd& q) {
    kin.set_posture_kinematics(q);  // poses and Jacobians only
    const Eigen::Vector3d p = kin.point_position_W(su.tcp);
    const Eigen::Matrix3d R = kin.link_pose_W(su.tcp).linear();
    kin.point_jacobian(su.tcp, &J_v, &J_w);
    const int n = static_cast<int>(q.size());
    if (su.path->orientation() == OrientationMode::kFixed) {
      e.resize(6);
      xi.resize(6);
      J.resize(6, n);
      const Eigen::AngleAxisd aa(pt.R_WF * R.transpose());
      e << pt.p_W - p, aa.angle() * aa.axis();
      xi << pt.dp_ds, pt.omega_W;
      J << J_v, J_w;
    } else {
      Eigen::Vector3d b1, b2;
      across(pt.tool_axis_W, &b1, &b2);
      const Eigen::Vector3d e_ang = R.col(2).cross(pt.tool_axis_W);
      e.resize(5);
      xi.resize(5);
      J.resize(5, n);
      e << pt.p_W - p, b1.dot(e_ang), b2.dot(e_ang);
      xi << pt.dp_ds, b1.dot(pt.omega_W), b2.dot(pt.omega_W);
      J << J_v, b1.transpose() * J_w, b2.transpose() * J_w;
    }
  }
  double error_m() const { return e.head<3>().norm(); }
  double error_rad() const { return e.tail(e.size() - 3).norm(); }
};

// J^+ v = J^T (J J^T)^-1 v
struct PseudoInverse {
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  const Eigen::MatrixXd* J{nullptr};
  void factor(const Eigen::MatrixXd& J_) {
    J = &J_;
    ldlt.compute(J_ * J_.transpose());
  }
  Eigen::VectorXd apply(const Eigen::VectorXd& v) const { return J->transpose() * ldlt.solve(v); }
  Eigen::VectorXd null_project(const Eigen::VectorXd& z) const { return z - apply(*J * z); }
};

// an orthonormal basis of the null space of J (m x n, full row rank): the last n - m
// columns of the Q of J^T = Q R
Eigen::MatrixXd null_basis(const Eigen::MatrixXd& J) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J.transpose());
  const Eigen::MatrixXd Q = qr.householderQ();
  return Q.rightCols(J.cols() - J.rows());
}

double sigma_min(const Eigen::MatrixXd& J) {
  // the task has at most 6 rows: fixed-capacity storage, no allocation per sample
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const Small JJt = J * J.transpose();
  const Eigen::SelfAdjointEigenSolver<Small> es(JJt, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, es.eigenvalues()[0]));
}

// the joint-limit push of every strategy [rad/m]
Eigen::VectorXd limit_push(const ResolutionSetup& su, const Eigen::VectorXd& q) {
  const double m = su.options.limit_margin_rad, k = su.options.limit_gain_per_m;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(q.size());
  if (!(m > 0.0) || !(k > 0.0)) return z;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double d_lo = q[i] - su.lower_rad[i], d_hi = su.upper_rad[i] - q[i];
    z[i] = k * (std::max(0.0, m - d_lo) - std::max(0.0, m - d_hi)) / m;
  }
  return z;
}

// second-order finite differences on a uniform stretch (one-sided at its ends)
StretchDerivatives differentiate(const Eigen::MatrixXd& q, const std::vector<double>& s, int begin, int end) {
  StretchDerivatives d;
  d.begin = begin;
  d.end = end;
  const int m = end - begin + 1;
  const Eigen::Index n = q.rows();
  d.dq_ds.resize(n, m);
  d.d2q_ds2.resize(n, m);
  const double h = (s[static_cast<size_t>(end)] - s[static_cast<size_t>(begin)]) / (m - 1);
  const auto Q = [&](int i) { return q.col(begin + i); };
  for (int i = 0; i < m; ++i) {
    if (i == 0) {
      d.dq_ds.col(i) = (-3.0 * Q(0) + 4.0 * Q(1) - Q(2)) / (2.0 * h);
      d.d2q_ds2.col(i) = (2.0 * Q(0) - 5.0 * Q(1) + 4.0 * Q(2) - Q(3)) / (h * h);
    } else if (i == m - 1) {
      d.dq_ds.col(i) = (3.0 * Q(m - 1) - 4.0 * Q(m - 2) + Q(m - 3)) / (2.0 * h);
      d.d2q_ds2.col(i) = (2.0 * Q(m - 1) - 5.0 * Q(m - 2) + 4.0 * Q(m - 3) - Q(m - 4)) / (h * h);
    } else {
      d.dq_ds.col(i) = (Q(i + 1) - Q(i - 1)) / (2.0 * h);
      d.d2q_ds2.col(i) = (Q(i + 1) - 2.0 * Q(i) + Q(i - 1)) / (h * h);
    }
  }
  return d;
}

}  // namespace

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kBaseline: return "baseline";
    case Strategy::kLocal: return "local";
    case Strategy::kDatabase: return "database";
  }
  return "?";
}

PathGrid make_path_grid(const TcpPath& path, int samples) {
  PathGrid g;
  const std::vector<double>& stops = path.stops_m();
  const double L = path.length_m();
  g.s.push_back(0.0);
  for (size_t j = 0; j + 1 < stops.size(); ++j) {
    const double a = stops[j], b = stops[j + 1];
    // at least 8 steps: the one-sided differences at a stretch's ends need 4 points
    const int steps = std::max(8, static_cast<int>(std::lround((samples - 1) * (b - a) / L)));
    g.stretch_begin.push_back(static_cast<int>(g.s.size()) - 1);
    for (int i = 1; i <= steps; ++i) g.s.push_back(i == steps ? b : a + (b - a) * i / steps);
  }
  g.stretch_begin.push_back(static_cast<int>(g.s.size()) - 1);
  return g;
}

bool project_to_path(RobotKinematics& kin, const ResolutionSetup& su, double s, Eigen::VectorXd* q) {
  const PathPoint pt = su.path->at(s);
  Task task;
  PseudoInverse pinv;
  for (int it = 0; it < 50; ++it) {
    task.evaluate(kin, su, pt, *q);
    if (task.error_m() <= 1e-10 && task.error_rad() <= 1e-10) return true;
    pinv.factor(task.J);
    *q += pinv.apply(task.e);
    if (!q->allFinite()) return false;
  }
  return false;
}

double task_sigma_min(RobotKinematics& kin, const ResolutionSetup& su, double s, const Eigen::VectorXd& q) {
  Task task;
  task.evaluate(kin, su, su.path->at(s), q);
  return sigma_min(task.J);
}

ResolvedPath resolve_path(RobotKinematics& kin, const ResolutionSetup& su, Strategy strategy,
                          const Eigen::VectorXd& q_start, DatabaseAttractor* attractor) {
  MRMS_CHECK(strategy != Strategy::kDatabase || attractor, "resolve_path: the database strategy needs its attractor");
  const std::vector<double>& s = su.grid.s;
  const int N = static_cast<int>(s.size()) - 1;
  const int n = static_cast<int>(q_start.size());
  ResolvedPath r;
  r.strategy = strategy;
  r.q_start = q_start;
  r.q.resize(n, N + 1);
  r.min_sigma = std::numeric_limits<double>::infinity();
  const RedundancyOptions& o = su.options;
  Eigen::VectorXd q = q_start;
  Task task;
  PseudoInverse pinv;
  const auto stop = [&](int k, const std::string& why) {
    r.complete = false;
    r.stop_index = k;
    r.stop_message = why;
    r.s.assign(s.begin(), s.begin() + k + 1);
    r.q.conservativeResize(n, k + 1);
    return r;
  };
  r.q.col(0) = q;
  bool evaluated = false;  // task holds q's evaluation (Newton's last, at the next pose)
  for (int k = 0; k < N; ++k) {
    if (!evaluated) task.evaluate(kin, su, su.path->at(s[static_cast<size_t>(k)]), q);
    const double sigma = sigma_min(task.J);
    r.min_sigma = std::min(r.min_sigma, sigma);
    if (sigma < kSingularSigma)
      return stop(k, "the path meets a singularity at " + su.path->where(s[static_cast<size_t>(k)]) +
                         " (smallest singular value of the task Jacobian " + significant(sigma, 2) + ")");
    pinv.factor(task.J);
    // the strategy's pull
    Eigen::VectorXd z = limit_push(su, q);
    if (strategy == Strategy::kLocal) {
      // -k N dMRM/dq = -k V (V^T dMRM/dq), V an orthonormal basis of the null space: the
      // analytic derivative along its d directions only (mrm_gradient.h)
      const Eigen::MatrixXd V = null_basis(task.J);
      const Eigen::VectorXd d = mrm_directional_derivatives(kin, q, su.primary, V);
      if (d.size() == V.cols()) z -= o.local_gain * (V * d);
    } else if (strategy == Strategy::kDatabase) {
      // the pull acts on q7, the Panda's self-motion coordinate (on one IK branch q7 and the
      // pose fix the posture): the other joints of the minimum follow from it
      z[6] -= o.database_gain_per_m * (q[6] - attractor->target(kin, k, q)[6]);
    }
    Eigen::VectorXd null_rate = pinv.null_project(z);
    const double rate = null_rate.cwiseAbs().maxCoeff();
    if (rate > o.max_null_rate_rad_per_m) null_rate *= o.max_null_rate_rad_per_m / rate;
    const double h = s[static_cast<size_t>(k) + 1] - s[static_cast<size_t>(k)];
    Eigen::VectorXd q_next = q + h * (pinv.apply(task.xi) + null_rate);
    // Newton onto the next pose
    const PathPoint next = su.path->at(s[static_cast<size_t>(k) + 1]);
    bool converged = false;
    for (int it = 0; it < kNewtonSteps; ++it) {
      task.evaluate(kin, su, next, q_next);
      if (task.error_m() <= kNewtonTol && task.error_rad() <= kNewtonTol) {
        converged = evaluated = true;
        break;
      }
      pinv.factor(task.J);
      q_next += pinv.apply(task.e);
    }
    const std::string where = su.path->where(s[static_cast<size_t>(k) + 1]);
    if (!converged || !q_next.allFinite())
      return stop(k, "the IK does not converge at " + where +
                         " (the pose is out of reach of the self-motion the robot is on)");
    r.max_pose_error_m = std::max(r.max_pose_error_m, task.error_m());
    r.max_pose_error_rad = std::max(r.max_pose_error_rad, task.error_rad());
    const double jump = (q_next - q).cwiseAbs().maxCoeff();
    if (jump > kMaxJointStep_rad)
      return stop(k, "a joint would move " + significant(jump, 3) + " rad in one sample at " + where +
                         ": the joint path turns faster than the samples resolve (an IK branch switch or the approach "
                         "to a singularity); the path forces it there");
    for (int i = 0; i < n; ++i) {
      if (q_next[i] < su.lower_rad[i] || q_next[i] > su.upper_rad[i]) {
        const JointInfo& j = su.robot->joints()[static_cast<size_t>(i)];
        return stop(k, "joint " + j.name + " reaches its " + (q_next[i] < su.lower_rad[i] ? "lower" : "upper") +
                           " limit at " + where +
                           " although the null space pushes it back: the path forces it; no continuous in-limit "
                           "continuation from this start (a branch switch would be needed)");
      }
    }
    q = q_next;
    r.q.col(k + 1) = q;
  }
  r.complete = true;
  r.s = s;
  for (int j = 0; j < su.grid.stretches(); ++j)
    r.stretches.push_back(differentiate(r.q, s, su.grid.stretch_begin[static_cast<size_t>(j)],
                                        su.grid.stretch_begin[static_cast<size_t>(j) + 1]));
  if (strategy == Strategy::kDatabase) attractor->collect_notes(&r.notes);
  return r;
}

}  // namespace mrms::motion
