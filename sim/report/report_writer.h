#pragma once
// The run folder's report: report.md (and report.html with the same content, images
// embedded by relative path) bundling the Table I comparison, the rows the cover was fitted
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
  std::vector<std::pair<std::string, std::string>> facts;  // e.g. {"peak force (cover)", "153.2 N"}
  std::vector<std::string> warnings;
};

struct ReportInputs {
  std::string title;            // e.g. "Table I replay: scenario I"
  std::string table1_markdown;  // table1_md() of the run: converted to the report's table(s)
  std::string bar_chart_png, bar_chart_svg;
  std::vector<ReportRun> runs;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value
  std::vector<std::string> data_files;  // relative paths of the result files to link
  std::string suite_version;            // suite_version() below
  std::string mujoco_version;
  std::string command_line;
  std::vector<std::string> notes;  // e.g. why clips or plots are missing
};

std::string report_markdown(const ReportInputs& in);
std::string report_html(const ReportInputs& in);

// Every relative file the report links or embeds (for tests and for the up-front checks).
std::vector<std::string> report_links(const ReportInputs& in);

// "0.1.0 (git 6fd62fa-dirty)": MRMS_VERSION and `git describe --always --dirty` of the
// source tree at run time, or "(git: not available)" without git or a repository.
std::string suite_version();

}  // namespace mrms::report
