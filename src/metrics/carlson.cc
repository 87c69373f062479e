#include "src/metrics/carlson.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrms {
namespace {

// Duplication stops once 4^-n * Q < |A_n|, with Q = (3 r)^(-1/6) max|A0 - x_i| for R_F and
// (r/4)^(-1/6) max|A0 - x_i| for R_D (Carlson 1995, eqs. 2.2 and 2.3): the truncated
// series below then has relative error < r. r = 1e-16 is the unit round-off of double.
constexpr double kRoundoff = 1e-16;

}  // namespace

double carlson_rf(double x, double y, double z) {
  if (!(x >= 0.0 && y >= 0.0 && z >= 0.0) || (x == 0.0) + (y == 0.0) + (z == 0.0) > 1 ||
      !std::isfinite(x + y + z)) {
    throw std::domain_error("carlson_rf: arguments must be finite, >= 0, with at most one zero");
  }
  const double a0 = (x + y + z) / 3.0;
  const double q = std::pow(3.0 * kRoundoff, -1.0 / 6.0) *
                   std::max({std::abs(a0 - x), std::abs(a0 - y), std::abs(a0 - z)});
  double a = a0, xn = x, yn = y, zn = z, scale = 1.0;  // scale = 4^-n
  while (scale * q >= std::abs(a)) {
    const double sx = std::sqrt(xn), sy = std::sqrt(yn), sz = std::sqrt(zn);
    const double lambda = sx * sy + sx * sz + sy * sz;
    xn = 0.25 * (xn + lambda);
    yn = 0.25 * (yn + lambda);
    zn = 0.25 * (zn + lambda);
    a = 0.25 * (a + lambda);
    scale *= 0.25;
  }
  const double dx = (a0 - x) * scale / a;
  const double dy = (a0 - y) * scale / a;
  const double dz = -(dx + dy);
  const double e2 = dx * dy - dz * dz;
  const double e3 = dx * dy * dz;
  // series of Carlson 1995 eq. (2.2), terms up to total degree 5 in the deviations (the
  // stopping rule above bounds the omitted degree-6 terms by r)
  return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / std::sqrt(a);
}

double carlson_rd(double x, double y, double z) {
  if (!(x >= 0.0 && y >= 0.0 && z > 0.0) || (x == 0.0 && y == 0.0) || !std::isfinite(x + y + z)) {
    throw std::domain_error("carlson_rd: need x, y >= 0 (not both zero), z > 0, all finite");
  }
  const double a0 = (x + y + 3.0 * z) / 5.0;
  const double q = std::pow(0.25 * kRoundoff, -1.0 / 6.0) *
                   std::max({std::abs(a0 - x), std::abs(a0 - y), std::abs(a0 - z)});
  double a = a0, xn = x, yn = y, zn = z, scale = 1.0, sum = 0.0;
  while (scale * q >= std::abs(a)) {
    const double sx = std::sqrt(xn), sy = std::sqrt(yn), sz = std::sqrt(zn);
    const double lambda = sx * sy + sx * sz + sy * sz;
    sum += scale / (sz * (zn + lambda));
    xn = 0.25 * (xn + lambda);
    yn = 0.25 * (yn + lambda);
    zn = 0.25 * (zn + lambda);
    a = 0.25 * (a + lambda);
    scale *= 0.25;
  }
  const double dx = (a0 - x) * scale / a;
  const double dy = (a0 - y) * scale / a;
  const double dz = -(dx + dy) / 3.0;
  const double xy = dx * dy, z2 = dz * dz;
  const double e2 = xy - 6.0 * z2;
  const double e3 = (3.0 * xy - 8.0 * z2) * dz;
  const double e4 = 3.0 * (xy - z2) * z2;
  const double e5 = xy * z2 * dz;
  // series of Carlson 1995 eq. (2.3)
  const double series = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0 - 3.0 * e4 / 22.0 -
                        9.0 * e2 * e3 / 52.0 + 3.0 * e5 / 26.0;
  return scale * series / (a * std::sqrt(a)) + 3.0 * sum;
}

}  // namespace mrms
