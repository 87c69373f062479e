#include "src/metrics/reflected_mass.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <numbers>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "src/metrics/carlson.h"
#include "src/metrics/symmetric_eigen3.h"
#include "src/metrics/quadrature.h"

namespace mrms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_masses(double m1, double m2, double m3, const char* who) {
  for (double m : {m1, m2, m3}) {
    if (!(m > 0.0) || !std::isfinite(m)) {
      throw std::domain_error(std::string(who) + ": principal masses must be finite and > 0, got " +
                              std::to_string(m));
    }
  }
}

}  // namespace

const char* to_string(MetricsStatus status) {
  switch (status) {
    case MetricsStatus::kOk: return "ok";
    case MetricsStatus::kNearSingular: return "near_singular";
    case MetricsStatus::kSingular: return "singular";
  }
  return "unknown";
}

Eigen::Matrix3d lambda_v_inv(const Eigen::MatrixXd& M, const Matrix3Xd& J_v) {
  if (M.rows() != M.cols() || M.rows() != J_v.cols()) {
    throw std::invalid_argument("lambda_v_inv: expected M of size n x n and J_v of size 3 x n, got M " +
                                std::to_string(M.rows()) + " x " + std::to_string(M.cols()) +
                                " and J_v 3 x " + std::to_string(J_v.cols()));
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("lambda_v_inv: M is not symmetric positive definite");
  }
  // J_v M^-1 J_v^T = (L^-1 J_v^T)^T (L^-1 J_v^T) is symmetric by construction
  const Eigen::MatrixXd X = llt.matrixL().solve(J_v.transpose());
  return X.transpose() * X;
}

PrincipalMasses principal_masses(const Eigen::Matrix3d& Lambda_v_inv) {
  Eigen::Vector3d mu;  // eigenvalues of Lambda_v_inv [1/kg]
  Eigen::Matrix3d V;
  symmetric_eigen_3x3(Lambda_v_inv, &mu, &V);
  // order by descending eigenvalue = ascending principal mass (three compare-exchanges)
  std::array<int, 3> idx = {0, 1, 2};
  auto order = [&](int a, int b) {
    if (mu[idx[b]] > mu[idx[a]]) std::swap(idx[a], idx[b]);
  };
  order(0, 1);
  order(1, 2);
  order(0, 1);
  PrincipalMasses out;
  const double mu_max = mu[idx[0]], mu_min = mu[idx[2]];
  for (int i = 0; i < 3; ++i) out.axes.col(i) = V.col(idx[i]);
  if (!(mu_max > 0.0) || !std::isfinite(mu_max)) {
    out.masses_kg.setConstant(kInf);
    out.mass_ratio = kInf;
    out.status = MetricsStatus::kSingular;
    return out;
  }
  for (int i = 0; i < 3; ++i) {
    const double m = mu[idx[i]];
    out.masses_kg[i] = (m > 0.0 && mu_max / m <= kSingularRatio) ? 1.0 / m : kInf;
  }
  out.mass_ratio = mu_min > 0.0 ? mu_max / mu_min : kInf;
  out.status = out.mass_ratio > kSingularRatio     ? MetricsStatus::kSingular
               : out.mass_ratio > kNearSingularRatio ? MetricsStatus::kNearSingular
                                                     : MetricsStatus::kOk;
  return out;
}

double reflected_mass(const Eigen::Matrix3d& Lambda_v_inv, const Eigen::Vector3d& u) {
  const double norm = u.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("reflected_mass: direction must be finite and non-zero");
  }
  const Eigen::Vector3d n = u / norm;
  const double q = n.dot(Lambda_v_inv * n);
  return q > 0.0 ? 1.0 / q : kInf;
}

// The masses divided by a power of two near the largest (exact: only the exponent
// changes), so that m1 m2 m3 and the sums inside R_F neither overflow (masses of 1e300)
// nor underflow (1e-300). The largest scaled mass lies in [1, 4).
namespace {
Eigen::Vector3d scaled_masses(double m1, double m2, double m3, int* even_exponent, const char* who) {
  const double big = std::max({m1, m2, m3});
  *even_exponent = 2 * static_cast<int>(std::floor(std::ilogb(big) / 2.0));
  const Eigen::Vector3d a(std::ldexp(m1, -*even_exponent), std::ldexp(m2, -*even_exponent),
                          std::ldexp(m3, -*even_exponent));
  // a ratio beyond the double range (1e300 kg and 1e-300 kg) leaves a scaled mass without
  // its digits or at 0, where R_F diverges: refused rather than answered wrong
  if (a.minCoeff() < std::numeric_limits<double>::min()) {
    throw std::domain_error(std::string(who) + ": principal masses differing by more than a factor of 1e307 (got " +
                            std::to_string(std::min({m1, m2, m3})) + " and " + std::to_string(big) +
                            "): beyond the double range of the closed form");
  }
  return a;
}

// Masses whose product and R_F's sums stay far inside the double range: evaluated as they
// are (so every result of a robot's masses is the same to the last bit as before scaling)
bool plain_range(double m1, double m2, double m3) {
  for (const double m : {m1, m2, m3})
    if (!(m >= 1e-90 && m <= 1e90)) return false;
  return true;
}
}  // namespace

// (reflected_mass.h) Evaluated on the masses scaled by a power of two: exact over the whole
// double range (1e300 kg three times gives 1e300 kg, 1e-300 kg gives 1e-300 kg); masses
// whose ratio exceeds 1e307 are refused with std::domain_error.
double mrm_closed_form(double m1, double m2, double m3) {
  check_masses(m1, m2, m3, "mrm_closed_form");
  if (plain_range(m1, m2, m3)) return std::sqrt(m1 * m2 * m3) * carlson_rf(m1, m2, m3);
  // MRM is homogeneous of degree 1 in the masses: MRM(m) = 2^e MRM(m / 2^e)
  int e = 0;
  const Eigen::Vector3d a = scaled_masses(m1, m2, m3, &e, "mrm_closed_form");
  // each root taken alone: the product of three scaled masses may underflow (ratios above 1e150)
  return std::ldexp(std::sqrt(a[0]) * std::sqrt(a[1]) * std::sqrt(a[2]) * carlson_rf(a[0], a[1], a[2]), e);
}

Eigen::Vector3d mrm_closed_form_gradient(const Eigen::Vector3d& m_in) {
  check_masses(m_in[0], m_in[1], m_in[2], "mrm_closed_form_gradient");
  // the gradient is homogeneous of degree 0: that of the scaled masses
  int e = 0;
  const Eigen::Vector3d m = plain_range(m_in[0], m_in[1], m_in[2])
                                ? m_in
                                : scaled_masses(m_in[0], m_in[1], m_in[2], &e, "mrm_closed_form_gradient");
  // MRM = sqrt(m1 m2 m3) R_F(m1, m2, m3) and dR_F/dz = -R_D(x, y, z) / 6
  const double root = std::sqrt(m[0] * m[1] * m[2]);
  const double mrm = root * carlson_rf(m[0], m[1], m[2]);
  Eigen::Vector3d g;
  g[0] = 0.5 * mrm / m[0] - root * carlson_rd(m[1], m[2], m[0]) / 6.0;
  g[1] = 0.5 * mrm / m[1] - root * carlson_rd(m[0], m[2], m[1]) / 6.0;
  g[2] = 0.5 * mrm / m[2] - root * carlson_rd(m[0], m[1], m[2]) / 6.0;
  return g;
}

double mrm_quadrature(double m1, double m2, double m3, double rel_tol) {
  check_masses(m1, m2, m3, "mrm_quadrature");
  // eq. (12): a^2, b^2, c^2 are the principal masses
  const double a2 = m1, b2 = m2, c2 = m3;
  const double abc2 = a2 * b2 * c2;
  auto r2 = [&](double lambda, double gamma) {
    const double cl = std::cos(lambda), sl = std::sin(lambda);
    const double cg = std::cos(gamma), sg = std::sin(gamma);
    return abc2 / (c2 * (b2 * cl * cl + a2 * sl * sl) * cg * cg + a2 * b2 * sg * sg);
  };
  // inner tolerance tighter than the outer one so that inner errors do not dominate
  const double inner_tol = 0.1 * rel_tol;
  auto inner = [&](double gamma) {
    const double cg = std::cos(gamma);
    return cg * integrate_gk15([&](double lambda) { return r2(lambda, gamma); }, 0.0, 0.5 * std::numbers::pi, inner_tol)
                    .value;
  };
  return (2.0 / std::numbers::pi) * integrate_gk15(inner, 0.0, 0.5 * std::numbers::pi, rel_tol).value;
}

double gim(const Eigen::Matrix3d& Lambda_v_inv) {
  const double det = Lambda_v_inv.determinant();
  return det > 0.0 ? 1.0 / std::sqrt(det) : kInf;
}

namespace {

// A = L D L^T of a symmetric 3x3 matrix (L unit lower triangular), written out without
// square roots (Eigen's LLT of a fixed 3x3 goes through its general triangular-solve path:
// ~6x the instructions). Returns false when A is not positive definite.
struct Ldl3 {
  double d0, d1, d2, r0, r1, r2;  // pivots and their reciprocals
  double l10, l20, l21;
};
bool ldl3(const Eigen::Matrix3d& A, Ldl3* f) {
  f->d0 = A(0, 0);
  if (!(f->d0 > 0.0)) return false;
  f->r0 = 1.0 / f->d0;
  f->l10 = A(1, 0) * f->r0;
  f->l20 = A(2, 0) * f->r0;
  f->d1 = A(1, 1) - f->l10 * A(1, 0);
  if (!(f->d1 > 0.0)) return false;
  f->r1 = 1.0 / f->d1;
  f->l21 = (A(2, 1) - f->l20 * A(1, 0)) * f->r1;
  f->d2 = A(2, 2) - f->l20 * A(2, 0) - f->l21 * f->l21 * f->d1;
  if (!(f->d2 > 0.0)) return false;
  f->r2 = 1.0 / f->d2;
  return true;
}

}  // namespace

double manipulability_from_gram(const Eigen::Matrix3d& vv, const Eigen::Matrix3d& vw, const Eigen::Matrix3d& ww) {
  // det [vv vw; vw^T ww] = det(vv) det(ww - vw^T vv^-1 vw) (Schur complement), both factors
  // as products of LDL^T pivots; J J^T is positive semi-definite, so a failed factorisation
  // means a zero determinant
  Ldl3 a;
  if (!ldl3(vv, &a)) return 0.0;
  // vw^T vv^-1 vw = Y^T D^-1 Y with Y = L^-1 vw (unit forward substitution)
  Eigen::Matrix3d Y;
  for (int j = 0; j < 3; ++j) {
    Y(0, j) = vw(0, j);
    Y(1, j) = vw(1, j) - a.l10 * Y(0, j);
    Y(2, j) = vw(2, j) - a.l20 * Y(0, j) - a.l21 * Y(1, j);
  }
  const Eigen::Vector3d r(a.r0, a.r1, a.r2);
  Eigen::Matrix3d S;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) S(i, j) = S(j, i) = ww(i, j) - (Y.col(i).cwiseProduct(r)).dot(Y.col(j));
  }
  Ldl3 b;
  if (!ldl3(S, &b)) return 0.0;
  return std::sqrt((a.d0 * a.d1 * a.d2) * (b.d0 * b.d1 * b.d2));
}

double coupled_manipulability_from_gram(const Eigen::Matrix3d& vv, const Eigen::Matrix3d& vw) {
  const double det = (vv - vw).determinant();
  return std::copysign(std::sqrt(std::abs(det)), det);
}

double manipulability(const Matrix3Xd& J_v, const Matrix3Xd& J_w) {
  return manipulability_from_gram(J_v * J_v.transpose(), J_v * J_w.transpose(), J_w * J_w.transpose());
}

double coupled_manipulability(const Matrix3Xd& J_v, const Matrix3Xd& J_w) {
  return coupled_manipulability_from_gram(J_v * J_v.transpose(), J_v * J_w.transpose());
}

}  // namespace mrms
