// Tests sim/collide/cover_law.h against published numbers and closed forms.
#include "sim/collide/cover_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/common/errors.h"

namespace mrms::collide {
namespace {

TEST(CoverLawTest, PublishedRelationsAt75ShoreA) {
  // the published formulas evaluated at 75 ShA by hand, quoted to 2-3 digits:
  // tolerance = half a unit of the last quoted digit
  EXPECT_NEAR(shore_a_to_modulus_Pa(75, HardnessRelation::kGent) / 1e6, 7.05, 0.005);
  EXPECT_NEAR(shore_a_to_modulus_Pa(75, HardnessRelation::kQi) / 1e6, 6.5, 0.05);
  // Ruess: 10^(0.0235 * 75 - 0.6403) = 10^1.1222 = 13.25 MPa (the notes round it to 13.3)
  EXPECT_NEAR(shore_a_to_modulus_Pa(75, HardnessRelation::kRuess) / 1e6, 13.25, 0.005);
  EXPECT_THROW(shore_a_to_modulus_Pa(100, HardnessRelation::kGent), InputError);
}

TEST(CoverLawTest, HertzLimitWithoutLayerCorrection) {
  // rigid sphere on an incompressible half-space: F = (4/3) E/(1 - nu^2) sqrt(R) delta^1.5, nu = 0.5
  CoverLawParams p;
  p.layer_correction = false;
  const CoverLaw law(p);
  const double d = 1e-3;
  const double hertz = 4.0 / 3.0 * p.youngs_modulus_Pa / (1 - 0.25) * std::sqrt(p.impactor_radius_m) * std::pow(d, 1.5);
  EXPECT_NEAR(law.elastic_force_N(d), hertz, 1e-9 * hertz);
  EXPECT_EQ(law.force_N(-1e-4, 1.0), 0.0);
}

TEST(CoverLawTest, LayerStiffensWithCompression) {
  CoverLawParams p;
  const CoverLaw layer(p);
  p.layer_correction = false;
  const CoverLaw half_space(p);
  // the bonded-layer factor grows with chi = sqrt(R delta)/t: ratio increases with delta
  const double r1 = layer.elastic_force_N(0.2e-3) / half_space.elastic_force_N(0.2e-3);
  const double r2 = layer.elastic_force_N(2e-3) / half_space.elastic_force_N(2e-3);
  EXPECT_GT(r1, 1.0);
  EXPECT_GT(r2, r1);
}

TEST(CoverLawTest, EnergyIntegralMatchesClosedFormOfPowerLaw) {
  CoverLawParams p;
  p.kind = CoverLawKind::kPower;
  p.k_power = 2.0e6;
  p.exponent = 1.5;
  const CoverLaw law(p);
  const double d = 1.7e-3;
  const double exact = p.k_power * std::pow(d, 2.5) / 2.5;
  // Simpson with 200 panels on a smooth integrand: far below 1e-8 relative
  EXPECT_NEAR(law.elastic_energy_J(d), exact, 1e-8 * exact);
}

TEST(CoverLawTest, LinearisationOfLinearSpringIsItsStiffness) {
  CoverLawParams p;
  p.kind = CoverLawKind::kLinear;
  p.k_power = 1.5e5;
  const CoverLaw law(p);
  const Linearisation l = linearise_energy_equivalent(law, 1.2, 0.3);
  // bisection to 100 halvings and Simpson exactness for a linear integrand: ~1e-12
  EXPECT_NEAR(l.stiffness_N_per_m, p.k_power, 1e-6 * p.k_power);
  EXPECT_NEAR(l.peak_force_N, 0.3 * std::sqrt(1.2 * p.k_power), 1e-6 * l.peak_force_N);
}

TEST(CoverLawTest, DampingAddsOnLoadingAndNeverPulls) {
  CoverLawParams p;
  p.damping_s_per_m = 0.5;
  const CoverLaw law(p);
  EXPECT_GT(law.force_N(1e-3, 0.3), law.elastic_force_N(1e-3));
  EXPECT_LT(law.force_N(1e-3, -0.3), law.elastic_force_N(1e-3));
  EXPECT_EQ(law.force_N(1e-3, -10.0), 0.0);  // 1 + alpha v < 0: no adhesion
}

}  // namespace
}  // namespace mrms::collide
