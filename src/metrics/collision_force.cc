#include "src/metrics/collision_force.h"

#include <numbers>
#include <cmath>
#include <stdexcept>
#include <string>

#include "src/metrics/quadrature.h"

namespace mrms {
namespace {
}  // namespace

double reduced_mass_kg(double m_robot_kg, double m_struck_kg) {
  if (!(m_robot_kg > 0.0) || !(m_struck_kg > 0.0)) {
    throw std::invalid_argument("reduced_mass_kg: masses must be > 0, got " + std::to_string(m_robot_kg) +
                                " and " + std::to_string(m_struck_kg));
  }
  if (std::isinf(m_robot_kg)) return m_struck_kg;
  if (std::isinf(m_struck_kg)) return m_robot_kg;
  return m_robot_kg * m_struck_kg / (m_robot_kg + m_struck_kg);
}

double collision_force_N(double m_robot_kg, double m_struck_kg, double k_N_per_m, double v_mps) {
  if (!(k_N_per_m >= 0.0) || !std::isfinite(k_N_per_m) || !(v_mps >= 0.0) || !std::isfinite(v_mps)) {
    throw std::invalid_argument("collision_force_N: stiffness and speed must be finite and >= 0, got k = " +
                                std::to_string(k_N_per_m) + " N/m, v = " + std::to_string(v_mps) + " m/s");
  }
  return std::sqrt(reduced_mass_kg(m_robot_kg, m_struck_kg) * k_N_per_m) * v_mps;
}

double mean_collision_force_N(const Eigen::Vector3d& m, double m_struck_kg, double k_N_per_m, double v_mps,
                              double rel_tol) {
  for (int i = 0; i < 3; ++i) {
    if (!(m[i] > 0.0)) throw std::invalid_argument("mean_collision_force_N: principal masses must be > 0");
  }
  // work with the eigenvalues mu_i = 1/m_i of Lambda_v_inv; m_u = 1 / sum mu_i u_i^2. The
  // integrand depends on u_i^2 only, so one octant carries the mean (as in eq. 12).
  const Eigen::Vector3d mu = m.cwiseInverse();
  const double c = std::sqrt(k_N_per_m) * v_mps;
  auto force_at = [&](double lambda, double gamma) {
    const double cl = std::cos(lambda), sl = std::sin(lambda);
    const double cg = std::cos(gamma), sg = std::sin(gamma);
    const double q = mu[0] * cg * cg * cl * cl + mu[1] * cg * cg * sl * sl + mu[2] * sg * sg;
    // mu_red = m_u M / (m_u + M) = M / (1 + M q), finite even where m_u is unbounded
    return c * std::sqrt(m_struck_kg / (1.0 + m_struck_kg * q));
  };
  auto inner = [&](double gamma) {
    return std::cos(gamma) *
           integrate_gk15([&](double lambda) { return force_at(lambda, gamma); }, 0.0, 0.5 * std::numbers::pi, 0.1 * rel_tol)
               .value;
  };
  return (2.0 / std::numbers::pi) * integrate_gk15(inner, 0.0, 0.5 * std::numbers::pi, rel_tol).value;
}

}  // namespace mrms
