// Tests sim/collide/table1.h writers: the paper's stated MRM sits next to ours in every
// output, labelled as the paper's, and a missing one is shown as missing (not as zero).
#include "sim/collide/table1.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

namespace mrms::collide {
namespace {

Table1 two_rows(double paper_mrm_min, double paper_mrm_max) {
  Table1 t;
  TableRow lo, hi;
  lo.scenario = hi.scenario = "I";
  lo.configuration = "q_min";
  hi.configuration = "q_max";
  lo.mrm_kg = 1.689;
  hi.mrm_kg = 2.466;
  lo.paper_force_N = 121.84;
  hi.paper_force_N = 149.05;
  lo.paper_mrm_kg = paper_mrm_min;
  hi.paper_mrm_kg = paper_mrm_max;
  t.rows = {lo, hi};
  Ratio r;
  r.scenario = "I";
  r.paper_mrm = paper_mrm_max / paper_mrm_min;
  r.mrm = hi.mrm_kg / lo.mrm_kg;
  t.ratios = {r};
  return t;
}

TEST(Table1Test, PapersMrmInJsonCsvAndMarkdown) {
  const Table1 t = two_rows(1.38, 2.75);
  ExperimentConfig cfg;
  cfg.source = "experiments/table1.yaml";
  const nlohmann::json j = nlohmann::json::parse(table1_json(t, cfg));
  EXPECT_DOUBLE_EQ(j["rows"][0]["paper_mrm_kg"].get<double>(), 1.38);
  EXPECT_DOUBLE_EQ(j["rows"][1]["paper_mrm_kg"].get<double>(), 2.75);
  EXPECT_NEAR(j["ratios_qmax_over_qmin"][0]["paper_mrm"].get<double>(), 2.75 / 1.38, 1e-12);
  EXPECT_NE(j["paper_mrm_note"].get<std::string>().find("not computed here"), std::string::npos);
  const std::string csv = table1_csv(t);
  EXPECT_NE(csv.find("paper_sd_N,paper_mrm_kg,"), std::string::npos);
  EXPECT_NE(csv.find(",1.38,"), std::string::npos);
  const std::string md = table1_md(t);
  EXPECT_NE(md.find("| paper's MRM [kg] |"), std::string::npos);
  EXPECT_NE(md.find("| 1.69 | 0.00 | 1.38 |"), std::string::npos) << md;  // ours, m_u, the paper's
  EXPECT_NE(md.find("| 1.993 |"), std::string::npos) << md;              // the paper's MRM ratio
}

TEST(Table1Test, MissingPapersMrmIsShownAsMissing) {
  const Table1 t = two_rows(NAN, NAN);
  ExperimentConfig cfg;
  cfg.source = "x.yaml";
  const nlohmann::json j = nlohmann::json::parse(table1_json(t, cfg));
  EXPECT_TRUE(j["rows"][0]["paper_mrm_kg"].is_null());
  EXPECT_NE(table1_md(t).find("| n/a |"), std::string::npos);
}

// The ratio's pair comes from what the experiment declares, whatever the postures are named:
// its lowest and highest MRM rows of the scenario (the paper's stated MRM when all rows state
// one, else ours), in any row order.
TEST(Table1Test, RatioPairIsTheLowAndHighMrmPostureOfTheScenario) {
  auto row = [](const char* sc, const char* conf, double mrm, double paper_mrm) {
    TableRow r;
    r.scenario = sc;
    r.configuration = conf;
    r.mrm_kg = mrm;
    r.paper_mrm_kg = paper_mrm;
    return r;
  };
  // stated MRM decides, though ours orders the two the other way
  std::vector<TableRow> rows = {row("A", "tucked", 2.0, 3.0), row("A", "stretched", 1.0, 1.5), row("B", "tucked", 2.0, NAN)};
  RatioPair p = ratio_pair(rows, "A");
  ASSERT_NE(p.low, nullptr);
  ASSERT_NE(p.high, nullptr);
  EXPECT_EQ(p.low->configuration, "stretched");
  EXPECT_EQ(p.high->configuration, "tucked");
  // one row only: no ratio
  p = ratio_pair(rows, "B");
  EXPECT_EQ(p.low, nullptr);
  EXPECT_EQ(p.high, nullptr);
  // a row without a stated MRM: ours decides for the whole scenario
  rows.push_back(row("B", "stretched", 1.0, 0.5));
  p = ratio_pair(rows, "B");
  ASSERT_NE(p.low, nullptr);
  EXPECT_EQ(p.low->configuration, "stretched");
  EXPECT_EQ(p.high->configuration, "tucked");
  rows[3].mrm_kg = 3.0;
  EXPECT_EQ(ratio_pair(rows, "B").high->configuration, "stretched");
  EXPECT_EQ(ratio_pair(rows, "C").low, nullptr);
}

}  // namespace
}  // namespace mrms::collide
