#include "src/metrics/symmetric_eigen3.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace mrms {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Reference eigenvalues of the stored (double) matrix by cyclic Jacobi in long double,
// started from the matrix itself and run to convergence: an independent route with 11
// more bits than the code under test.
std::array<long double, 3> reference_eigenvalues(const Eigen::Matrix3d& A) {
  long double a[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = A(i, j);
  }
  for (int sweep = 0; sweep < 60; ++sweep) {
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0L) continue;
        const long double theta = (a[q][q] - a[p][p]) / (2.0L * a[p][q]);
        const long double t = (theta >= 0 ? 1.0L : -1.0L) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0L));
        const long double c = 1.0L / std::sqrt(t * t + 1.0L), s = t * c;
        for (int k = 0; k < 3; ++k) {  // columns p, q
          const long double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // rows p, q
          const long double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
    }
  }
  std::array<long double, 3> ev = {a[0][0], a[1][1], a[2][2]};
  std::sort(ev.begin(), ev.end());
  return ev;
}

// Checks A = V diag(ev) V^T: eigenvalues to 8 eps * (|lambda|_max / |lambda_i|) relative
// (what the data allow: the stored A carries eps * |A| of round-off), V orthonormal and the
// residual A V - V diag(ev) at round-off of |A|.
void expect_accurate(const Eigen::Matrix3d& A, const char* what) {
  Eigen::Vector3d ev;
  Eigen::Matrix3d V;
  symmetric_eigen_3x3(A, &ev, &V);
  Eigen::Vector3d sorted = ev;
  std::sort(sorted.data(), sorted.data() + 3);
  const auto ref = reference_eigenvalues(A);
  const double max_abs = std::max(std::abs(static_cast<double>(ref[0])), std::abs(static_cast<double>(ref[2])));
  for (int i = 0; i < 3; ++i) {
    const double r = static_cast<double>(ref[i]);
    EXPECT_LE(std::abs(sorted[i] - r), 8.0 * kEps * max_abs + 1e-300) << what << " eigenvalue " << i << " = " << r;
  }
  EXPECT_LT((V.transpose() * V - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 8.0 * kEps) << what;
  EXPECT_LT((A * V - V * ev.asDiagonal()).cwiseAbs().maxCoeff(), 8.0 * kEps * max_abs) << what;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

TEST(SymmetricEigen3Test, IllConditionedMatricesKeepTheirSmallEigenvalues) {
  // condition up to 1e12: the small eigenvalues are where a closed-form (trigonometric)
  // solver loses digits; the bound above scales with the condition, so it is the
  // data-limited accuracy, not a fixed tolerance
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> e(-6.0, 6.0);
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector3d d(std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng)));
    const Eigen::Matrix3d R = random_rotation(rng);
    expect_accurate(R * d.asDiagonal() * R.transpose(), "random");
  }
}

TEST(SymmetricEigen3Test, RepeatedAndNearlyRepeatedEigenvalues) {
  std::mt19937_64 rng(12);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 5), Eigen::Vector3d(2, 5, 5),
                                  Eigen::Vector3d(1, 1 + 1e-9, 1 - 1e-9), Eigen::Vector3d(1e-3, 1e-3, 1e3),
                                  Eigen::Vector3d(0.7034, 0.7071, 0.0085),  // Panda link 1 moments
                                  Eigen::Vector3d(0, 1, 2), Eigen::Vector3d(-1, 0.5, 3)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Matrix3d R = random_rotation(rng);
      expect_accurate(R * d.asDiagonal() * R.transpose(), "repeated");
    }
    expect_accurate(Eigen::Matrix3d(d.asDiagonal()), "diagonal");
  }
}

TEST(SymmetricEigen3Test, AxesOfNearlyEqualMomentsAreExact) {
  // the case that moved M(q) when MuJoCo decomposed the Panda's link-1 inertia itself:
  // nearly equal moments, axes that must still diagonalise the tensor to round-off
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d I = R * Eigen::Vector3d(0.70343, 0.70714, 0.00852).asDiagonal() * R.transpose();
  Eigen::Vector3d ev;
  Eigen::Matrix3d V;
  symmetric_eigen_3x3(I, &ev, &V);
  const Eigen::Matrix3d B = V.transpose() * I * V;
  EXPECT_LT((B - Eigen::Matrix3d(B.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 4.0 * kEps);
}

}  // namespace
}  // namespace mrms
