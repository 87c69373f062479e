#include "sim/report/report_writer.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "sim/render/subprocess.h"
#include "sim/report/report_document.h"

namespace mrms::report {
namespace {

// The report as a list of blocks (report_document.h), rendered to Markdown or HTML from the
// same list, so the two files cannot drift apart.
using Block = ReportBlock;

// A video block's rows: one row of width, height, frame count and frame rate as encoded.
std::vector<std::vector<std::string>> video_facts(const ReportRun& r) {
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.12g", r.clip_fps);
  return {{std::to_string(r.clip_width_px), std::to_string(r.clip_height_px), std::to_string(r.clip_frames), fps}};
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// table1_md(): a "# " title (dropped), paragraphs and pipe tables (header, separator, rows)
std::vector<Block> blocks_from_table1_markdown(const std::string& md) {
  std::vector<Block> out;
  std::istringstream lines(md);
  std::string line;
  Block* table = nullptr;
  while (std::getline(lines, line)) {
    if (line.rfind("# ", 0) == 0) continue;
    if (line.rfind("|", 0) != 0) {
      table = nullptr;
      if (!trim(line).empty()) out.push_back({Block::Kind::kParagraph, trim(line), {}, {}});
      continue;
    }
    if (!table) {
      out.push_back({Block::Kind::kTable, "", {}, {}});
      table = &out.back();
    }
    if (line.find("---") != std::string::npos && line.find_first_not_of("|- ") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream cs(line.substr(1));
    while (std::getline(cs, cell, '|')) cells.push_back(trim(cell));
    table->rows.push_back(cells);
  }
  return out;
}

std::vector<Block> build(const ReportInputs& in) {
  using K = Block::Kind;
  std::vector<Block> b;
  b.push_back({K::kParagraph, "Suite " + in.suite_version + ", MuJoCo " + in.mujoco_version + ".", {}, {}});
  for (const auto& n : in.notes) b.push_back({K::kParagraph, "Note: " + n, {}, {}});
  if (!in.table1_markdown.empty()) {
    b.push_back({K::kHeading, "Comparison with the paper (Table I)", {}, {}});
    for (auto& t : blocks_from_table1_markdown(in.table1_markdown)) b.push_back(std::move(t));
    b.push_back({K::kParagraph,
                 "Errors are relative to the paper's mean. \"sim 300 Hz\" is the emulated F/T sensor (2nd-order "
                 "Butterworth, sampled at 300 Hz) and is the simulated counterpart of the paper's measurement; \"sim "
                 "peak\" is the cover force at the full simulation rate.",
                 {}, {}});
  }
  for (const auto& p : in.table1_paragraphs) b.push_back({K::kParagraph, p, {}, {}});
  if (!in.bar_chart_png.empty()) {
    b.push_back({K::kImage, "Table I peak forces as a grouped bar chart", {}, {{"", in.bar_chart_png}}});
    b.push_back({K::kLinks, "", {}, {{"bar chart (SVG)", in.bar_chart_svg}}});
  }
  if (!in.why.empty()) {
    b.push_back({K::kHeading, "Why the replay differs from Table I", {}, {}});
    for (const auto& p : in.why.intro) b.push_back({K::kParagraph, p, {}, {}});
    for (const ExplanationPart* part : {&in.why.direction_map, &in.why.sensitivity, &in.why.candidates}) {
      if (part->empty()) continue;
      b.push_back({K::kSubheading, part->heading, {}, {}});
      for (const auto& p : part->paragraphs) b.push_back({K::kParagraph, p, {}, {}});
      for (const auto& t : part->tables) {
        if (!t.caption.empty()) b.push_back({K::kParagraph, t.caption, {}, {}});
        b.push_back({K::kTable, "", t.rows, {}});
      }
      for (const auto& f : part->figures) {
        b.push_back({K::kImage, f.caption, {}, {{"", f.png}}});
        if (!f.svg.empty()) b.push_back({K::kLinks, "", {}, {{f.caption + " (SVG)", f.svg}}});
      }
    }
    if (!in.why.conclusion.empty()) {
      b.push_back({K::kSubheading, "Conclusion", {}, {}});
      for (const auto& p : in.why.conclusion) b.push_back({K::kParagraph, p, {}, {}});
    }
  }
  for (const auto& r : in.runs) {
    b.push_back({K::kHeading, "Run " + r.row_name, {}, {}});
    std::vector<std::vector<std::string>> facts{{"quantity", "value"}};
    for (const auto& [k, v] : r.facts) facts.push_back({k, v});
    b.push_back({K::kTable, "", facts, {}});
    for (const auto& w : r.warnings) b.push_back({K::kParagraph, "Warning: " + w, {}, {}});
    // a clip plays in the page, its still as the poster; Markdown has no video: the still
    if (!r.clip_mp4.empty() && !r.still_png.empty())
      b.push_back({K::kVideo, r.row_name + " at the peak force", video_facts(r), {{r.clip_mp4, r.still_png}}});
    else if (!r.still_png.empty())
      b.push_back({K::kImage, r.row_name + " at the peak force", {}, {{"", r.still_png}}});
    if (!r.plot_png.empty()) b.push_back({K::kImage, r.row_name + " force over time", {}, {{"", r.plot_png}}});
    std::vector<std::pair<std::string, std::string>> links;
    if (!r.clip_mp4.empty()) links.push_back({"clip (MP4, H.264)", r.clip_mp4});
    if (!r.plot_svg.empty()) links.push_back({"force plot (SVG)", r.plot_svg});
    if (!links.empty()) b.push_back({K::kLinks, "", {}, links});
  }
  if (!in.parameters.empty()) {
    b.push_back({K::kHeading, "Parameters", {}, {}});
    std::vector<std::vector<std::string>> params{{"parameter", "value"}};
    for (const auto& [k, v] : in.parameters) params.push_back({k, v});
    b.push_back({K::kTable, "", params, {}});
  }
  b.push_back({K::kHeading, "Files", {}, {}});
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& f : in.data_files) files.push_back({f, f});
  b.push_back({K::kLinks, "", {}, files});
  b.push_back({K::kHeading, "Command", {}, {}});
  b.push_back({K::kCode, in.command_line, {}, {}});
  return b;
}

ReportDocument document(const ReportInputs& in) {
  ReportDocument doc;
  doc.title = in.title;
  doc.blocks = build(in);
  return doc;
}

}  // namespace

std::string report_markdown(const ReportInputs& in) { return document_markdown(document(in)); }

std::string report_html(const ReportInputs& in) { return document_html(document(in)); }

std::vector<std::string> report_links(const ReportInputs& in) { return document_links(document(in)); }

}  // namespace mrms::report
