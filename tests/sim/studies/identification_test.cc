// Tests sim/studies/identification.h: on rows generated from a model at known parameter
// values the multi-start fit recovers them; the held-out rows never enter the fit.
#include "sim/studies/identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>

#include "sim/studies/unknowns.h"
#include "src/common/errors.h"

namespace mrms::studies {
using namespace collide;
namespace {

const ExperimentConfig& shipped() {
  static const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  return c;
}

// eq. (16)-like: F = v sqrt(K mu) with K from the modulus scale and a row-dependent mass that
// the plate mass shifts differently per posture (so two parameters are identifiable from 3 rows)
double analytic_peak(const ExperimentConfig& c, const RowSpec& r) {
  const double k = 2.0e5 * c.cover.modulus_scale;
  const double m = (r.configuration == "q_min" ? 1.0 : 1.6) + (r.configuration == "q_min" ? 0.5 : 2.0) * c.pendulum.plate_mass_kg;
  return c.scenario_velocity_mps.at(r.scenario) * std::sqrt(k * m);
}
PeakModel analytic_model() {
  return [](const ExperimentConfig& c, const std::vector<RowSpec>& rows) {
    std::vector<double> y;
    for (const auto& r : rows) y.push_back(analytic_peak(c, r));
    return y;
  };
}

ExperimentConfig with_rows_from(const ExperimentConfig& truth, const ExperimentConfig& base) {
  ExperimentConfig c = base;
  for (auto& p : c.paper) p.force_N = analytic_peak(truth, {p.scenario, p.configuration});
  return c;
}

TEST(IdentificationTest, RecoversKnownParametersFromSyntheticRows) {
  const std::vector<std::string> free = {"cover.modulus_scale", "plate.mass_kg"};
  const ExperimentConfig truth = apply_unknowns(shipped(), free, {1.4, 0.55});
  const ExperimentConfig cfg = with_rows_from(truth, shipped());
  FitOptions o;
  o.starts = 4;
  o.max_evals_per_start = 400;
  o.xtol_unit = 1e-7;
  const auto rows = all_paper_rows(cfg);
  const FitResult f = fit_unknowns(cfg, "synthetic", free, {rows[0], rows[1], rows[2]}, analytic_model(), o);
  // the simplex stops at 1e-7 in the unit cube: values to ~1e-6 relative
  EXPECT_NEAR(f.values[0], 1.4, 1e-5);
  EXPECT_NEAR(f.values[1], 0.55, 1e-5);
  EXPECT_FALSE(f.any_at_bound());
  ASSERT_EQ(f.held_out_rows.size(), 1u);
  EXPECT_EQ(f.held_out_rows[0].name(), rows[3].name());
  EXPECT_LT(f.max_abs_held_out_error(), 1e-5);
  EXPECT_TRUE(f.reproduces());
}

TEST(IdentificationTest, HeldOutRowsNeverEnterTheFit) {
  const std::vector<std::string> free = {"cover.modulus_scale", "plate.mass_kg"};
  const ExperimentConfig truth = apply_unknowns(shipped(), free, {1.2, 0.3});
  ExperimentConfig cfg = with_rows_from(truth, shipped());
  const auto rows = all_paper_rows(cfg);
  const std::vector<RowSpec> fit = {rows[0], rows[2]};
  std::vector<std::vector<std::string>> calls;
  std::mutex m;
  const PeakModel base = analytic_model();
  PeakModel recording = [&](const ExperimentConfig& c, const std::vector<RowSpec>& r) {
    std::lock_guard<std::mutex> lock(m);
    std::vector<std::string> names;
    for (const auto& x : r) names.push_back(x.name());
    calls.push_back(names);
    return base(c, r);
  };
  FitOptions o;
  o.starts = 3;
  o.max_evals_per_start = 50;
  o.threads = 1;  // calls in order
  const FitResult f1 = fit_unknowns(cfg, "a", free, fit, recording, o);
  // every call but the last asks for exactly the fit rows; the last for exactly the held-out ones
  ASSERT_GE(calls.size(), 3u);
  for (size_t i = 0; i + 1 < calls.size(); ++i)
    EXPECT_EQ(calls[i], (std::vector<std::string>{rows[0].name(), rows[2].name()})) << "call " << i;
  EXPECT_EQ(calls.back(), (std::vector<std::string>{rows[1].name(), rows[3].name()}));
  // absurd paper values on the held-out rows change nothing in the fit
  cfg.paper[1].force_N *= 50;
  cfg.paper[3].force_N *= 0.01;
  const FitResult f2 = fit_unknowns(cfg, "a", free, fit, base, o);
  EXPECT_EQ(f1.values, f2.values);
  EXPECT_EQ(f1.evaluations, f2.evaluations);
  EXPECT_GT(f2.max_abs_held_out_error(), 0.9);
  EXPECT_FALSE(f2.reproduces());
}

TEST(IdentificationTest, PriorFitsNothingAndHoldsOutEveryRow) {
  const FitResult f = fit_unknowns(shipped(), "prior", {}, {}, analytic_model(), FitOptions{});
  EXPECT_TRUE(f.free.empty());
  EXPECT_EQ(f.held_out_rows.size(), 4u);
  EXPECT_EQ(f.evaluations, 0);
  EXPECT_EQ(f.ratio.size(), 2u);
}

TEST(IdentificationTest, AtBoundIsFlaggedAndNotPlausible) {
  // the truth lies beyond the documented range: the fit ends at the bound
  ExperimentConfig cfg = with_rows_from(apply_unknowns(shipped(), {"cover.modulus_scale"}, {3.0}), shipped());
  FitOptions o;
  o.starts = 2;
  o.max_evals_per_start = 80;
  const auto rows = all_paper_rows(cfg);
  const FitResult f = fit_unknowns(cfg, "beyond", {"cover.modulus_scale"}, {rows[0]}, analytic_model(), o);
  EXPECT_NEAR(f.values[0], unknown_range(cfg, "cover.modulus_scale").high, 1e-9);
  EXPECT_TRUE(f.any_at_bound());
  EXPECT_FALSE(f.plausible());
  EXPECT_NE(candidates_verdict({f}).find("no plausible set fits"), std::string::npos);
}

TEST(IdentificationTest, BadRequestsAreInputErrors) {
  const auto rows = all_paper_rows(shipped());
  EXPECT_THROW(fit_unknowns(shipped(), "x", {"controller.feedforward"}, {rows[0]}, analytic_model(), {}), InputError);
  EXPECT_THROW(fit_unknowns(shipped(), "x", {"cover.modulus_scale"}, {rows[0], rows[0]}, analytic_model(), {}), InputError);
  EXPECT_THROW(fit_unknowns(shipped(), "x", {"cover.modulus_scale", "cover.modulus_scale"}, {rows[0]}, analytic_model(), {}),
               InputError);
  EXPECT_THROW(fit_unknowns(shipped(), "x", {"cover.modulus_scale"}, {}, analytic_model(), {}), InputError);
}

// The synthetic rows are the model's forces at the given values, row by row (the route of
// with_rows_from above, which sets them one at a time), and nothing else of the file changes.
TEST(IdentificationTest, SyntheticRowsAreTheModelsForcesAtTheValues) {
  const std::vector<std::string> names = {"cover.modulus_scale", "plate.mass_kg"};
  const ExperimentConfig c = with_synthetic_rows(shipped(), names, {1.4, 0.55}, analytic_model());
  const ExperimentConfig expected = with_rows_from(apply_unknowns(shipped(), names, {1.4, 0.55}), shipped());
  ASSERT_EQ(c.paper.size(), shipped().paper.size());
  for (size_t i = 0; i < c.paper.size(); ++i) {
    EXPECT_EQ(c.paper[i].force_N, expected.paper[i].force_N) << i;
    EXPECT_NE(c.paper[i].force_N, shipped().paper[i].force_N) << i;
    EXPECT_EQ(c.paper[i].sd_N, shipped().paper[i].sd_N) << i;
  }
  // only the rows: the unknowns themselves keep the file's values
  EXPECT_EQ(c.cover.modulus_scale, shipped().cover.modulus_scale);
  EXPECT_EQ(c.pendulum.plate_mass_kg, shipped().pendulum.plate_mass_kg);
}

// The prior first, then each set on each row set in order, each fit the one fit_unknowns
// gives on its own; progress is told of every fit but the prior's.
TEST(IdentificationTest, ParameterSetsFitThePriorThenEverySetOnEveryRowSet) {
  const ExperimentConfig cfg = shipped();
  const std::vector<ParameterSet> sets = {{"cover", {"cover.modulus_scale"}}, {"plate", {"plate.mass_kg"}}};
  const auto row_sets = leave_one_out_row_sets(cfg);
  FitOptions o;
  o.starts = 2;
  o.max_evals_per_start = 6;
  std::vector<std::string> told;
  const auto fits = fit_parameter_sets(cfg, sets, row_sets, analytic_model(), o,
                                       [&](const std::string& name, size_t rows, const FitResult& f) {
                                         told.push_back(name + "/" + std::to_string(rows) + "/" + f.set_name);
                                       });
  ASSERT_EQ(fits.size(), 1 + sets.size() * row_sets.size());
  EXPECT_EQ(fits[0].set_name, "prior");
  EXPECT_TRUE(fits[0].free.empty());
  ASSERT_EQ(told.size(), sets.size() * row_sets.size());
  for (size_t s = 0; s < sets.size(); ++s)
    for (size_t r = 0; r < row_sets.size(); ++r) {
      const FitResult& f = fits[1 + s * row_sets.size() + r];
      const FitResult alone = fit_unknowns(cfg, sets[s].first, sets[s].second, row_sets[r], analytic_model(), o);
      EXPECT_EQ(f.set_name, sets[s].first);
      EXPECT_EQ(f.values, alone.values);
      ASSERT_EQ(f.held_out_rows.size(), 1u);
      EXPECT_EQ(f.held_out_rows[0].name(), alone.held_out_rows[0].name());
      EXPECT_EQ(told[s * row_sets.size() + r], sets[s].first + "/" + std::to_string(row_sets[r].size()) + "/" + sets[s].first);
    }
  // an empty progress is allowed
  EXPECT_EQ(fit_parameter_sets(cfg, {}, row_sets, analytic_model(), o).size(), 1u);
}

}  // namespace
}  // namespace mrms::studies
