// Tests sim/safety/regions.h: the --region spec, the experiment with a region target and
// Annex A's speed limit of the linear two-body model (against the ISO/TS 15066 table's
// numbers worked by hand).
#include "sim/safety/regions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/common/errors.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::safety {
namespace {

TEST(RegionsTest, SpecNamesOneRegionOrAllTwelve) {
  EXPECT_EQ(region_keys("all").size(), 12u);
  EXPECT_EQ(region_keys("chest"), std::vector<std::string>{"chest"});
  EXPECT_THROW(region_keys("knee"), InputError);
  try {
    region_keys("knee");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--region: unknown body region 'knee'"), std::string::npos) << e.what();
  }
}

TEST(RegionsTest, WithRegionReplacesOnlyTheTarget) {
  const collide::ExperimentConfig& base = mrms::testing::shipped_config();
  const collide::ExperimentConfig free = with_region(base, "hand", false);
  EXPECT_EQ(free.target.kind, collide::TargetKind::kBodyRegion);
  EXPECT_EQ(free.target.region, "hand");
  EXPECT_EQ(with_region(base, "hand", true).target.kind, collide::TargetKind::kBodyRegionClamped);
  EXPECT_EQ(free.postures, base.postures);
}

TEST(RegionsTest, Eq16SpeedLimitIsAnnexAsTwoBodyModel) {
  // chest: k = 25 N/mm, m_H = 40 kg, F_qs = 140 N (transient 280 N); a 4 kg robot mass
  const BodyRegion& chest = iso15066_body_region("chest");
  const double mu = 1.0 / (1.0 / 4.0 + 1.0 / 40.0);
  EXPECT_NEAR(eq16_speed_limit_mps(chest, false, 4.0), 280.0 / std::sqrt(mu * 25e3), 1e-12);
  // clamped: the robot's mass alone
  EXPECT_NEAR(eq16_speed_limit_mps(chest, true, 4.0), 280.0 / std::sqrt(4.0 * 25e3), 1e-12);
  // face: no transient contact; clamped against the quasi-static 65 N at 75 N/mm
  const BodyRegion& face = iso15066_body_region("face");
  EXPECT_TRUE(std::isnan(eq16_speed_limit_mps(face, false, 4.0)));
  EXPECT_NEAR(eq16_speed_limit_mps(face, true, 4.0), 65.0 / std::sqrt(4.0 * 75e3), 1e-12);
}

}  // namespace
}  // namespace mrms::safety
