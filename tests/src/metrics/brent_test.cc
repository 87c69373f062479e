// Tests src/metrics/brent.h against functions with known minima and roots.

#include "src/metrics/brent.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mrms {
namespace {

TEST(BrentTest, MinimiseFindsAnalyticMinima) {
  // smooth: cos has its minimum at pi; parabolic steps reach it to ~sqrt(eps) in x,
  // i.e. f to ~eps (the error in f is quadratic in the error in x)
  BrentMinimum m = brent_minimise([](double x) { return std::cos(x); }, 2.0, 4.5, 3.0, 1e-12);
  EXPECT_NEAR(m.x, M_PI, 1e-7);
  EXPECT_NEAR(m.f, -1.0, 1e-14);
  EXPECT_LT(m.evaluations, 30);
  // a kink (|x - 0.3| + 0.1 x): golden-section steps still converge to the tolerance
  m = brent_minimise([](double x) { return std::abs(x - 0.3) + 0.1 * x; }, -1.0, 2.0, 1.5, 1e-12);
  EXPECT_NEAR(m.x, 0.3, 1e-7);
  // monotone: converges to within the tolerance of the lower end, never evaluating it
  bool touched_end = false;
  m = brent_minimise([&](double x) { touched_end |= x <= 1.0; return x; }, 1.0, 2.0, 1.5, 1e-10);
  EXPECT_FALSE(touched_end);
  EXPECT_NEAR(m.x, 1.0, 1e-7);
}

TEST(BrentTest, RootBracketKeepsTheSignsOfTheEnds) {
  const auto f = [](double x) { return x * x * x - 2.0; };
  const BrentRoot r = brent_root(f, 0.0, 3.0, f(0.0), f(3.0), 1e-15);
  const double root = std::cbrt(2.0);
  EXPECT_LE(r.f_a, 0.0);
  EXPECT_GE(r.f_b, 0.0);
  EXPECT_LE(r.x_a, root + 1e-15);
  EXPECT_GE(r.x_b, root - 1e-15);
  EXPECT_LT(std::abs(r.x_b - r.x_a), 1e-14);
  // decreasing function: the a side is the positive one
  const auto g = [](double x) { return std::sqrt(std::max(0.0, 1.0 - x)) - 0.5; };  // sqrt shape, root 0.75
  const BrentRoot s = brent_root(g, 0.0, 1.0, g(0.0), g(1.0), 1e-15);
  EXPECT_GE(s.f_a, 0.0);
  EXPECT_LE(s.f_b, 0.0);
  EXPECT_NEAR(s.x_a, 0.75, 1e-14);
  EXPECT_NEAR(s.x_b, 0.75, 1e-14);
}

}  // namespace
}  // namespace mrms
