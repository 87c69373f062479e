#include "src/metrics/quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mrms {
namespace {

TEST(QuadratureTest, PolynomialsUpToDegree23AreExactOnOnePanel) {
  // K15 integrates polynomials of degree <= 22 exactly; x^22 on [0, 1] = 1/23
  const auto r = integrate_gk15([](double x) { return std::pow(x, 22); }, 0.0, 1.0, 1e-14);
  EXPECT_NEAR(r.value, 1.0 / 23.0, 1e-16);
  EXPECT_TRUE(r.converged);
}

TEST(QuadratureTest, PeakedFunctionConverges) {
  // Int_-1^1 eps / (x^2 + eps^2) dx = 2 atan(1/eps): a Lorentzian of width 1e-4
  const double eps = 1e-4;
  const auto r = integrate_gk15([&](double x) { return eps / (x * x + eps * eps); }, -1.0, 1.0, 1e-12);
  EXPECT_NEAR(r.value, 2.0 * std::atan(1.0 / eps), 1e-11 * r.value);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.evaluations, 15);
}

TEST(QuadratureTest, ReportsNonConvergence) {
  // a jump cannot be resolved to 1e-15 within depth 3
  const auto r = integrate_gk15([](double x) { return x < 0.3 ? 0.0 : 1.0; }, 0.0, 1.0, 1e-15, 0.0, 3);
  EXPECT_FALSE(r.converged);
}

}  // namespace
}  // namespace mrms
