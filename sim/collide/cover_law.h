#pragma once
// The collision cover's contact law in physical units (N, m, s). Pure physics: no MuJoCo.
//
// Default law ("hertz_layer"): a rigid sphere of radius R indents an elastic, nearly
// incompressible cover layer of thickness t bonded to the rigid collision plate.
//
//   F_el(delta) = s_E (16/9) E sqrt(R) delta^1.5 P(chi),   chi = sqrt(R delta) / t
//   P(chi) = 1 + 1.133 chi + 1.283 chi^2 + 0.769 chi^3 + 0.0975 chi^4
//
// (16/9) E = (4/3) E / (1 - nu^2) at nu = 0.5 is Hertz; P is the bonded-layer correction of
// Dimitriadis et al. (2002, Biophys. J. 82:2798, eq. 10, nu = 0.5), valid for chi up to ~1:
// the thin layer stiffens with compression beyond Hertz. E comes from the Shore A hardness
// (shore_a_to_modulus_Pa). Damping is Hunt-Crossley (1975) with a material constant:
//
//   F(delta, delta_dot) = max(0, F_el(delta) (1 + alpha delta_dot))
//
// alpha [s/m] does not depend on the impact speed or on the striking mass (unlike the
// Lankarani-Nikravesh form, whose lambda scales with 1/v_in), so the force is a function
// of the cover's state alone: the same cover gives the same law whatever strikes it.
// "linear" (F = k delta (1 + alpha delta_dot)) and "power" (F = k delta^n (...)) are kept
// for tests and sensitivity studies.

#include <string>

namespace mrms::collide {

enum class HardnessRelation { kGent, kQi, kRuess };
enum class CoverLawKind { kHertzLayer, kPower, kLinear };

// Young's modulus [Pa] of a rubber of Shore A hardness shore_a (0 < S < 100):
//   Gent (1958): E[MPa] = 0.0981 (56 + 7.62336 S) / (0.137505 (254 - 2.54 S))
//   Qi et al. (2003): S = 100 erf(3.186e-4 sqrt(E[Pa])), inverted
//   Ruess / BS 903: log10 E[MPa] = 0.0235 S - 0.6403
// Throws InputError for S outside (0, 100).
double shore_a_to_modulus_Pa(double shore_a, HardnessRelation relation);

struct CoverLawParams {
  CoverLawKind kind{CoverLawKind::kHertzLayer};
  double youngs_modulus_Pa{7.05e6};  // E (hertz_layer), e.g. from 75 ShA by Gent
  double modulus_scale{1.0};         // s_E, the calibration knob (1: uncalibrated)
  double impactor_radius_m{0.0125};  // R of the rigid spherical impactor
  double thickness_m{0.010};         // t of the cover layer
  bool layer_correction{true};       // P(chi) on (true) or plain Hertz (false)
  double k_power{1.0e6};             // k [N/m^n] (power) or [N/m] (linear)
  double exponent{1.5};              // n (power)
  double damping_s_per_m{0.0};       // alpha, Hunt-Crossley [s/m]
};

class CoverLaw {
 public:
  explicit CoverLaw(const CoverLawParams& p);
  // Elastic (rate-independent) force [N] at penetration delta_m >= 0; 0 for delta_m <= 0.
  double elastic_force_N(double delta_m) const;
  // Total force [N] at penetration delta_m and penetration rate delta_dot_mps (> 0
  // compressing); never negative (no adhesion).
  double force_N(double delta_m, double delta_dot_mps) const;
  // Stored elastic energy integral_0^delta F_el [J] (Simpson, 200 panels: relative error
  // below 1e-8 for these smooth polynomials in sqrt(delta)).
  double elastic_energy_J(double delta_m) const;
  // chi = sqrt(R delta)/t, the layer-correction argument (0 unless hertz_layer).
  double layer_chi(double delta_m) const;
  const CoverLawParams& params() const { return p_; }

 private:
  CoverLawParams p_;
  double k_hertz_;  // s_E (16/9) E sqrt(R) [N/m^1.5]
};

// The linearisation used for eq. (16): the energy-equivalent linear stiffness of the
// undamped cover at the operating point (reduced mass mu_kg, closing speed v_mps). The
// elastic peak penetration delta* solves elastic_energy_J(delta*) = mu v^2 / 2; the linear
// spring that stores the same energy at the same peak force has K = F_el(delta*)^2 / (mu v^2).
// Eq. (16) with this K reproduces the peak force of the undamped nonlinear cover exactly,
// so the prediction's error measures the mass model (MRM / m_u vs the simulated robot,
// pendulum and controller) and the damping, not the linearisation.
struct Linearisation {
  double stiffness_N_per_m{0.0};
  double peak_penetration_m{0.0};
  double peak_force_N{0.0};
};
Linearisation linearise_energy_equivalent(const CoverLaw& law, double mu_kg, double v_mps);

}  // namespace mrms::collide
