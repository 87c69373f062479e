// Tests sim/studies/sensitivity.h on models with known answers: a model linear in its
// (linear-scale) parameters has one-at-a-time spans and Morris effects equal to its
// coefficients times the ranges, with sigma 0; the design is a proper Morris design; the
// threaded replay gives the serial replay's numbers.
#include "sim/studies/sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/studies/unknowns.h"
#include "src/common/errors.h"

namespace mrms::studies {
using namespace collide;
namespace {

const ExperimentConfig& shipped() {
  static const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  return c;
}

const std::vector<std::string> kLinearParams = {"pendulum.length_m", "plate.mass_kg", "cover.damping_s_per_m"};
// peak_row = 100 + (row + 1) * (c0 x0 + c1 x1 + c2 x2): exact in the parameters
const double kCoef[3] = {10.0, -20.0, 5.0};
double linear_peak(const ExperimentConfig& c, size_t row) {
  double s = 100.0;
  for (size_t j = 0; j < 3; ++j) s += (row + 1.0) * kCoef[j] * unknown_nominal(c, kLinearParams[j]);
  return s;
}
PeakModel linear_model() {
  return [](const ExperimentConfig& c, const std::vector<RowSpec>& rows) {
    std::vector<double> y;
    for (const auto& r : rows) {
      const auto all = all_paper_rows(c);
      for (size_t i = 0; i < all.size(); ++i)
        if (all[i].name() == r.name()) y.push_back(linear_peak(c, i));
    }
    return y;
  };
}

TEST(SensitivityTest, LinearModelGivesItsCoefficientsInBothMethods) {
  SensitivityOptions o;
  o.params = kLinearParams;
  o.morris_trajectories = 7;
  o.threads = 2;
  const SensitivityResult s = run_sensitivity(shipped(), linear_model(), o);
  ASSERT_EQ(s.outputs.size(), 6u);  // 4 rows + 2 ratios
  ASSERT_EQ(s.oat.size(), 3u);
  ASSERT_EQ(s.morris.size(), 3u);
  EXPECT_EQ(s.runs, 1 + 2 * 3 + 7 * 4);
  for (size_t j = 0; j < 3; ++j) {
    const UnknownRange& r = unknown_range(shipped(), kLinearParams[j]);
    for (size_t row = 0; row < 4; ++row) {
      const double expect = (row + 1.0) * kCoef[j] * (r.high - r.low);
      // round-off of sums of ~100 N: 1e-9 relative
      EXPECT_NEAR(s.oat[j].y_high[row] - s.oat[j].y_low[row], expect, 1e-9 * 100) << kLinearParams[j];
      EXPECT_NEAR(s.morris[j].mu[row], expect, 1e-9 * 100) << kLinearParams[j];
      EXPECT_NEAR(s.morris[j].mu_star[row], std::fabs(expect), 1e-9 * 100);
      EXPECT_NEAR(s.morris[j].sigma[row], 0.0, 1e-8);
    }
    // a ratio of two linear functions is not linear: its effects vary (sigma > 0)
    EXPECT_GT(s.morris[j].mu_star[4], 0.0);
  }
  // ratios are q_max / q_min of the same run
  EXPECT_NEAR(s.y_nominal[4], s.y_nominal[1] / s.y_nominal[0], 1e-15);
}

TEST(SensitivityTest, MorrisDesignChangesEachCoordinateOnceByDelta) {
  const int k = 5, r = 4, p = 4;
  const double delta = p / (2.0 * (p - 1));
  const auto pts = morris_design(k, r, p, 3);
  ASSERT_EQ(pts.size(), static_cast<size_t>(r * (k + 1)));
  for (int t = 0; t < r; ++t) {
    std::set<int> changed;
    for (int s = 0; s < k; ++s) {
      const auto& a = pts[static_cast<size_t>(t * (k + 1) + s)];
      const auto& b = pts[static_cast<size_t>(t * (k + 1) + s + 1)];
      int n = 0;
      for (int q = 0; q < k; ++q) {
        if (a[static_cast<size_t>(q)] != b[static_cast<size_t>(q)]) {
          ++n;
          changed.insert(q);
          EXPECT_NEAR(std::fabs(a[static_cast<size_t>(q)] - b[static_cast<size_t>(q)]), delta, 1e-15);
        }
      }
      EXPECT_EQ(n, 1);
      for (double v : b) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
        EXPECT_NEAR(v * (p - 1), std::round(v * (p - 1)), 1e-12) << "on the grid";
      }
    }
    EXPECT_EQ(changed.size(), static_cast<size_t>(k));
  }
  EXPECT_EQ(morris_design(k, r, p, 3), pts) << "seeded";
  EXPECT_NE(morris_design(k, r, p, 4), pts);
}

TEST(SensitivityTest, BadOptionsAreInputErrors) {
  SensitivityOptions o;
  o.morris_levels = 3;
  EXPECT_THROW(run_sensitivity(shipped(), linear_model(), o), InputError);
  o = {};
  o.params = {"pendulum.length_m", "pendulum.length_m"};
  EXPECT_THROW(run_sensitivity(shipped(), linear_model(), o), InputError);
  o = {};
  o.params = {"no.such"};
  EXPECT_THROW(run_sensitivity(shipped(), linear_model(), o), InputError);
  ExperimentConfig bare = shipped();
  bare.unknowns = {};
  EXPECT_THROW(run_sensitivity(bare, linear_model(), SensitivityOptions{}), InputError);
}

TEST(SensitivityTest, ThreadedReplayEqualsSerialReplay) {
  // the replay compiles a MuJoCo model per run: two at once must not interfere
  SensitivityOptions o;
  o.params = {"cover.modulus_scale"};
  o.morris = false;
  o.threads = 1;
  const SensitivityResult serial = run_sensitivity(shipped(), replay_peak_model(), o);
  o.threads = 2;
  const SensitivityResult threaded = run_sensitivity(shipped(), replay_peak_model(), o);
  EXPECT_EQ(serial.oat[0].y_low, threaded.oat[0].y_low);
  EXPECT_EQ(serial.oat[0].y_high, threaded.oat[0].y_high);
  EXPECT_NE(serial.oat[0].y_low, serial.oat[0].y_high);
}

}  // namespace
}  // namespace mrms::studies
