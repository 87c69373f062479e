// Tests sim/collide/experiment_config.h: the shipped file loads; bad files name the key.
#include "sim/collide/experiment_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "src/common/errors.h"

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

// The paper's stated MRMs (its Sec. V) come from the file, per configuration, and are optional.
TEST(collide_ExperimentConfig, PapersStatedMrmIsReadPerConfiguration) {
  const ExperimentConfig c = parse_experiment(shipped_text(), "test.yaml");
  for (const auto& p : c.paper) EXPECT_DOUBLE_EQ(p.mrm_kg, p.configuration == "q_min" ? 1.38 : 2.75) << p.scenario;
  // rows of one posture must agree: one posture has one MRM
  const std::string clash = std::regex_replace(shipped_text(), std::regex("sd_N: 1.28, mrm_kg: 2.75"), "sd_N: 1.28, mrm_kg: 2.5");
  EXPECT_NE(error_of(clash).find("paper[3].mrm_kg: expected the same value"), std::string::npos) << error_of(clash);
  const std::string negative = std::regex_replace(shipped_text(), std::regex("sd_N: 1.72, mrm_kg: 1.38"), "sd_N: 1.72, mrm_kg: -1");
  EXPECT_NE(error_of(negative).find("paper[0].mrm_kg: expected a value > 0"), std::string::npos) << error_of(negative);
  // without the key (every row): not given, NaN
  const std::string absent = std::regex_replace(shipped_text(), std::regex(", mrm_kg: [0-9.]+"), "");
  const ExperimentConfig a = parse_experiment(absent, "test.yaml");
  for (const auto& p : a.paper) EXPECT_TRUE(std::isnan(p.mrm_kg));
}

}  // namespace
}  // namespace mrms::collide
