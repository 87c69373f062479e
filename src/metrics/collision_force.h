#pragma once
// Transient (unconstrained) collision force of the mass-spring model (paper eq. 16,
// ISO/TS 15066 Annex A): F = sqrt(mu K) v with mu = m_r m_h / (m_r + m_h).

#include <Eigen/Core>

namespace mrms {

// Reduced mass m_r m_h / (m_r + m_h) [kg]; either mass may be +inf (then it is the other).
double reduced_mass_kg(double m_robot_kg, double m_struck_kg);

// Peak force of eq. (16) [N]: robot mass m_robot_kg (e.g. the reflected mass), struck mass
// m_struck_kg, contact stiffness k_N_per_m [N/m], relative speed v_mps [m/s].
// Throws std::invalid_argument for negative or non-finite stiffness/speed or non-positive masses.
double collision_force_N(double m_robot_kg, double m_struck_kg, double k_N_per_m, double v_mps);

// Mean of eq. (16) over all directions u of the unit sphere, with m_robot = m_u from the
// principal masses (any order, each > 0; +inf allowed for a singular axis). Adaptive
// quadrature to rel_tol [N].
double mean_collision_force_N(const Eigen::Vector3d& principal_masses_kg, double m_struck_kg,
                              double k_N_per_m, double v_mps, double rel_tol = 1e-10);

// The paper's head example (Sec. IV): M_H = 4.5 kg, K_H = 1000 N/mm, v = 1 m/s. Not the
// ISO/TS 15066 values (4.4 kg, 150 N/mm), see iso15066.h.
struct PaperHeadExample {
  static constexpr double m_kg = 4.5;
  static constexpr double k_N_per_m = 1000.0e3;
  static constexpr double v_mps = 1.0;
};

}  // namespace mrms
