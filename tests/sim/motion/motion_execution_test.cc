// Tests sim/motion/motion_execution.h and motion_strikes.h: the commanded state between
// samples (Hermite in s, the constant path acceleration in t) against the samples and against
// finite differences of itself; the planned motion executed in MuJoCo tracks the plan and
// keeps its executed speed at the limit the plan aimed at; the strikes are taken at the
// executed instants they claim and agree with a strike of the same case built by hand.

#include "sim/motion/motion_execution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/safety/strike_check.h"
#include "sim/safety/vmax_search.h"
#include "sim/motion/motion_strikes.h"
#include "src/common/data_path.h"
#include "src/robot/posture_metrics.h"

namespace mrms::motion {
namespace {

const std::string kTasks = std::string(MRMS_SOURCE_DIR) + "/experiments/motions/";

const Robot& panda() {
  static const Robot robot{RobotOptions{}};
  return robot;
}

// a short vertical lift (0.15 m): the lower-leg limit binds over most of it
const MotionPlan& lift() {
  static const MotionPlan plan = [] {
    MotionTask t = parse_motion_task("limits: " + kTasks + "panda_limits.yaml\nwaypoints:\n"
                                     "  - {position_m: [0.515, 0.0, 0.15], tool_down_yaw_rad: 0.7853981633974483}\n"
                                     "  - {position_m: [0.515, 0.0, 0.30]}\nsamples: 300\n",
                                     "lift.yaml");
    return plan_motion(panda(), t, PlanOptions{{Strategy::kBaseline}, std::nullopt, std::nullopt});
  }();
  return plan;
}

const collide::ExperimentConfig& experiment() {
  static const collide::ExperimentConfig cfg = collide::load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  return cfg;
}

TEST(MotionExecutionTest, CommandedStateInterpolatesTheSamples) {
  const TimedMotion& tm = lift().strategies.front().timed;
  ASSERT_TRUE(lift().strategies.front().ok());
  for (size_t k = 0; k + 1 < tm.t_s.size(); k += 37) {
    const MotionState st = motion_state_at(tm, tm.t_s[k]);
    EXPECT_NEAR(st.s_m, tm.s_m[k], 1e-12);
    EXPECT_LT((st.q - tm.q.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((st.qd - tm.qd.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff(), 1e-9);
    // between samples: qd is the time derivative of q (central differences, h = 1e-6 s:
    // truncation ~h^2 |q'''| ~1e-10, round-off ~1e-16 / 1e-6)
    const double t = 0.5 * (tm.t_s[k] + tm.t_s[k + 1]), h = 1e-6;
    const MotionState a = motion_state_at(tm, t - h), b = motion_state_at(tm, t + h), m = motion_state_at(tm, t);
    EXPECT_LT(((b.q - a.q) / (2 * h) - m.qd).cwiseAbs().maxCoeff(), 1e-6);
  }
  // at rest after the end, on the last posture
  const MotionState end = motion_state_at(tm, tm.cycle_time_s() + 1.0);
  EXPECT_EQ(end.sd, 0.0);
  EXPECT_EQ(end.sdd, 0.0);
  EXPECT_LT((end.q - tm.q.col(tm.q.cols() - 1)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MotionExecutionTest, ExecutionTracksThePlanAndItsSpeedLimit) {
  const StrategyPlan& sp = lift().strategies.front();
  const ExecutionResult e = execute_motion(panda(), experiment(), lift(), sp);
  EXPECT_EQ(e.mujoco_instabilities, 0);
  EXPECT_EQ(e.torque_clamped_steps, 0);
  EXPECT_NEAR(e.t_s.back(), sp.timed.cycle_time_s() + 0.1, 2e-3);  // the plan and 0.1 s at rest
  // the feed-forward of the simulated robot's own dynamics leaves the impedance only the
  // reference's interpolation error: far below a millimetre (measured ~1e-5 m)
  EXPECT_LT(e.max_joint_error_rad, 1e-3);
  EXPECT_LT(e.max_tcp_error_m, 1e-3);
  // the plan aims at 99.9 % of the limit: the execution stays within 0.2 % of the limit
  EXPECT_GT(sp.worst.ratio, 0.998);
  EXPECT_LT(e.worst_ratio, 1.002);
  EXPECT_GT(e.worst_ratio, 0.99);
  // the executed speed recomputed by hand at one sample: |J_v q_dot| of the logged state
  RobotKinematics kin(panda());
  const Eigen::Index c = e.q.cols() / 2;
  kin.set_posture(e.q.col(c));
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(panda().point("tcp"), &J_v, &J_w);
  EXPECT_NEAR((J_v * e.qd.col(c)).norm(), e.points.front().speed_mps[static_cast<size_t>(c)], 1e-12);
  // elastic joints belong to the strike replays, not to the execution
  collide::ExperimentConfig elastic = experiment();
  elastic.physics.elasticity.enabled = true;
  EXPECT_THROW(execute_motion(panda(), elastic, lift(), sp), InputError);
}

TEST(MotionExecutionTest, StrikesAreTakenAtTheExecutedInstants) {
  const StrategyPlan& sp = lift().strategies.front();
  const ExecutionResult e = execute_motion(panda(), experiment(), lift(), sp);
  StrikeSelection sel;
  sel.tightest = 1;
  sel.evenly_spaced = 1;
  sel.vmax_for_findings = false;
  const std::vector<MotionStrike> strikes = strike_motion(experiment(), panda(), lift(), e, sel);
  ASSERT_EQ(strikes.size(), 2u);
  // the tightest one is at the executed motion's worst speed / limit
  const MotionStrike* tight = strikes[0].why == "tightest margin" ? &strikes[0] : &strikes[1];
  EXPECT_NEAR(tight->t_s, e.worst_t_s, 1e-12);
  EXPECT_NEAR(tight->robot_speed_mps / tight->plan_limit_mps, e.worst_ratio, 1e-12);
  for (const MotionStrike& s : strikes) {
    ASSERT_TRUE(s.struck) << s.skipped;
    EXPECT_EQ(std::string(lift().limits.regions[static_cast<size_t>(s.region)]->key), s.check.region_key);
    EXPECT_NEAR(s.check.v_mps, s.strike_speed_mps, 1e-15);
    EXPECT_GT(s.u_W.z(), 0.99);  // the lift moves up
    // eq. (16) with m_u at the strike speed: within the limit at the plan's speeds
    EXPECT_TRUE(s.eq16_safe);
    EXPECT_EQ(s.finding, !s.check.pass);
  }
  // the same case struck by hand: the experiment's rig along +z at the instant's posture
  collide::ExperimentConfig rig = experiment();
  rig.strike.direction_mode = collide::DirectionMode::kVector;
  rig.strike.direction_W = tight->u_W;
  safety::StrikeCase sc;
  sc.posture = "by hand";
  sc.q_contact = tight->q;
  sc.v_mps = tight->strike_speed_mps;
  const safety::RegionCheck by_hand = safety::check_region(rig, panda(), sc, tight->check.region_key);
  EXPECT_EQ(by_hand.peak_force_N, tight->check.peak_force_N);
  EXPECT_EQ(by_hand.pass, tight->check.pass);
}

}  // namespace
}  // namespace mrms::motion
