#include "sim/report/report_writer.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "sim/render/subprocess.h"
#include "src/common/xml_escape.h"

namespace mrms::report {
namespace {

// The report as a list of blocks, rendered to Markdown or HTML from the same list, so the
// two files cannot drift apart.
struct Block {
  enum class Kind { kHeading, kParagraph, kTable, kImage, kLinks, kCode, kSubheading, kVideo } kind;
  std::string text;                                       // heading, paragraph, code; image alt
  std::vector<std::vector<std::string>> rows;             // table (first row: header)
  std::vector<std::pair<std::string, std::string>> refs;  // links/image: label, path; video: clip, poster
};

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

// Markdown table cells: '|' would end the cell
std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string html_escape(const std::string& s) { return xml_escape(s); }

}  // namespace

std::string report_markdown(const ReportInputs& in) {
  std::ostringstream s;
  s << "# " << in.title << "\n";
  for (const Block& b : build(in)) {
    s << "\n";
    switch (b.kind) {
      case Block::Kind::kHeading: s << "## " << b.text << "\n"; break;
      case Block::Kind::kSubheading: s << "### " << b.text << "\n"; break;
      case Block::Kind::kParagraph: s << b.text << "\n"; break;
      case Block::Kind::kCode: s << "```\n" << b.text << "\n```\n"; break;
      case Block::Kind::kImage: s << "![" << b.text << "](" << b.refs.front().second << ")\n"; break;
      case Block::Kind::kVideo: s << "![" << b.text << "](" << b.refs.front().second << ")\n"; break;
      case Block::Kind::kLinks:
        for (const auto& r : b.refs) s << "- [" << r.first << "](" << r.second << ")\n";
        break;
      case Block::Kind::kTable:
        for (std::size_t i = 0; i < b.rows.size(); ++i) {
          s << "|";
          for (const auto& c : b.rows[i]) s << " " << md_cell(c) << " |";
          s << "\n";
          if (i == 0) {
            s << "|";
            for (std::size_t k = 0; k < b.rows[i].size(); ++k) s << "---|";
            s << "\n";
          }
        }
        break;
    }
  }
  return s.str();
}

std::string report_html(const ReportInputs& in) {
  const std::vector<Block> blocks = build(in);
  // the video rule only on pages with clips: a report without clips stays as it was
  const bool has_video =
      std::any_of(blocks.begin(), blocks.end(), [](const Block& b) { return b.kind == Block::Kind::kVideo; });
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(in.title)
    << "</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; color: #222; }\n"
    << "table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }\n"
    << "th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; }\n"
    << "th { background: #eee; }\n"
    << "img { max-width: 100%; border: 1px solid #ddd; margin: 0.5em 0; }\n"
    << (has_video ? "video { max-width: 100%; height: auto; border: 1px solid #ddd; margin: 0.5em 0; }\n" : "")
    << "pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; }\n"
    << "</style>\n</head>\n<body>\n<h1>" << html_escape(in.title) << "</h1>\n";
  for (const Block& b : blocks) {
    switch (b.kind) {
      case Block::Kind::kHeading: s << "<h2>" << html_escape(b.text) << "</h2>\n"; break;
      case Block::Kind::kSubheading: s << "<h3>" << html_escape(b.text) << "</h3>\n"; break;
      case Block::Kind::kParagraph: s << "<p>" << html_escape(b.text) << "</p>\n"; break;
      case Block::Kind::kCode: s << "<pre>" << html_escape(b.text) << "</pre>\n"; break;
      case Block::Kind::kImage:
        s << "<p><img src=\"" << html_escape(b.refs.front().second) << "\" alt=\"" << html_escape(b.text)
          << "\"></p>\n";
        break;
      case Block::Kind::kVideo: {
        const std::vector<std::string>& v = b.rows.front();  // video_facts
        s << "<p><video controls muted playsinline preload=\"metadata\" poster=\"" << html_escape(b.refs.front().second)
          << "\" width=\"" << v[0] << "\" height=\"" << v[1] << "\" data-frames=\"" << v[2] << "\" data-fps=\""
          << v[3] << "\">"
          << "<source src=\"" << html_escape(b.refs.front().first) << "\" type=\"video/mp4\">"
          << "<a href=\"" << html_escape(b.refs.front().first) << "\">" << html_escape(b.text) << " (MP4)</a>"
          << "</video></p>\n";
        break;
      }
      case Block::Kind::kLinks:
        s << "<ul>\n";
        for (const auto& r : b.refs)
          s << "<li><a href=\"" << html_escape(r.second) << "\">" << html_escape(r.first) << "</a></li>\n";
        s << "</ul>\n";
        break;
      case Block::Kind::kTable:
        s << "<table>\n";
        for (std::size_t i = 0; i < b.rows.size(); ++i) {
          s << "<tr>";
          for (const auto& c : b.rows[i]) s << (i == 0 ? "<th>" : "<td>") << html_escape(c) << (i == 0 ? "</th>" : "</td>");
          s << "</tr>\n";
        }
        s << "</table>\n";
        break;
    }
  }
  s << "</body>\n</html>\n";
  return s.str();
}

std::vector<std::string> report_links(const ReportInputs& in) {
  std::vector<std::string> out;
  for (const Block& b : build(in)) {
    if (b.kind == Block::Kind::kImage || b.kind == Block::Kind::kLinks)
      for (const auto& r : b.refs) out.push_back(r.second);
    if (b.kind == Block::Kind::kVideo) out.push_back(b.refs.front().second);  // the still (the clip is linked too)
  }
  return out;
}

}  // namespace mrms::report
