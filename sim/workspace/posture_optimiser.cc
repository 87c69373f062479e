#include "sim/workspace/posture_optimiser.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "sim/workspace/manifold_minimum.h"
#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/robot/mrm_gradient.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// central-difference step for the (15) term: balances truncation (~h^2) and round-off
// (~1e-16 / h) for a quantity of order 0.1
constexpr double kFdStep = 1e-6;

using Matrix6x7 = Eigen::Matrix<double, 6, 7>;

Matrix6x7 task_jacobian(RobotKinematics& kin, const PointOfInterest& tcp) {
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(tcp, &J_v, &J_w);
  Matrix6x7 J;
  J.topRows<3>() = J_v;
  J.bottomRows<3>() = J_w;
  return J;
}

}  // namespace

const char* to_string(OptimiserStatus s) {
  switch (s) {
    case OptimiserStatus::kConverged: return "converged";
    case OptimiserStatus::kIterationLimit: return "iteration_limit";
    case OptimiserStatus::kLostPose: return "lost_pose";
  }
  return "?";
}

PostureOptimiser::PostureOptimiser(const Robot& robot, const PointOfInterest& poi, const PostureOptimiserOptions& o)
    : robot_(&robot), poi_(poi), tcp_(robot.point("tcp")), options_(o) {
  if (robot.dof() != 7) throw InputError("posture optimiser: expected a 7-joint robot");
  if (!(o.manipulability_weight >= 0.0) || !std::isfinite(o.manipulability_weight)) {
    throw InputError("manipulability weight: expected a finite value >= 0");
  }
  if (o.max_iterations < 1 || !(o.max_step_rad > 0.0) || !(o.min_step_rad > 0.0)) {
    throw InputError("posture optimiser: iterations and step sizes must be positive");
  }
  for (int i = 0; i < 7; ++i) {
    const JointInfo& j = robot.joints()[static_cast<size_t>(i)];
    lower_[i] = j.limited ? j.lower : -kInf;
    upper_[i] = j.limited ? j.upper : kInf;
  }
}

Vector7d PostureOptimiser::clamp(const Vector7d& q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }

double PostureOptimiser::objective(RobotKinematics& kin, const Vector7d& q, double* mrm_kg) const {
  const PostureMetrics pm = posture_metrics(kin, q, poi_);
  if (mrm_kg) *mrm_kg = pm.mrm_kg;
  if (pm.status == MetricsStatus::kSingular) return kInf;
  return pm.mrm_kg - options_.manipulability_weight * pm.coupled_manipulability;
}

bool PostureOptimiser::project_to_pose(RobotKinematics& kin, const EndEffectorPose& pose, Vector7d* q) const {
  for (int it = 0; it <= options_.newton_iterations; ++it) {
    kin.set_posture(*q);
    const Eigen::Vector3d e_p = pose.p_tcp_W - kin.point_position_W(tcp_);
    const Eigen::AngleAxisd aa(pose.R_WF * kin.link_pose_W(tcp_).linear().transpose());
    const Eigen::Vector3d e_r = aa.angle() * aa.axis();
    if (e_p.norm() <= options_.pose_tol_m && e_r.norm() <= options_.pose_tol_rad) return true;
    if (it == options_.newton_iterations) break;
    Eigen::Matrix<double, 6, 1> e;
    e << e_p, e_r;
    const Matrix6x7 J = task_jacobian(kin, tcp_);
    // minimum-norm step: J^T (J J^T)^-1 e
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    *q = clamp(*q + J.transpose() * JJt.ldlt().solve(e));
  }
  return false;
}

OptimiserResult PostureOptimiser::from_posture(RobotKinematics& kin, const Vector7d& q_start) const {
  return descend(kin, q_start, end_effector_pose(kin, q_start));
}

OptimiserResult PostureOptimiser::descend(RobotKinematics& kin, const Vector7d& q_start,
                                          const EndEffectorPose& pose) const {
  OptimiserResult r;
  r.q_start = q_start;
  Vector7d q = clamp(q_start);
  if (!project_to_pose(kin, pose, &q)) {
    r.status = OptimiserStatus::kLostPose;
    r.q = q;
    r.objective_start = r.objective = objective(kin, q, &r.mrm_start_kg);
    r.mrm_kg = r.mrm_start_kg;
    return r;
  }
  double f = objective(kin, q, &r.mrm_start_kg);
  r.objective_start = f;
  r.status = OptimiserStatus::kIterationLimit;
  for (r.iterations = 0; r.iterations < options_.max_iterations; ++r.iterations) {
    // gradient of the objective: analytic for the MRM, central differences for (15)
    const MrmGradient grad = mrm_gradient(kin, q, poi_);
    if (grad.dmrm_dq.size() != 7) break;  // singular: no gradient
    Vector7d g = grad.dmrm_dq;
    if (options_.manipulability_weight > 0.0) {
      for (int k = 0; k < 7; ++k) {
        Vector7d qp = q, qm = q;
        qp[k] += kFdStep;
        qm[k] -= kFdStep;
        const double wp = posture_metrics(kin, qp, poi_).coupled_manipulability;
        const double wm = posture_metrics(kin, qm, poi_).coupled_manipulability;
        g[k] -= options_.manipulability_weight * (wp - wm) / (2.0 * kFdStep);
      }
    }
    const Matrix6x7 J = task_jacobian(kin, tcp_);
    // active set: joints at a limit that the descent -g would push further out are frozen
    Eigen::Matrix<double, 7, 7> S = Eigen::Matrix<double, 7, 7>::Identity();
    for (int k = 0; k < 7; ++k) {
      const bool at_lower = q[k] <= lower_[k] + 1e-12 && g[k] > 0.0;
      const bool at_upper = q[k] >= upper_[k] - 1e-12 && g[k] < 0.0;
      if (at_lower || at_upper) S(k, k) = 0.0;
    }
    const Matrix6x7 Jf = J * S;
    // null-space projector of the free-joint task Jacobian (SVD: robust near singularities)
    const Eigen::JacobiSVD<Matrix6x7> svd(Jf, Eigen::ComputeFullV);
    Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Zero();
    const double smax = svd.singularValues()[0];
    for (int k = 0; k < 7; ++k) {
      const double s = k < 6 ? svd.singularValues()[k] : 0.0;
      if (s <= 1e-9 * smax) N += svd.matrixV().col(k) * svd.matrixV().col(k).transpose();
    }
    const Vector7d d = -(S * N * S) * g;
    const double dmax = d.cwiseAbs().maxCoeff();
    if (!(dmax > 0.0)) {
      r.status = OptimiserStatus::kConverged;
      break;
    }
    double step = options_.max_step_rad / dmax;  // largest joint change = max_step_rad
    bool accepted = false;
    while (step * dmax >= options_.min_step_rad) {
      Vector7d q_trial = clamp(q + step * d);
      if (project_to_pose(kin, pose, &q_trial)) {
        const double f_trial = objective(kin, q_trial);
        if (f_trial < f) {
          const double improvement = f - f_trial;
          q = q_trial;
          f = f_trial;
          accepted = true;
          if (improvement < options_.objective_tol_kg) step = 0.0;  // signal convergence
          break;
        }
      }
      step *= 0.5;
    }
    if (!accepted || step == 0.0) {
      r.status = OptimiserStatus::kConverged;
      ++r.iterations;
      break;
    }
  }
  r.q = q;
  r.objective = objective(kin, q, &r.mrm_kg);
  kin.set_posture(q);
  Eigen::Isometry3d T_target = Eigen::Isometry3d::Identity(), T = kin.link_pose_W(tcp_);
  T_target.linear() = pose.R_WF;
  T_target.translation() = pose.p_tcp_W;
  T.translation() = kin.point_position_W(tcp_);
  r.pose_error = pose_error(T, T_target);
  return r;
}

OptimiserResult PostureOptimiser::for_pose(RobotKinematics& kin, const PandaSelfMotion& self_motion,
                                           const EndEffectorPose& pose,
                                           const std::vector<MinimaEntry>* database) const {
  std::vector<Vector7d> seeds;
  // seed 1: the best configuration of the discretised self-motion
  double best = kInf;
  Vector7d q_best = Vector7d::Zero();
  for (const SelfMotionConfiguration& c : self_motion.enumerate(pose)) {
    const double f = objective(kin, c.q);
    if (f < best) {
      best = f;
      q_best = c.q;
    }
  }
  if (std::isfinite(best)) seeds.push_back(q_best);
  // seed 0: the exact MRM minimum of the manifold (intervals, Brent; manifold_minimum.h)
  ManifoldMinimaOptions mo;
  mo.body = {"paper_head", PaperHeadExample::m_kg, PaperHeadExample::k_N_per_m};
  const ManifoldMinima mm = manifold_minima(kin, self_motion, pose, poi_, mo);
  if (mm.mrm_min.branch >= 0) seeds.insert(seeds.begin(), mm.mrm_min.q);
  // seed 2: the nearest database minimum with the same flange orientation
  if (database) {
    const MinimaEntry* nearest = nullptr;
    double d_best = kInf;
    for (const MinimaEntry& e : *database) {
      if (Eigen::AngleAxisd(e.R_WF.transpose() * pose.R_WF).angle() > 1e-6) continue;
      const double d = (e.p_tcp_W - pose.p_tcp_W).norm();
      if (d < d_best) {
        d_best = d;
        nearest = &e;
      }
    }
    if (nearest) seeds.push_back(nearest->q);
  }
  OptimiserResult best_result;
  best_result.status = OptimiserStatus::kLostPose;
  best_result.objective = kInf;
  for (const Vector7d& s : seeds) {
    const OptimiserResult r = descend(kin, s, pose);
    if (r.status != OptimiserStatus::kLostPose && r.objective < best_result.objective) best_result = r;
  }
  return best_result;
}

}  // namespace mrms::workspace
