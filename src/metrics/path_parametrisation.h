#pragma once
// Time-optimal parametrisation of a fixed path: the fastest s(t) along a path q(s),
// s in [s_0, s_N], under first-order (speed) and second-order (acceleration, torque)
// constraints, by the reachability analysis of TOPP-RA (H. Pham and Q.-C. Pham, "A New
// Approach to Time-Optimal Path Parameterization Based on Reachability Analysis", IEEE
// T-RO 34(3), 2018). It computes the same optimum as the forward/backward integration on
// the limit curve (Bobrow, Dubowsky and Gibson, IJRR 1985), without its switch-point
// search, and stays robust where a constraint's coefficient of the path acceleration
// vanishes (zero-inertia points).
//
// Variables on the grid s_0 < s_1 < ... < s_N: x_i = sdot(s_i)^2 [ (unit of s)^2 / s^2 ]
// and u_i = sddot on [s_i, s_{i+1}], constant there, so x_{i+1} = x_i + 2 (s_{i+1} - s_i) u_i
// exactly. At each grid point i the constraints are
//   first order:   0 <= x_i <= x_max_i                  (speed limits: sdot <= v / |dp/ds|)
//   second order:  lo_ij <= a_ij u_i + b_ij x_i <= hi_ij  (j = 0..m-1; joint accelerations
//                  qdd = q' u + q'' x: a = q'_j, b = q''_j; torques: a = (M q')_j, ...)
// The rows hold at both ends of every step: u_i satisfies the rows of s_i with x_i and the
// rows of s_{i+1} with x_{i+1} = x_i + 2 d_i u_i, so at every grid point both one-sided
// accelerations (of the step before and of the step after it) are within the bounds, and a
// check of the samples cannot find an exceeded row whichever side it differentiates from.
// (TOPP-RA applies them at s_i only; this is slightly stricter, and the optimum below is the
// time-optimal one under this discretisation.) Between grid points nothing is checked: how
// close that comes to the continuous optimum depends on the grid's fineness.
//
// Method. Backward pass: the controllable set K_i (the x_i from which the end is reachable)
// from K_N = {x_end}: K_i = {x : some u satisfies the rows of i and x + 2 d_i u in K_{i+1}},
// an exact two-variable linear programme per point, solved here by eliminating u
// (Fourier-Motzkin: every lower bound on u against every upper bound gives a bound on x;
// exact, O(m^2) for m rows, no iteration and no tolerance). Forward pass: from x_0 = x_start,
// the largest u_i keeping x_{i+1} in K_{i+1} (greedy; TOPP-RA's Theorem 2: time-optimal).
// Time: t_{i+1} = t_i + 2 d_i / (sqrt(x_i) + sqrt(x_{i+1})) (constant acceleration per step).
//
// Hand-written rather than a Debian LP library (GLPK): the programme has two variables and
// ~20 constraints at ~1000 points; a general simplex per point would cost more than the
// whole elimination, and its tolerances would have to be tuned; the elimination is exact.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mrms {

// The problem on a grid of N+1 points. Rows with a = b = 0 or infinite bounds constrain
// nothing (a row's lo may be -inf, its hi +inf).
struct PathScalingProblem {
  std::vector<double> s;       // N+1 values, strictly increasing (N >= 1)
  std::vector<double> x_max;   // N+1 first-order bounds on sdot^2 (+inf: none; must be >= 0)
  Eigen::MatrixXd a, b, lo, hi;  // (N+1) x m second-order rows (m may be 0)
  double x_start{0.0};         // sdot^2 at s_0 (0: starts at rest)
  double x_end{0.0};           // sdot^2 at s_N (0: ends at rest)
};

enum class PathScalingStatus {
  kOk,
  kInfeasible,  // no parametrisation satisfies the constraints (see infeasible_index)
};

// What limits the motion at a grid point of the solution.
enum class PathBindingKind {
  kNone,         // nothing within the binding tolerance (interior of every constraint)
  kFirstOrder,   // x_i at x_max_i
  kSecondOrder,  // a row at one of its bounds (row: j)
  kRest,         // the start or end at rest (x_start / x_end)
};

struct PathBinding {
  PathBindingKind kind{PathBindingKind::kNone};
  int row{-1};        // kSecondOrder: the row j
  bool upper{false};  // kSecondOrder: at hi (else at lo)
};

struct PathScalingResult {
  PathScalingStatus status{PathScalingStatus::kOk};
  int infeasible_index{-1};      // kInfeasible: the grid point whose set became empty
  std::string message;           // kInfeasible: why, in words
  std::vector<double> x;         // N+1: sdot^2
  std::vector<double> u;         // N: sddot on each step
  std::vector<double> t;         // N+1: time at each grid point [s], t_0 = 0
  std::vector<double> k_lo, k_hi;  // N+1: the controllable sets of the backward pass
  std::vector<PathBinding> binding;  // N+1: the active constraint at each point
  double duration_s() const { return t.empty() ? 0.0 : t.back(); }
};

// Relative tolerance of "at its bound" in PathBinding (the solution lies on its active
// constraint to round-off, ~1e-12 relative; 1e-6 separates that from a constraint that is
// merely close).
inline constexpr double kPathBindingTol = 1e-6;

// Solves the problem. Throws std::invalid_argument for inconsistent sizes, a grid that is not
// strictly increasing, NaN, negative x_max or lo > hi (a caller's bug: user input is checked
// before it becomes a problem). An infeasible problem is a status, not an exception.
PathScalingResult solve_path_scaling(const PathScalingProblem& p);

// The limit curve of the second-order rows alone: at each grid point the largest x for
// which some u satisfies that point's rows (the maximum-velocity curve of the acceleration
// constraints, Bobrow's limit curve), +inf where they do not bound x. For plots and reports.
std::vector<double> second_order_limit_curve(const PathScalingProblem& p);

// The state on the parametrised path at time t: s, sdot, sddot (t clamped to [0, duration]).
struct PathState {
  double s{0.0}, sd{0.0}, sdd{0.0};
  int step{0};  // the grid step i with t_i <= t <= t_{i+1}
};
PathState path_state_at(const PathScalingProblem& p, const PathScalingResult& r, double t);

}  // namespace mrms
