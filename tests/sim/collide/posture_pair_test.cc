// The ratio's postures: one rule (the lowest and the highest MRM of a scenario's paper rows,
// stated or ours, never mixed) whatever the postures are named, for every caller.
#include "sim/collide/posture_pair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/studies/direction_map.h"
#include "sim/collide/rig.h"
#include "sim/studies/peak_model.h"
#include "sim/collide/table1.h"
#include "src/common/errors.h"
#include "src/robot/posture_metrics.h"
#include "tests/support/experiment_text.h"
#include "tests/support/shipped_experiment.h"
#include "tests/support/yaml_edit.h"

namespace mrms::collide {
using namespace studies;  // the studies use the same rule and pairs
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PosturePairTest, LowHighMrmTakesTheStatedMassesOnlyWhenEveryRowStatesOne) {
  int asked = 0;
  const auto ours = [&](size_t i) {
    ++asked;
    return std::vector<double>{5.0, 1.0, 3.0}[i];
  };
  // stated: 2.0 < 4.0 < 6.0 although ours orders them otherwise
  auto p = low_high_mrm({4.0, 2.0, 6.0}, ours);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->first, 1u);
  EXPECT_EQ(p->second, 2u);
  EXPECT_EQ(asked, 0);
  // one row without: ours for all three (1.0 lowest at 1, 5.0 highest at 0)
  p = low_high_mrm({4.0, kNaN, 6.0}, ours);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->first, 1u);
  EXPECT_EQ(p->second, 0u);
  EXPECT_EQ(asked, 3);
  // ties keep the first row; no difference or a single row: no pair
  p = low_high_mrm({1.0, 1.0, 2.0, 2.0}, ours);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->first, 0u);
  EXPECT_EQ(p->second, 2u);
  EXPECT_FALSE(low_high_mrm({1.5, 1.5}, ours));
  EXPECT_FALSE(low_high_mrm({1.5}, ours));
  EXPECT_FALSE(low_high_mrm({}, ours));
}

// An experiment whose postures are not called q_min / q_max, listed high MRM first
ExperimentConfig renamed() {
  ExperimentConfig c = testing::shipped_config();
  c.postures = {{"tucked", c.postures.at("q_max")}, {"stretched", c.postures.at("q_min")}};
  c.paper = {{"I", "tucked", 150.0, 1.0, 2.75}, {"I", "stretched", 120.0, 1.0, 1.38},
             {"II", "tucked", 60.0, 1.0, 2.75}, {"II", "stretched", 40.0, 1.0, 1.38}};
  return c;
}

TEST(PosturePairTest, PairsFollowTheDeclaredNamesAndTheirStatedMrm) {
  const std::vector<PosturePair> pairs = posture_pairs(renamed());
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].scenario, "I");
  EXPECT_EQ(pairs[0].low, "stretched");
  EXPECT_EQ(pairs[0].high, "tucked");
  EXPECT_DOUBLE_EQ(pairs[0].paper_ratio(), 150.0 / 120.0);
  EXPECT_DOUBLE_EQ(pairs[0].velocity_mps, 0.3);
  EXPECT_DOUBLE_EQ(pairs[1].paper_ratio(), 60.0 / 40.0);
  EXPECT_EQ(ratio_label(pairs), "tucked / stretched");
  // the studies and the map use the same pair
  EXPECT_EQ(ratio_scenarios(renamed()), (std::vector<std::string>{"I", "II"}));
  const std::vector<double> r = high_low_ratios(renamed(), {150.0, 100.0, 60.0, 30.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0], 1.5);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
  const RatioRows rr = ratio_rows(renamed());
  EXPECT_EQ(rr.low, "stretched");
  EXPECT_EQ(rr.high, "tucked");
  EXPECT_EQ(rr.paper_ratio, (std::vector<double>{150.0 / 120.0, 60.0 / 40.0}));
}

// Without a stated MRM the robot's own MRM at the striking point orders the postures: the
// shipped pair's (our MRM is larger at q_max at the TCP, as the paper's)
TEST(PosturePairTest, WithoutStatedMrmOursAtTheStrikingPointDecides) {
  ExperimentConfig c = renamed();
  for (auto& p : c.paper) p.mrm_kg = kNaN;
  const Robot& robot = testing::shipped_robot();
  RobotKinematics kin(robot);
  auto ours = [&](const std::string& name) {
    const Eigen::VectorXd& q = c.postures.at(name);
    return posture_metrics(kin, q, strike_frame(c, robot, q).poi).mrm_kg;
  };
  const bool stretched_lower = ours("stretched") < ours("tucked");
  const std::vector<PosturePair> pairs = posture_pairs(c);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].low, stretched_lower ? "stretched" : "tucked");
  EXPECT_EQ(pairs[0].high, stretched_lower ? "tucked" : "stretched");
  // a stated MRM that reverses ours is taken (its rows all state one)
  c.paper[0].mrm_kg = stretched_lower ? 1.0 : 2.0;
  c.paper[1].mrm_kg = stretched_lower ? 2.0 : 1.0;
  const std::vector<PosturePair> mixed = posture_pairs(c);
  EXPECT_EQ(mixed[0].low, pairs[0].high);
  EXPECT_EQ(mixed[1].low, pairs[1].low);  // scenario II still states none: ours
  EXPECT_EQ(ratio_label(mixed), "higher / lower MRM posture");
  // the map needs one pair for all its scenarios
  try {
    ratio_rows(c);
    FAIL() << "scenarios with different pairs were accepted by the map";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one pair of postures in every scenario"), std::string::npos) << e.what();
  }
}

TEST(PosturePairTest, AScenarioWithoutTwoPosturesHasNoPair) {
  ExperimentConfig c = renamed();
  c.paper.erase(c.paper.begin() + 3);  // II keeps only "tucked"
  const std::vector<PosturePair> pairs = posture_pairs(c);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].scenario, "I");
  c.paper = {c.paper[0]};
  EXPECT_TRUE(posture_pairs(c).empty());
  EXPECT_THROW(ratio_rows(c), InputError);
}

TEST(PosturePairTest, TableOneLabelsItsRatiosWithThePostureNames) {
  Table1 t;
  t.ratios.push_back({"I", 1.2, 1.1, 1.1, 1.3, 1.2, 2.0, 1.9, "stretched", "tucked"});
  EXPECT_NE(table1_md(t).find("Force ratio tucked / stretched:"), std::string::npos) << table1_md(t);
  EXPECT_NE(table1_text(t).find("force ratio tucked/stretched:"), std::string::npos) << table1_text(t);
  t.ratios.push_back({"II", 1.2, 1.1, 1.1, 1.3, 1.2, 2.0, 1.9, "tucked", "stretched"});
  EXPECT_NE(table1_md(t).find("Force ratio higher / lower MRM posture:"), std::string::npos) << table1_md(t);
}

TEST(PosturePairTest, ExperimentRefusesNamesThatCannotNameFiles) {
  const std::string text = testing::shipped_experiment_text();
  for (const char* bad : {"../up", "a/b", "a,b", "I:q", ".hidden", "-x", "white space"}) {
    const std::string t = testing::with_yaml_key(text, "postures", bad, "[0, 0, 0, 0, 0, 0, 0]");
    try {
      parse_experiment(t, "x.yaml");
      FAIL() << "posture name '" << bad << "' was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("postures.") + bad + ": expected a posture name"), std::string::npos)
          << e.what();
    }
  }
  const std::string t = testing::with_yaml_key(text, "scenarios", "I I", "{velocity_mps: 0.1}");
  EXPECT_THROW(parse_experiment(t, "x.yaml"), InputError);
  EXPECT_NO_THROW(parse_experiment(testing::with_yaml_key(text, "postures", "q_mid-2.b", "[0, 0, 0, -1, 0, 1, 0]"), "x.yaml"));
}

// A calibration without --fit fits on the experiment's first row, whatever it is named
TEST(PosturePairTest, TheDefaultFitRowIsTheFirstPaperRow) {
  ExperimentConfig c = renamed();
  EXPECT_EQ(default_fit_row(c).name(), "I:tucked");
  c.paper.clear();
  EXPECT_THROW(default_fit_row(c), InputError);
  EXPECT_EQ(default_fit_row(testing::shipped_config()).name(), "I:q_min");
}

}  // namespace
}  // namespace mrms::collide
