// Tests src/common/result_table.h: one declaration of a table's columns gives its CSV,
// Markdown and JSON. The expected texts are written by hand from the format rules (RFC 4180
// quoting, "%.*g" numbers, empty CSV field for a missing number, pipe tables).
#include "src/common/result_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrms {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sample {
  std::string name;
  double mass_kg{0};
  double limit_N{0};  // NaN: none
  int count{0};
  bool pass{false};
  std::vector<std::string> notes;
};

std::string one_decimal(double x) {
  if (std::isnan(x)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", x);
  return b;
}

ResultTable<Sample> sample_table(int digits = 17) {
  return ResultTable<Sample>(
      {
          {.key = "name", .value = [](const Sample& s) { return Cell::text(s.name); }, .heading = "sample",
           .markdown = [](const Sample& s) { return s.name; }},
          {.key = "mass_kg", .value = number_of(&Sample::mass_kg), .heading = "m", .unit = "kg",
           .markdown = [](const Sample& s) { return one_decimal(s.mass_kg); }},
          {.key = "limit_N", .value = [](const Sample& s) { return Cell::number_or_empty(s.limit_N); }},
          {.key = "count", .value = [](const Sample& s) { return Cell::integer(s.count); }, .in = CellIn::kCsv},
          {.heading = "limit", .unit = "N", .markdown = [](const Sample& s) { return one_decimal(s.limit_N); }},
          {.key = "pass", .value = [](const Sample& s) { return Cell::flag(s.pass); }, .heading = "verdict",
           .markdown = [](const Sample& s) { return std::string(s.pass ? "PASS" : "FAIL"); }},
          {.key = "notes", .value = [](const Sample& s) { return Cell::texts(s.notes); }, .in = CellIn::kJson},
      },
      digits);
}

const std::vector<Sample> kRows{{"chest", 40.0, 280.0, 3, true, {}}, {"face, \"upper\"", 4.4, kNaN, 1, false, {"no transient", "b"}}};

TEST(ResultTableTest, CsvQuotesWhatNeedsItAndLeavesMissingNumbersEmpty) {
  EXPECT_EQ(sample_table().csv(kRows),
            "name,mass_kg,limit_N,count,pass\n"
            "chest,40,280,3,1\n"
            "\"face, \"\"upper\"\"\",4.4000000000000004,,1,0\n");
}

TEST(ResultTableTest, CsvDigitsAreTheTables) {
  // 4.4 has no exact double: 17 digits show the difference, 9 do not
  EXPECT_EQ(sample_table(9).csv({kRows[1]}),
            "name,mass_kg,limit_N,count,pass\n"
            "\"face, \"\"upper\"\"\",4.4,,1,0\n");
}

TEST(ResultTableTest, MarkdownHasHeadingsWithUnitsInDeclarationOrder) {
  EXPECT_EQ(sample_table().markdown(kRows),
            "| sample | m [kg] | limit [N] | verdict |\n"
            "|---|---|---|---|\n"
            "| chest | 40.0 | 280.0 | PASS |\n"
            "| face, \"upper\" | 4.4 | n/a | FAIL |\n");
}

TEST(ResultTableTest, MarkdownEscapesAPipeAndKeepsAnEmptyCell) {
  std::vector<Sample> rows{{"a|b", 1.0, 2.0, 0, true, {}}, {"", 1.0, 2.0, 0, true, {}}};
  EXPECT_EQ(sample_table().markdown(rows),
            "| sample | m [kg] | limit [N] | verdict |\n"
            "|---|---|---|---|\n"
            "| a\\|b | 1.0 | 2.0 | PASS |\n"
            "|  | 1.0 | 2.0 | PASS |\n");
}

TEST(ResultTableTest, JsonHasTheJsonColumnsTyped) {
  const nlohmann::json j = sample_table().json<nlohmann::json>(kRows);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  // count is CSV only; the Markdown-only limit column has no key
  EXPECT_EQ(j[1].dump(), R"({"limit_N":null,"mass_kg":4.4,"name":"face, \"upper\"","notes":["no transient","b"],"pass":false})");
  EXPECT_TRUE(j[0]["pass"].is_boolean());
  EXPECT_TRUE(j[0]["notes"].is_array());
  EXPECT_EQ(j[0]["limit_N"].get<double>(), 280.0);
}

TEST(ResultTableTest, EmptyTableIsHeaderOnly) {
  EXPECT_EQ(sample_table().csv({}), "name,mass_kg,limit_N,count,pass\n");
  EXPECT_EQ(sample_table().markdown({}), "| sample | m [kg] | limit [N] | verdict |\n|---|---|---|---|\n");
  EXPECT_EQ(sample_table().json<nlohmann::json>({}).dump(), "[]");
}

// the console table: printf-style padding (right, left, never cut) and the gap per column
TEST(ResultTableTest, ConsoleTablePadsAsPrintfDoes) {
  using Columns = std::vector<TableColumn<Sample>>;
  const ResultTable<Sample> table(Columns{
      {.key = "name", .value = [](const Sample& s) { return Cell::text(s.name); }, .label = "name", .width = -6,
       .text = [](const Sample& s) { return s.name; }},
      {.key = "mass_kg", .value = number_of(&Sample::mass_kg), .label = "m[kg]", .width = 6,
       .text = [](const Sample& s) { return one_decimal(s.mass_kg); }},
      {.label = "verdict", .text = [](const Sample& s) { return std::string(s.pass ? "PASS" : "FAIL"); }, .gap = "  "},
  });
  EXPECT_EQ(table.text(kRows),
            "name    m[kg]  verdict\n"
            "chest    40.0  PASS\n"
            "face, \"upper\"    4.4  FAIL\n");
  // the console columns are not in the CSV unless they have a key
  EXPECT_EQ(table.csv({}), "name,mass_kg\n");
}

TEST(ResultTableTest, FixedWidthTableMatchesPrintf) {
  char b[64];
  std::snprintf(b, sizeof b, "%-4s %5s|%s\n", "ab", "xyz", "tail");
  EXPECT_EQ(fixed_width_table({"ab", "xyz", "tail"}, {-4, 5, 0}, {"", " ", "|"}, {}), b);
}

TEST(ResultTableTest, NumberTextAndFields) {
  EXPECT_EQ(number_text(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(number_text(0.1, 9), "0.1");
  EXPECT_EQ(number_text(-1.5e-300, 3), "-1.5e-300");
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_field("\""), "\"\"\"\"");
  EXPECT_EQ(csv_field(""), "");
  // a non-finite number without the empty policy is written as printf writes it
  EXPECT_EQ(Cell::number(std::numeric_limits<double>::infinity()).csv(17), "inf");
  EXPECT_EQ(Cell::number_or_empty(std::numeric_limits<double>::infinity()).csv(17), "inf");
  EXPECT_EQ(Cell::integer(-12).csv(17), "-12");
}

TEST(ResultTableTest, DeclarationMistakesAreInternalChecks) {
  using Columns = std::vector<TableColumn<Sample>>;
  EXPECT_DEATH(ResultTable<Sample>(Columns{{.key = "a"}}), "has a key but no value");
  EXPECT_DEATH(ResultTable<Sample>(Columns{{.heading = "a"}}), "has a heading but no text");
  EXPECT_DEATH(ResultTable<Sample>(Columns{{.key = "a", .value = number_of(&Sample::mass_kg)},
                                           {.key = "a", .value = number_of(&Sample::limit_N)}}),
               "given twice");
  const ResultTable<Sample> lists(Columns{{.key = "notes", .value = [](const Sample& s) { return Cell::texts(s.notes); }}});
  EXPECT_DEATH(lists.csv(kRows), "is a list");
}

}  // namespace
}  // namespace mrms
