#include "src/metrics/symmetric_eigen3.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mrms {

void symmetric_eigen_3x3(const Eigen::Matrix3d& A, Eigen::Vector3d* eigenvalues, Eigen::Matrix3d* V) {
  // start from the closed-form solver's axes: B = V0^T A V0 is then diagonal up to
  // round-off, and the Jacobi sweeps below converge in one or two sweeps
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> direct;
  direct.computeDirect(A);
  *V = direct.eigenvectors();
  const Eigen::Matrix3d B = V->transpose() * A * *V;
  // the six distinct entries of the symmetric iterate
  double d[3] = {B(0, 0), B(1, 1), B(2, 2)};
  double off[3] = {0.5 * (B(0, 1) + B(1, 0)), 0.5 * (B(0, 2) + B(2, 0)), 0.5 * (B(1, 2) + B(2, 1))};  // 01, 02, 12
  constexpr double kEps2 = std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  // pair k = (p, q) with third index r; off index of (p, r) and (q, r)
  constexpr int kP[3] = {0, 0, 1}, kQ[3] = {1, 2, 2}, kR[3] = {2, 1, 0};
  constexpr int kOffPR[3] = {1, 0, 0}, kOffQR[3] = {2, 2, 1};
  for (int sweep = 0; sweep < 16; ++sweep) {
    bool rotated = false;
    for (int k = 0; k < 3; ++k) {
      const int p = kP[k], q = kQ[k], r = kR[k];
      const double apq = off[k];
      // skip when the entry is negligible against the diagonal (relative accuracy, Demmel
      // & Veselic) or against the gap: then the rotation angle ~apq/(d_q - d_p) is below
      // eps and the rotation would change nothing representable
      const double gap = d[q] - d[p];
      if (apq * apq <= kEps2 * std::max(std::abs(d[p] * d[q]), gap * gap)) {
        off[k] = 0.0;
        continue;
      }
      rotated = true;
      const double theta = (d[q] - d[p]) / (2.0 * apq);
      const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
      d[p] -= t * apq;
      d[q] += t * apq;
      off[k] = 0.0;
      const double arp = off[kOffPR[k]], arq = off[kOffQR[k]];
      off[kOffPR[k]] = c * arp - s * arq;
      off[kOffQR[k]] = s * arp + c * arq;
      (void)r;
      for (int i = 0; i < 3; ++i) {
        const double vip = (*V)(i, p), viq = (*V)(i, q);
        (*V)(i, p) = c * vip - s * viq;
        (*V)(i, q) = s * vip + c * viq;
      }
    }
    if (!rotated) break;
  }
  *eigenvalues = Eigen::Vector3d(d[0], d[1], d[2]);
}

}  // namespace mrms
