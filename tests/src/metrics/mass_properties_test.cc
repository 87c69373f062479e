// Tests src/metrics/mass_properties.h against closed forms: a box cut in two halves is the
// whole box again (its inertia m/12 (b^2 + c^2), ...), and point masses on a line.
#include "src/metrics/mass_properties.h"

#include <gtest/gtest.h>

namespace mrms {
namespace {

// solid box of mass m and edges a, b, c (along x, y, z) centred at c_B
MassPart box(double m, double a, double b, double c, const Eigen::Vector3d& c_B) {
  MassPart p;
  p.mass_kg = m;
  p.com_B = c_B;
  p.inertia_B.diagonal() << m / 12 * (b * b + c * c), m / 12 * (a * a + c * c), m / 12 * (a * a + b * b);
  return p;
}

TEST(MassPropertiesTest, TwoHalvesOfABoxAreTheWholeBox) {
  const double m = 2.5, a = 0.4, b = 0.3, c = 0.1;
  const Eigen::Vector3d centre(0.1, -0.2, 0.3);
  const MassPart whole = box(m, a, b, c, centre);
  const MassPart left = box(0.5 * m, 0.5 * a, b, c, centre - Eigen::Vector3d(0.25 * a, 0, 0));
  const MassPart right = box(0.5 * m, 0.5 * a, b, c, centre + Eigen::Vector3d(0.25 * a, 0, 0));
  const MassPart joined = combine_mass_parts({left, right});
  EXPECT_DOUBLE_EQ(joined.mass_kg, m);
  // a handful of roundings on values of order 1e-2: 1e-15 absolute is a few ulps
  EXPECT_LT((joined.com_B - centre).norm(), 1e-15);
  EXPECT_LT((joined.inertia_B - whole.inertia_B).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(MassPropertiesTest, PointMassesOnALineGiveTheirSecondMoment) {
  // 1 kg at z = -1 m and 3 kg at z = 1/3 m: centre of mass at 0, I_xx = I_yy = 1 + 3/9 kg m^2
  MassPart a, b;
  a.mass_kg = 1.0;
  a.com_B = Eigen::Vector3d(0, 0, -1.0);
  b.mass_kg = 3.0;
  b.com_B = Eigen::Vector3d(0, 0, 1.0 / 3.0);
  const MassPart t = combine_mass_parts({a, b});
  EXPECT_DOUBLE_EQ(t.mass_kg, 4.0);
  EXPECT_NEAR(t.com_B.z(), 0.0, 1e-16);
  EXPECT_NEAR(t.inertia_B(0, 0), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(t.inertia_B(1, 1), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(t.inertia_B(2, 2), 0.0, 1e-15);
}

TEST(MassPropertiesTest, OnePartIsReturnedAsItIs) {
  const MassPart p = box(1.3, 0.1, 0.2, 0.3, Eigen::Vector3d(0.7, 0.1, -0.4));
  const MassPart t = combine_mass_parts({p});
  EXPECT_EQ(t.mass_kg, p.mass_kg);
  EXPECT_EQ(t.com_B, p.com_B);
  EXPECT_EQ(t.inertia_B, p.inertia_B);
}

}  // namespace
}  // namespace mrms
