#include "src/common/result_table.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace mrms {

std::string number_text(double x, int digits) {
  MRMS_CHECK(digits >= 1 && digits <= 17, "number_text: digits outside 1..17");
  char buf[32];  // "-1.2345678901234567e-308": 24 characters
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += fields[i];
  }
  return out + "\n";
}

std::string Cell::csv(int digits) const {
  struct Text {
    int digits;
    bool empty_if_nan;
    std::string operator()(double x) const { return empty_if_nan && std::isnan(x) ? std::string() : number_text(x, digits); }
    std::string operator()(long long n) const { return std::to_string(n); }
    std::string operator()(bool b) const { return b ? "1" : "0"; }
    std::string operator()(const std::string& s) const { return csv_field(s); }
    std::string operator()(const std::vector<std::string>&) const {
      MRMS_CHECK(false, "result table: a list of texts is not a CSV field");
      return {};
    }
  };
  return std::visit(Text{digits, empty_if_nan_}, value_);
}

namespace {

// '|' would end the cell
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string markdown_line(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) {
    out += ' ';
    out += markdown_cell(c);
    out += " |";
  }
  return out + "\n";
}

}  // namespace

std::string markdown_table(const std::vector<std::string>& headings, const std::vector<std::vector<std::string>>& rows) {
  std::string out = markdown_line(headings) + "|";
  for (size_t i = 0; i < headings.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows) {
    MRMS_CHECK(r.size() == headings.size(), "markdown table: a row with another count of cells than headings");
    out += markdown_line(r);
  }
  return out;
}

std::string fixed_width_table(const std::vector<std::string>& labels, const std::vector<int>& widths,
                              const std::vector<std::string>& gaps, const std::vector<std::vector<std::string>>& rows) {
  MRMS_CHECK(widths.size() == labels.size() && gaps.size() == labels.size(), "fixed-width table: one width and gap per label");
  const auto line = [&](const std::vector<std::string>& cells) {
    MRMS_CHECK(cells.size() == labels.size(), "fixed-width table: a row with another count of cells than labels");
    std::string out;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i) out += gaps[i];
      const size_t w = static_cast<size_t>(std::abs(widths[i]));
      const std::string fill(cells[i].size() < w ? w - cells[i].size() : 0, ' ');
      out += widths[i] < 0 ? cells[i] + fill : fill + cells[i];
    }
    return out + "\n";
  };
  std::string out = line(labels);
  for (const auto& r : rows) out += line(r);
  return out;
}

}  // namespace mrms
