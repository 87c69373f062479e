#include "src/metrics/carlson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/metrics/quadrature.h"

namespace mrms {
namespace {

// Reference values printed in Carlson 1995 (Numer. Algorithms 10), section 3, given there
// to 14 significant digits: hence the 1e-13 relative tolerance.
TEST(CarlsonTest, PublishedValues) {
  EXPECT_NEAR(carlson_rf(1.0, 2.0, 0.0), 1.3110287771461, 1e-13 * 1.32);
  EXPECT_NEAR(carlson_rf(2.0, 3.0, 4.0), 0.58408284167715, 1e-13 * 0.59);
  EXPECT_NEAR(carlson_rd(0.0, 2.0, 1.0), 1.7972103521034, 1e-13 * 1.8);
  EXPECT_NEAR(carlson_rd(2.0, 3.0, 4.0), 0.16510527294261, 1e-13 * 0.17);
}

TEST(CarlsonTest, EqualArgumentsAreElementary) {
  for (double x : {1e-6, 0.3, 1.0, 7.0, 1e5}) {
    EXPECT_NEAR(carlson_rf(x, x, x) * std::sqrt(x), 1.0, 1e-15);
    EXPECT_NEAR(carlson_rd(x, x, x) * x * std::sqrt(x), 1.0, 1e-15);
  }
}

TEST(CarlsonTest, HomogeneityAndSymmetry) {
  // R_F(kx, ky, kz) = k^-1/2 R_F(x, y, z), R_D scales with k^-3/2; R_F is symmetric
  const double rf = carlson_rf(0.2, 3.0, 40.0);
  EXPECT_NEAR(carlson_rf(0.8, 12.0, 160.0), rf / 2.0, 1e-15 * rf);
  EXPECT_NEAR(carlson_rf(40.0, 0.2, 3.0), rf, 1e-15 * rf);
  const double rd = carlson_rd(0.2, 3.0, 40.0);
  EXPECT_NEAR(carlson_rd(0.8, 12.0, 160.0), rd / 8.0, 1e-15 * rd);
  EXPECT_NEAR(carlson_rd(3.0, 0.2, 40.0), rd, 1e-15 * rd);
}

TEST(CarlsonTest, AgreesWithTheDefiningIntegral) {
  // t = (u / (1 - u))^2 maps [0, 1) to [0, inf) with dt = 2u / (1 - u)^3 du; the
  // integrands then stay bounded at both ends (t^-3/2 dt -> 2 du / u^2 as u -> 1)
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> logm(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double x = std::pow(10.0, logm(rng)), y = std::pow(10.0, logm(rng)), z = std::pow(10.0, logm(rng));
    auto jac = [](double u, double* t) {
      const double r = u / (1.0 - u);
      *t = r * r;
      return 2.0 * u / ((1.0 - u) * (1.0 - u) * (1.0 - u));
    };
    auto rf_integrand = [&](double u) {
      double t;
      const double dt = jac(u, &t);
      return 0.5 * dt / std::sqrt((t + x) * (t + y) * (t + z));
    };
    auto rd_integrand = [&](double u) {
      double t;
      const double dt = jac(u, &t);
      return 1.5 * dt / ((t + z) * std::sqrt((t + x) * (t + y) * (t + z)));
    };
    // the integrands are smooth but can be sharply peaked near u = 0 for small arguments:
    // adaptive GK15 to 1e-12 is accurate to ~1e-11 relative here
    const double rf_q = integrate_gk15(rf_integrand, 0.0, 1.0, 1e-13).value;
    const double rd_q = integrate_gk15(rd_integrand, 0.0, 1.0, 1e-13).value;
    EXPECT_NEAR(carlson_rf(x, y, z), rf_q, 1e-11 * rf_q) << x << " " << y << " " << z;
    EXPECT_NEAR(carlson_rd(x, y, z), rd_q, 1e-11 * rd_q) << x << " " << y << " " << z;
  }
}

TEST(CarlsonTest, RejectsInvalidArguments) {
  EXPECT_THROW(carlson_rf(-1.0, 1.0, 1.0), std::domain_error);
  EXPECT_THROW(carlson_rf(0.0, 0.0, 1.0), std::domain_error);
  EXPECT_THROW(carlson_rf(std::nan(""), 1.0, 1.0), std::domain_error);
  EXPECT_THROW(carlson_rd(1.0, 1.0, 0.0), std::domain_error);
  EXPECT_THROW(carlson_rd(0.0, 0.0, 1.0), std::domain_error);
}

}  // namespace
}  // namespace mrms
