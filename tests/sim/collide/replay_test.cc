// Tests sim/collide/replay.h on the full rig: contact speed and posture at first contact,
// timestep convergence, and that the checks do fire when the motion is poor.
#include "sim/collide/replay.h"

#include "sim/studies/peak_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/common/errors.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::collide {
using namespace studies;  // the studies use the same rule and pairs
namespace {

using mrms::testing::shipped_config;
using mrms::testing::shipped_robot;

ReplayOptions quiet() {
  ReplayOptions o;
  o.log_series = o.log_states = false;
  return o;
}

TEST(ReplayTest, ContactSpeedAndPostureMeetTheirBands) {
  for (const char* name : {"q_min", "q_max"}) {
    for (double v : {0.3, 0.15}) {
      const ReplayResult r = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at(name), v, quiet());
      ASSERT_TRUE(r.contact) << name;
      // the replay's bands (replay.cc): 1 % of v_r, 1 mrad per joint
      EXPECT_LE(std::abs(r.v_contact_mps - v), 0.01 * v) << name << " at " << v;
      EXPECT_LE(r.posture_error_rad, 1e-3) << name << " at " << v;
      EXPECT_TRUE(r.velocity_ok && r.posture_ok);
      EXPECT_EQ(r.mujoco_contact_steps, 0);
      EXPECT_TRUE(r.separated);
    }
  }
}

TEST(ReplayTest, ChecksFireForASoftControllerWithoutFeedForward) {
  ExperimentConfig c = shipped_config();
  c.controller.stiffness_Nm_per_rad.assign(7, 50.0);
  c.controller.feedforward = false;  // no gravity compensation: the arm sags off the path
  const ReplayResult r = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
  EXPECT_FALSE(r.contact && r.velocity_ok && r.posture_ok);
  EXPECT_FALSE(r.warnings.empty());
}

TEST(ReplayTest, HalvingTheTimestepChangesThePeakByLessThanOnePercent) {
  ExperimentConfig fine = shipped_config();
  fine.sim.timestep_s = 0.5 * shipped_config().sim.timestep_s;
  const ReplayResult a = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const ReplayResult b = run_replay(fine, shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  EXPECT_NEAR(a.peak_force_N, b.peak_force_N, 0.01 * b.peak_force_N);
  EXPECT_NEAR(a.peak_sensor_N, b.peak_sensor_N, 0.01 * b.peak_sensor_N);
  // the 300 Hz reading interpolates between steps at fixed sample times: same bound
  EXPECT_NEAR(a.peak_sensor_300hz_N, b.peak_sensor_300hz_N, 0.01 * b.peak_sensor_300hz_N);
}

TEST(ReplayTest, PendulumEffectiveMassLiesBetweenItsPartsAndItsTotal) {
  const ReplayResult r = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const PendulumConfig& p = shipped_config().pendulum;
  // a rod of mass m about its end reflects m/3 at its tip; the parts at the plate reflect
  // about their own mass: bounds from below (rod/3 + the parts at the bottom, minus 5 % for
  // their lever being slightly shorter than the plate's) and above (the total mass)
  const double cover = p.plate_side_m * p.plate_side_m * shipped_config().cover.thickness_m * p.cover_density_kg_m3;
  const double bottom = p.load_mass_kg + p.sensor_mass_kg + p.plate_mass_kg + cover;
  EXPECT_GT(r.pendulum_effective_mass_kg, 0.95 * (bottom + p.arm_mass_kg / 3));
  EXPECT_LT(r.pendulum_effective_mass_kg, bottom + p.arm_mass_kg);
}

// --- robot_physics: elastic joints, control loop, reflex; strike.primitives ---

ExperimentConfig elastic(double K, double J_m, double dt) {
  ExperimentConfig e = shipped_config();
  e.sim.timestep_s = dt;
  e.physics.elasticity.enabled = true;
  e.physics.elasticity.stiffness_Nm_per_rad.assign(7, K);
  e.physics.elasticity.rotor_inertia_kgm2.assign(7, J_m);
  return e;
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(ReplayTest, StiffElasticJointsAreTheRigidRobotWithArmature) {
  // reference: rigid joints with armature J_m on every joint, the same timestep
  const double J_m = 0.1, dt = 2.5e-5;
  ExperimentConfig rigid_cfg = shipped_config();
  rigid_cfg.sim.timestep_s = dt;
  rigid_cfg.robot.armature_kgm2 = J_m;
  const Robot rigid_robot(rigid_cfg.robot);
  const ReplayResult rigid = run_replay(rigid_cfg, rigid_robot, rigid_cfg.postures.at("q_min"), 0.3, quiet());
  ASSERT_TRUE(rigid.contact && rigid.separated);
  // What the spring changes: on the contact's time scale (omega_c = pi / duration) a joint
  // whose mode omega_j is faster follows rigidly up to O((omega_c / omega_j)^2); every
  // joint's omega_j >= sqrt(K / J_m) (the link's inertia only raises it)
  const double omega_c = M_PI / rigid.impact_duration_s;
  double err_prev = 0.0;
  for (double K : {1.0e5, 1.0e6}) {
    const ReplayResult e = run_replay(elastic(K, J_m, dt), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
    ASSERT_TRUE(e.contact && e.separated) << K;
    const double bound = std::pow(omega_c / std::sqrt(K / J_m), 2);  // 5 % at 1e5, 0.5 % at 1e6
    const double err = rel(e.peak_force_N, rigid.peak_force_N);
    EXPECT_LE(err, bound) << "K = " << K;
    EXPECT_LE(rel(e.peak_sensor_N, rigid.peak_sensor_N), bound) << "K = " << K;
    EXPECT_LE(rel(e.peak_sensor_300hz_N, rigid.peak_sensor_300hz_N), bound) << "K = " << K;
    EXPECT_LE(rel(e.impact_duration_s, rigid.impact_duration_s), bound + 2 * dt / rigid.impact_duration_s) << "K = " << K;
    // the approach: contact speed and posture as rigid (the rotor reference carries the
    // gravity deflection, so the link tracks the same path)
    EXPECT_LE(std::abs(e.v_contact_mps - rigid.v_contact_mps), 1e-3 * 0.3) << "K = " << K;
    EXPECT_LE(e.posture_error_rad, 1e-4) << "K = " << K;
    // converging as 1/K: ten times stiffer, at least five times closer
    if (err_prev > 0.0) {
      EXPECT_LT(err, err_prev / 5.0);
    }
    err_prev = err;
  }
}

TEST(ReplayTest, ElasticJointsWithoutRotorInertiaAndStiffAreTodaysModel) {
  // J_m -> 0 and K -> inf together (J_m -> 0 alone leaves the joint spring in series with
  // the motor-side controller)
  const double K = 1.0e6, J_m = 1.0e-3, dt = 1.25e-5;  // omega_j dt <= 0.5 needs dt <= 1.6e-5
  ExperimentConfig today_cfg = shipped_config();
  today_cfg.sim.timestep_s = dt;
  const ReplayResult today = run_replay(today_cfg, shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const ReplayResult e = run_replay(elastic(K, J_m, dt), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  ASSERT_TRUE(today.contact && e.contact);
  // bound, term by term: the controller stiffness in series with the spring softens it by
  // K_c / K (3000 / 1e6); the joint mode (omega_j >= sqrt(K / J_m)) on the contact's time
  // scale, (omega_c / omega_j)^2; the rotor's J_m as armature, scaled from the peak's
  // change with armature 0.1 (same model, default timestep)
  ExperimentConfig arm_cfg = shipped_config();
  arm_cfg.robot.armature_kgm2 = 0.1;
  const Robot arm_robot(arm_cfg.robot);
  const ReplayResult arm = run_replay(arm_cfg, arm_robot, arm_cfg.postures.at("q_min"), 0.3, quiet());
  const ReplayResult base = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const double omega_c = M_PI / today.impact_duration_s;
  const double bound = 3000.0 / K + std::pow(omega_c / std::sqrt(K / J_m), 2) +
                       rel(arm.peak_force_N, base.peak_force_N) * (J_m / 0.1);
  EXPECT_LE(rel(e.peak_force_N, today.peak_force_N), bound);
  EXPECT_LE(rel(e.peak_sensor_300hz_N, today.peak_sensor_300hz_N), bound);
  EXPECT_LE(std::abs(e.v_contact_mps - today.v_contact_mps), 1e-3 * 0.3);
}

TEST(ReplayTest, ElasticJointsNeedATimestepThatResolvesTheirMode) {
  // K = 1e6 on J_m = 1e-3: omega_j >= 3.2e4 rad/s, far beyond the default 1e-4 s step
  try {
    run_replay(elastic(1.0e6, 1.0e-3, 1.0e-4), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
    FAIL() << "expected InputError";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("robot_physics.joint_elasticity.stiffness_Nm_per_rad"), std::string::npos);
  }
  EXPECT_THROW(run_replay(elastic(1.0e4, 0.0, 1.0e-4), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet()), InputError);
}

TEST(ReplayTest, ControlAtTheTimestepRateIsPerStepControl) {
  ExperimentConfig c = shipped_config();
  c.physics.control_loop.rate_hz = 1.0 / c.sim.timestep_s;
  const ReplayResult a = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const ReplayResult b = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
  EXPECT_EQ(a.peak_force_N, b.peak_force_N);
  EXPECT_EQ(a.peak_sensor_300hz_N, b.peak_sensor_300hz_N);
  EXPECT_EQ(a.control_updates, b.control_updates);
}

TEST(ReplayTest, ZeroOrderHoldConvergesAsThePeriodShrinksToTheTimestep) {
  const ReplayResult per_step = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  double err_prev = 1e9;
  for (double rate : {1000.0, 2000.0, 5000.0}) {
    ExperimentConfig c = shipped_config();
    c.physics.control_loop.rate_hz = rate;
    const ReplayResult r = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
    // held torques: 10, 5, 2 steps per cycle, the controller evaluated that often
    EXPECT_EQ(r.control_updates, static_cast<int>(std::ceil(r.steps * shipped_config().sim.timestep_s * rate)));
    const double err = rel(r.peak_force_N, per_step.peak_force_N);
    EXPECT_LT(err, err_prev) << rate << " Hz";
    // a hold of T delays the controller by T/2 (0.5 ms at 1 kHz) against a contact of
    // ~14 ms whose force the controller carries only in part: a few per mille per kHz^-1
    EXPECT_LT(err, 1.0e-2 * (1000.0 / rate)) << rate << " Hz";
    err_prev = err;
  }
}

TEST(ReplayTest, TorqueRateLimitIsNeverExceededInTheLoggedTorques) {
  ExperimentConfig c = shipped_config();
  c.physics.control_loop.rate_hz = 1000.0;
  const ReplayResult free_rate = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
  const double limit = 1000.0;  // libfranka kMaxTorqueRate
  ASSERT_GT(free_rate.max_torque_rate_Nm_per_s, 1.5 * limit) << "the limit would not be active: no test";
  c.physics.control_loop.torque_rate_limit_Nm_per_s = limit;
  ReplayOptions o = quiet();
  o.log_torques = true;
  const ReplayResult r = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, o);
  ASSERT_EQ(r.torques.size(), static_cast<size_t>(r.steps));
  // the held torque changes only at control cycles: each change bounded by the limit times
  // the time since the previous cycle (1e-9 Nm: round-off of the clamp)
  int changes = 0;
  double t_last_change = r.torque_t_s[0];
  for (size_t k = 1; k < r.torques.size(); ++k) {
    const double step = (r.torques[k] - r.torques[k - 1]).cwiseAbs().maxCoeff();
    if (step == 0.0) continue;
    ++changes;
    EXPECT_LE(step, limit * (r.torque_t_s[k] - t_last_change) + 1e-9) << "t = " << r.torque_t_s[k];
    t_last_change = r.torque_t_s[k];
  }
  EXPECT_GT(changes, 300);  // ~360 cycles in 0.36 s
  EXPECT_LE(r.max_torque_rate_Nm_per_s, limit * (1 + 1e-9));
  EXPECT_TRUE(r.contact && r.separated);
}

TEST(ReplayTest, ReflexFiresAtTheForceThresholdAndLowersThePeak) {
  ReplayOptions o = quiet();
  o.log_series = true;
  const ReplayResult without = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, o);
  ExperimentConfig c = shipped_config();
  c.physics.reflex.enabled = true;
  c.physics.reflex.force_threshold_N = 20.0;
  c.physics.reflex.joint_torque_threshold_Nm.assign(7, 1e3);  // only the force can fire it
  const ReplayResult with = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, o);
  ASSERT_TRUE(with.reflex_triggered);
  EXPECT_EQ(with.reflex_joint, -1);
  // the cover force (the script: the same run up to the trigger) first exceeds 20 N at the
  // step the reflex fired, and was below it one step earlier
  size_t k = 0;
  while (k < without.series.size() && without.series[k].cover_force_N <= 20.0) ++k;
  ASSERT_LT(k, without.series.size());
  ASSERT_GT(k, 0u);
  EXPECT_DOUBLE_EQ(with.t_reflex_s, without.series[k].t_s);
  EXPECT_DOUBLE_EQ(with.reflex_force_N, without.series[k].cover_force_N);
  EXPECT_LE(without.series[k - 1].cover_force_N, 20.0);
  // stopping cannot make it hit harder
  EXPECT_LE(with.peak_force_N, without.peak_force_N);
  EXPECT_LE(with.peak_sensor_300hz_N, without.peak_sensor_300hz_N);
}

TEST(ReplayTest, ReflexOnExternalJointTorqueFiresAndLowersThePeak) {
  ExperimentConfig c = shipped_config();
  c.physics.reflex.enabled = true;
  c.physics.reflex.force_threshold_N = 1e4;  // only a joint torque can fire it
  const ReplayResult without = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  const ReplayResult with = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
  ASSERT_TRUE(with.reflex_triggered);
  EXPECT_GE(with.reflex_joint, 0);
  // 20 Nm at a joint needs at least 20 Nm / (longest lever, the TCP ~ 1 m from any axis) = 20 N
  EXPECT_GE(with.reflex_force_N, 20.0);
  EXPECT_LE(with.peak_force_N, without.peak_force_N);
}

TEST(ReplayTest, OneStrikingSphereEqualToTheImpactorIsTodaysCase) {
  ExperimentConfig c = shipped_config();
  const double r = c.strike.impactor_radius_m;
  // the impactor: front point at the TCP (flange + 0.1034 along z), moving along flange z
  ImpactorPrimitive p;
  p.name = "tip";
  p.centre_L = c.robot.tcp_offset_F - r * Eigen::Vector3d::UnitZ();
  p.radius_m = r;
  c.strike.primitives = {p};
  const ReplayResult a = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_max"), 0.3, quiet());
  const ReplayResult b = run_replay(c, shipped_robot(), c.postures.at("q_max"), 0.3, quiet());
  // the same sphere, placed by a different route (front-most sphere vs the point): equal up
  // to the round-off of the placement (1e-17 m)
  EXPECT_NEAR(b.peak_force_N, a.peak_force_N, 1e-9 * a.peak_force_N);
  EXPECT_NEAR(b.peak_sensor_300hz_N, a.peak_sensor_300hz_N, 1e-9 * a.peak_sensor_300hz_N);
  EXPECT_NEAR(b.pendulum_effective_mass_kg, a.pendulum_effective_mass_kg, 1e-9);
}

TEST(ReplayTest, FrontMostStrikingSphereTouchesAtTheContactPosture) {
  // two finger pads beside the TCP, one 2 mm further forward: the rig is placed for that one
  ExperimentConfig c = shipped_config();
  ImpactorPrimitive a, b;
  a.name = "left";
  a.centre_L = Eigen::Vector3d(0.0057, 0.0057, 0.0954);
  a.radius_m = 0.008;
  b = a;
  b.name = "right";
  b.centre_L = Eigen::Vector3d(-0.0057, -0.0057, 0.0974);
  c.strike.primitives = {a, b};
  const ReplayResult r = run_replay(c, shipped_robot(), c.postures.at("q_min"), 0.3, quiet());
  ASSERT_TRUE(r.contact);
  // first contact within a step or two of the plan, at the contact posture and speed, as
  // with the impactor (the same bands)
  EXPECT_LE(std::abs(r.t_contact_s - r.t_contact_planned_s), 2.0 * c.sim.timestep_s + 1e-12);
  EXPECT_TRUE(r.velocity_ok && r.posture_ok);
  EXPECT_FALSE(r.left_cover);
  // the cover's surface sits 0.0974 + 0.008 m along flange z from the flange: 0.0020 m ahead of the TCP
  const ReplayResult today = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, quiet());
  EXPECT_NEAR((r.p_contact_W - today.p_contact_W).norm(), 0.0974 + 0.008 - 0.1034, 1e-9);
}

}  // namespace
}  // namespace mrms::collide

namespace mrms::collide {
namespace {

int g_unstable_warnings = 0;
void count_warning(const char*) { ++g_unstable_warnings; }

// A run that MuJoCo resets after NaN or huge accelerations is flagged, and the studies'
// peak model treats it as having no peak: its numbers are meaningless. A controller 1e5
// times too stiff for the timestep (explicit torques, unclamped) makes one.
TEST(collide_Replay, AnUnstableSimulationIsFlaggedAndHasNoPeak) {
  ExperimentConfig c = shipped_config();
  for (double& k : c.controller.stiffness_Nm_per_rad) k *= 1e5;
  c.controller.clamp_torque = false;
  g_unstable_warnings = 0;
  void (*previous)(const char*) = mju_user_warning;
  mju_user_warning = &count_warning;  // the test's guard would fail on the expected warnings
  ReplayOptions ro;
  ro.log_series = ro.log_states = false;
  const ReplayResult r = run_replay(c, shipped_robot(), c.postures.at("q_min"), c.scenario_velocity_mps.at("I"), ro);
  const std::vector<double> peaks = replay_peak_model()(c, {{"I", "q_min"}});
  mju_user_warning = previous;
  EXPECT_GT(g_unstable_warnings, 0);
  EXPECT_GT(r.mujoco_instabilities, 0);
  bool said = false;
  for (const auto& w : r.warnings) said = said || w.find("the simulation was unstable") != std::string::npos;
  EXPECT_TRUE(said);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_TRUE(std::isnan(peaks[0]));
  // and the shipped configuration is stable
  const ReplayResult ok = run_replay(shipped_config(), shipped_robot(), shipped_config().postures.at("q_min"), 0.3, ro);
  EXPECT_EQ(ok.mujoco_instabilities, 0);
}

}  // namespace
}  // namespace mrms::collide
