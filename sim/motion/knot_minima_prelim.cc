// PRELIMINARY (not committed): per-interval MRM minima until sim/workspace/manifold_minimum.h
// gains them after the split.
#include <cmath>
#include <limits>

#include "sim/motion/database_attractor.h"
#include "src/metrics/brent.h"
#include "src/robot/posture_metrics.h"

namespace mrms::motion {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}
void knot_minima(RobotKinematics& kin, const PandaSelfMotion& sm, const PointOfInterest& poi, AttractorKnot* k) {
  k->intervals = sm.intervals(k->pose);
  const Eigen::Isometry3d T = sm.flange_pose_W(k->pose);
  k->global_min = workspace::ManifoldPoint{};
  k->global_min.mrm_kg = kInf;
  const auto f = [&](int b, double q7, Vector7d* qo) {
    Vector7d q;
    if (sm.branch_feasibility(T, b, q7, &q) < 0.0) return kInf;
    const PostureMetrics pm = posture_metrics(kin, q, poi);
    if (qo) *qo = q;
    return pm.status == MetricsStatus::kSingular ? kInf : pm.mrm_kg;
  };
  k->minima.clear();
  k->minimum_interval.clear();
  for (size_t ii = 0; ii < k->intervals.size(); ++ii) {
    const SelfMotionInterval& iv = k->intervals[ii];
    std::vector<double> ts{iv.q7_lo_rad};
    for (int i = 0; i < sm.options().q7_samples; ++i) {
      const double t = sm.q7_at(i);
      if (t > iv.q7_lo_rad && t < iv.q7_hi_rad) ts.push_back(t);
    }
    if (ts.size() == 1) ts.push_back(0.5 * (iv.q7_lo_rad + iv.q7_hi_rad));
    ts.push_back(iv.q7_hi_rad);
    std::vector<double> v(ts.size());
    for (size_t i = 0; i < ts.size(); ++i) v[i] = f(iv.branch, ts[i], nullptr);
    for (size_t i = 0; i < ts.size(); ++i) {
      if (!std::isfinite(v[i])) continue;
      if ((i > 0 && v[i - 1] < v[i]) || (i + 1 < ts.size() && v[i + 1] < v[i])) continue;
      double x = ts[i], bv = v[i];
      if (i > 0 && i + 1 < ts.size()) {
        const BrentMinimum bm = brent_minimise([&](double t) { return f(iv.branch, t, nullptr); }, ts[i - 1], ts[i + 1], ts[i], 1e-7, 80, 0.0, bv);
        if (bm.f < bv) x = bm.x, bv = bm.f;
      }
      workspace::ManifoldPoint p;
      p.branch = iv.branch;
      f(iv.branch, x, &p.q);
      p.mrm_kg = bv;
      k->minima.push_back(p);
      k->minimum_interval.push_back(static_cast<int>(ii));
      if (p.mrm_kg < k->global_min.mrm_kg) k->global_min = p;
    }
  }
  if (!std::isfinite(k->global_min.mrm_kg)) k->global_min.branch = -1;
}
}  // namespace mrms::motion
