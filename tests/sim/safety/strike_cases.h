#pragma once
// The strikes the safety tests share: the shipped experiment with the controller reduced to
// its feed-forward (the assumption of eq. (16)), a strike case at a named posture, and the
// tolerance of eq. (16) for a free robot.

#include <string>

#include "sim/safety/strike_check.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::safety::testing {

// The controller reduced to its feed-forward M qdd_d + c + g: the robot follows the approach
// exactly until the contact and is then a free body of reflected mass m_u along u, the
// assumption of eq. (16).
inline collide::ExperimentConfig free_robot() {
  collide::ExperimentConfig c = mrms::testing::shipped_config();
  c.controller.stiffness_Nm_per_rad.assign(7, 0.0);
  c.controller.damping_ratio = 0.0;
  c.controller.feedforward = true;
  return c;
}

inline StrikeCase strike(const std::string& posture, double v, bool clamped = false) {
  StrikeCase s;
  s.posture = posture;
  s.q_contact = mrms::testing::shipped_config().postures.at(posture);
  s.v_mps = v;
  s.clamped = clamped;
  return s;
}

// Where eq. (16)'s assumptions hold (a free robot mass, a linear undamped spring) the
// simulation differs from it only by the robot's motion during the contact (a few mm at
// 0.3 m/s: m_u changes by well under 1 %), the gravity and Coriolis terms the feed-forward
// evaluates on the planned state, and the integrator (< 0.1 %, body_region_test): 2 %
// bounds their sum.
inline constexpr double kEq16Tol = 0.02;

}  // namespace mrms::safety::testing
