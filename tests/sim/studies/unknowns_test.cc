// Tests sim/studies/unknowns.h: the shipped file documents every unknown; the section is
// strict; applying values changes exactly the named config fields.
#include "sim/studies/unknowns.h"

#include <gtest/gtest.h>

#include "tests/support/experiment_text.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "src/common/errors.h"

namespace mrms::studies {
using namespace collide;
namespace {

std::string shipped_text() { return mrms::testing::shipped_experiment_text(); }

// The shipped text with the first occurrence of `from` replaced (the test fails if absent).
std::string edited(const std::string& from, const std::string& to) {
  std::string t = shipped_text();
  const size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

// the message of the experiment loader every tool uses (the section read as data, then
// checked against the registry)
std::string error_of(const std::string& text) {
  try {
    studies::parse_experiment(text, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UnknownsTest, ShippedFileDocumentsEveryRegistryEntryWithSourceAndNominalInside) {
  const ExperimentConfig c = parse_experiment(shipped_text(), "table1.yaml");
  ASSERT_EQ(c.unknowns.ranges.size(), unknown_registry().size());
  for (const auto& p : unknown_registry()) {
    const UnknownRange& r = unknown_range(c, p.name);
    EXPECT_FALSE(r.source.empty()) << p.name;
    const double x = unknown_nominal(c, p.name);
    EXPECT_GE(x, r.low) << p.name;
    EXPECT_LE(x, r.high) << p.name;
    EXPECT_EQ(p.boolean, r.scale == "boolean") << p.name;
  }
  EXPECT_TRUE(c.unknowns.free.empty()) << "the shipped prior is fitted on nothing";
}

TEST(UnknownsTest, FileWithoutSectionStillLoads) {
  std::string t = shipped_text();
  t = t.substr(0, t.find("\nunknowns:"));
  const ExperimentConfig c = parse_experiment(t, "old.yaml");
  EXPECT_TRUE(c.unknowns.ranges.empty());
  EXPECT_THROW(unknown_range(c, "pendulum.length_m"), InputError);
}

TEST(UnknownsTest, StrictSectionNamesTheKey) {
  EXPECT_NE(error_of(edited("    pendulum.length_m: {low: 0.3,", "    pendulum.lenght_m: {low: 0.3,")).find("unknowns.ranges.pendulum.lenght_m: unknown parameter"),
            std::string::npos);
  // dropping an entry: every registry entry must be documented
  {
    std::string t = shipped_text();
    const size_t a = t.find("    plate.mass_kg:");
    t.erase(a, t.find('\n', a) - a + 1);
    EXPECT_NE(error_of(t).find("unknowns.ranges.plate.mass_kg: missing"), std::string::npos) << error_of(t);
  }
  EXPECT_NE(error_of(edited("{low: 0.3, high: 1.0, scale: linear,", "{low: 0.3, high: 1.0, scale: linear, sauce: x,"))
                .find("unknowns.ranges.pendulum.length_m.sauce: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(edited("{low: 0.3, high: 1.0,", "{low: 1.0, high: 0.3,")).find("expected low < high"), std::string::npos);
  EXPECT_NE(error_of(edited("{low: 0.3, high: 1.0,", "{low: 0.6, high: 1.0,")).find("lies outside [0.6, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(edited("{low: 0.005, high: 0.05, scale: log", "{low: 0, high: 0.05, scale: log"))
                .find("strike.impactor_radius_m.low: expected a value > 0 for scale log"),
            std::string::npos);
  EXPECT_NE(error_of(edited("{low: 0, high: 1, scale: boolean, source: \"model", "{low: 0, high: 1, scale: linear, source: \"model"))
                .find("controller.feedforward.scale: expected boolean"),
            std::string::npos);
  EXPECT_NE(error_of(edited("  free: []                   # what", "  free: [controller.feedforward]  # what"))
                .find("is a switch"),
            std::string::npos);
  EXPECT_NE(error_of(edited("  free: []                   # what", "  free: [cover.hardness]  # what"))
                .find("unknowns.free[0]: 'cover.hardness' is not a documented unknown"),
            std::string::npos);
  EXPECT_NE(error_of(edited("source: \"pivot to plate centre of the CSM device (Kirschner et al. 2021), geometry not published: bench-top devices of 0.3-1 m\"", "source: \" \""))
                .find("pendulum.length_m.source: expected a non-empty source"),
            std::string::npos);
}

TEST(UnknownsTest, ApplySetsExactlyTheNamedFields) {
  const ExperimentConfig base = parse_experiment(shipped_text(), "table1.yaml");
  const ExperimentConfig c = apply_unknowns(base, {"pendulum.length_m", "controller.stiffness_scale", "sensor.phase_fraction"},
                                            {0.8, 0.5, 0.25});
  EXPECT_DOUBLE_EQ(c.pendulum.length_m, 0.8);
  for (size_t i = 0; i < c.controller.stiffness_Nm_per_rad.size(); ++i)
    EXPECT_DOUBLE_EQ(c.controller.stiffness_Nm_per_rad[i], 0.5 * base.controller.stiffness_Nm_per_rad[i]);
  EXPECT_DOUBLE_EQ(c.sensor.phase_s, 0.25 / 300.0);
  EXPECT_DOUBLE_EQ(c.pendulum.arm_mass_kg, base.pendulum.arm_mass_kg);
  // direction: azimuth 90 deg, elevation 0 is +y0; nominal values leave tool_z untouched
  const ExperimentConfig d = apply_unknowns(base, {"strike.azimuth_deg"}, {90.0});
  EXPECT_EQ(d.strike.direction_mode, DirectionMode::kVector);
  EXPECT_NEAR(d.strike.direction_W.y(), 1.0, 1e-15);
  EXPECT_NEAR(d.strike.direction_W.x(), 0.0, 1e-15);
  const ExperimentConfig e = apply_unknowns(base, {"strike.azimuth_deg", "strike.elevation_deg"}, {0.0, 0.0});
  EXPECT_EQ(e.strike.direction_mode, DirectionMode::kToolZ);
  const ExperimentConfig f = apply_unknowns(base, {"strike.elevation_deg", "strike.azimuth_deg"}, {30.0, 45.0});
  EXPECT_NEAR(unknown_nominal(f, "strike.azimuth_deg"), 45.0, 1e-12);
  EXPECT_NEAR(unknown_nominal(f, "strike.elevation_deg"), 30.0, 1e-12);
  EXPECT_NEAR(f.strike.direction_W.z(), 0.5, 1e-15);
  EXPECT_THROW(apply_unknowns(base, {"nope"}, {1.0}), InputError);
  EXPECT_THROW(apply_unknowns(base, {"pendulum.length_m"}, {}), InputError);
}

TEST(UnknownsTest, UnitMappingRoundTripsLinearAndLog) {
  const UnknownRange lin{"x", 2.0, 6.0, "linear", "s"}, lg{"y", 0.01, 1.0, "log", "s"};
  EXPECT_DOUBLE_EQ(from_unit(lin, 0.25), 3.0);
  EXPECT_NEAR(from_unit(lg, 0.5), 0.1, 1e-15);  // the geometric mean
  for (double u : {0.0, 0.3, 1.0}) {
    EXPECT_NEAR(to_unit(lin, from_unit(lin, u)), u, 1e-15);
    EXPECT_NEAR(to_unit(lg, from_unit(lg, u)), u, 1e-15);
  }
  const UnknownRange b{"b", 0.0, 1.0, "boolean", "s"};
  EXPECT_EQ(from_unit(b, 0.49), 0.0);
  EXPECT_EQ(from_unit(b, 0.5), 1.0);
}

}  // namespace
}  // namespace mrms::studies

namespace mrms::studies {
using namespace collide;
namespace {

TEST(collide_Unknowns, RobotPhysicsEntriesSetTheirOptions) {
  const ExperimentConfig base = parse_experiment(shipped_text(), "table1.yaml");
  // the shipped prior has every robot_physics option off
  for (const char* n : {"robot_physics.joint_elasticity", "robot_physics.control_loop_1khz", "robot_physics.torque_rate_limit",
                        "robot_physics.reflex"}) {
    EXPECT_TRUE(find_unknown(n).boolean) << n;
    EXPECT_EQ(unknown_nominal(base, n), 0.0) << n;
  }
  const ExperimentConfig c = apply_unknowns(
      base,
      {"robot_physics.joint_elasticity", "robot_physics.joint_stiffness_scale", "robot_physics.rotor_inertia_scale",
       "robot_physics.control_loop_1khz", "robot_physics.torque_rate_limit", "robot_physics.reflex",
       "robot_physics.reflex_threshold_scale"},
      {1.0, 3.0, 0.5, 1.0, 1.0, 1.0, 2.0});
  EXPECT_TRUE(c.physics.elasticity.enabled);
  for (size_t i = 0; i < c.physics.elasticity.stiffness_Nm_per_rad.size(); ++i) {
    EXPECT_DOUBLE_EQ(c.physics.elasticity.stiffness_Nm_per_rad[i], 3.0 * base.physics.elasticity.stiffness_Nm_per_rad[i]);
    EXPECT_DOUBLE_EQ(c.physics.elasticity.rotor_inertia_kgm2[i], 0.5 * base.physics.elasticity.rotor_inertia_kgm2[i]);
    EXPECT_DOUBLE_EQ(c.physics.reflex.joint_torque_threshold_Nm[i], 2.0 * base.physics.reflex.joint_torque_threshold_Nm[i]);
  }
  // libfranka's 1 kHz cycle and kMaxTorqueRate
  EXPECT_EQ(c.physics.control_loop.rate_hz, 1000.0);
  EXPECT_EQ(c.physics.control_loop.torque_rate_limit_Nm_per_s, 1000.0);
  EXPECT_TRUE(c.physics.reflex.enabled);
  EXPECT_DOUBLE_EQ(c.physics.reflex.force_threshold_N, 2.0 * base.physics.reflex.force_threshold_N);
  // and back off
  const ExperimentConfig d = apply_unknowns(c, {"robot_physics.control_loop_1khz", "robot_physics.torque_rate_limit"}, {0.0, 0.0});
  EXPECT_EQ(d.physics.control_loop.rate_hz, 0.0);
  EXPECT_EQ(d.physics.control_loop.torque_rate_limit_Nm_per_s, 0.0);
}

TEST(collide_Unknowns, CandidateSetsAreReadInFileOrderAndStrictly) {
  const ExperimentConfig c = parse_experiment(shipped_text(), "table1.yaml");
  ASSERT_FALSE(c.unknowns.candidates.empty());
  EXPECT_EQ(c.unknowns.candidates.front().first, "direction");
  EXPECT_EQ(c.unknowns.candidates.front().second, (std::vector<std::string>{"strike.azimuth_deg", "strike.elevation_deg"}));
  for (const auto& [name, params] : c.unknowns.candidates)
    for (const auto& p : params) EXPECT_FALSE(find_unknown(p).boolean) << name << ": " << p;
  const std::string line = "    direction: [strike.azimuth_deg, strike.elevation_deg]";
  EXPECT_NE(error_of(edited(line, "    direction: [strike.azimuth_deg, strike.azimut_deg]"))
                .find("unknowns.candidates.direction[1]: 'strike.azimut_deg' is not a documented unknown"),
            std::string::npos);
  EXPECT_NE(error_of(edited(line, "    direction: [strike.azimuth_deg, strike.azimuth_deg]")).find("named twice"),
            std::string::npos);
  EXPECT_NE(error_of(edited(line, "    direction: [robot_physics.reflex]")).find("is a switch"), std::string::npos);
  EXPECT_NE(error_of(edited(line, "    direction: []")).find("unknowns.candidates.direction: expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of(edited(line, "    \"a b\": [strike.azimuth_deg]")).find("expected a name without spaces"),
            std::string::npos);
  EXPECT_NE(error_of(edited("  candidates:\n", "  candidate:\n")).find("unknowns.candidate: unknown key"), std::string::npos);
}

}  // namespace
}  // namespace mrms::studies
