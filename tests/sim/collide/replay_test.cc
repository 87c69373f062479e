// Tests sim/collide/replay.h on the full rig: contact speed and posture at first contact,
// timestep convergence, and that the checks do fire when the motion is poor.
#include "sim/collide/replay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mrms::collide {
namespace {

const ExperimentConfig& config() {
  static const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  return c;
}
const Robot& robot() {
  static const Robot r(config().robot);
  return r;
}

ReplayOptions quiet() {
  ReplayOptions o;
  o.log_series = o.log_states = false;
  return o;
}

TEST(collide_Replay, ContactSpeedAndPostureMeetTheirBands) {
  for (const char* name : {"q_min", "q_max"}) {
    for (double v : {0.3, 0.15}) {
      const ReplayResult r = run_replay(config(), robot(), config().postures.at(name), v, quiet());
      ASSERT_TRUE(r.contact) << name;
      // the bands: 1 % of v_r, 1 mrad per joint
      EXPECT_LE(std::abs(r.v_contact_mps - v), 0.01 * v) << name << " at " << v;
      EXPECT_LE(r.posture_error_rad, 1e-3) << name << " at " << v;
      EXPECT_TRUE(r.velocity_ok && r.posture_ok);
      EXPECT_EQ(r.mujoco_contact_steps, 0);
      EXPECT_TRUE(r.separated);
    }
  }
}

TEST(collide_Replay, ChecksFireForASoftControllerWithoutFeedForward) {
  ExperimentConfig c = config();
  c.controller.stiffness_Nm_per_rad.assign(7, 50.0);
  c.controller.feedforward = false;  // no gravity compensation: the arm sags off the path
  const ReplayResult r = run_replay(c, robot(), c.postures.at("q_min"), 0.3, quiet());
  EXPECT_FALSE(r.contact && r.velocity_ok && r.posture_ok);
  EXPECT_FALSE(r.warnings.empty());
}

TEST(collide_Replay, HalvingTheTimestepChangesThePeakByLessThanOnePercent) {
  ExperimentConfig fine = config();
  fine.sim.timestep_s = 0.5 * config().sim.timestep_s;
  const ReplayResult a = run_replay(config(), robot(), config().postures.at("q_min"), 0.3, quiet());
  const ReplayResult b = run_replay(fine, robot(), config().postures.at("q_min"), 0.3, quiet());
  EXPECT_NEAR(a.peak_force_N, b.peak_force_N, 0.01 * b.peak_force_N);
  EXPECT_NEAR(a.peak_sensor_N, b.peak_sensor_N, 0.01 * b.peak_sensor_N);
  // the 300 Hz reading interpolates between steps at fixed sample times: same bound
  EXPECT_NEAR(a.peak_sensor_300hz_N, b.peak_sensor_300hz_N, 0.01 * b.peak_sensor_300hz_N);
}

TEST(collide_Replay, PendulumEffectiveMassLiesBetweenItsPartsAndItsTotal) {
  const ReplayResult r = run_replay(config(), robot(), config().postures.at("q_min"), 0.3, quiet());
  const PendulumConfig& p = config().pendulum;
  // a rod of mass m about its end reflects m/3 at its tip; the parts at the plate reflect
  // about their own mass: bounds from below (rod/3 + the parts at the bottom, minus 5 % for
  // their lever being slightly shorter than the plate's) and above (the total mass)
  const double cover = p.plate_side_m * p.plate_side_m * config().cover.thickness_m * p.cover_density_kg_m3;
  const double bottom = p.load_mass_kg + p.sensor_mass_kg + p.plate_mass_kg + cover;
  EXPECT_GT(r.pendulum_effective_mass_kg, 0.95 * (bottom + p.arm_mass_kg / 3));
  EXPECT_LT(r.pendulum_effective_mass_kg, bottom + p.arm_mass_kg);
}

}  // namespace
}  // namespace mrms::collide
