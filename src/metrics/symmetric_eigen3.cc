#include "src/metrics/symmetric_eigen3.h"

#include <cmath>
#include <limits>

namespace mrms {

void symmetric_eigen_3x3(const Eigen::Matrix3d& A_in, Eigen::Vector3d* eigenvalues, Eigen::Matrix3d* V) {
  Eigen::Matrix3d A = A_in;
  V->setIdentity();
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0; sweep < 16; ++sweep) {
    bool rotated = false;
    for (const auto& pq : kPairs) {
      const int p = pq[0], q = pq[1];
      const double apq = A(p, q);
      if (std::abs(apq) <= kEps * std::sqrt(std::abs(A(p, p) * A(q, q)))) {
        A(p, q) = A(q, p) = 0.0;
        continue;
      }
      rotated = true;
      const double theta = (A(q, q) - A(p, p)) / (2.0 * apq);
      const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0), sn = t * c;
      // A <- J^T A J with the rotation J in the (p, q) plane
      for (int r = 0; r < 3; ++r) {
        const double arp = A(r, p), arq = A(r, q);
        A(r, p) = c * arp - sn * arq;
        A(r, q) = sn * arp + c * arq;
      }
      for (int r = 0; r < 3; ++r) {
        const double apr = A(p, r), aqr = A(q, r);
        A(p, r) = c * apr - sn * aqr;
        A(q, r) = sn * apr + c * aqr;
      }
      A(p, q) = A(q, p) = 0.0;
      for (int r = 0; r < 3; ++r) {
        const double vrp = (*V)(r, p), vrq = (*V)(r, q);
        (*V)(r, p) = c * vrp - sn * vrq;
        (*V)(r, q) = sn * vrp + c * vrq;
      }
    }
    if (!rotated) break;
  }
  *eigenvalues = A.diagonal();
}


}  // namespace mrms
