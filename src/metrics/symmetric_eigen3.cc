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
  // its axes are orthonormal only to ~1e-13 where eigenvalues are close (Eigen 3.4 gets two
  // of them independently), and Jacobi rotations keep whatever orthogonality they start
  // from. One Newton-Schulz step V <- V (3 I - V^T V) / 2 squares the error (1e-13 ->
  // 1e-26) without a square root or division on the dependency chain; a start further
  // off (rare) is re-orthonormalised by Gram-Schmidt instead.
  const Eigen::Matrix3d G = V->transpose() * *V - Eigen::Matrix3d::Identity();
  const double g = G.cwiseAbs().maxCoeff();
  if (g <= 2.0 * std::numeric_limits<double>::epsilon()) {
    // orthonormal to round-off already (well separated eigenvalues): nothing to do
  } else if (g <= 1e-8) {
    *V = *V * (Eigen::Matrix3d::Identity() - 0.5 * G);
  } else {
    V->col(0).normalize();
    V->col(1) -= V->col(0).dot(V->col(1)) * V->col(0);
    V->col(1).normalize();
    V->col(2) = V->col(0).cross(V->col(1));
  }
  // the six distinct entries of the symmetric iterate B = V0^T A V0
  const Eigen::Matrix3d AV = A * *V;
  double d[3], off[3];  // off: 01, 02, 12
  for (int i = 0; i < 3; ++i) d[i] = V->col(i).dot(AV.col(i));
  off[0] = 0.5 * (V->col(0).dot(AV.col(1)) + V->col(1).dot(AV.col(0)));
  off[1] = 0.5 * (V->col(0).dot(AV.col(2)) + V->col(2).dot(AV.col(0)));
  off[2] = 0.5 * (V->col(1).dot(AV.col(2)) + V->col(2).dot(AV.col(1)));
  constexpr double kEps2 = std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  constexpr double kSmallAngle2 = 1e-16;  // (apq / gap)^2 below which the rotation is linearised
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
      double t, c, s;
      if (apq * apq <= kSmallAngle2 * gap * gap) {
        // small angle (the usual case after the closed-form start): t = apq / gap has
        // relative error (apq / gap)^2 <= 1e-16 against the formula below, and c rounds
        // to 1 exactly; no square roots on the dependency chain
        t = apq / gap;
        c = 1.0;
        s = t;
      } else {
        const double theta = gap / (2.0 * apq);
        t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        c = 1.0 / std::sqrt(t * t + 1.0);
        s = t * c;
      }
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
