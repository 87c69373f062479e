#pragma once
// The run folder's report: report.md (and report.html with the same content, images
// embedded by relative path; each clip in a <video> with its still as the poster, where
// report.md shows the still and links the clip) bundling the Table I comparison, the rows the cover was fitted
// on, the plots, one still per run, links to the clips and data files, the run's parameters,
// the suite version and the command line. Pure text generation: no clock, no file access,
// so the same inputs give the same bytes.

#include <string>
#include <utility>
#include <vector>

namespace mrms::report {

// One replayed row. Paths are relative to the run folder; empty when not produced.
struct ReportRun {
  std::string row_name;  // "I:q_min"
  std::string plot_png, plot_svg, still_png, clip_mp4;
  // the clip as encoded, for the page's <video> (its size and length before it loads)
  int clip_width_px{0}, clip_height_px{0}, clip_frames{0};
  double clip_fps{0.0};
  std::vector<std::pair<std::string, std::string>> facts;  // e.g. {"peak force (cover)", "153.2 N"}
  std::vector<std::string> warnings;
};

// A figure (paths relative to the run folder) or a table (first row: header) of a section.
struct ReportFigure {
  std::string caption, png, svg;
};
struct ReportTable {
  std::string caption;
  std::vector<std::vector<std::string>> rows;
};

// One part of the explanation below, under its own sub-heading; an empty part is left out.
struct ExplanationPart {
  std::string heading;
  std::vector<std::string> paragraphs;
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  bool empty() const { return paragraphs.empty() && tables.empty() && figures.empty(); }
};

// "Why the replay differs from Table I", assembled from optional parts so that each study
// fills its own: the direction and point map (collide map), the sensitivity of every unknown
// (collide sensitivity: the tornado chart), the candidate explanations (collide calibrate:
// the candidates table), then the plain-language conclusion. Left out when all are empty.
struct ExplanationSection {
  std::vector<std::string> intro;
  ExplanationPart direction_map, sensitivity, candidates;
  std::vector<std::string> conclusion;
  bool empty() const {
    return intro.empty() && direction_map.empty() && sensitivity.empty() && candidates.empty() && conclusion.empty();
  }
};

struct ReportInputs {
  std::string title;            // e.g. "Table I replay: scenario I"
  std::string table1_markdown;  // table1_md() of the run: converted to the report's table(s)
  std::vector<std::string> table1_paragraphs;  // after the comparison, e.g. what the paper's text says
  std::string bar_chart_png, bar_chart_svg;
  std::vector<ReportRun> runs;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value
  std::vector<std::string> data_files;  // relative paths of the result files to link
  std::string suite_version;            // src/common/build_info.h's suite_version()
  std::string mujoco_version;
  std::string command_line;
  std::vector<std::string> notes;  // e.g. why clips or plots are missing
  ExplanationSection why;          // after the comparison (before the runs); empty: none
};

std::string report_markdown(const ReportInputs& in);
std::string report_html(const ReportInputs& in);

// Every relative file the report links or embeds (for tests and for the up-front checks).
std::vector<std::string> report_links(const ReportInputs& in);

}  // namespace mrms::report
