#include "sim/report/report_document.h"

#include <algorithm>
#include <sstream>

#include "src/common/xml_escape.h"

namespace mrms::report {
namespace {

// Markdown table cells: '|' would end the cell
std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string html_escape(const std::string& s) { return xml_escape(s); }

}  // namespace

std::string document_markdown(const ReportDocument& doc) {
  using K = ReportBlock::Kind;
  std::ostringstream s;
  s << "# " << doc.title << "\n";
  for (const ReportBlock& b : doc.blocks) {
    s << "\n";
    switch (b.kind) {
      case K::kHeading: s << "## " << b.text << "\n"; break;
      case K::kSubheading: s << "### " << b.text << "\n"; break;
      case K::kParagraph: s << b.text << "\n"; break;
      case K::kCode: s << "```\n" << b.text << "\n```\n"; break;
      case K::kImage: s << "![" << b.text << "](" << b.refs.front().second << ")\n"; break;
      case K::kVideo: s << "![" << b.text << "](" << b.refs.front().second << ")\n"; break;
      case K::kLinks:
        for (const auto& r : b.refs) s << "- [" << r.first << "](" << r.second << ")\n";
        break;
      case K::kTable:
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

std::string document_html(const ReportDocument& doc) {
  using K = ReportBlock::Kind;
  // the video rule only on pages with clips: a report without clips stays as it was
  const bool has_video =
      std::any_of(doc.blocks.begin(), doc.blocks.end(), [](const ReportBlock& b) { return b.kind == K::kVideo; });
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(doc.title)
    << "</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; color: #222; }\n"
    << "table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }\n"
    << "th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; }\n"
    << "th { background: #eee; }\n"
    << "img { max-width: 100%; border: 1px solid #ddd; margin: 0.5em 0; }\n"
    << (has_video ? "video { max-width: 100%; height: auto; border: 1px solid #ddd; margin: 0.5em 0; }\n" : "")
    << "pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; }\n"
    << "</style>\n</head>\n<body>\n<h1>" << html_escape(doc.title) << "</h1>\n";
  for (const ReportBlock& b : doc.blocks) {
    switch (b.kind) {
      case K::kHeading: s << "<h2>" << html_escape(b.text) << "</h2>\n"; break;
      case K::kSubheading: s << "<h3>" << html_escape(b.text) << "</h3>\n"; break;
      case K::kParagraph: s << "<p>" << html_escape(b.text) << "</p>\n"; break;
      case K::kCode: s << "<pre>" << html_escape(b.text) << "</pre>\n"; break;
      case K::kImage:
        s << "<p><img src=\"" << html_escape(b.refs.front().second) << "\" alt=\"" << html_escape(b.text)
          << "\"></p>\n";
        break;
      case K::kVideo: {
        const std::vector<std::string>& v = b.rows.front();  // width, height, frames, fps
        s << "<p><video controls muted playsinline preload=\"metadata\" poster=\"" << html_escape(b.refs.front().second)
          << "\" width=\"" << v[0] << "\" height=\"" << v[1] << "\" data-frames=\"" << v[2] << "\" data-fps=\""
          << v[3] << "\">"
          << "<source src=\"" << html_escape(b.refs.front().first) << "\" type=\"video/mp4\">"
          << "<a href=\"" << html_escape(b.refs.front().first) << "\">" << html_escape(b.text) << " (MP4)</a>"
          << "</video></p>\n";
        break;
      }
      case K::kLinks:
        s << "<ul>\n";
        for (const auto& r : b.refs)
          s << "<li><a href=\"" << html_escape(r.second) << "\">" << html_escape(r.first) << "</a></li>\n";
        s << "</ul>\n";
        break;
      case K::kTable:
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

std::vector<std::string> document_links(const ReportDocument& doc) {
  std::vector<std::string> out;
  for (const ReportBlock& b : doc.blocks) {
    if (b.kind == ReportBlock::Kind::kImage || b.kind == ReportBlock::Kind::kLinks)
      for (const auto& r : b.refs) out.push_back(r.second);
    if (b.kind == ReportBlock::Kind::kVideo) out.push_back(b.refs.front().second);  // the still (the clip is linked too)
  }
  return out;
}

}  // namespace mrms::report
