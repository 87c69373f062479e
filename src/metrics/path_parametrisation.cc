#include "src/metrics/path_parametrisation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A coefficient of u below this (after the row is scaled to max(|alpha|, |beta|) = 1) is a
// zero-inertia row: treated as a bound on x alone. Its u term is then at most 1e-13 |u|,
// far below the round-off of the x bound it gives.
constexpr double kZeroAlpha = 1e-13;
// Round-off allowance of the interval tests, relative to the magnitudes involved: the
// elimination combines two scaled rows, each exact to a few ulp.
constexpr double kRoundoff = 1e-12;

// alpha u + beta x <= gamma, scaled so that max(|alpha|, |beta|) = 1.
struct HalfPlane {
  double alpha, beta, gamma;
};

// lo <= alpha u + beta x <= hi as up to two half-planes; a row with alpha = beta = 0 must
// have 0 in [lo, hi] (else a half-plane 0 <= -1 makes the set empty).
void add_row(std::vector<HalfPlane>* hp, double alpha, double beta, double lo, double hi) {
  const double scale = std::max(std::abs(alpha), std::abs(beta));
  if (!(scale > 0.0)) {
    if (lo > 0.0 || hi < 0.0) hp->push_back({0.0, 0.0, -1.0});
    return;
  }
  alpha /= scale;
  beta /= scale;
  if (std::abs(alpha) < kZeroAlpha) alpha = 0.0;
  if (hi < kInf) hp->push_back({alpha, beta, hi / scale});
  if (lo > -kInf) hp->push_back({-alpha, -beta, -lo / scale});
}

// The x of {(u, x) : every half-plane}: eliminates u (Fourier-Motzkin). False if empty.
bool x_interval(const std::vector<HalfPlane>& hp, double* lo, double* hi) {
  double xlo = -kInf, xhi = kInf;
  const auto bound = [&](double e, double f) {  // e x <= f
    if (e > 0.0) {
      xhi = std::min(xhi, f / e);
    } else if (e < 0.0) {
      xlo = std::max(xlo, f / e);
    } else if (f < 0.0) {
      return false;
    }
    return true;
  };
  for (const HalfPlane& h : hp) {
    if (h.alpha != 0.0) continue;
    if (!bound(h.beta, h.gamma + kRoundoff * std::abs(h.gamma))) return false;
  }
  for (const HalfPlane& l : hp) {
    if (!(l.alpha < 0.0)) continue;  // l bounds u from below
    for (const HalfPlane& k : hp) {
      if (!(k.alpha > 0.0)) continue;  // k bounds u from above
      const double e = k.alpha * l.beta - l.alpha * k.beta;
      const double f = k.alpha * l.gamma - l.alpha * k.gamma;
      const double slack = kRoundoff * (std::abs(k.alpha * l.gamma) + std::abs(l.alpha * k.gamma));
      if (e == 0.0) {
        if (f < -slack) return false;
        continue;
      }
      bound(e, f);
    }
  }
  if (xlo > xhi) {
    // an empty set by round-off only (a degenerate, single-point set) is that point
    if (xlo - xhi > kRoundoff * std::max(1.0, std::abs(xlo))) return false;
    xlo = xhi = 0.5 * (xlo + xhi);
  }
  *lo = xlo;
  *hi = xhi;
  return true;
}

// The largest u of {u : every half-plane at x}. Where the bounds cross by round-off (x at
// the edge of a set found by the elimination, rows with a small u coefficient magnify its
// last bits into u), the u that balances the two crossing rows' violations is taken if no
// row is then violated beyond kRowTol of its scale. False otherwise.
constexpr double kRowTol = 1e-9;
bool largest_u(const std::vector<HalfPlane>& hp, double x, double* u) {
  double ulo = -kInf, uhi = kInf;
  const HalfPlane *lo_row = nullptr, *hi_row = nullptr;
  for (const HalfPlane& h : hp) {
    const double r = h.gamma - h.beta * x;
    if (h.alpha > 0.0 && r / h.alpha < uhi) uhi = r / h.alpha, hi_row = &h;
    if (h.alpha < 0.0 && r / h.alpha > ulo) ulo = r / h.alpha, lo_row = &h;
  }
  if (ulo <= uhi) {
    *u = uhi;
    return true;
  }
  // violation of a row at u: alpha u + beta x - gamma (rows scaled to max(|alpha|, |beta|) = 1)
  const double c_lo = lo_row->beta * x - lo_row->gamma, c_hi = hi_row->beta * x - hi_row->gamma;
  const double u_eq = (c_lo - c_hi) / (hi_row->alpha - lo_row->alpha);
  for (const HalfPlane& h : hp) {
    if (h.alpha * u_eq + h.beta * x - h.gamma > kRowTol * std::max(1.0, std::abs(h.gamma))) return false;
  }
  *u = u_eq;
  return true;
}

void check_problem(const PathScalingProblem& p) {
  const size_t n = p.s.size();
  if (n < 2) throw std::invalid_argument("path scaling: expected at least 2 grid points, got " + std::to_string(n));
  if (p.x_max.size() != n)
    throw std::invalid_argument("path scaling: x_max has " + std::to_string(p.x_max.size()) + " values, expected " +
                                std::to_string(n));
  const Eigen::Index m = p.a.cols();
  for (const Eigen::MatrixXd* M : {&p.a, &p.b, &p.lo, &p.hi}) {
    if (M->rows() != static_cast<Eigen::Index>(n) || M->cols() != m)
      throw std::invalid_argument("path scaling: the row matrices must all be (N+1) x m");
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.s[i]) || (i > 0 && !(p.s[i] > p.s[i - 1])))
      throw std::invalid_argument("path scaling: the grid must be finite and strictly increasing (point " +
                                  std::to_string(i) + ")");
    if (std::isnan(p.x_max[i]) || p.x_max[i] < 0.0)
      throw std::invalid_argument("path scaling: x_max[" + std::to_string(i) + "] must be >= 0");
    for (Eigen::Index j = 0; j < m; ++j) {
      const Eigen::Index r = static_cast<Eigen::Index>(i);
      if (!std::isfinite(p.a(r, j)) || !std::isfinite(p.b(r, j)) || std::isnan(p.lo(r, j)) || std::isnan(p.hi(r, j)) ||
          p.lo(r, j) > p.hi(r, j))
        throw std::invalid_argument("path scaling: row " + std::to_string(j) + " at point " + std::to_string(i) +
                                    " must have finite coefficients and lo <= hi");
    }
  }
  if (!(p.x_start >= 0.0) || !(p.x_end >= 0.0) || !std::isfinite(p.x_start) || !std::isfinite(p.x_end))
    throw std::invalid_argument("path scaling: x_start and x_end must be finite and >= 0");
}

// The half-planes of step i (from s_i to s_{i+1}) in (u_i, x_i), with x_{i+1} in [k_lo, k_hi].
void step_half_planes(const PathScalingProblem& p, Eigen::Index i, double k_lo, double k_hi,
                      std::vector<HalfPlane>* hp) {
  hp->clear();
  const double two_d = 2.0 * (p.s[static_cast<size_t>(i) + 1] - p.s[static_cast<size_t>(i)]);
  for (Eigen::Index j = 0; j < p.a.cols(); ++j) {
    // the row at s_i with x_i, and the row at s_{i+1} with x_{i+1} = x_i + 2 d u_i
    add_row(hp, p.a(i, j), p.b(i, j), p.lo(i, j), p.hi(i, j));
    add_row(hp, p.a(i + 1, j) + two_d * p.b(i + 1, j), p.b(i + 1, j), p.lo(i + 1, j), p.hi(i + 1, j));
  }
  const double x_max = p.x_max[static_cast<size_t>(i)];
  add_row(hp, 0.0, 1.0, 0.0, x_max);
  add_row(hp, two_d, 1.0, k_lo, k_hi);
}

// Smallest relative slack of the rows at point i with acceleration u (and x); sets *row,
// *upper to the row it belongs to.
double row_slack(const PathScalingProblem& p, Eigen::Index i, double u, double x, int* row, bool* upper) {
  double best = kInf;
  for (Eigen::Index j = 0; j < p.a.cols(); ++j) {
    const double v = p.a(i, j) * u + p.b(i, j) * x;
    const double scale = std::max({std::abs(p.lo(i, j)) < kInf ? std::abs(p.lo(i, j)) : 0.0,
                                   std::abs(p.hi(i, j)) < kInf ? std::abs(p.hi(i, j)) : 0.0, 1e-300});
    if (p.hi(i, j) < kInf && (p.hi(i, j) - v) / scale < best) {
      best = (p.hi(i, j) - v) / scale;
      *row = static_cast<int>(j);
      *upper = true;
    }
    if (p.lo(i, j) > -kInf && (v - p.lo(i, j)) / scale < best) {
      best = (v - p.lo(i, j)) / scale;
      *row = static_cast<int>(j);
      *upper = false;
    }
  }
  return best;
}

}  // namespace

PathScalingResult solve_path_scaling(const PathScalingProblem& p) {
  check_problem(p);
  const size_t n = p.s.size();
  const Eigen::Index last = static_cast<Eigen::Index>(n) - 1;
  PathScalingResult r;
  r.k_lo.assign(n, 0.0);
  r.k_hi.assign(n, 0.0);
  const auto infeasible = [&](size_t i, const std::string& why) {
    r.status = PathScalingStatus::kInfeasible;
    r.infeasible_index = static_cast<int>(i);
    r.message = why;
    return r;
  };

  // backward pass: the controllable sets
  if (p.x_end > p.x_max[n - 1] * (1.0 + kRoundoff))
    return infeasible(n - 1, "the end speed exceeds the first-order bound at the last point");
  r.k_lo[n - 1] = r.k_hi[n - 1] = p.x_end;
  std::vector<HalfPlane> hp;
  hp.reserve(static_cast<size_t>(4 * p.a.cols() + 4));
  for (Eigen::Index i = last - 1; i >= 0; --i) {
    const size_t k = static_cast<size_t>(i);
    step_half_planes(p, i, r.k_lo[k + 1], r.k_hi[k + 1], &hp);
    double lo = 0.0, hi = 0.0;
    if (!x_interval(hp, &lo, &hi))
      return infeasible(k, "no path speed at this point satisfies its constraints and reaches the end");
    r.k_lo[k] = std::max(lo, 0.0);
    r.k_hi[k] = hi;
  }

  // forward pass: the largest acceleration that stays controllable
  if (p.x_start < r.k_lo[0] * (1.0 - kRoundoff) || p.x_start > r.k_hi[0] * (1.0 + kRoundoff) + kRoundoff)
    return infeasible(0, "the start speed is outside the controllable set (the end cannot be reached from it)");
  r.x.assign(n, 0.0);
  r.u.assign(n - 1, 0.0);
  r.t.assign(n, 0.0);
  r.x[0] = std::clamp(p.x_start, r.k_lo[0], r.k_hi[0]);
  for (Eigen::Index i = 0; i < last; ++i) {
    const size_t k = static_cast<size_t>(i);
    step_half_planes(p, i, r.k_lo[k + 1], r.k_hi[k + 1], &hp);
    double u = 0.0;
    if (!largest_u(hp, r.x[k], &u))
      return infeasible(k, "round-off left the controllable set (forward pass found no acceleration)");
    const double d = p.s[k + 1] - p.s[k];
    r.x[k + 1] = std::clamp(r.x[k] + 2.0 * d * u, r.k_lo[k + 1], r.k_hi[k + 1]);
    // the clamp moved x_{i+1} by round-off at most; u_i is made consistent with it exactly
    r.u[k] = (r.x[k + 1] - r.x[k]) / (2.0 * d);
    const double v_sum = std::sqrt(r.x[k]) + std::sqrt(r.x[k + 1]);
    if (!(v_sum > 0.0)) return infeasible(k, "the path speed is 0 on a whole step: a first-order bound is 0 there");
    r.t[k + 1] = r.t[k] + 2.0 * d / v_sum;
  }

  // what binds where
  r.binding.assign(n, PathBinding{});
  for (size_t k = 0; k < n; ++k) {
    PathBinding& b = r.binding[k];
    if ((k == 0 && p.x_start == 0.0) || (k == n - 1 && p.x_end == 0.0)) {
      b.kind = PathBindingKind::kRest;
      continue;
    }
    if (std::isfinite(p.x_max[k]) && r.x[k] >= p.x_max[k] * (1.0 - kPathBindingTol)) {
      b.kind = PathBindingKind::kFirstOrder;
      continue;
    }
    double best = kInf;
    for (const int side : {0, 1}) {  // the step before (u_{k-1}) and after (u_k) the point
      if ((side == 0 && k == 0) || (side == 1 && k == n - 1)) continue;
      const double u = side == 0 ? r.u[k - 1] : r.u[k];
      int row = -1;
      bool upper = false;
      const double slack = row_slack(p, static_cast<Eigen::Index>(k), u, r.x[k], &row, &upper);
      if (slack < best) {
        best = slack;
        if (slack <= kPathBindingTol) b = {PathBindingKind::kSecondOrder, row, upper};
      }
    }
  }
  return r;
}

std::vector<double> second_order_limit_curve(const PathScalingProblem& p) {
  check_problem(p);
  std::vector<double> out(p.s.size(), kInf);
  std::vector<HalfPlane> hp;
  for (size_t k = 0; k < p.s.size(); ++k) {
    hp.clear();
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    for (Eigen::Index j = 0; j < p.a.cols(); ++j) add_row(&hp, p.a(i, j), p.b(i, j), p.lo(i, j), p.hi(i, j));
    add_row(&hp, 0.0, 1.0, 0.0, kInf);
    double lo = 0.0, hi = 0.0;
    out[k] = x_interval(hp, &lo, &hi) ? hi : 0.0;
  }
  return out;
}

PathState path_state_at(const PathScalingProblem& p, const PathScalingResult& r, double t) {
  PathState st;
  if (r.t.size() < 2) return st;
  t = std::clamp(t, 0.0, r.t.back());
  // the step i with t_i <= t <= t_{i+1}
  const auto it = std::upper_bound(r.t.begin(), r.t.end(), t);
  size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - r.t.begin()) - 1));
  i = std::min(i, r.t.size() - 2);
  const double tau = t - r.t[i];
  const double sd0 = std::sqrt(r.x[i]);
  st.step = static_cast<int>(i);
  st.sdd = r.u[i];
  st.sd = std::max(0.0, sd0 + r.u[i] * tau);
  st.s = std::min(p.s[i + 1], p.s[i] + sd0 * tau + 0.5 * r.u[i] * tau * tau);
  return st;
}

}  // namespace mrms
