// Tests src/metrics/path_parametrisation.h against closed forms: the trapezoid and triangle
// profiles of a constant speed and acceleration limit, a joint's traversal time under its
// velocity and acceleration limits, the pointwise-largest profile of a path acceleration
// limit under any speed profile (the lower envelope of cones), a zero-inertia point, and
// the constraints at every grid point of random problems.

#include "src/metrics/path_parametrisation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace mrms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A uniform grid of n + 1 points on [0, L] with m second-order rows that constrain nothing.
PathScalingProblem uniform_problem(double L, int n, int m) {
  PathScalingProblem p;
  for (int i = 0; i <= n; ++i) p.s.push_back(L * i / n);
  p.x_max.assign(static_cast<size_t>(n) + 1, kInf);
  p.a = Eigen::MatrixXd::Zero(n + 1, m);
  p.b = Eigen::MatrixXd::Zero(n + 1, m);
  p.lo = Eigen::MatrixXd::Constant(n + 1, m, -kInf);
  p.hi = Eigen::MatrixXd::Constant(n + 1, m, kInf);
  return p;
}

// |sddot| <= a_max and sdot <= v_max on [0, L]
PathScalingProblem speed_and_acceleration(double L, int n, double v_max, double a_max) {
  PathScalingProblem p = uniform_problem(L, n, 1);
  p.x_max.assign(p.s.size(), v_max * v_max);
  p.a.setOnes();
  p.lo.setConstant(-a_max);
  p.hi.setConstant(a_max);
  return p;
}

// The largest sdot^2 on the grid under |x_{i+1} - x_i| <= 2 a d_i, x_i <= x_max_i, rest at
// both ends: every profile satisfying them lies below each cone x_max_j + 2 a |s - s_j|, and
// their lower envelope satisfies them, so it is the pointwise largest (a route that does not
// share the solver's elimination or its passes).
std::vector<double> lower_envelope(const PathScalingProblem& p, double a_max) {
  const size_t n = p.s.size();
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) {
    double v = std::min(2.0 * a_max * (p.s[i] - p.s.front()), 2.0 * a_max * (p.s.back() - p.s[i]));
    for (size_t j = 0; j < n; ++j) v = std::min(v, p.x_max[j] + 2.0 * a_max * std::abs(p.s[i] - p.s[j]));
    x[i] = v;
  }
  return x;
}

// Every row at every point with both one-sided accelerations, and every first-order bound,
// to the solver's round-off (1e-9 of the bound).
void expect_constraints_hold(const PathScalingProblem& p, const PathScalingResult& r) {
  const size_t n = p.s.size();
  ASSERT_EQ(r.x.size(), n);
  ASSERT_EQ(r.u.size(), n - 1);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_GE(r.x[i], 0.0) << "point " << i;
    if (std::isfinite(p.x_max[i])) {
      EXPECT_LE(r.x[i], p.x_max[i] * (1.0 + 1e-9)) << "point " << i;
    }
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && i == 0) || (side == 1 && i == n - 1)) continue;
      const double u = side == 0 ? r.u[i - 1] : r.u[i];
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      for (Eigen::Index j = 0; j < p.a.cols(); ++j) {
        const double v = p.a(k, j) * u + p.b(k, j) * r.x[i];
        const double tol = 1e-9 * std::max({1.0, std::abs(p.hi(k, j)) < kInf ? std::abs(p.hi(k, j)) : 0.0,
                                            std::abs(p.lo(k, j)) < kInf ? std::abs(p.lo(k, j)) : 0.0});
        EXPECT_LE(v, p.hi(k, j) + tol) << "row " << j << " at point " << i << (side ? " (step after)" : " (step before)");
        EXPECT_GE(v, p.lo(k, j) - tol) << "row " << j << " at point " << i << (side ? " (step after)" : " (step before)");
      }
    }
  }
}

TEST(PathParametrisationTest, TrapezoidProfileHasItsCycleTime) {
  // L = 1 m, v = 0.5 m/s, a = 2 m/s^2: v^2 / a = 0.125 m < L, so accelerate 0.0625 m,
  // cruise, brake 0.0625 m: T = L / v + v / a = 2.25 s
  const PathScalingProblem p = speed_and_acceleration(1.0, 1000, 0.5, 2.0);
  const PathScalingResult r = solve_path_scaling(p);
  ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
  // the grid step (1 mm) does not hold the switch point 62.5 mm: one step accelerates at
  // less than a, costing d (1/v_a - 1/v) < 1e-5 s twice
  EXPECT_NEAR(r.duration_s(), 2.25, 2e-5);
  // the discrete optimum exactly: the lower envelope of the cones
  const std::vector<double> env = lower_envelope(p, 2.0);
  for (size_t i = 0; i < env.size(); ++i) EXPECT_NEAR(r.x[i], env[i], 1e-12) << "point " << i;
  expect_constraints_hold(p, r);
  // cruise binds the speed, the ramps the acceleration row (upper while accelerating)
  EXPECT_EQ(r.binding[500].kind, PathBindingKind::kFirstOrder);
  EXPECT_EQ(r.binding[30].kind, PathBindingKind::kSecondOrder);
  EXPECT_TRUE(r.binding[30].upper);
  EXPECT_EQ(r.binding[970].kind, PathBindingKind::kSecondOrder);
  EXPECT_FALSE(r.binding[970].upper);
  EXPECT_EQ(r.binding.front().kind, PathBindingKind::kRest);
  EXPECT_EQ(r.binding.back().kind, PathBindingKind::kRest);
}

TEST(PathParametrisationTest, TriangleProfileHasItsCycleTime) {
  // L = 0.1 m < v^2 / a: the speed limit is never reached, T = 2 sqrt(L / a), peak sqrt(a L)
  const PathScalingProblem p = speed_and_acceleration(0.1, 1000, 0.5, 2.0);
  const PathScalingResult r = solve_path_scaling(p);
  ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
  // the peak is on the grid (L/2), so the profile is exact: x = 2 a min(s, L - s)
  EXPECT_NEAR(r.duration_s(), 2.0 * std::sqrt(0.1 / 2.0), 1e-12);
  EXPECT_NEAR(std::sqrt(r.x[500]), std::sqrt(2.0 * 0.1), 1e-12);
  for (size_t i = 0; i < r.x.size(); ++i) EXPECT_NEAR(r.x[i], 4.0 * std::min(p.s[i], 0.1 - p.s[i]), 1e-13);
  expect_constraints_hold(p, r);
}

TEST(PathParametrisationTest, BindingJointVelocityGivesTheJointsTraversalTime) {
  // a straight joint-space path q(s) = c s, s in [0, 1]: q' = c, q'' = 0; joint 1 moves 1.2
  // rad with the lowest velocity and acceleration headroom (1.5 / 1.2 = 1.25 < 2 / 0.5, 2 / 0.3;
  // 6 / 1.2 = 5 < 10 / 0.5, 10 / 0.3), so it is a trapezoid of joint 1 alone:
  // T = dq / qd_max + qd_max / qdd_max = 0.8 + 0.25 = 1.05 s, the ramps 0.1875 rad of joint 1
  // (s = 0.15625, on the grid of 1/3200)
  const double c[3] = {0.5, -1.2, 0.3}, qd_max[3] = {2.0, 1.5, 2.0}, qdd_max[3] = {10.0, 6.0, 10.0};
  PathScalingProblem p = uniform_problem(1.0, 3200, 3);
  double x_max = kInf;
  for (int j = 0; j < 3; ++j) x_max = std::min(x_max, std::pow(qd_max[j] / std::abs(c[j]), 2));
  p.x_max.assign(p.s.size(), x_max);
  for (int j = 0; j < 3; ++j) {
    p.a.col(j).setConstant(c[j]);
    p.lo.col(j).setConstant(-qdd_max[j]);
    p.hi.col(j).setConstant(qdd_max[j]);
  }
  const PathScalingResult r = solve_path_scaling(p);
  ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
  // the switch points are grid points: exact to the round-off of 3200 summed steps
  EXPECT_NEAR(r.duration_s(), 1.05, 1e-12);
  EXPECT_NEAR(std::sqrt(r.x[1600]) * 1.2, 1.5, 1e-12);  // joint 1 at its velocity limit
  EXPECT_EQ(r.binding[1600].kind, PathBindingKind::kFirstOrder);
  ASSERT_EQ(r.binding[100].kind, PathBindingKind::kSecondOrder);
  EXPECT_EQ(r.binding[100].row, 1);  // joint 1's acceleration
  expect_constraints_hold(p, r);
}

TEST(PathParametrisationTest, OptimumIsTheLowerEnvelopeUnderAnySpeedProfile) {
  // random speed limits on an uneven grid, a constant path acceleration limit
  std::mt19937 rng(20230501);
  std::uniform_real_distribution<double> step(0.5e-3, 2e-3), speed(0.05, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    PathScalingProblem p;
    double s = 0.0;
    for (int i = 0; i <= 600; ++i) {
      p.s.push_back(s);
      s += step(rng);
      const double v = speed(rng);
      p.x_max.push_back(v * v);
    }
    const Eigen::Index n = static_cast<Eigen::Index>(p.s.size());
    p.a = Eigen::MatrixXd::Ones(n, 1);
    p.b = Eigen::MatrixXd::Zero(n, 1);
    p.lo = Eigen::MatrixXd::Constant(n, 1, -3.0);
    p.hi = Eigen::MatrixXd::Constant(n, 1, 3.0);
    const PathScalingResult r = solve_path_scaling(p);
    ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
    const std::vector<double> env = lower_envelope(p, 3.0);
    for (size_t i = 0; i < env.size(); ++i) ASSERT_NEAR(r.x[i], env[i], 1e-12 * std::max(1.0, env[i])) << "point " << i;
    expect_constraints_hold(p, r);
  }
}

TEST(PathParametrisationTest, ZeroInertiaPointIsHandled) {
  // one joint q(s) = sin(s) on [0, pi] with |qd| <= 1, |qdd| <= 1: at s = pi/2 its
  // acceleration row loses its u term (q' = 0) and bounds x alone (|q''| x = x <= 1). In
  // joint space the motion is 0 -> 1 -> 0 from rest to rest, turning at q = 1 with qd = 0:
  // the time-optimal joint motion is bang-bang, +1, -1, -1, +1 rad/s^2 for 1 s each (qd
  // reaches exactly its limit 1 at q = 0.5), T = 4 s, and s = asin(q) realises it.
  const auto build = [](int n) {
    PathScalingProblem p = uniform_problem(M_PI, n, 1);
    for (int i = 0; i <= n; ++i) {
      const double s = p.s[static_cast<size_t>(i)];
      const double qd = std::cos(s);
      p.x_max[static_cast<size_t>(i)] = std::abs(qd) > 0.0 ? 1.0 / (qd * qd) : kInf;
      p.a(i, 0) = qd;
      p.b(i, 0) = -std::sin(s);
      p.lo(i, 0) = -1.0;
      p.hi(i, 0) = 1.0;
    }
    return p;
  };
  const PathScalingProblem p = build(1000);
  const PathScalingResult r = solve_path_scaling(p);
  ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
  expect_constraints_hold(p, r);
  EXPECT_LE(r.x[500], 1.0 + 1e-12);  // the zero-inertia bound at pi/2 (on the grid)
  // the collocation converges to the optimum at first order in the step: it starts every
  // step from rest-like speeds at the ends, where sdot = sqrt(2 s) is not resolved
  const double e1 = r.duration_s() - 4.0;
  EXPECT_GT(e1, 0.0);  // never faster than the optimum
  EXPECT_LT(e1, 1.5e-3);
  for (const int n : {2000, 4000}) {  // n = 4000 puts pi/2 exactly on the grid again
    const PathScalingResult rn = solve_path_scaling(build(n));
    ASSERT_EQ(rn.status, PathScalingStatus::kOk) << "n = " << n << ": " << rn.message;
    EXPECT_NEAR((rn.duration_s() - 4.0) / e1, 1000.0 / n, 0.05) << "n = " << n;
  }
}

TEST(PathParametrisationTest, RandomProblemsKeepEveryConstraint) {
  // seven joints on a smooth random path (sums of sines), velocity and acceleration limits
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coef(-1.0, 1.0), freq(0.5, 6.0), lim(1.0, 15.0);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 800, m = 7;
    PathScalingProblem p = uniform_problem(0.6, n, m);
    double A[m], w[m], qd_max[m];
    for (int j = 0; j < m; ++j) {
      A[j] = coef(rng);
      w[j] = freq(rng);
      qd_max[j] = 0.2 * lim(rng);
    }
    for (int i = 0; i <= n; ++i) {
      const double s = p.s[static_cast<size_t>(i)];
      double x_max = kInf;
      for (int j = 0; j < m; ++j) {
        const double dq = A[j] * w[j] * std::cos(w[j] * s) + 0.3, ddq = -A[j] * w[j] * w[j] * std::sin(w[j] * s);
        if (dq != 0.0) x_max = std::min(x_max, std::pow(qd_max[j] / dq, 2));
        p.a(i, j) = dq;
        p.b(i, j) = ddq;
        p.lo(i, j) = -lim(rng);
        p.hi(i, j) = lim(rng);
      }
      p.x_max[static_cast<size_t>(i)] = x_max;
    }
    const PathScalingResult r = solve_path_scaling(p);
    ASSERT_EQ(r.status, PathScalingStatus::kOk) << r.message;
    expect_constraints_hold(p, r);
    // the controllable sets contain the solution
    for (size_t i = 0; i < r.x.size(); ++i) {
      EXPECT_GE(r.x[i], r.k_lo[i] - 1e-12);
      EXPECT_LE(r.x[i], r.k_hi[i] * (1.0 + 1e-12) + 1e-15);
    }
  }
}

TEST(PathParametrisationTest, StateAtTimeFollowsTheSteps) {
  const PathScalingProblem p = speed_and_acceleration(1.0, 100, 0.5, 2.0);
  const PathScalingResult r = solve_path_scaling(p);
  ASSERT_EQ(r.status, PathScalingStatus::kOk);
  for (size_t i = 0; i + 1 < p.s.size(); ++i) {
    const PathState st = path_state_at(p, r, r.t[i]);
    EXPECT_NEAR(st.s, p.s[i], 1e-12);
    EXPECT_NEAR(st.sd, std::sqrt(r.x[i]), 1e-12);
    // mid-step: constant acceleration
    const double tm = 0.5 * (r.t[i] + r.t[i + 1]);
    const PathState mid = path_state_at(p, r, tm);
    EXPECT_NEAR(mid.sdd, r.u[i], 1e-12);
    EXPECT_GT(mid.s, p.s[i] - 1e-15);
    EXPECT_LT(mid.s, p.s[i + 1] + 1e-15);
  }
  EXPECT_NEAR(path_state_at(p, r, 1e9).s, 1.0, 1e-12);  // clamped to the end
  EXPECT_EQ(path_state_at(p, r, -1.0).s, 0.0);
}

TEST(PathParametrisationTest, SecondOrderLimitCurveOfTheRowsAlone) {
  // rows |u + x| <= 1 and |u - x| <= 1 at every point: |u| + |x| <= 1, so x <= 1 (at u = 0)
  PathScalingProblem p = uniform_problem(1.0, 4, 2);
  p.a.setOnes();
  p.b.col(0).setOnes();
  p.b.col(1).setConstant(-1.0);
  p.lo.setConstant(-1.0);
  p.hi.setConstant(1.0);
  for (const double x : second_order_limit_curve(p)) EXPECT_NEAR(x, 1.0, 1e-15);
  // a row with a u term alone bounds nothing (u cancels any x); one without bounds x
  p = speed_and_acceleration(1.0, 4, 0.5, 2.0);
  for (const double x : second_order_limit_curve(p)) EXPECT_EQ(x, kInf);
  p.a(2, 0) = 0.0;
  p.b(2, 0) = 4.0;  // 4 x <= 2, to the elimination's round-off allowance (1e-12 relative)
  EXPECT_NEAR(second_order_limit_curve(p)[2], 0.5, 1e-12);
}

TEST(PathParametrisationTest, InfeasibleProblemsAreAStatus) {
  // a row that needs x >= 1 everywhere (e.g. a torque bound gravity alone violates at rest):
  // the rest start cannot satisfy it
  PathScalingProblem p = uniform_problem(1.0, 10, 1);
  p.b.setOnes();
  p.lo.setOnes();
  PathScalingResult r = solve_path_scaling(p);
  EXPECT_EQ(r.status, PathScalingStatus::kInfeasible);
  EXPECT_FALSE(r.message.empty());
  // a zero speed bound on two consecutive points: no motion across that step
  p = speed_and_acceleration(1.0, 10, 0.5, 2.0);
  p.x_max[4] = p.x_max[5] = 0.0;
  r = solve_path_scaling(p);
  EXPECT_EQ(r.status, PathScalingStatus::kInfeasible);
  EXPECT_EQ(r.infeasible_index, 4);
}

TEST(PathParametrisationTest, MalformedProblemsThrow) {
  PathScalingProblem p = speed_and_acceleration(1.0, 10, 0.5, 2.0);
  PathScalingProblem q = p;
  q.s[3] = q.s[2];
  EXPECT_THROW(solve_path_scaling(q), std::invalid_argument);
  q = p;
  q.x_max[2] = -1.0;
  EXPECT_THROW(solve_path_scaling(q), std::invalid_argument);
  q = p;
  q.lo(2, 0) = 5.0;
  EXPECT_THROW(solve_path_scaling(q), std::invalid_argument);
  q = p;
  q.x_max.pop_back();
  EXPECT_THROW(solve_path_scaling(q), std::invalid_argument);
  q = p;
  q.a(1, 0) = std::nan("");
  EXPECT_THROW(solve_path_scaling(q), std::invalid_argument);
}

}  // namespace
}  // namespace mrms
