#include "sim/motion/speed_scaling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "src/common/errors.h"
#include "src/metrics/path_parametrisation.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A point moving less than this per metre of TCP path does not move (its direction of
// motion, and so m_u, is undefined; its speed bound is infinite) [m/m]: 1e-9 m per metre
// is round-off of the finite differences of q.
constexpr double kNotMoving = 1e-9;

double sqrt_or_inf(double x) { return std::isfinite(x) ? std::sqrt(std::max(0.0, x)) : kInf; }

}  // namespace

const char* to_string(LimitKind k) {
  switch (k) {
    case LimitKind::kNone: return "none";
    case LimitKind::kRest: return "rest";
    case LimitKind::kSpeed: return "speed";
    case LimitKind::kJointVelocity: return "joint_velocity";
    case LimitKind::kJointAcceleration: return "joint_acceleration";
  }
  return "?";
}

std::string binding_label(const SampleBinding& b, const SpeedLimitSettings& set, const Robot& robot,
                          const std::vector<std::string>& point_labels) {
  switch (b.kind) {
    case LimitKind::kSpeed:
      return "speed " + point_labels[static_cast<size_t>(b.index)] + " (" +
             std::string(set.regions[static_cast<size_t>(b.region)]->name) + ")";
    case LimitKind::kJointVelocity: return "joint velocity " + robot.joints()[static_cast<size_t>(b.index)].name;
    case LimitKind::kJointAcceleration:
      return "joint acceleration " + robot.joints()[static_cast<size_t>(b.index)].name;
    case LimitKind::kRest: return "rest";
    case LimitKind::kNone: return "none";
  }
  return "?";
}

TimedMotion scale_speed(RobotKinematics& kin, const ResolvedPath& path, const TcpPath& tcp_path,
                        const SpeedLimitSettings& set) {
  MRMS_CHECK(path.complete, "scale_speed: the resolved path is incomplete");
  TimedMotion out;
  const int n = static_cast<int>(path.q.rows());
  const size_t np = set.points.size(), nr = set.regions.size();
  out.points.resize(np);
  for (PointTrack& pt : out.points) pt.region_limit_mps.resize(nr);
  const Eigen::Index samples = path.q.cols();
  out.q = path.q;
  out.qd.resize(n, samples);
  out.qdd.resize(n, samples);
  out.dq_ds.resize(n, samples);
  out.d2q_ds2.resize(n, samples);
  Matrix3Xd J_v, J_w;
  double t_offset = 0.0;
  for (size_t j = 0; j < path.stretches.size(); ++j) {
    const StretchDerivatives& st = path.stretches[j];
    const int m = st.end - st.begin + 1;
    PathScalingProblem p;
    p.s.assign(path.s.begin() + st.begin, path.s.begin() + st.end + 1);
    p.x_max.assign(static_cast<size_t>(m), kInf);
    p.a = st.dq_ds.transpose();
    p.b = st.d2q_ds2.transpose();
    p.lo.resize(m, n);
    p.hi.resize(m, n);
    for (int i = 0; i < m; ++i) {
      p.hi.row(i) = set.acceleration_rad_s2.transpose();
      p.lo.row(i) = -set.acceleration_rad_s2.transpose();
    }
    // per sample: every point's masses and limits, and which first-order bound is lowest
    std::vector<SampleBinding> first_order(static_cast<size_t>(m));
    std::vector<double> x_speed(static_cast<size_t>(m), kInf), x_joint(static_cast<size_t>(m), kInf);
    std::vector<std::vector<double>> speed_per_s(np, std::vector<double>(static_cast<size_t>(m), 0.0));
    // per point, per sample of the stretch: mass, m_u, MRM, max mass, limits
    struct Row {
      double mass, m_u, mrm, max_mass, limit;
      std::vector<double> region;
    };
    std::vector<std::vector<Row>> rows(np, std::vector<Row>(static_cast<size_t>(m)));
    bool stalled = false;
    double stall_s = 0.0;
    for (int i = 0; i < m; ++i) {
      const Eigen::VectorXd q = path.q.col(st.begin + i);
      const Eigen::VectorXd dq = st.dq_ds.col(i);
      for (int k = 0; k < n; ++k) {
        if (dq[k] == 0.0) continue;
        const double x = std::pow(set.velocity_rad_s[k] / dq[k], 2);
        if (x < x_joint[static_cast<size_t>(i)]) x_joint[static_cast<size_t>(i)] = x;
        if (x < p.x_max[static_cast<size_t>(i)]) {
          p.x_max[static_cast<size_t>(i)] = x;
          first_order[static_cast<size_t>(i)] = {LimitKind::kJointVelocity, k, -1};
        }
      }
      for (size_t pi = 0; pi < np; ++pi) {
        const PostureMetrics pm = posture_metrics(kin, q, set.points[pi]);
        kin.point_jacobian(set.points[pi], &J_v, &J_w);
        const Eigen::Vector3d v = J_v * dq;  // the point's velocity per metre of TCP path
        const double g = v.norm();
        speed_per_s[pi][static_cast<size_t>(i)] = g;
        Row& row = rows[pi][static_cast<size_t>(i)];
        row.mrm = pm.mrm_kg;
        row.max_mass = pm.principal.masses_kg.maxCoeff();
        row.region.assign(nr, kInf);
        row.limit = kInf;
        row.m_u = row.mass = kNaN;
        if (!(g > kNotMoving)) continue;
        row.m_u = reflected_mass(pm.Lambda_v_inv, v / g);
        row.mass = set.mass == MassMode::kDirectional ? row.m_u : set.mass == MassMode::kMrm ? row.mrm : row.max_mass;
        if (nr == 0) continue;  // no region: the joints' limits alone
        int strictest = -1;
        for (size_t r = 0; r < nr; ++r) {
          row.region[r] = *transient_speed_limit_mps(*set.regions[r], row.mass);
          if (strictest < 0 || row.region[r] < row.region[static_cast<size_t>(strictest)]) strictest = static_cast<int>(r);
        }
        const double allowed = kSpeedLimitFraction * row.region[static_cast<size_t>(strictest)] - set.human_speed_mps;
        row.limit = row.region[static_cast<size_t>(strictest)] - set.human_speed_mps;
        if (!(allowed > 0.0)) {
          // the human's speed alone uses up the limit: the robot may not move here
          if (!stalled) stall_s = p.s[static_cast<size_t>(i)];
          stalled = true;
          p.x_max[static_cast<size_t>(i)] = 0.0;
          first_order[static_cast<size_t>(i)] = {LimitKind::kSpeed, static_cast<int>(pi), strictest};
          continue;
        }
        const double x = std::pow(allowed / g, 2);
        x_speed[static_cast<size_t>(i)] = std::min(x_speed[static_cast<size_t>(i)], x);
        if (x < p.x_max[static_cast<size_t>(i)]) {
          p.x_max[static_cast<size_t>(i)] = x;
          first_order[static_cast<size_t>(i)] = {LimitKind::kSpeed, static_cast<int>(pi), strictest};
        }
      }
    }
    const PathScalingResult r = solve_path_scaling(p);
    if (r.status != PathScalingStatus::kOk) {
      char b[200];
      if (stalled) {
        std::snprintf(b, sizeof b,
                      "the human's speed %.3g m/s alone reaches the strictest region's limit at %s: no robot speed is "
                      "permitted there",
                      set.human_speed_mps, tcp_path.where(stall_s).c_str());
      } else {
        std::snprintf(b, sizeof b, "no time scaling satisfies the limits at %s: %s",
                      tcp_path.where(p.s[static_cast<size_t>(std::max(0, r.infeasible_index))]).c_str(),
                      r.message.c_str());
      }
      out.feasible = false;
      out.message = b;
      return out;
    }
    // the stretch's samples, its first one skipped after the first stretch (the stop it
    // shares with the stretch before)
    const std::vector<double> mvc = second_order_limit_curve(p);
    PhasePlane ph;
    for (int i = 0; i < m; ++i) {
      const size_t k = static_cast<size_t>(i);
      ph.s_m.push_back(p.s[k]);
      ph.sd.push_back(std::sqrt(r.x[k]));
      ph.speed_limit.push_back(sqrt_or_inf(x_speed[k]));
      ph.joint_velocity_limit.push_back(sqrt_or_inf(x_joint[k]));
      ph.acceleration_limit.push_back(sqrt_or_inf(mvc[k]));
      ph.controllable.push_back(sqrt_or_inf(r.k_hi[k]));
      if (j > 0 && i == 0) continue;
      const double sd = std::sqrt(r.x[k]);
      const double sdd = i < m - 1 ? r.u[k] : r.u[k - 1];
      out.s_m.push_back(p.s[k]);
      out.t_s.push_back(t_offset + r.t[k]);
      out.sd.push_back(sd);
      out.sdd.push_back(sdd);
      const Eigen::Index col = st.begin + i;  // the path's samples, each once
      out.dq_ds.col(col) = st.dq_ds.col(i);
      out.d2q_ds2.col(col) = st.d2q_ds2.col(i);
      out.qd.col(col) = st.dq_ds.col(i) * sd;
      out.qdd.col(col) = st.dq_ds.col(i) * sdd + st.d2q_ds2.col(i) * r.x[k];
      for (size_t pi = 0; pi < np; ++pi) {
        const Row& row = rows[pi][k];
        PointTrack& pt = out.points[pi];
        pt.speed_mps.push_back(speed_per_s[pi][k] * sd);
        pt.mass_kg.push_back(row.mass);
        pt.m_u_kg.push_back(row.m_u);
        pt.mrm_kg.push_back(row.mrm);
        pt.max_mass_kg.push_back(row.max_mass);
        pt.limit_mps.push_back(row.limit);
        for (size_t rr = 0; rr < nr; ++rr) pt.region_limit_mps[rr].push_back(row.region[rr]);
      }
      SampleBinding b;
      switch (r.binding[k].kind) {
        case PathBindingKind::kRest: b.kind = LimitKind::kRest; break;
        case PathBindingKind::kFirstOrder: b = first_order[k]; break;
        case PathBindingKind::kSecondOrder: b = {LimitKind::kJointAcceleration, r.binding[k].row, -1}; break;
        case PathBindingKind::kNone: break;
      }
      out.binding.push_back(b);
    }
    out.phase.push_back(std::move(ph));
    t_offset += r.duration_s();
  }
  out.feasible = true;
  return out;
}

MotionState motion_state_at(const TimedMotion& m, double t) {
  MotionState st;
  const size_t n_s = m.t_s.size();
  MRMS_CHECK(n_s >= 2, "motion_state_at: no timed motion");
  t = std::clamp(t, 0.0, m.t_s.back());
  const auto it = std::upper_bound(m.t_s.begin(), m.t_s.end(), t);
  size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - m.t_s.begin()) - 1));
  i = std::min(i, n_s - 2);
  const double ds = m.s_m[i + 1] - m.s_m[i];
  const double u = (m.sd[i + 1] * m.sd[i + 1] - m.sd[i] * m.sd[i]) / (2.0 * ds);  // the step's constant sddot
  const double tau = t - m.t_s[i];
  st.t_s = t;
  st.sdd = u;
  st.sd = std::max(0.0, m.sd[i] + u * tau);
  const double l = std::clamp(m.sd[i] * tau + 0.5 * u * tau * tau, 0.0, ds);
  st.s_m = m.s_m[i] + l;
  // cubic Hermite on [s_i, s_i+1] in w = l / ds
  const double w = l / ds, w2 = w * w, w3 = w2 * w;
  const Eigen::Index a = static_cast<Eigen::Index>(i), b = a + 1;
  const double h00 = 2 * w3 - 3 * w2 + 1, h10 = w3 - 2 * w2 + w, h01 = -2 * w3 + 3 * w2, h11 = w3 - w2;
  const double d00 = (6 * w2 - 6 * w) / ds, d10 = 3 * w2 - 4 * w + 1, d01 = (-6 * w2 + 6 * w) / ds, d11 = 3 * w2 - 2 * w;
  if (t >= m.t_s.back()) st.sd = st.sdd = 0.0;  // after the end: at rest on the last posture
  st.q = h00 * m.q.col(a) + h10 * ds * m.dq_ds.col(a) + h01 * m.q.col(b) + h11 * ds * m.dq_ds.col(b);
  const Eigen::VectorXd dq = d00 * m.q.col(a) + d10 * m.dq_ds.col(a) + d01 * m.q.col(b) + d11 * m.dq_ds.col(b);
  const Eigen::VectorXd ddq = (1.0 - w) * m.d2q_ds2.col(a) + w * m.d2q_ds2.col(b);
  st.qd = dq * st.sd;
  st.qdd = dq * st.sdd + ddq * st.sd * st.sd;
  return st;
}

}  // namespace mrms::motion
