// Tests sim/collide/experiment_config.h: the shipped file loads; bad files name the key.
#include "sim/collide/experiment_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "src/common/errors.h"
#include "tests/support/yaml_edit.h"

namespace mrms::collide {
namespace {

std::string shipped_text() {
  std::ifstream in(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::string& text) {
  try {
    parse_experiment(text, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(collide_ExperimentConfig, ShippedFileLoadsWithThePapersNumbers) {
  const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  ASSERT_EQ(c.paper.size(), 4u);
  EXPECT_DOUBLE_EQ(c.scenario_velocity_mps.at("I"), 0.3);
  EXPECT_DOUBLE_EQ(c.scenario_velocity_mps.at("II"), 0.15);
  EXPECT_DOUBLE_EQ(c.paper[0].force_N, 121.84);
  EXPECT_DOUBLE_EQ(c.postures.at("q_min")[0], 1.81);
  EXPECT_DOUBLE_EQ(c.pendulum.load_mass_kg, 1.0);
  EXPECT_DOUBLE_EQ(c.cover.shore_a, 75.0);
}

TEST(collide_ExperimentConfig, UnknownKeyIsNamed) {
  const std::string t = std::regex_replace(shipped_text(), std::regex("    thickness_m: 0.010  "), "    thicknes_m: 0.010  ");
  // the typo is reported with the key it should have been
  EXPECT_NE(error_of(t).find("rig.cover.thickness_m: missing"), std::string::npos) << error_of(t);
  EXPECT_NE(error_of(t).find("rig.cover.thicknes_m"), std::string::npos) << error_of(t);
  // an extra key next to a complete section is rejected as unknown
  const std::string x = std::regex_replace(shipped_text(), std::regex("  clamp_torque: true"), "  clamp_torque: true\n  gain_boost: 2");
  EXPECT_NE(error_of(x).find("controller.gain_boost: unknown key"), std::string::npos) << error_of(x);
}

TEST(collide_ExperimentConfig, MissingKeyIsNamed) {
  const std::string t = std::regex_replace(shipped_text(), std::regex("  damping_ratio: 1.0 "), "  # removed ");
  EXPECT_NE(error_of(t).find("controller.damping_ratio: missing"), std::string::npos) << error_of(t);
}

TEST(collide_ExperimentConfig, WrongTypeIsNamed) {
  const std::string t = std::regex_replace(shipped_text(), std::regex("length_m: 0.5 "), "length_m: long ");
  EXPECT_NE(error_of(t).find("rig.pendulum.length_m: expected a number, got 'long'"), std::string::npos) << error_of(t);
  const std::string b = std::regex_replace(shipped_text(), std::regex("feedforward: true"), "feedforward: 3");
  EXPECT_NE(error_of(b).find("controller.feedforward: expected true or false"), std::string::npos) << error_of(b);
}

TEST(collide_ExperimentConfig, BadValuesAreNamed) {
  const std::string t = std::regex_replace(shipped_text(), std::regex("law: hertz_layer"), "law: rubbery");
  EXPECT_NE(error_of(t).find("rig.cover.law: expected one of hertz_layer, power, linear"), std::string::npos);
  const std::string f = std::regex_replace(shipped_text(), std::regex("free: \\[modulus_scale\\]"), "free: [colour]");
  EXPECT_NE(error_of(f).find("rig.cover.free"), std::string::npos);
  const std::string p = std::regex_replace(shipped_text(), std::regex("configuration: q_max, force_N: 149.05"),
                                           "configuration: q_mid, force_N: 149.05");
  EXPECT_NE(error_of(p).find("paper[1].configuration: no posture named 'q_mid'"), std::string::npos) << error_of(p);
  EXPECT_NE(error_of("postures: [1, 2").find("not valid YAML"), std::string::npos);
}

}  // namespace
}  // namespace mrms::collide

namespace mrms::collide {
namespace {

std::string variant_error(const std::string& path, const std::string& value) {
  return error_of(mrms::testing::with_yaml_value(shipped_text(), path, value));
}

TEST(collide_ExperimentConfig, RangesAreClosedAtTheirDocumentedBounds) {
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
      {"robot.armature_kgm2", "10", "11"},
      {"paper[0].sd_N", "121.84", "121.85"},  // at most the row's force
  };
  for (const auto& c : cases) {
    EXPECT_EQ(variant_error(c.path, c.inside), "") << c.path << " = " << c.inside;
    EXPECT_NE(variant_error(c.path, c.outside).find(std::string("test.yaml: ") + c.path + ": expected"), std::string::npos)
        << c.path << " = " << c.outside << ": " << variant_error(c.path, c.outside);
  }
}

TEST(collide_ExperimentConfig, DuplicateKeysAreRefusedWhereverTheyAre) {
  EXPECT_NE(error_of(shipped_text() + "\nperturb: {velocity_rel: 0.5}\n").find("test.yaml: perturb: duplicate key"),
            std::string::npos);
  const std::string nested = mrms::testing::with_yaml_value(shipped_text(), "rig.sensor", "{rate_hz: 300, rate_hz: 100, filter_cutoff_hz: 50, phase_s: 0}");
  EXPECT_NE(error_of(nested).find("test.yaml: rig.sensor.rate_hz: duplicate key"), std::string::npos) << error_of(nested);
}

}  // namespace
}  // namespace mrms::collide
