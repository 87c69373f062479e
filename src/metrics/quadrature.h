#pragma once
// Adaptive Gauss-Kronrod (7-15) quadrature: the reference integrator of the metrics core.

#include <functional>

namespace mrms {

struct QuadratureResult {
  double value{0.0};
  double error_estimate{0.0};  // summed QUADPACK error estimates of the final panels
  int evaluations{0};
  bool converged{true};  // false when max_depth was hit before the tolerance was met
};

// Int_a^b f(x) dx by globally adaptive Gauss-Kronrod 15 (QUADPACK qag strategy and error
// estimate): the panel with the largest error is bisected until the summed error is below
// max(rel_tol * |value|, abs_tol). Panels narrower than (b - a) 2^-max_depth are not split;
// hitting that limit is reported through `converged`.
QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b,
                                double rel_tol, double abs_tol = 0.0, int max_depth = 40);

}  // namespace mrms
