#include "sim/motion/database_attractor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "src/common/errors.h"
#include "src/robot/panda_inverse_kinematics.h"

namespace mrms::motion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Two interval ends of different branches are one point of the manifold when their
// postures agree to this [rad]: at a branch end the roots merge as the square root of the q7
// distance, so ends refined to ~1e-14 rad in q7 (self_motion.h) are ~1e-7 rad apart; where q2
// passes through 0 the shoulder's two solutions swap labels (the IK drops postures within
// ~1e-9 of the crossing), ~1e-8 rad apart.
constexpr double kJoinTol_rad = 1e-4;
// The robot's posture is on IK branch b when the branch's solution at its q7 is this close
// [rad]: the continuation holds the pose to 1e-11, so a real match is ~1e-10 away and the
// next branch ~0.1 rad or more.
constexpr double kBranchTol_rad = 1e-6;

double wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

double posture_distance(const Vector7d& a, const Eigen::VectorXd& b) {
  double d = 0.0;
  for (int i = 0; i < 7; ++i) d = std::max(d, std::abs(wrapped(a[i] - b[i])));
  return d;
}

// union-find of the intervals joined through branch ends
int find(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) i = parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
  return i;
}

void components(AttractorKnot* k) {
  const int m = static_cast<int>(k->intervals.size());
  std::vector<int> parent(static_cast<size_t>(m));
  std::iota(parent.begin(), parent.end(), 0);
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      const SelfMotionInterval& ia = k->intervals[static_cast<size_t>(a)];
      const SelfMotionInterval& ib = k->intervals[static_cast<size_t>(b)];
      for (int sa = 0; sa < 2; ++sa) {
        for (int sb = 0; sb < 2; ++sb) {
          if (ia.branch == ib.branch) continue;
          if (posture_distance(sa ? ia.q_hi : ia.q_lo, sb ? ib.q_hi : ib.q_lo) <= kJoinTol_rad)
            parent[static_cast<size_t>(find(parent, a))] = find(parent, b);
        }
      }
    }
  }
  // component ids 0.. in interval order
  std::vector<int> id(static_cast<size_t>(m), -1);
  k->component.assign(static_cast<size_t>(m), -1);
  int next = 0;
  for (int i = 0; i < m; ++i) {
    const int root = find(parent, i);
    if (id[static_cast<size_t>(root)] < 0) id[static_cast<size_t>(root)] = next++;
    k->component[static_cast<size_t>(i)] = id[static_cast<size_t>(root)];
  }
}

}  // namespace

DatabaseAttractor::DatabaseAttractor(RobotKinematics& kin, const PandaSelfMotion& sm, const ResolutionSetup& su)
    : sm_(&sm), setup_(&su) {
  if (su.path->orientation() != OrientationMode::kFixed)
    throw InputError("the database strategy needs a task that holds the full tool orientation (orientation: fixed): "
                     "its database holds the 1-D self-motions of full poses");
  const double L = su.path->length_m();
  const int spans = std::max(1, static_cast<int>(std::ceil(L / su.options.database_knot_spacing_m - 1e-9)));
  workspace::ManifoldMinimaOptions mo;
  mo.force = false;        // the MRM alone: the mean force's quadrature is most of the cost
  mo.local_minima = true;  // every local minimum, for the continuity rule
  for (int j = 0; j <= spans; ++j) {
    AttractorKnot k;
    k.s_m = L * j / spans;
    const PathPoint pt = su.path->at(k.s_m);
    k.pose.p_tcp_W = pt.p_W;
    k.pose.R_WF = pt.R_WF;
    const workspace::ManifoldMinima mm = workspace::manifold_minima(kin, sm, k.pose, su.primary, mo);
    k.intervals = mm.intervals;
    k.minima = mm.mrm_local_minima;
    k.minimum_interval = mm.mrm_local_minimum_interval;
    k.global_min = mm.mrm_min;
    components(&k);
    knots_.push_back(std::move(k));
  }
  attractor_mrm_.assign(su.grid.s.size(), kNaN);
  const AttractorKnot& first = knots_.front();
  start_ = first.global_min;
  const double room = 0.5 * su.options.limit_margin_rad;
  double best = std::numeric_limits<double>::infinity();
  for (const workspace::ManifoldPoint& p : first.minima) {
    bool inside = true;
    for (int i = 0; i < 7; ++i) inside = inside && p.q[i] - su.lower_rad[i] >= room && su.upper_rad[i] - p.q[i] >= room;
    if (inside && p.mrm_kg < best) best = p.mrm_kg, start_ = p;
  }
}

int DatabaseAttractor::component_at(int j, int branch, double q7) const {
  const AttractorKnot& k = knots_[static_cast<size_t>(j)];
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k.intervals.size(); ++i) {
    const SelfMotionInterval& iv = k.intervals[i];
    if (iv.branch != branch) continue;
    // distance of q7 to the interval (0 inside)
    const double d = std::max({0.0, iv.q7_lo_rad - q7, q7 - iv.q7_hi_rad});
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best < 0 ? -1 : k.component[static_cast<size_t>(best)];
}

workspace::ManifoldPoint DatabaseAttractor::next_attractor(int j, int branch, double q7,
                                                          const workspace::ManifoldPoint& from) {
  const AttractorKnot& k = knots_[static_cast<size_t>(j) + 1];
  const int c = component_at(j + 1, branch, q7);
  if (c < 0) return from;  // the robot's branch has no interval there: hold the attractor
  // the followed minimum (nearest to the attractor before) and the component's lowest
  const workspace::ManifoldPoint *near = nullptr, *low = nullptr;
  double near_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k.minima.size(); ++i) {
    if (k.component[static_cast<size_t>(k.minimum_interval[i])] != c) continue;
    const workspace::ManifoldPoint& p = k.minima[i];
    const double d = posture_distance(p.q, from.q);
    if (d < near_d) near_d = d, near = &p;
    if (!low || p.mrm_kg < low->mrm_kg) low = &p;
  }
  if (!near) return from;
  workspace::ManifoldPoint out = *near;
  if (low->mrm_kg < near->mrm_kg * (1.0 - setup_->options.database_switch_fraction)) {
    out = *low;
    ++switches_;
    switch_s_.push_back(k.s_m);
  }
  // what the global minimum would have given
  if (k.global_min.branch >= 0) {
    const double gap = out.mrm_kg - k.global_min.mrm_kg;
    if (low->mrm_kg > k.global_min.mrm_kg * (1.0 + 1e-9)) {
      ++unreachable_;
      unreachable_gap_kg_ = std::max(unreachable_gap_kg_, low->mrm_kg - k.global_min.mrm_kg);
    } else if (gap > k.global_min.mrm_kg * 1e-9) {
      ++above_global_;
      above_gap_kg_ = std::max(above_gap_kg_, gap);
    }
  }
  return out;
}

Eigen::VectorXd DatabaseAttractor::target(RobotKinematics& kin, int k, const Eigen::VectorXd& q) {
  (void)kin;
  const double s = setup_->grid.s[static_cast<size_t>(k)];
  const double L = setup_->path->length_m();
  const int spans = static_cast<int>(knots_.size()) - 1;
  const int j = std::clamp(static_cast<int>(std::floor(s / L * spans)), 0, spans - 1);
  if (j != span_) {
    // entering the span [s_j, s_j+1]: the attractor at j is the one the span before ended
    // at (the start minimum at j = 0), the one at j + 1 is found from the robot's component
    // at its current posture: its IK branch at its own pose, and its q7
    const PathPoint pt = setup_->path->at(s);
    EndEffectorPose pose;
    pose.p_tcp_W = pt.p_W;
    pose.R_WF = pt.R_WF;
    const PandaIkBranches br = panda_ik_branches(sm_->dh(), sm_->flange_pose_W(pose), q[6]);
    int branch = -1;
    double best = kBranchTol_rad;
    for (int b = 0; b < 8; ++b) {
      if (!br.exists(b)) continue;
      const double d = posture_distance(br.q[static_cast<size_t>(b)], q);
      if (d <= best) best = d, branch = b;
    }
    a_lo_ = span_ < 0 ? start_ : a_hi_;
    a_hi_ = branch >= 0 ? next_attractor(j, branch, q[6], a_lo_) : a_lo_;
    span_ = j;
  }
  const double w = std::clamp((s - knots_[static_cast<size_t>(j)].s_m) /
                                  (knots_[static_cast<size_t>(j) + 1].s_m - knots_[static_cast<size_t>(j)].s_m),
                              0.0, 1.0);
  attractor_mrm_[static_cast<size_t>(k)] = (1.0 - w) * a_lo_.mrm_kg + w * a_hi_.mrm_kg;
  last_target_ = (1.0 - w) * a_lo_.q + w * a_hi_.q;
  return last_target_;
}

void DatabaseAttractor::collect_notes(std::vector<std::string>* notes) const {
  char b[400];
  const int n = static_cast<int>(knots_.size());
  if (switches_ > 0) {
    std::string where;
    for (const double s : switch_s_) where += (where.empty() ? "" : ", ") + std::to_string(s).substr(0, 5);
    std::snprintf(b, sizeof b,
                  "database: the attractor moved to a lower minimum of the robot's self-motion component %d times "
                  "(at s = %s m)",
                  switches_, where.c_str());
    notes->push_back(b);
  }
  if (unreachable_ > 0) {
    std::snprintf(b, sizeof b,
                  "database: at %d of %d knots the manifold's global MRM minimum lies on another self-motion "
                  "component than the robot's (reachable only by a branch switch), up to %.4f kg below the "
                  "component's lowest",
                  unreachable_, n, unreachable_gap_kg_);
    notes->push_back(b);
  }
  if (above_global_ > 0) {
    std::snprintf(b, sizeof b,
                  "database: at %d of %d knots the followed minimum is not the component's lowest (within the %.3g "
                  "switch fraction), up to %.4f kg above the global minimum",
                  above_global_, n, setup_->options.database_switch_fraction, above_gap_kg_);
    notes->push_back(b);
  }
}

}  // namespace mrms::motion
