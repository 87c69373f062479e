#pragma once
// Brent's bracketing methods in one variable (R. P. Brent, "Algorithms for Minimization
// without Derivatives", 1973: ch. 4 the zero finder, ch. 5 the minimiser). Both keep a
// bracket and fall back to bisection / golden section, so they converge for any
// continuous function, superlinearly where it is smooth.
//
// Own implementation rather than NLopt: NLopt has no one-dimensional bracketing method
// (its bounded derivative-free local algorithms are multi-dimensional trust-region or
// simplex methods, PRAXIS ignores bounds), and these two are short.

#include <functional>
#include <limits>

namespace mrms {

struct BrentMinimum {
  double x{0.0};       // best point evaluated
  double f{0.0};       // f(x)
  int evaluations{0};  // calls of f
};

// A local minimum of f on the open interval (a, b), a < b, started at x0 in (a, b) (best
// when f(x0) <= f(a), f(b), i.e. x0 brackets a minimum). Stops when the bracket around
// the best point is below 2 (rel_tol |x| + abs_tol) or after max_evaluations; the ends
// a and b themselves are never evaluated. f_x0, if not NaN, is f(x0) already known.
BrentMinimum brent_minimise(const std::function<double(double)>& f, double a, double b, double x0, double abs_tol,
                            int max_evaluations = 200, double rel_tol = 1.4901161193847656e-08,
                            double f_x0 = std::numeric_limits<double>::quiet_NaN());

struct BrentRoot {
  double x_a{0.0}, f_a{0.0};  // bracket end on the side of a: sign(f_a) = sign(f(a)) or 0
  double x_b{0.0}, f_b{0.0};  // bracket end on the side of b
  int evaluations{0};
};

// A sign change of f in [a, b] given fa = f(a), fb = f(b) of opposite signs (or zero):
// returns a bracket [x_a, x_b] no wider than 4 eps |x| + 2 abs_tol whose ends keep the
// signs of f(a) and f(b), so a caller can take the end on the side it needs.
BrentRoot brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double abs_tol,
                     int max_evaluations = 200);

}  // namespace mrms
