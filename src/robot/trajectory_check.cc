#include "src/robot/trajectory_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms {
namespace {

void check_times(const JointTrajectory& traj, int dof) {
  const size_t n = traj.t_s.size();
  if (n < 2) throw InputError("trajectory: expected at least 2 samples, got " + std::to_string(n));
  if (traj.q.cols() != static_cast<Eigen::Index>(n) || traj.q.rows() != dof) {
    std::ostringstream s;
    s << "trajectory: expected " << dof << " joint values per sample, got " << traj.q.rows();
    throw InputError(s.str());
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(traj.t_s[i])) throw InputError("trajectory: time of sample " + std::to_string(i + 1) + " is not finite");
    if (!(std::fabs(traj.t_s[i]) <= kMaxTrajectoryTimeS)) {
      std::ostringstream s;
      s << "trajectory: time of sample " << i + 1 << " is " << traj.t_s[i] << " s; expected |t| <= " << kMaxTrajectoryTimeS
        << " s";
      throw InputError(s.str());
    }
    if (i > 0 && !(traj.t_s[i] > traj.t_s[i - 1])) {
      std::ostringstream s;
      s << "trajectory: times must increase strictly; sample " << i + 1 << " (t = " << traj.t_s[i]
        << " s) is not after sample " << i << " (t = " << traj.t_s[i - 1] << " s)";
      throw InputError(s.str());
    }
  }
  // steps far below the span are rounding, not sampling: the finite differences would
  // divide by them (1e-200 s steps give infinite velocities)
  const double span = traj.t_s[n - 1] - traj.t_s[0];
  const double min_step = std::max(kMinTrajectoryStepS, kMinTrajectoryStepRel * span);
  for (size_t i = 1; i < n; ++i) {
    const double step = traj.t_s[i] - traj.t_s[i - 1];
    if (!(step >= min_step)) {
      std::ostringstream s;
      s << "trajectory: step from sample " << i << " to " << i + 1 << " is " << step << " s; expected steps of at least "
        << min_step << " s (" << kMinTrajectoryStepS << " s, and " << kMinTrajectoryStepRel << " of the span " << span
        << " s)";
      throw InputError(s.str());
    }
  }
}

}  // namespace

Eigen::MatrixXd joint_velocities(const JointTrajectory& traj) {
  const Eigen::Index n = static_cast<Eigen::Index>(traj.t_s.size());
  MRMS_CHECK(n >= 2 && traj.q.cols() == n, "joint_velocities needs >= 2 samples, one column each");
  Eigen::MatrixXd qd(traj.q.rows(), n);
  const auto& t = traj.t_s;
  qd.col(0) = (traj.q.col(1) - traj.q.col(0)) / (t[1] - t[0]);
  qd.col(n - 1) = (traj.q.col(n - 1) - traj.q.col(n - 2)) / (t[n - 1] - t[n - 2]);
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    // three-point derivative on uneven steps a = t_i - t_{i-1}, b = t_{i+1} - t_i
    const double a = t[i] - t[i - 1], b = t[i + 1] - t[i];
    qd.col(i) = (a * a * traj.q.col(i + 1) - b * b * traj.q.col(i - 1) + (b * b - a * a) * traj.q.col(i)) / (a * b * (a + b));
  }
  return qd;
}

TrajectoryCheck check_trajectory(const Robot& robot, const PointOfInterest& poi, const JointTrajectory& traj,
                                 const std::vector<const BodyRegion*>& regions, bool allow_outside_limits) {
  const int dof = robot.dof();
  check_times(traj, dof);
  const size_t n = traj.t_s.size();
  for (size_t i = 0; i < n; ++i) {
    try {
      robot.check_posture(traj.q.col(static_cast<Eigen::Index>(i)), allow_outside_limits);
    } catch (const InputError& e) {
      throw InputError("trajectory sample " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  const Eigen::MatrixXd qd = joint_velocities(traj);
  TrajectoryCheck out;
  out.t_s = traj.t_s;
  out.mrm_kg.resize(n);
  out.speed_mps.resize(n);
  out.m_v_kg.resize(n);
  for (const BodyRegion* r : regions) {
    MRMS_CHECK(r != nullptr, "regions must be given");
    RegionTrack tr;
    tr.region = r;
    tr.limit_mps.resize(n);
    tr.violation.assign(n, 0);
    out.regions.push_back(std::move(tr));
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RobotKinematics kin(robot);
  Eigen::VectorXd q(dof);
  for (size_t i = 0; i < n; ++i) {
    q = traj.q.col(static_cast<Eigen::Index>(i));
    const PostureMetrics pm = posture_metrics(kin, q, poi);
    if (pm.status == MetricsStatus::kSingular) ++out.singular_samples;
    // J_v is still in the workspace's buffers after posture_metrics
    const Eigen::Vector3d v_W = kin.jacobian_v() * qd.col(static_cast<Eigen::Index>(i));
    const double speed = v_W.norm();
    // the time and step ranges keep velocities finite; a robot or posture that still
    // gives a non-finite speed must not pass for a slow motion (NaN > limit is false)
    if (!std::isfinite(speed)) {
      std::ostringstream s;
      s << "trajectory sample " << i + 1 << " (t = " << traj.t_s[i]
        << " s): the point's speed is not finite (joint velocities from the steps around it overflow)";
      throw InputError(s.str());
    }
    out.mrm_kg[i] = pm.mrm_kg;
    out.speed_mps[i] = speed;
    // at rest the direction of a strike is unknown: the limit then uses the MRM
    const double m_v = speed > 0.0 ? reflected_mass(pm.Lambda_v_inv, v_W) : std::numeric_limits<double>::quiet_NaN();
    out.m_v_kg[i] = m_v;
    const double m_limit = speed > 0.0 ? m_v : pm.mrm_kg;
    for (RegionTrack& tr : out.regions) {
      const BodyRegion& r = *tr.region;
      double limit = 0.0;
      if (r.transient_permitted) limit = r.f_transient_N() / std::sqrt(reduced_mass_kg(m_limit, r.m_kg) * r.k_N_per_m);
      tr.limit_mps[i] = limit;
      const double ratio = limit > 0.0 ? speed / limit : (speed > 0.0 ? kInf : 0.0);
      tr.worst_ratio = std::max(tr.worst_ratio, ratio);
      if (speed > limit) {
        tr.violation[i] = 1;
        if (tr.violations++ == 0) tr.first_violation_t_s = traj.t_s[i];
      }
    }
  }
  return out;
}

}  // namespace mrms
