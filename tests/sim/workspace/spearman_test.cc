// Tests sim/workspace/spearman.h against cases worked out by hand.

#include "sim/workspace/spearman.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mrms::workspace {
namespace {

TEST(SpearmanTest, TiesShareTheMeanRank) {
  EXPECT_EQ(fractional_ranks({10, 20, 20, 30}), (std::vector<double>{1, 2.5, 2.5, 4}));
  EXPECT_EQ(fractional_ranks({3, 1, 2}), (std::vector<double>{3, 1, 2}));
  EXPECT_EQ(fractional_ranks({5, 5, 5}), (std::vector<double>{2, 2, 2}));
}

TEST(SpearmanTest, NoTiesMatchesTheTextbookFormula) {
  // d = (-1, 1, -1, 1, 0), sum d^2 = 4: rho = 1 - 6 * 4 / (5 * (25 - 1)) = 0.8
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-15);
}

TEST(SpearmanTest, TiesByHand) {
  // ranks y = (1, 2, 3.5, 5, 3.5); deviations from 3: x (-2,-1,0,1,2), y (-2,-1,.5,2,.5):
  // sum xy = 8, sum xx = 10, sum yy = 9.5 -> rho = 8 / sqrt(95)
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8.0 / std::sqrt(95.0), 1e-15);
}

TEST(SpearmanTest, MonotoneAndReversed) {
  EXPECT_DOUBLE_EQ(spearman_rho({1, 2, 3, 4}, {1, 8, 27, 1000}), 1.0);
  EXPECT_DOUBLE_EQ(spearman_rho({1, 2, 3, 4}, {4, 3, 2, -7}), -1.0);
}

TEST(SpearmanTest, UndefinedAndBadInput) {
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2, 3}, {2, 2, 2})));
  EXPECT_THROW(spearman_rho({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(spearman_rho({1}, {1}), std::invalid_argument);
  EXPECT_THROW(spearman_rho({1, NAN}, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace mrms::workspace
