// Tests sim/safety/vmax_search.h: with the controller's gains off the largest safe speed
// found by bisection on the simulated verdict is eq. (16)'s limit with m_u; a region that
// permits no transient contact has no safe speed and is not simulated.
#include "sim/safety/vmax_search.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(VmaxSearchTest, VmaxOfTheFreeRobotIsTheEq16Limit) {
  VmaxOptions o;
  // regions whose limit lies below the fastest approach the planner can reach at q_max
  // (~1.09 m/s: beyond it the approach path leaves the joint limits)
  for (const char* region : {"chest", "lower_leg"}) {
    const VmaxResult v = find_vmax(free_robot(), shipped_robot(), strike("q_max", 0.3), region, o);
    ASSERT_FALSE(v.capped) << region;
    // the peak is linear in v, so the speed limit inherits the peak's 2 %; the bisection
    // adds at most its 1 mm/s
    EXPECT_NEAR(v.v_sim_mps / v.v_eq16_mu_mps, 1.0, kEq16Tol + o.resolution_mps / v.v_eq16_mu_mps) << region;
    EXPECT_GT(v.replays, 5);
    const BodyRegion& br = iso15066_body_region(region);
    EXPECT_NEAR(v.v_eq16_mu_mps, br.f_transient_N() / std::sqrt(reduced_mass_kg(v.m_u_kg, br.m_kg) * br.k_N_per_m), 1e-12);
  }
}

TEST(VmaxSearchTest, NoTransientContactPermittedMeansNoSafeSpeedAndNoReplay) {
  const VmaxResult vh = find_vmax(shipped_config(), shipped_robot(), strike("q_min", 0.3), "skull");
  EXPECT_TRUE(std::isnan(vh.v_sim_mps));
  EXPECT_EQ(vh.replays, 0);
  EXPECT_FALSE(vh.notes.empty());
}

}  // namespace
}  // namespace mrms::safety
