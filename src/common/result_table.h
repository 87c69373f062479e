#pragma once
// Result tables (one row per region, per Table I row, per bin...) written as CSV, Markdown
// and JSON records from one declaration of their columns, so the formats of one table
// cannot drift apart and no writer carries its own copy of the header/row/separator loop.
//
// A column is declared once: its key (CSV header field and JSON key), the row's value (a
// Cell: what the CSV text and the JSON value are made from) and, for the Markdown table,
// its heading, unit and rounded text. A key with a value puts the column into the CSV and
// the JSON (or one of them, TableColumn::in), a heading into the Markdown (a column shown
// in some cases only has a heading in those). Each format takes its columns in declaration
// order; where two formats order the same quantity differently, it has a column at each
// place (e.g. a Markdown-only column next to the CSV/JSON one).
//
// CSV: a header line of the keys, one line per row, fields joined by ',' (RFC 4180: a
// field with a comma, a double quote or a line break is quoted, its quotes doubled).
// Numbers with a fixed count of significant digits ("%.*g"; 17 reads back as the same
// double). Markdown: "| a | b |", a "|---|---|" line, one line per row ('|' in a cell
// written as "\|"). JSON: an array with one object per row, built with the caller's JSON
// type (nlohmann::json), so this header does not depend on a JSON library. A console table
// (fixed width, its own short labels) may be declared with the same columns.

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "src/common/errors.h"

namespace mrms {

// One value of a row, typed, so that each format writes it its own way.
class Cell {
 public:
  // A number: CSV with the table's digits (NaN and inf as printf writes them), JSON number
  // (a non-finite one is null in nlohmann's text).
  static Cell number(double x) { return Cell(x, false); }
  // A number that may be missing (NaN): an empty CSV field; JSON as number().
  static Cell number_or_empty(double x) { return Cell(x, true); }
  static Cell integer(long long n) { return Cell(Value(n)); }
  // CSV 1 or 0, JSON true or false.
  static Cell flag(bool b) { return Cell(Value(b)); }
  static Cell text(std::string s) { return Cell(Value(std::move(s))); }
  // A list of texts (warnings, notes): JSON only, an array of strings.
  static Cell texts(std::vector<std::string> v) { return Cell(Value(std::move(v))); }

  bool is_texts() const { return std::holds_alternative<std::vector<std::string>>(value_); }
  // The CSV field (quoted where needed); numbers with `digits` significant digits.
  std::string csv(int digits) const;
  // The JSON value, e.g. json<nlohmann::json>().
  template <class Json>
  Json json() const {
    return std::visit([](const auto& x) { return Json(x); }, value_);
  }

 private:
  using Value = std::variant<double, long long, bool, std::string, std::vector<std::string>>;
  explicit Cell(Value v) : value_(std::move(v)) {}
  Cell(double x, bool empty_if_nan) : value_(x), empty_if_nan_(empty_if_nan) {}
  Value value_;
  bool empty_if_nan_{false};
};

// "%.*g" of x with `digits` significant digits (1..17): 17 reads back as the same double.
std::string number_text(double x, int digits);
// A CSV field: text as is, or quoted (its double quotes doubled) if it holds a comma, a
// double quote, CR or LF.
std::string csv_field(const std::string& text);
// The fields joined by ',' and a line end (the fields already CSV text).
std::string csv_line(const std::vector<std::string>& fields);
// A Markdown table's text: a line of headings, the "|---|" line, one line per row of cells
// (each row as many cells as headings); '|' in a heading or cell written as "\|".
std::string markdown_table(const std::vector<std::string>& headings, const std::vector<std::vector<std::string>>& rows);

// A fixed-width table's text: a line of labels, one line per row of cells; column i's
// label and cells padded to widths[i] as printf's "%*s" pads, after gaps[i] (i > 0).
std::string fixed_width_table(const std::vector<std::string>& labels, const std::vector<int>& widths,
                              const std::vector<std::string>& gaps, const std::vector<std::vector<std::string>>& rows);

// Which of CSV and JSON a column with a key is in.
enum class CellIn { kCsvAndJson, kCsv, kJson };

template <class Row>
struct TableColumn {
  std::string key{};                               // CSV header field and JSON key; empty: in neither
  std::function<Cell(const Row&)> value{};         // the row's value (needed with a key)
  CellIn in{CellIn::kCsvAndJson};
  std::string heading{};                           // Markdown heading; empty: not in the Markdown
  std::string unit{};                              // written as "heading [unit]"; empty: no unit
  std::function<std::string(const Row&)> markdown{};  // the Markdown text (needed with a heading)
  // console table (fixed width, read on a terminal): in it when text is set; label and text
  // padded to width as printf pads ("%*s": > 0 right-aligned, < 0 left-aligned, never cut),
  // after gap (not before the first column)
  std::string label{};
  int width{0};
  std::function<std::string(const Row&)> text{};
  std::string gap{" "};
};

// The value of a double member as a number: number_of(&Region::mass_kg).
template <class Row>
std::function<Cell(const Row&)> number_of(double Row::*member) {
  return [member](const Row& r) { return Cell::number(r.*member); };
}

template <class Row>
class ResultTable {
 public:
  // csv_digits: significant digits of the CSV numbers (1..17).
  explicit ResultTable(std::vector<TableColumn<Row>> columns, int csv_digits = 17)
      : columns_(std::move(columns)), digits_(csv_digits) {
    MRMS_CHECK(digits_ >= 1 && digits_ <= 17, "result table: CSV digits outside 1..17");
    for (const auto& c : columns_) {
      MRMS_CHECK(c.key.empty() || c.value, "result table: column '" + c.key + "' has a key but no value");
      MRMS_CHECK(c.heading.empty() || c.markdown, "result table: column '" + c.heading + "' has a heading but no text");
    }
    // a key given twice would be a repeated CSV header field and an overwritten JSON value
    for (size_t i = 0; i < columns_.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        MRMS_CHECK(columns_[i].key.empty() || columns_[i].key != columns_[j].key,
                   "result table: key '" + columns_[i].key + "' given twice");
  }

  std::string csv(const std::vector<Row>& rows) const {
    std::vector<std::string> fields;
    for (const auto& c : columns_)
      if (in_csv(c)) fields.push_back(csv_field(c.key));
    std::string out = csv_line(fields);
    for (const Row& r : rows) {
      fields.clear();
      for (const auto& c : columns_) {
        if (!in_csv(c)) continue;
        const Cell cell = c.value(r);
        MRMS_CHECK(!cell.is_texts(), "result table: column '" + c.key + "' is a list, not a CSV field");
        fields.push_back(cell.csv(digits_));
      }
      out += csv_line(fields);
    }
    return out;
  }

  std::string markdown(const std::vector<Row>& rows) const {
    std::vector<std::string> headings;
    for (const auto& c : columns_)
      if (!c.heading.empty()) headings.push_back(c.unit.empty() ? c.heading : c.heading + " [" + c.unit + "]");
    std::vector<std::vector<std::string>> cells;
    for (const Row& r : rows) {
      cells.emplace_back();
      for (const auto& c : columns_)
        if (!c.heading.empty()) cells.back().push_back(c.markdown(r));
    }
    return markdown_table(headings, cells);
  }

  // The console table: the columns with a text, fixed width.
  std::string text(const std::vector<Row>& rows) const {
    std::vector<std::string> labels, gaps;
    std::vector<int> widths;
    for (const auto& c : columns_) {
      if (!c.text) continue;
      labels.push_back(c.label);
      widths.push_back(c.width);
      gaps.push_back(c.gap);
    }
    std::vector<std::vector<std::string>> cells;
    for (const Row& r : rows) {
      cells.emplace_back();
      for (const auto& c : columns_)
        if (c.text) cells.back().push_back(c.text(r));
    }
    return fixed_width_table(labels, widths, gaps, cells);
  }

  // An array of one object per row: the JSON columns' keys and values.
  template <class Json>
  Json json(const std::vector<Row>& rows) const {
    Json out = Json::array();
    for (const Row& r : rows) {
      Json o = Json::object();
      for (const auto& c : columns_)
        if (in_json(c)) o[c.key] = c.value(r).template json<Json>();
      out.push_back(std::move(o));
    }
    return out;
  }

 private:
  static bool in_csv(const TableColumn<Row>& c) { return !c.key.empty() && c.in != CellIn::kJson; }
  static bool in_json(const TableColumn<Row>& c) { return !c.key.empty() && c.in != CellIn::kCsv; }
  std::vector<TableColumn<Row>> columns_;
  int digits_;
};

}  // namespace mrms
