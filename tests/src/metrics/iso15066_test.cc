#include "src/metrics/iso15066.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/common/errors.h"

namespace mrms {
namespace {

TEST(Iso15066Test, TableValuesAndUnits) {
  ASSERT_EQ(iso15066_body_regions().size(), 12u);
  const BodyRegion& hand = iso15066_body_region("hand");
  EXPECT_DOUBLE_EQ(hand.k_N_per_m, 75e3);
  EXPECT_DOUBLE_EQ(hand.m_kg, 0.6);
  EXPECT_DOUBLE_EQ(hand.f_transient_N(), 280.0);
  EXPECT_FALSE(iso15066_body_region("skull").transient_permitted);
  EXPECT_FALSE(iso15066_body_region("face").transient_permitted);
  EXPECT_THROW(iso15066_body_region("elbow"), InputError);
}

TEST(Iso15066Test, TransientSpeedLimitByHand) {
  const BodyRegion& chest = iso15066_body_region("chest");
  // m_R = 10 kg, m_H = 40 kg: mu = 8 kg; k = 25e3 N/m; F = 280 N -> 280 / sqrt(2e5)
  EXPECT_NEAR(*transient_speed_limit_mps(chest, 10.0), 280.0 / std::sqrt(8.0 * 25e3), 1e-12);
  // an unbounded robot mass leaves the human mass alone
  EXPECT_NEAR(*transient_speed_limit_mps(chest, INFINITY), 280.0 / std::sqrt(40.0 * 25e3), 1e-12);
  EXPECT_FALSE(transient_speed_limit_mps(iso15066_body_region("face"), 1.0).has_value());
  // lower robot mass, higher permitted speed
  EXPECT_GT(*transient_speed_limit_mps(chest, 2.0), *transient_speed_limit_mps(chest, 10.0));
}

}  // namespace
}  // namespace mrms
