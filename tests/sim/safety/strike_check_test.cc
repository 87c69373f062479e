// Tests sim/safety/strike_check.h with the Panda in the loop: with the controller's gains
// off (feed-forward only, the robot a free articulated body during the contact) the
// simulated peak is that of eq. (16) with m_u; the verdicts follow the standard's limits;
// bad input is rejected.
#include "sim/safety/strike_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "tests/sim/safety/strike_cases.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::safety {
using namespace collide;
namespace {

using mrms::testing::shipped_config;
using mrms::testing::shipped_robot;
using testing::free_robot;
using testing::kEq16Tol;
using testing::strike;



TEST(StrikeCheckTest, FreeRobotStrikeReproducesEq16WithTheReflectedMass) {
  for (const char* posture : {"q_min", "q_max"}) {
    for (const char* region : {"hand", "lower_arm", "chest"}) {
      const RegionCheck k = check_region(free_robot(), shipped_robot(), strike(posture, 0.3), region);
      const BodyRegion& br = iso15066_body_region(region);
      const double expected = 0.3 * std::sqrt(reduced_mass_kg(k.m_u_kg, br.m_kg) * br.k_N_per_m);
      EXPECT_NEAR(k.peak_force_N / expected, 1.0, kEq16Tol) << posture << " " << region;
      EXPECT_NEAR(k.eq16_mu_N, expected, 1e-9 * expected);
    }
  }
}

TEST(StrikeCheckTest, FreeRobotOnAClampedRegionReproducesTheClampedPeak) {
  for (const char* region : {"hand", "abdomen"}) {
    const RegionCheck k = check_region(free_robot(), shipped_robot(), strike("q_min", 0.2, true), region);
    const double expected = 0.2 * std::sqrt(k.m_u_kg * iso15066_body_region(region).k_N_per_m);
    EXPECT_NEAR(k.peak_force_N / expected, 1.0, kEq16Tol) << region;
  }
}

TEST(StrikeCheckTest, VerdictsFollowTheLimits) {
  const RegionCheck slow = check_region(shipped_config(), shipped_robot(), strike("q_min", 0.05), "chest");
  EXPECT_TRUE(slow.pass);
  EXPECT_EQ(slow.verdict, "PASS");
  EXPECT_NEAR(slow.margin_N, 280.0 - slow.peak_force_N, 1e-9);
  // the lower legs (60 N/mm, 75 kg, 260 N) at 1.4 x eq. (16)'s speed limit with m_u (~0.5 m/s;
  // the approach to q_min can be planned up to ~0.79 m/s)
  const RegionCheck fast = check_region(shipped_config(), shipped_robot(), strike("q_min", 0.7), "lower_leg");
  EXPECT_FALSE(fast.pass);
  EXPECT_LT(fast.margin_N, 0.0);
  const RegionCheck head = check_region(shipped_config(), shipped_robot(), strike("q_min", 0.01), "face");
  EXPECT_FALSE(head.pass);
  EXPECT_EQ(head.verdict, "FAIL (no transient contact permitted)");
  // clamped: the quasi-static limit binds the press at the end of the window
  const RegionCheck cl = check_region(shipped_config(), shipped_robot(), strike("q_min", 0.3, true), "chest");
  EXPECT_NEAR(cl.margin_N, std::min(280.0 - cl.peak_force_N, 140.0 - cl.end_force_N), 1e-9);
  EXPECT_EQ(cl.pass, cl.margin_N >= 0.0);
}

TEST(StrikeCheckTest, BadInputIsRejectedNamingIt) {
  StrikeCase s = strike("q_min", 0.3);
  s.q_contact[1] = 5.0;  // outside joint 2's limits
  EXPECT_THROW(check_regions(shipped_config(), shipped_robot(), s, {"hand"}, 1), InputError);
  EXPECT_THROW(check_region(shipped_config(), shipped_robot(), strike("q_min", -0.1), "hand"), InputError);
  EXPECT_THROW(check_regions(shipped_config(), shipped_robot(), strike("q_min", 0.3), {"hand", "knee"}, 2), InputError);
}

}  // namespace
}  // namespace mrms::safety
