#include "sim/workspace/manifold_minimum.h"

#include <numbers>
#include <cmath>
#include <limits>

#include "src/metrics/brent.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Brent's tolerance in q7 [rad]: the error of a smooth minimum's value is quadratic in
// it, f'' tol^2 / 2 < 1e-11 relative for the metrics' curvatures (below 1e3 per rad^2
// relative to the value, also near singularities of the sweep's cube)
constexpr double kQ7Tol = 1e-7;
// ... and in the tool yaw of the 5-D task [rad] (same argument)
constexpr double kYawTol = 1e-7;
constexpr int kBrentEvaluations = 80;

enum Metric { kMrm = 0, kGim = 1, kForce = 2 };

double metric_of(const ManifoldPoint& p, int m) { return m == kMrm ? p.mrm_kg : m == kGim ? p.gim_kg32 : p.force_N; }

struct Evaluator {
  RobotKinematics& kin;
  const PandaSelfMotion& sm;
  const EndEffectorPose& pose;
  Eigen::Isometry3d T_WF;
  const PointOfInterest& poi;
  PointOfInterest tcp;
  const ManifoldMinimaOptions& o;

  // metrics of branch b at q7; false if the branch is not on the manifold there
  bool at(int b, double q7, bool with_force, ManifoldPoint* p, bool* singular) {
    Vector7d q;
    if (sm.branch_feasibility(T_WF, b, q7, &q) < 0.0) return false;
    const PostureMetrics pm = posture_metrics(kin, q, poi);
    p->q = q;
    p->branch = b;
    *singular = pm.status == MetricsStatus::kSingular;
    if (*singular) {
      p->mrm_kg = p->gim_kg32 = p->force_N = kInf;
      return true;
    }
    p->mrm_kg = pm.mrm_kg;
    p->gim_kg32 = pm.gim_kg32;
    p->force_N = with_force ? mean_collision_force_N(pm.principal.masses_kg, o.body.m_kg, o.body.k_N_per_m,
                                                     o.velocity_mps, o.force_rel_tol)
                            : kInf;
    return true;
  }

  void record_pose_error(ManifoldMinima* r) {
    // the posture set by the last posture_metrics call, by the robot's own kinematics
    const Eigen::Vector3d p_W = kin.point_position_W(tcp);
    const Eigen::Matrix3d R_WF = kin.link_pose_W(tcp).linear();
    r->pose_error_max_m = std::max(r->pose_error_max_m, (p_W - pose.p_tcp_W).norm());
    r->pose_error_max_rad = std::max(r->pose_error_max_rad, Eigen::AngleAxisd(pose.R_WF.transpose() * R_WF).angle());
  }
};

struct Candidate {
  int branch{-1};
  double q7{0.0}, value{kInf};
};

// a discrete local minimum of the samples: (a, c) brackets a minimum, sampled value at x0
struct Bracket {
  int branch{-1}, interval{-1};
  double a{0.0}, c{0.0}, x0{0.0}, value{kInf};
  bool x0_known{false};  // value is f(x0)
};

}  // namespace

ManifoldMinima manifold_minima(RobotKinematics& kin, const PandaSelfMotion& sm, const EndEffectorPose& pose,
                               const PointOfInterest& poi, const ManifoldMinimaOptions& o) {
  ManifoldMinima r;
  Evaluator ev{kin, sm, pose, sm.flange_pose_W(pose), poi, kin.robot().point("tcp"), o};
  r.intervals = sm.intervals(pose);
  r.mrm_max_kg = r.force_max_N = -kInf;
  Candidate best[3];
  std::vector<Bracket> brackets[3];
  const int n_grid = sm.options().q7_samples;
  // a local minimum of the MRM for options.local_minima
  const auto add_local_minimum = [&](const ManifoldPoint& p, int interval) {
    r.mrm_local_minima.push_back(p);
    r.mrm_local_minimum_interval.push_back(interval);
  };
  for (size_t ii = 0; ii < r.intervals.size(); ++ii) {
    const SelfMotionInterval& iv = r.intervals[ii];
    // bracketing samples: the ends and the grid values inside (at least one inner point)
    std::vector<double> ts{iv.q7_lo_rad};
    for (int i = 0; i < n_grid; ++i) {
      const double t = sm.q7_at(i);
      if (t > iv.q7_lo_rad && t < iv.q7_hi_rad) ts.push_back(t);
    }
    if (iv.q7_hi_rad > iv.q7_lo_rad) {
      if (ts.size() == 1) ts.push_back(0.5 * (iv.q7_lo_rad + iv.q7_hi_rad));
      ts.push_back(iv.q7_hi_rad);
    }
    std::vector<ManifoldPoint> pts(ts.size());
    std::vector<bool> ok(ts.size(), false);
    for (size_t k = 0; k < ts.size(); ++k) {
      bool singular = false;
      ok[k] = ev.at(iv.branch, ts[k], o.force, &pts[k], &singular);
      if (!ok[k]) continue;  // an inner gap narrower than the feasibility search resolves
      ev.record_pose_error(&r);
      ++r.samples;
      if (singular) {
        ++r.singular;
        continue;
      }
      r.mrm_max_kg = std::max(r.mrm_max_kg, pts[k].mrm_kg);
      r.force_max_N = std::max(r.force_max_N, pts[k].force_N);
    }
    const size_t n = ts.size();
    for (int m = 0; m < 3; ++m) {
      if (m == kForce && !o.force) continue;
      const bool list = m == kMrm && o.local_minima;
      const auto value = [&](size_t k) { return ok[k] ? metric_of(pts[k], m) : kInf; };
      for (size_t k = 0; k < n; ++k) {
        const double v = value(k);
        if (!std::isfinite(v)) continue;
        if (v < best[m].value) best[m] = {iv.branch, ts[k], v};
        const double vl = k > 0 ? value(k - 1) : v, vr = k + 1 < n ? value(k + 1) : v;
        if (vl < v || vr < v) continue;  // not a discrete minimum
        const double a = ts[k > 0 ? k - 1 : 0], c = ts[k + 1 < n ? k + 1 : n - 1];
        if (!(c > a)) {  // a single-point interval: its point
          if (list) add_local_minimum(pts[k], static_cast<int>(ii));
          continue;
        }
        Bracket br;
        br.branch = iv.branch;
        br.interval = static_cast<int>(ii);
        br.a = a;
        br.c = c;
        br.x0_known = k != 0 && k != n - 1;
        br.x0 = br.x0_known ? ts[k] : 0.5 * (a + c);
        br.value = v;
        if (!br.x0_known) {
          // an interval end lower than its neighbour sample: the minimum is the end itself
          // unless f first decreases into the cell (one extremum per cell, as for the
          // intervals); one evaluation a hair inside tells
          const double t_in = k == 0 ? ts[0] + 1e-6 * (c - a) : ts[n - 1] - 1e-6 * (c - a);
          ManifoldPoint p;
          bool singular = false;
          if (!ev.at(iv.branch, t_in, m == kForce, &p, &singular) || metric_of(p, m) >= v) {
            if (list) add_local_minimum(pts[k], static_cast<int>(ii));  // the end is the minimum
            continue;
          }
        }
        brackets[m].push_back(br);
      }
    }
  }
  // refine every bracket
  for (int m = 0; m < 3; ++m) {
    if (m == kForce && !o.force) continue;
    for (const Bracket& br : brackets[m]) {
      const BrentMinimum bm = brent_minimise(
          [&](double t) {
            ManifoldPoint p;
            bool singular = false;
            return ev.at(br.branch, t, m == kForce, &p, &singular) ? metric_of(p, m) : kInf;
          },
          br.a, br.c, br.x0, kQ7Tol, kBrentEvaluations, 0.0, br.x0_known ? br.value : kNaN);
      if (bm.f < best[m].value) best[m] = {br.branch, bm.x, bm.f};
      if (m == kMrm && o.local_minima) {
        ManifoldPoint p;
        bool singular = false;
        if (ev.at(br.branch, bm.x, false, &p, &singular) && !singular) add_local_minimum(p, br.interval);
      }
    }
  }
  // the minimisers with all their metrics
  ManifoldPoint* out[3] = {&r.mrm_min, &r.gim_min, &r.force_min};
  for (int m = 0; m < 3; ++m) {
    if (best[m].branch < 0) continue;
    bool singular = false;
    ev.at(best[m].branch, best[m].q7, o.force, out[m], &singular);
    ev.record_pose_error(&r);
  }
  if (r.mrm_min.branch < 0) r.mrm_max_kg = r.force_max_N = kInf;
  if (!o.force) r.force_max_N = 0.0;
  return r;
}

ManifoldMinima manifold_minima_tool_axis(RobotKinematics& kin, const PandaSelfMotion& sm, const Eigen::Vector3d& p_tcp_W,
                                         const PointOfInterest& poi, const ManifoldMinimaOptions& o) {
  const auto at_yaw = [&](double yaw) {
    EndEffectorPose pose;
    pose.p_tcp_W = p_tcp_W;
    pose.R_WF = tool_orientation_W(yaw);
    return manifold_minima(kin, sm, pose, poi, o);
  };
  const int n = kTaskYawSamples;
  const double step = 2.0 * std::numbers::pi / n;
  std::vector<ManifoldMinima> grid;
  for (int k = 0; k < n; ++k) grid.push_back(at_yaw(-std::numbers::pi + step * k));
  ManifoldMinima r;
  r.mrm_max_kg = r.force_max_N = -kInf;
  for (const ManifoldMinima& g : grid) {
    r.samples += g.samples;
    r.singular += g.singular;
    r.pose_error_max_m = std::max(r.pose_error_max_m, g.pose_error_max_m);
    r.pose_error_max_rad = std::max(r.pose_error_max_rad, g.pose_error_max_rad);
    if (g.mrm_min.branch >= 0) {
      r.mrm_max_kg = std::max(r.mrm_max_kg, g.mrm_max_kg);
      r.force_max_N = std::max(r.force_max_N, g.force_max_N);
    }
  }
  ManifoldPoint ManifoldMinima::*field[3] = {&ManifoldMinima::mrm_min, &ManifoldMinima::gim_min, &ManifoldMinima::force_min};
  for (int m = 0; m < 3; ++m) {
    const auto value = [&](const ManifoldMinima& g) {
      const ManifoldPoint& p = g.*field[m];
      return p.branch >= 0 ? metric_of(p, m) : kInf;
    };
    ManifoldPoint best;
    double best_value = kInf;
    const auto consider = [&](const ManifoldMinima& g) {
      if (value(g) < best_value) {
        best_value = value(g);
        best = g.*field[m];
      }
    };
    std::vector<Bracket> brackets;
    for (int k = 0; k < n; ++k) {
      const double v = value(grid[static_cast<size_t>(k)]);
      if (!std::isfinite(v)) continue;
      consider(grid[static_cast<size_t>(k)]);
      // periodic neighbours
      const double vl = value(grid[static_cast<size_t>((k + n - 1) % n)]);
      const double vr = value(grid[static_cast<size_t>((k + 1) % n)]);
      if (vl < v || vr < v) continue;
      const double yaw_k = -std::numbers::pi + step * k;
      Bracket br;
      br.a = yaw_k - step;
      br.c = yaw_k + step;
      br.x0 = yaw_k;
      br.value = v;
      brackets.push_back(br);
    }
    for (const Bracket& br : brackets) {
      brent_minimise(
          [&](double yaw) {
            const ManifoldMinima g = at_yaw(yaw);
            consider(g);
            return value(g);
          },
          br.a, br.c, br.x0, kYawTol, kBrentEvaluations, 0.0, br.value);
    }
    r.*field[m] = best;
  }
  if (r.mrm_min.branch < 0) r.mrm_max_kg = r.force_max_N = kInf;
  return r;
}

}  // namespace mrms::workspace
