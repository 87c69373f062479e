#include "sim/collide/cover_law.h"

#include <cmath>

#include "src/common/errors.h"

namespace mrms::collide {

double shore_a_to_modulus_Pa(double s, HardnessRelation relation) {
  if (!(s > 0.0 && s < 100.0)) throw InputError("Shore A hardness: expected a value in (0, 100), got " + std::to_string(s));
  switch (relation) {
    case HardnessRelation::kGent:
      return 1e6 * 0.0981 * (56.0 + 7.62336 * s) / (0.137505 * (254.0 - 2.54 * s));
    case HardnessRelation::kQi: {
      // invert S = 100 erf(c sqrt(E)) by bisection on sqrt(E): erf is monotone
      const double c = 3.186e-4, target = s / 100.0;
      double lo = 0.0, hi = 10.0 / c;  // erf(10) = 1 to double precision
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (std::erf(c * mid) < target ? lo : hi) = mid;
      }
      const double r = 0.5 * (lo + hi);
      return r * r;
    }
    case HardnessRelation::kRuess:
      return 1e6 * std::pow(10.0, 0.0235 * s - 0.6403);
  }
  return 0.0;
}

CoverLaw::CoverLaw(const CoverLawParams& p) : p_(p) {
  auto positive = [](double x, const char* what) {
    if (!(x > 0.0) || !std::isfinite(x)) throw InputError(std::string(what) + ": expected a finite value > 0");
  };
  positive(p.modulus_scale, "cover modulus_scale");
  if (!(p.damping_s_per_m >= 0.0) || !std::isfinite(p.damping_s_per_m))
    throw InputError("cover damping_s_per_m: expected a finite value >= 0");
  if (p.kind == CoverLawKind::kHertzLayer) {
    positive(p.youngs_modulus_Pa, "cover Young's modulus");
    positive(p.impactor_radius_m, "impactor radius");
    positive(p.thickness_m, "cover thickness_m");
  } else {
    positive(p.k_power, "cover k");
    if (p.kind == CoverLawKind::kPower) positive(p.exponent, "cover exponent");
  }
  k_hertz_ = p.modulus_scale * (16.0 / 9.0) * p.youngs_modulus_Pa * std::sqrt(p.impactor_radius_m);
}

double CoverLaw::layer_chi(double delta_m) const {
  if (p_.kind != CoverLawKind::kHertzLayer || delta_m <= 0.0) return 0.0;
  return std::sqrt(p_.impactor_radius_m * delta_m) / p_.thickness_m;
}

double CoverLaw::elastic_force_N(double delta_m) const {
  if (delta_m <= 0.0) return 0.0;
  switch (p_.kind) {
    case CoverLawKind::kLinear:
      return p_.modulus_scale * p_.k_power * delta_m;
    case CoverLawKind::kPower:
      return p_.modulus_scale * p_.k_power * std::pow(delta_m, p_.exponent);
    case CoverLawKind::kHertzLayer: {
      double f = k_hertz_ * delta_m * std::sqrt(delta_m);
      if (p_.layer_correction) {
        const double c = layer_chi(delta_m);
        f *= 1.0 + c * (1.133 + c * (1.283 + c * (0.769 + c * 0.0975)));
      }
      return f;
    }
  }
  return 0.0;
}

double CoverLaw::force_N(double delta_m, double delta_dot_mps) const {
  if (delta_m <= 0.0) return 0.0;
  const double f = elastic_force_N(delta_m) * (1.0 + p_.damping_s_per_m * delta_dot_mps);
  return f > 0.0 ? f : 0.0;
}

double CoverLaw::elastic_energy_J(double delta_m) const {
  if (delta_m <= 0.0) return 0.0;
  // substitute delta = x^2: integrand 2 x F(x^2) is a smooth polynomial-like function of x
  constexpr int kPanels = 200;
  const double X = std::sqrt(delta_m), h = X / kPanels;
  double sum = 0.0;
  for (int i = 0; i <= kPanels; ++i) {
    const double x = i * h, w = (i == 0 || i == kPanels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * 2.0 * x * elastic_force_N(x * x);
  }
  return sum * h / 3.0;
}

Linearisation linearise_energy_equivalent(const CoverLaw& law, double mu_kg, double v_mps) {
  MRMS_CHECK(mu_kg > 0.0 && v_mps > 0.0, "linearisation needs a positive mass and speed");
  const double energy = 0.5 * mu_kg * v_mps * v_mps;
  // bracket then bisect: stored energy is strictly increasing in delta
  double lo = 0.0, hi = 1e-4;
  while (law.elastic_energy_J(hi) < energy) hi *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (law.elastic_energy_J(mid) < energy ? lo : hi) = mid;
  }
  Linearisation r;
  r.peak_penetration_m = 0.5 * (lo + hi);
  r.peak_force_N = law.elastic_force_N(r.peak_penetration_m);
  r.stiffness_N_per_m = r.peak_force_N * r.peak_force_N / (mu_kg * v_mps * v_mps);
  return r;
}

}  // namespace mrms::collide
