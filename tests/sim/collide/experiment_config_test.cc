// Tests sim/collide/experiment_config.h: the shipped file loads; bad files name the key.
#include "sim/collide/experiment_config.h"

#include <gtest/gtest.h>

#include "tests/support/experiment_text.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "src/common/errors.h"
#include "tests/support/yaml_edit.h"

namespace mrms::collide {
namespace {

std::string shipped_text() { return mrms::testing::shipped_experiment_text(); }

std::string error_of(const std::string& text) { return mrms::testing::experiment_error(text); }

using mrms::testing::with_yaml_key;
using mrms::testing::with_yaml_value;
using mrms::testing::without_yaml_key;

TEST(ExperimentConfigTest, ShippedFileLoadsWithThePapersNumbers) {
  const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  ASSERT_EQ(c.paper.size(), 4u);
  EXPECT_DOUBLE_EQ(c.scenario_velocity_mps.at("I"), 0.3);
  EXPECT_DOUBLE_EQ(c.scenario_velocity_mps.at("II"), 0.15);
  EXPECT_DOUBLE_EQ(c.paper[0].force_N, 121.84);
  EXPECT_DOUBLE_EQ(c.postures.at("q_min")[0], 1.81);
  EXPECT_DOUBLE_EQ(c.pendulum.load_mass_kg, 1.0);
  EXPECT_DOUBLE_EQ(c.cover.shore_a, 75.0);
}

TEST(ExperimentConfigTest, UnknownKeyIsNamed) {
  const std::string t = with_yaml_key(without_yaml_key(shipped_text(), "rig.cover.thickness_m"), "rig.cover", "thicknes_m", "0.010");
  // the typo is reported with the key it should have been
  EXPECT_NE(error_of(t).find("rig.cover.thickness_m: missing"), std::string::npos) << error_of(t);
  EXPECT_NE(error_of(t).find("rig.cover.thicknes_m"), std::string::npos) << error_of(t);
  // an extra key next to a complete section is rejected as unknown
  const std::string x = with_yaml_key(shipped_text(), "controller", "gain_boost", "2");
  EXPECT_NE(error_of(x).find("controller.gain_boost: unknown key"), std::string::npos) << error_of(x);
}

TEST(ExperimentConfigTest, MissingKeyIsNamed) {
  const std::string t = without_yaml_key(shipped_text(), "controller.damping_ratio");
  EXPECT_NE(error_of(t).find("controller.damping_ratio: missing"), std::string::npos) << error_of(t);
}

TEST(ExperimentConfigTest, WrongTypeIsNamed) {
  const std::string t = with_yaml_value(shipped_text(), "rig.pendulum.length_m", "long");
  EXPECT_NE(error_of(t).find("rig.pendulum.length_m: expected a number, got 'long'"), std::string::npos) << error_of(t);
  const std::string b = with_yaml_value(shipped_text(), "controller.feedforward", "3");
  EXPECT_NE(error_of(b).find("controller.feedforward: expected true or false"), std::string::npos) << error_of(b);
}

TEST(ExperimentConfigTest, BadValuesAreNamed) {
  const std::string t = with_yaml_value(shipped_text(), "rig.cover.law", "rubbery");
  EXPECT_NE(error_of(t).find("rig.cover.law: expected one of hertz_layer, power, linear"), std::string::npos);
  const std::string f = with_yaml_value(shipped_text(), "rig.cover.free", "[colour]");
  EXPECT_NE(error_of(f).find("rig.cover.free"), std::string::npos);
  const std::string p = with_yaml_value(shipped_text(), "paper[1].configuration", "q_mid");
  EXPECT_NE(error_of(p).find("paper[1].configuration: no posture named 'q_mid'"), std::string::npos) << error_of(p);
  EXPECT_NE(error_of("postures: [1, 2").find("not valid YAML"), std::string::npos);
}

TEST(ExperimentConfigTest, RobotPhysicsShipsOffAndIsOptional) {
  const ExperimentConfig c = parse_experiment(shipped_text(), "test.yaml");
  // the shipped defaults keep the rigid, per-step-controlled replay
  EXPECT_FALSE(c.physics.elasticity.enabled);
  EXPECT_EQ(c.physics.control_loop.rate_hz, 0.0);
  EXPECT_EQ(c.physics.control_loop.torque_rate_limit_Nm_per_s, 0.0);
  EXPECT_FALSE(c.physics.reflex.enabled);
  EXPECT_TRUE(c.strike.primitives.empty());
  EXPECT_DOUBLE_EQ(c.physics.elasticity.rotor_inertia_kgm2[0], 0.606);
  EXPECT_DOUBLE_EQ(c.physics.reflex.force_threshold_N, 20.0);
  // a file without the section reads as all off
  const std::string t = shipped_text();
  const auto a = t.find("robot_physics:"), b = t.find("# Straight Cartesian approach");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const ExperimentConfig d = parse_experiment(t.substr(0, a) + t.substr(b), "test.yaml");
  EXPECT_FALSE(d.physics.elasticity.enabled || d.physics.reflex.enabled);
}

TEST(ExperimentConfigTest, RobotPhysicsValuesAreCheckedAndNamed) {
  const std::string k = with_yaml_value(shipped_text(), "robot_physics.joint_elasticity.stiffness_Nm_per_rad[2]", "-5");
  EXPECT_NE(error_of(k).find("robot_physics.joint_elasticity.stiffness_Nm_per_rad[2]: expected a value in"), std::string::npos)
      << error_of(k);
  // a rate above the documented range, and one inside it that the timestep cannot resolve
  const std::string r = with_yaml_value(shipped_text(), "robot_physics.control_loop.rate_hz", "20000");
  EXPECT_NE(error_of(r).find("robot_physics.control_loop.rate_hz: expected a value in [500, 10000]"), std::string::npos)
      << error_of(r);
  const std::string r2 = with_yaml_value(with_yaml_value(shipped_text(), "robot_physics.control_loop.rate_hz", "5000"),
                                         "simulation.timestep_s", "3.0e-4");
  EXPECT_NE(error_of(r2).find("robot_physics.control_loop.rate_hz: expected a control period no shorter"), std::string::npos)
      << error_of(r2);
  const std::string u = with_yaml_key(shipped_text(), "robot_physics.reflex", "retract", "true");
  EXPECT_NE(error_of(u).find("robot_physics.reflex.retract: unknown key"), std::string::npos) << error_of(u);
  const std::string l =
      with_yaml_value(shipped_text(), "robot_physics.joint_elasticity.rotor_inertia_kgm2", "[0.606, 0.462, 0.462, 0.206, 0.206, 0.206]");
  EXPECT_NE(error_of(l).find("robot_physics.joint_elasticity.rotor_inertia_kgm2: expected 7 numbers"), std::string::npos)
      << error_of(l);
}

TEST(ExperimentConfigTest, StrikingSpheresAreReadAndChecked) {
  // two spheres, a flow list: [{name, centre_m, radius_m}, ...]
  const auto spheres = [](const std::string& name_b, const std::string& radius_a) {
    return "[{name: a, centre_m: [0, 0.01, 0.095], radius_m: " + radius_a + "}, {name: " + name_b +
           ", centre_m: [0, -0.01, 0.095], radius_m: 0.008}]";
  };
  const ExperimentConfig c = parse_experiment(with_yaml_value(shipped_text(), "strike.primitives", spheres("b", "0.008")), "test.yaml");
  ASSERT_EQ(c.strike.primitives.size(), 2u);
  EXPECT_EQ(c.strike.primitives[1].name, "b");
  EXPECT_DOUBLE_EQ(c.strike.primitives[1].centre_L.y(), -0.01);
  EXPECT_DOUBLE_EQ(c.strike.primitives[0].radius_m, 0.008);
  const std::string e = error_of(with_yaml_value(shipped_text(), "strike.primitives", spheres("a", "0.008")));
  EXPECT_NE(e.find("strike.primitives[1].name: duplicate"), std::string::npos) << e;
  const std::string e2 = error_of(with_yaml_value(shipped_text(), "strike.primitives", spheres("b", "0.5")));
  EXPECT_NE(e2.find("strike.primitives[0].radius_m: expected a value in [0.001, 0.1] m"), std::string::npos) << e2;
}

}  // namespace
}  // namespace mrms::collide

namespace mrms::collide {
namespace {

// The paper's stated MRMs (its Sec. V) come from the file, per configuration, and are optional.
TEST(ExperimentConfigTest, PapersStatedMrmIsReadPerConfiguration) {
  const ExperimentConfig c = parse_experiment(shipped_text(), "test.yaml");
  for (const auto& p : c.paper) EXPECT_DOUBLE_EQ(p.mrm_kg, p.configuration == "q_min" ? 1.38 : 2.75) << p.scenario;
  // rows of one posture must agree: one posture has one MRM
  const std::string clash = with_yaml_value(shipped_text(), "paper[3].mrm_kg", "2.5");
  EXPECT_NE(error_of(clash).find("paper[3].mrm_kg: expected the same value"), std::string::npos) << error_of(clash);
  const std::string negative = with_yaml_value(shipped_text(), "paper[0].mrm_kg", "-1");
  EXPECT_NE(error_of(negative).find("paper[0].mrm_kg: expected a value in [0.001, 1000] kg"), std::string::npos) << error_of(negative);
  // without the key (every row): not given, NaN
  std::string absent = shipped_text();
  for (int i = 0; i < 4; ++i) absent = without_yaml_key(absent, "paper[" + std::to_string(i) + "].mrm_kg");
  const ExperimentConfig a = parse_experiment(absent, "test.yaml");
  for (const auto& p : a.paper) EXPECT_TRUE(std::isnan(p.mrm_kg));
}

}  // namespace
}  // namespace mrms::collide

namespace mrms::collide {
namespace {

// the shipped file without its optional unknowns section, whose study ranges (narrower
// than the parser's) would otherwise refuse the parser's own bounds
std::string without_unknowns(const std::string& text) { return mrms::testing::without_yaml_key(text, "unknowns"); }

std::string variant_error(const std::string& path, const std::string& value) {
  return error_of(mrms::testing::with_yaml_value(without_unknowns(shipped_text()), path, value));
}

TEST(ExperimentConfigTest, RangesAreClosedAtTheirDocumentedBounds) {
  // each bound of experiment_config.h is accepted, the next value beyond it refused naming
  // the key (the sensor rate is 300 Hz in the shipped file)
  const struct {
    const char* path;
    const char* inside;
    const char* outside;
  } cases[] = {
      {"scenarios.I.velocity_mps", "2.0", "2.001"},
      {"scenarios.II.velocity_mps", "0.001", "0.0009"},
      {"rig.sensor.filter_cutoff_hz", "150", "150.001"},
      {"rig.sensor.filter_cutoff_hz", "0", "-1"},
      {"simulation.timestep_s", "1e-6", "9e-7"},
      {"simulation.timestep_s", "3.3e-4", "3.4e-4"},  // 1 / (10 * 300 Hz) = 3.33e-4 s
      {"simulation.ik_step_m", "1e-6", "9e-7"},
      {"perturb.modulus_rel", "0.5", "0.51"},
      {"rig.cover.damping_s_per_m", "10", "10.5"},
      {"approach.after_contact_s", "1.0", "1.1"},
      {"robot.armature_kgm2", "1000", "1000.5"},
      {"paper[0].sd_N", "121.84", "121.85"},  // at most the row's force
  };
  for (const auto& c : cases) {
    EXPECT_EQ(variant_error(c.path, c.inside), "") << c.path << " = " << c.inside;
    EXPECT_NE(variant_error(c.path, c.outside).find(std::string("test.yaml: ") + c.path + ": expected"), std::string::npos)
        << c.path << " = " << c.outside << ": " << variant_error(c.path, c.outside);
  }
}

TEST(ExperimentConfigTest, DuplicateKeysAreRefusedWhereverTheyAre) {
  EXPECT_NE(error_of(shipped_text() + "\nperturb: {velocity_rel: 0.5}\n").find("test.yaml: perturb: duplicate key"),
            std::string::npos);
  const std::string nested = mrms::testing::with_yaml_value(shipped_text(), "rig.sensor", "{rate_hz: 300, rate_hz: 100, filter_cutoff_hz: 50, phase_s: 0}");
  EXPECT_NE(error_of(nested).find("test.yaml: rig.sensor.rate_hz: duplicate key"), std::string::npos) << error_of(nested);
}

}  // namespace
}  // namespace mrms::collide
