// Tests sim/report/explain_report.h: the conclusion follows the evidence it is given (every
// branch), the fast level writes exactly the files it announces and reports the map's own
// maxima, and the full level on a small study runs every part and judges the candidates on
// the rows they were not fitted on.
#include "sim/report/explain_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/studies/direction_map.h"
#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "tests/support/tool_run.h"

namespace mrms::report {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

ExplanationEvidence evidence_short_of_the_paper() {
  ExplanationEvidence e;
  e.scenarios = {"I", "II"};
  e.paper_ratio = {1.223, 1.441};
  e.eq16_max_ratio = {1.06, 1.06};
  e.sim_map_max_ratio = {NAN, NAN};
  e.sensitivity_max_ratio = {NAN, NAN};
  return e;
}

TEST(report_Explanation, ConclusionFollowsTheEvidence) {
  // the map alone, short of the paper: no claim about unknowns that were not varied
  ExplanationEvidence e = evidence_short_of_the_paper();
  std::string c = joined(explanation_conclusion(e));
  EXPECT_NE(c.find("I 1.223, II 1.441"), std::string::npos) << c;
  EXPECT_NE(c.find("I 1.060, II 1.060"), std::string::npos) << c;
  EXPECT_NE(c.find("no striking direction at the mapped point"), std::string::npos) << c;
  EXPECT_EQ(c.find("any unknown"), std::string::npos) << c;
  EXPECT_EQ(c.find("What would have to be true"), std::string::npos) << c;

  // the sensitivity reached further than the map: the larger value is reported
  e.sensitivity_ran = true;
  e.sensitivity_max_ratio = {1.10, 1.30};
  e.candidates_ran = true;
  e.best_candidate = "cover (held out I:q_min)";
  e.best_candidate_ratio = {1.13, 1.21};
  c = joined(explanation_conclusion(e));
  EXPECT_NE(c.find("I 1.100, II 1.300"), std::string::npos) << c;
  EXPECT_NE(c.find("alone or together"), std::string::npos) << c;
  EXPECT_NE(c.find("No plausible candidate"), std::string::npos) << c;
  EXPECT_NE(c.find("cover (held out I:q_min), gives ratios I 1.130, II 1.210"), std::string::npos) << c;
  EXPECT_NE(c.find("What would have to be true"), std::string::npos) << c;
  EXPECT_NE(c.find("differ by 0.218"), std::string::npos) << c;

  // a route within the tolerance of one paper ratio: not "none reaches"
  e.sensitivity_max_ratio = {1.20, 1.30};
  c = joined(explanation_conclusion(e));
  EXPECT_EQ(c.find("None reaches"), std::string::npos) << c;

  // a direction that reproduces both, and a reproducing candidate: said as candidates
  e.direction_match = true;
  e.reproducing_candidates = {"struck_mass"};
  c = joined(explanation_conclusion(e));
  EXPECT_NE(c.find("candidate explanation, not a finding"), std::string::npos) << c;
  EXPECT_NE(c.find("Plausible candidates reproduce held-out rows within the tolerances: struck_mass"), std::string::npos) << c;
  EXPECT_EQ(c.find("What would have to be true"), std::string::npos) << c;
}

TEST(report_Explanation, LevelsParseStrictly) {
  EXPECT_EQ(parse_explain_level("none"), ExplainLevel::kNone);
  EXPECT_EQ(parse_explain_level("fast"), ExplainLevel::kFast);
  EXPECT_EQ(parse_explain_level("full"), ExplainLevel::kFull);
  for (const char* bad : {"", "Full", "fast ", "all"}) {
    try {
      parse_explain_level(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--explain: expected none, fast or full"), std::string::npos) << e.what();
    }
  }
}

const collide::ExperimentConfig& shipped() {
  static const collide::ExperimentConfig c = collide::load_experiment(default_experiment_path());
  return c;
}

std::set<std::string> files_below(const fs::path& dir) {
  std::set<std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) s.insert(fs::relative(e.path(), dir).string());
  return s;
}

TEST(report_Explanation, FastLevelWritesWhatItAnnouncesAndReportsTheMapsMaximum) {
  const Robot robot(shipped().robot);
  ExplainOptions o;
  o.level = ExplainLevel::kFast;
  o.plots = false;
  const fs::path out = mrms::testing::fresh_temp_dir("explain_fast");
  const Explanation ex = write_explanation(out, shipped(), robot, o);
  const auto planned = explanation_output_files(shipped(), o);
  EXPECT_EQ(files_below(out), std::set<std::string>(planned.begin(), planned.end()));
  ASSERT_FALSE(ex.section.direction_map.empty());
  EXPECT_TRUE(ex.section.sensitivity.empty());
  EXPECT_TRUE(ex.section.candidates.empty());
  ASSERT_FALSE(ex.section.conclusion.empty());
  // the conclusion's largest ratio I, recomputed from the CSV the map wrote: the maximum of
  // eq16_ratio_I over the directions where the rig and the leading checks pass
  std::ifstream csv(out / "why/map_eq16_tcp.csv");
  std::string line, header;
  while (std::getline(csv, line) && line.rfind('#', 0) == 0) {
  }
  header = line;
  std::vector<std::string> cols;
  {
    std::istringstream h(header);
    std::string c;
    while (std::getline(h, c, ',')) cols.push_back(c);
  }
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return i;
    ADD_FAILURE() << "no column " << name << " in " << header;
    return size_t{0};
  };
  const size_t rig = col("rig_ok"), lmin = col("leading_ok_q_min"), lmax = col("leading_ok_q_max"), rI = col("eq16_ratio_I");
  double best = -1.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream l(line);
    std::string x;
    while (std::getline(l, x, ',')) f.push_back(x);
    ++rows;
    if (f[rig] == "1" && f[lmin] == "1" && f[lmax] == "1") best = std::max(best, std::stod(f[rI]));
  }
  const studies::DirectionMapConfig mc = studies::load_direction_map_config(studies::default_direction_map_path());
  EXPECT_EQ(rows, mc.eq16_latitudes * mc.eq16_longitudes);
  ASSERT_GT(best, 0.0);
  char expect[64];
  std::snprintf(expect, sizeof expect, "I %.3f", best);
  EXPECT_NE(joined(ex.section.conclusion).find(std::string("reaches are ") + expect), std::string::npos)
      << expect << "\n" << joined(ex.section.conclusion);
  fs::remove_all(out);
}

TEST(report_Explanation, NoneWritesNothing) {
  ExplainOptions o;
  o.level = ExplainLevel::kNone;
  const Robot robot(shipped().robot);
  const fs::path out = mrms::testing::fresh_temp_dir("explain_none");
  const Explanation ex = write_explanation(out, shipped(), robot, o);
  EXPECT_TRUE(ex.section.empty());
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(explanation_output_files(shipped(), o).empty());
}

// An experiment without a ratio (one posture per scenario) is told to run the table alone
TEST(report_Explanation, AnExperimentWithoutARatioIsPointedToExplainNone) {
  collide::ExperimentConfig single = shipped();
  std::vector<collide::PaperRow> rows;
  for (const auto& p : single.paper)
    if (p.configuration == "q_min") rows.push_back(p);
  single.paper = rows;
  ExplainOptions o;
  o.level = ExplainLevel::kFast;
  try {
    check_explain_inputs(single, o);
    FAIL() << "an experiment without a ratio was accepted for the explanation";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--explain: "), std::string::npos) << m;
    EXPECT_NE(m.find("two postures of different MRM"), std::string::npos) << m;
    EXPECT_NE(m.find("use --explain none"), std::string::npos) << m;
  }
  o.level = ExplainLevel::kNone;
  EXPECT_NO_THROW(check_explain_inputs(single, o));
}

TEST(report_Explanation, BadOptionsAreRefusedBeforeAnyRun) {
  ExplainOptions o;
  o.level = ExplainLevel::kFull;
  o.threads = 0;
  EXPECT_THROW(check_explain_inputs(shipped(), o), InputError);
  o.threads = 2;
  o.morris_levels = 3;
  EXPECT_THROW(check_explain_inputs(shipped(), o), InputError);
  o.morris_levels = 4;
  o.map_config = "/nonexistent/map.yaml";
  EXPECT_THROW(check_explain_inputs(shipped(), o), InputError);
  // a file without unknowns cannot be explained at the full level, but can at the fast one
  collide::ExperimentConfig bare = shipped();
  bare.unknowns = {};
  o.map_config.clear();
  EXPECT_THROW(check_explain_inputs(bare, o), InputError);
  o.level = ExplainLevel::kFast;
  EXPECT_NO_THROW(check_explain_inputs(bare, o));
}

// Every part on a small study: 2 x 3 simulated directions, two unknowns, one candidate set
// of one parameter, a tiny optimiser budget. What is checked is the structure and the
// honesty of the judgement, not the physics (the studies have their own tests).
TEST(report_Explanation, FullLevelRunsEveryPartAndJudgesOnHeldOutRows) {
  collide::ExperimentConfig cfg = shipped();
  cfg.unknowns.candidates = {{"pendulum", {"pendulum.sensor_mass_kg"}}};
  const Robot robot(cfg.robot);
  ExplainOptions o;
  o.level = ExplainLevel::kFull;
  o.plots = false;
  o.map_config = mrms::testing::test_data("explain/small_map.yaml").string();
  o.sensitivity_params = {"cover.modulus_scale", "pendulum.sensor_mass_kg"};
  o.morris_trajectories = 1;
  o.fit_starts = 1;
  o.fit_evals_per_start = 3;
  o.threads = 2;
  const fs::path out = mrms::testing::fresh_temp_dir("explain_full");
  const Explanation ex = write_explanation(out, cfg, robot, o);
  const auto planned = explanation_output_files(cfg, o);
  EXPECT_EQ(files_below(out), std::set<std::string>(planned.begin(), planned.end()));
  EXPECT_FALSE(ex.section.direction_map.empty());
  ASSERT_FALSE(ex.section.sensitivity.empty());
  ASSERT_FALSE(ex.section.candidates.empty());
  // the candidates table: header, the prior, one leave-one-row-out fit per paper row, each
  // holding out exactly one row, a different one each time
  ASSERT_EQ(ex.section.candidates.tables.size(), 1u);
  const auto& rows = ex.section.candidates.tables.front().rows;
  ASSERT_EQ(rows.size(), 2 + cfg.paper.size());
  EXPECT_EQ(rows[1][0], "prior");
  std::set<std::string> held;
  for (size_t i = 2; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], "pendulum");
    EXPECT_EQ(rows[i][2].find(','), std::string::npos) << "one held-out row: " << rows[i][2];
    held.insert(rows[i][2]);
  }
  EXPECT_EQ(held.size(), cfg.paper.size());
  const std::string c = joined(ex.section.conclusion);
  EXPECT_NE(c.find("and over every sensitivity run"), std::string::npos) << c;
  // the verdict agrees with the table: "reproduces" appears as yes only with a named candidate
  bool any_yes = false;
  for (size_t i = 2; i < rows.size(); ++i) any_yes = any_yes || rows[i].back() == "yes";
  EXPECT_EQ(c.find("Plausible candidates reproduce") != std::string::npos, any_yes) << c;
  fs::remove_all(out);
}

}  // namespace
}  // namespace mrms::report
