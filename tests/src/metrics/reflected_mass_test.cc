#include "src/metrics/reflected_mass.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <random>

namespace mrms {
namespace {

// Principal masses log-uniform in [1e-3, 1e3] kg, fixed seed.
Eigen::Vector3d random_masses(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> e(-3.0, 3.0);
  return {std::pow(10.0, e(rng)), std::pow(10.0, e(rng)), std::pow(10.0, e(rng))};
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

// Lambda_v_inv with the given principal masses along the axes of R
Eigen::Matrix3d lambda_inv_from(const Eigen::Vector3d& m, const Eigen::Matrix3d& R) {
  return R * m.cwiseInverse().asDiagonal() * R.transpose();
}

TEST(ReflectedMassTest, ClosedFormMatchesQuadratureOfEq12) {
  std::mt19937_64 rng(1);
  double worst = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Vector3d m = random_masses(rng);
    const double cf = mrm_closed_form(m[0], m[1], m[2]);
    const double quad = mrm_quadrature(m[0], m[1], m[2], 1e-14);
    worst = std::max(worst, std::abs(cf - quad) / quad);
    // the quadrature is asked for 1e-14; its summation round-off over at most a few
    // thousand panels stays below 1e-13 relative
    EXPECT_NEAR(cf, quad, 1e-13 * quad) << m.transpose();
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_relative_difference", buf);
}

TEST(ReflectedMassTest, IsotropicAndNearlyDegenerateCases) {
  for (double m : {1e-3, 1.0, 42.0, 1e3}) EXPECT_NEAR(mrm_closed_form(m, m, m), m, 1e-15 * m);
  // two equal masses and a third 1e6 times larger or smaller (ellipsoid of revolution)
  for (const Eigen::Vector3d& m : {Eigen::Vector3d(1e-3, 1e-3, 1e3), Eigen::Vector3d(1e-3, 1e3, 1e3),
                                  Eigen::Vector3d(1.0, 1.0 + 1e-9, 1.0 - 1e-9)}) {
    const double cf = mrm_closed_form(m[0], m[1], m[2]);
    EXPECT_NEAR(cf, mrm_quadrature(m[0], m[1], m[2], 1e-14), 1e-13 * cf) << m.transpose();
  }
}

TEST(ReflectedMassTest, ClosedFormMatchesSeededMonteCarlo) {
  // uniform directions on the sphere (normalised Gaussians); mean of 1/(u^T A u).
  // The MC standard error is estimated from the sample; 5 sigma bounds a false failure
  // rate of ~6e-7 per case.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 8; ++trial) {
    const Eigen::Vector3d m = random_masses(rng);
    const Eigen::Vector3d mu = m.cwiseInverse();
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d u(g(rng), g(rng), g(rng));
      u.normalize();
      const double mu_u = 1.0 / (mu.dot(u.cwiseProduct(u)));
      sum += mu_u;
      sum2 += mu_u * mu_u;
    }
    const double mean = sum / n;
    const double se = std::sqrt((sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mrm_closed_form(m[0], m[1], m[2]), mean, 5.0 * se) << m.transpose();
  }
}

TEST(ReflectedMassTest, InvariantUnderRotationOfLambda) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d m = random_masses(rng);
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Matrix3d A = lambda_inv_from(m, Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d A_rot = lambda_inv_from(m, R);
    const PrincipalMasses p = principal_masses(A), p_rot = principal_masses(A_rot);
    Eigen::Vector3d sorted = m;
    std::sort(sorted.data(), sorted.data() + 3);
    // principal masses from a rotated matrix: eigenvalues of a matrix with condition up
    // to 1e6 are recovered to ~1e-16 * cond relative
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(p.masses_kg[i], sorted[i], 1e-9 * sorted[i]);
      EXPECT_NEAR(p_rot.masses_kg[i], sorted[i], 1e-9 * sorted[i]);
    }
    // reflected mass along u in one frame equals that along R u in the rotated one
    std::normal_distribution<double> g;
    const Eigen::Vector3d u(g(rng), g(rng), g(rng));
    const double m_u = reflected_mass(A, u);
    EXPECT_NEAR(reflected_mass(A_rot, R * u), m_u, 1e-12 * m_u);
    // along a principal axis the reflected mass is that principal mass
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(reflected_mass(A_rot, p_rot.axes.col(i)), p_rot.masses_kg[i], 1e-8 * p_rot.masses_kg[i]);
    }
  }
}

TEST(ReflectedMassTest, ReflectedMassIsBoundedByPrincipalMasses) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  const Eigen::Vector3d m(0.7, 2.0, 9.0);
  const Eigen::Matrix3d A = lambda_inv_from(m, random_rotation(rng));
  for (int i = 0; i < 1000; ++i) {
    const double m_u = reflected_mass(A, Eigen::Vector3d(g(rng), g(rng), g(rng)));
    EXPECT_GE(m_u, 0.7 * (1 - 1e-12));
    EXPECT_LE(m_u, 9.0 * (1 + 1e-12));
  }
}

TEST(ReflectedMassTest, GradientOfClosedFormMatchesCentralDifferences) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d m = random_masses(rng);
    const Eigen::Vector3d grad = mrm_closed_form_gradient(m);
    for (int i = 0; i < 3; ++i) {
      // step h = 1e-5 m_i: truncation ~h^2 |f'''| ~ 1e-10 relative, round-off ~1e-16/1e-5
      const double h = 1e-5 * m[i];
      Eigen::Vector3d mp = m, mm = m;
      mp[i] += h;
      mm[i] -= h;
      const double fd = (mrm_closed_form(mp[0], mp[1], mp[2]) - mrm_closed_form(mm[0], mm[1], mm[2])) / (2 * h);
      EXPECT_NEAR(grad[i], fd, 1e-7 * std::abs(fd) + 1e-12) << m.transpose() << " i=" << i;
    }
  }
}

TEST(ReflectedMassTest, LambdaFromMassMatrixAndJacobian) {
  // M = diag(2, 3, 5), J_v = I: Lambda_v_inv = M^-1
  Eigen::MatrixXd M = Eigen::Vector3d(2, 3, 5).asDiagonal();
  const Matrix3Xd J = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d A = lambda_v_inv(M, J);
  EXPECT_TRUE(A.isApprox(Eigen::Vector3d(0.5, 1.0 / 3.0, 0.2).asDiagonal().toDenseMatrix(), 1e-15));
  EXPECT_NEAR(gim(A), std::sqrt(30.0), 1e-14);
  EXPECT_THROW(lambda_v_inv(Eigen::MatrixXd::Identity(4, 4), J), std::invalid_argument);
  EXPECT_THROW(lambda_v_inv(-Eigen::MatrixXd::Identity(3, 3), J), std::invalid_argument);
}

TEST(ReflectedMassTest, SingularAndNearSingularStatus) {
  // a direction the point cannot move in: zero eigenvalue of Lambda_v_inv
  Eigen::Matrix3d A = Eigen::Vector3d(1.0, 0.5, 0.0).asDiagonal();
  PrincipalMasses p = principal_masses(A);
  EXPECT_EQ(p.status, MetricsStatus::kSingular);
  EXPECT_TRUE(std::isinf(p.masses_kg[2]));
  EXPECT_TRUE(std::isinf(gim(A)));
  EXPECT_TRUE(std::isinf(reflected_mass(A, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(reflected_mass(A, Eigen::Vector3d::UnitX()), 1.0, 1e-15);
  A = Eigen::Vector3d(1.0, 0.5, 1e-8).asDiagonal();
  p = principal_masses(A);
  EXPECT_EQ(p.status, MetricsStatus::kNearSingular);
  EXPECT_NEAR(p.masses_kg[2], 1e8, 1e-3);
  A = Eigen::Vector3d(1.0, 0.5, 0.25).asDiagonal();
  EXPECT_EQ(principal_masses(A).status, MetricsStatus::kOk);
  EXPECT_THROW(mrm_closed_form(1.0, 0.0, 1.0), std::domain_error);
  EXPECT_THROW(reflected_mass(A, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(ReflectedMassTest, ManipulabilityOfAKnownJacobian) {
  // J_v = diag(1, 2, 3), J_w = I (n = 3): det(J J^T) = det([Jv Jv^T, Jv; Jv, I])
  //   = det(I) det(Jv Jv^T - Jv Jv^T) = 0 -> a rank-3 6 x 3 Jacobian has zero
  // manipulability; with n = 6 and J = I_6 it is 1.
  Matrix3Xd Jv = Eigen::Vector3d(1, 2, 3).asDiagonal().toDenseMatrix();
  Matrix3Xd Jw = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(manipulability(Jv, Jw), 0.0, 1e-12);
  Matrix3Xd Jv6 = Matrix3Xd::Zero(3, 6), Jw6 = Matrix3Xd::Zero(3, 6);
  Jv6.leftCols(3) = Eigen::Vector3d(1, 2, 3).asDiagonal();
  Jw6.rightCols(3) = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(manipulability(Jv6, Jw6), 6.0, 1e-12);
  // eq. (15): Jv Jv^T - Jv Jw^T = diag(1, 4, 9) - 0
  EXPECT_NEAR(coupled_manipulability(Jv6, Jw6), 6.0, 1e-12);
}

TEST(ReflectedMassTest, ManipulabilityMatchesDeterminantOfJJt) {
  // the Schur/LDL route against Eigen's LU determinant of the full 6 x 6 J J^T, for random
  // 7-dof Jacobians, and rank-deficient ones (a zero column space direction) giving ~0
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 200; ++trial) {
    Matrix3Xd Jv(3, 7), Jw(3, 7);
    for (int j = 0; j < 7; ++j) {
      Jv.col(j) = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.5;
      Jw.col(j) = Eigen::Vector3d(g(rng), g(rng), g(rng));
    }
    Eigen::Matrix<double, 6, 7> J;
    J << Jv, Jw;
    const double ref = std::sqrt((J * J.transpose()).eval().fullPivLu().determinant());
    EXPECT_NEAR(manipulability(Jv, Jw), ref, 1e-12 * ref) << "trial " << trial;
    const Eigen::Matrix3d A = Jv * Jv.transpose() - Jv * Jw.transpose();
    const double det = A.fullPivLu().determinant();
    EXPECT_NEAR(coupled_manipulability(Jv, Jw), std::copysign(std::sqrt(std::abs(det)), det), 1e-12 * std::sqrt(std::abs(det)));
    // J_v confined to a plane: translational singularity, det(J_v J_v^T) = 0
    Matrix3Xd Jv_flat = Jv;
    Jv_flat.row(2).setZero();
    EXPECT_EQ(manipulability(Jv_flat, Jw), 0.0);
    // J of rank 5: every column projected onto the hyperplane normal to a random n
    Eigen::Matrix<double, 6, 7> J5 = J;
    Eigen::Matrix<double, 6, 1> n;
    for (int i = 0; i < 6; ++i) n[i] = g(rng);
    n.normalize();
    J5 -= n * (n.transpose() * J5);
    EXPECT_LT(manipulability(J5.topRows(3), J5.bottomRows(3)), 1e-6 * ref) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mrms
