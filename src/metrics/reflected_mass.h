#pragma once
// Reflected mass of a robot at a point and its mean over all directions (the MRM).
//
// Notation (the MRM paper's eqs. 2-12, Kirschner, Haddadin et al.): M (n x n) joint-space inertia, J_v (3 x n) the
// translational Jacobian of the point of interest (POI), Lambda_v_inv = J_v M^-1 J_v^T
// (3 x 3, [1/kg]), reflected mass along unit u: m_u = 1 / (u^T Lambda_v_inv u) [kg].
// Principal masses m_1 <= m_2 <= m_3 are the eigenvalues of Lambda_v = Lambda_v_inv^-1.

#include <Eigen/Core>

namespace mrms {

// Expected outcome of a posture evaluation; callers must handle it.
enum class MetricsStatus {
  kOk,
  kNearSingular,  // principal-mass ratio above kNearSingularRatio: values finite but ill-conditioned
  kSingular,      // translational singularity: a principal mass is unbounded; MRM and GIM are +inf
};
const char* to_string(MetricsStatus status);

// Principal-mass ratio m_3 / m_1 above which a posture is flagged near-singular.
inline constexpr double kNearSingularRatio = 1e6;
// Ratio above which it is singular: Lambda_v_inv carries round-off of ~1e-16 * cond(M)
// relative to its largest eigenvalue, so beyond ~1e12 its smallest eigenvalue is noise.
inline constexpr double kSingularRatio = 1e12;

using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Lambda_v_inv = J_v M^-1 J_v^T for M (n x n, symmetric positive definite) and J_v (3 x n).
// Throws std::invalid_argument on mismatched sizes ("expected X, got Y") or a non-SPD M.
Eigen::Matrix3d lambda_v_inv(const Eigen::MatrixXd& M, const Matrix3Xd& J_v);

// Eigen-decomposition of Lambda_v_inv into principal masses and axes.
struct PrincipalMasses {
  Eigen::Vector3d masses_kg{Eigen::Vector3d::Zero()};  // ascending; +inf where singular
  Eigen::Matrix3d axes{Eigen::Matrix3d::Identity()};   // column i: unit axis of masses_kg[i], frame of the input
  double mass_ratio{1.0};                              // m_3 / m_1 (+inf where singular)
  MetricsStatus status{MetricsStatus::kOk};
};
PrincipalMasses principal_masses(const Eigen::Matrix3d& Lambda_v_inv);

// Reflected mass (5) along direction u (any non-zero length; normalised here) [kg].
// Throws std::invalid_argument for a zero or non-finite u. Returns +inf when u lies in the
// null space of a singular Lambda_v_inv.
double reflected_mass(const Eigen::Matrix3d& Lambda_v_inv, const Eigen::Vector3d& u);

// MRM from principal masses by the closed form sqrt(m1 m2 m3) * R_F(m1, m2, m3) [kg].
// Masses must be finite and > 0 (throws std::domain_error otherwise). Symmetric in its args.
double mrm_closed_form(double m1_kg, double m2_kg, double m3_kg);

// d MRM / d m_i of the closed form [kg/kg]; used by the posture gradient.
Eigen::Vector3d mrm_closed_form_gradient(const Eigen::Vector3d& masses_kg);

// MRM by adaptive quadrature of the paper's eq. (12) over the octant, in the paper's own
// variables (lambda, gamma) with the cos(gamma) area weight: the reference route.
// rel_tol is the requested relative accuracy (e.g. 1e-8, 1e-12).
double mrm_quadrature(double m1_kg, double m2_kg, double m3_kg, double rel_tol);

// Generalized impact measure (6): sqrt(det(Lambda_v)) [kg^(3/2)]; +inf where singular.
double gim(const Eigen::Matrix3d& Lambda_v_inv);

// Yoshikawa manipulability (14): sqrt(det(J J^T)) for the 6 x n Jacobian [J_v; J_w].
double manipulability(const Matrix3Xd& J_v, const Matrix3Xd& J_w);

// The paper's rotational/coupling variant (15): sqrt(det(J_v J_v^T - J_v J_w^T)). That
// matrix is not symmetric and its determinant can be negative; the signed root
// sign(det) * sqrt(|det|) is returned so that the sign is not lost.
double coupled_manipulability(const Matrix3Xd& J_v, const Matrix3Xd& J_w);

// Both manipulabilities from the 3x3 blocks of J J^T (vv = J_v J_v^T, vw = J_v J_w^T,
// ww = J_w J_w^T): the allocation-free form used on the posture hot path.
double manipulability_from_gram(const Eigen::Matrix3d& vv, const Eigen::Matrix3d& vw, const Eigen::Matrix3d& ww);
double coupled_manipulability_from_gram(const Eigen::Matrix3d& vv, const Eigen::Matrix3d& vw);

}  // namespace mrms
