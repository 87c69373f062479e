// Tests sim/collide/safety_check.h with the Panda in the loop: with the controller's gains
// off (feed-forward only, the robot a free articulated body during the contact) the
// simulated peak and the largest safe speed are those of eq. (16) with m_u; the verdicts
// follow the standard's limits; bad input is rejected.
#include "sim/collide/safety_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::collide {
namespace {

using mrms::testing::shipped_config;
using mrms::testing::shipped_robot;

// The controller reduced to its feed-forward M qdd_d + c + g: the robot follows the approach
// exactly until the contact and is then a free body of reflected mass m_u along u, the
// assumption of eq. (16).
ExperimentConfig free_robot() {
  ExperimentConfig c = shipped_config();
  c.controller.stiffness_Nm_per_rad.assign(7, 0.0);
  c.controller.damping_ratio = 0.0;
  c.controller.feedforward = true;
  return c;
}

StrikeCase strike(const std::string& posture, double v, bool clamped = false) {
  StrikeCase s;
  s.posture = posture;
  s.q_contact = shipped_config().postures.at(posture);
  s.v_mps = v;
  s.clamped = clamped;
  return s;
}

// Where eq. (16)'s assumptions hold (a free robot mass, a linear undamped spring) the
// simulation differs from it only by the robot's motion during the contact (a few mm at
// 0.3 m/s: m_u changes by well under 1 %), the gravity and Coriolis terms the feed-forward
// evaluates on the planned state, and the integrator (< 0.1 %, body_region_test): 2 %
// bounds their sum.
constexpr double kEq16Tol = 0.02;

TEST(collide_SafetyCheck, FreeRobotStrikeReproducesEq16WithTheReflectedMass) {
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

TEST(collide_SafetyCheck, FreeRobotOnAClampedRegionReproducesTheClampedPeak) {
  for (const char* region : {"hand", "abdomen"}) {
    const RegionCheck k = check_region(free_robot(), shipped_robot(), strike("q_min", 0.2, true), region);
    const double expected = 0.2 * std::sqrt(k.m_u_kg * iso15066_body_region(region).k_N_per_m);
    EXPECT_NEAR(k.peak_force_N / expected, 1.0, kEq16Tol) << region;
  }
}

TEST(collide_SafetyCheck, VmaxOfTheFreeRobotIsTheEq16Limit) {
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

TEST(collide_SafetyCheck, VerdictsFollowTheLimits) {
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
  const VmaxResult vh = find_vmax(shipped_config(), shipped_robot(), strike("q_min", 0.3), "skull");
  EXPECT_TRUE(std::isnan(vh.v_sim_mps));
  EXPECT_EQ(vh.replays, 0);
  // clamped: the quasi-static limit binds the press at the end of the window
  const RegionCheck cl = check_region(shipped_config(), shipped_robot(), strike("q_min", 0.3, true), "chest");
  EXPECT_NEAR(cl.margin_N, std::min(280.0 - cl.peak_force_N, 140.0 - cl.end_force_N), 1e-9);
  EXPECT_EQ(cl.pass, cl.margin_N >= 0.0);
}

TEST(collide_SafetyCheck, BadInputIsRejectedNamingIt) {
  EXPECT_THROW(region_keys("knee"), InputError);
  try {
    region_keys("knee");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--region: unknown body region 'knee'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(region_keys("all").size(), 12u);
  StrikeCase s = strike("q_min", 0.3);
  s.q_contact[1] = 5.0;  // outside joint 2's limits
  EXPECT_THROW(check_regions(shipped_config(), shipped_robot(), s, {"hand"}, 1), InputError);
  EXPECT_THROW(check_region(shipped_config(), shipped_robot(), strike("q_min", -0.1), "hand"), InputError);
}

}  // namespace
}  // namespace mrms::collide
