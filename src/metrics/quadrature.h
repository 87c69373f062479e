#pragma once
// Adaptive Gauss-Kronrod (7-15) quadrature: the reference integrator of the metrics core.

#include <functional>

namespace mrms {

struct QuadratureResult {
  double value{0.0};
  double error_estimate{0.0};  // sum of |K15 - G7| over accepted panels
  int evaluations{0};
  bool converged{true};  // false when max_depth was hit before the tolerance was met
};

// Int_a^b f(x) dx, bisecting panels until each panel's |K15 - G7| is below its share of
// max(rel_tol * |estimate|, abs_tol). Panels deeper than max_depth are accepted as they are
// and reported through `converged`.
QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b,
                                double rel_tol, double abs_tol = 0.0, int max_depth = 40);

}  // namespace mrms
