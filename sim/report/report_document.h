#pragma once
// A report as a list of blocks (headings, paragraphs, tables, images, clips, links, code), rendered
// to Markdown and to HTML from the same list, so that report.md and report.html of a run
// cannot drift apart. Pure text generation: no clock, no file access, so the same document
// gives the same bytes. The run report of `collide` (report_writer.h) and the motion report
// (sim/motion/motion_report.h) are both built as such a document.

#include <string>
#include <utility>
#include <vector>

namespace mrms::report {

struct ReportBlock {
  enum class Kind { kHeading, kSubheading, kParagraph, kTable, kImage, kLinks, kCode, kVideo } kind;
  std::string text;                                       // heading, paragraph, code; image alt text
  std::vector<std::vector<std::string>> rows;             // table (first row: the header); video: {{width, height, frames, fps}}
  std::vector<std::pair<std::string, std::string>> refs;  // links: label, path; image: {"", path}; video: {clip, poster}
};

struct ReportDocument {
  std::string title;  // the page's one "# " heading
  std::vector<ReportBlock> blocks;

  void heading(const std::string& text) { blocks.push_back({ReportBlock::Kind::kHeading, text, {}, {}}); }
  void subheading(const std::string& text) { blocks.push_back({ReportBlock::Kind::kSubheading, text, {}, {}}); }
  void paragraph(const std::string& text) { blocks.push_back({ReportBlock::Kind::kParagraph, text, {}, {}}); }
  void table(std::vector<std::vector<std::string>> rows) {
    blocks.push_back({ReportBlock::Kind::kTable, "", std::move(rows), {}});
  }
  void image(const std::string& alt, const std::string& path) {
    blocks.push_back({ReportBlock::Kind::kImage, alt, {}, {{"", path}}});
  }
  void links(std::vector<std::pair<std::string, std::string>> label_and_path) {
    blocks.push_back({ReportBlock::Kind::kLinks, "", {}, std::move(label_and_path)});
  }
  void code(const std::string& text) { blocks.push_back({ReportBlock::Kind::kCode, text, {}, {}}); }
};

std::string document_markdown(const ReportDocument& doc);
std::string document_html(const ReportDocument& doc);
// Every relative file the document links or embeds (for tests and up-front checks).
std::vector<std::string> document_links(const ReportDocument& doc);

}  // namespace mrms::report
