#pragma once
// Everything the collide tool writes into a run folder besides the result files: plots
// (gnuplot), clips and stills (OSMesa + ffmpeg, with --render) and report.md / report.html.
//
// Layout (relative to the run folder):
//   plots/force_<sc>_<conf>.png|svg, plots/table1_peak_forces.png|svg
//   clips/<sc>_<conf>.mp4, stills/<sc>_<conf>_peak.png
//   report.md, report.html

#include <filesystem>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/replay.h"
#include "sim/collide/table1.h"
#include "sim/report/explain_report.h"
#include "sim/report/replay_clip.h"
#include "src/robot/robot.h"

namespace mrms::report {

struct ReportOptions {
  bool plots{true};   // cheap: drawn on every run unless --no-plots or gnuplot is missing
  bool clips{false};  // --render
  ClipOptions clip;
  int clip_threads{2};  // clips made side by side (--threads), one OSMesa context each
  bool plots_required{false};  // --render: a missing gnuplot is an error, not a note
  ExplainOptions explain;      // the section "Why the replay differs from Table I" (--explain)
};

// Checks the external programs the options need, before any simulation: with clips, ffmpeg
// (with libx264) and gnuplot must be present (InputError naming the program and its Debian
// package); without, a missing gnuplot turns plots off and returns a note for the report.
std::vector<std::string> check_report_tools(ReportOptions* o);

// Relative paths of the files write_run_report will create for rows (the explanation's:
// explanation_output_files).
std::vector<std::string> report_output_files(const std::vector<collide::RowSpec>& rows, const ReportOptions& o);

inline std::string clip_path(const collide::RowSpec& r) { return "clips/" + r.scenario + "_" + r.configuration + ".mp4"; }
inline std::string still_path(const collide::RowSpec& r) {
  return "stills/" + r.scenario + "_" + r.configuration + "_peak.png";
}

// What the report states about the run.
struct RunDescription {
  std::string scenario;         // as given on the command line ("I", "all")
  std::string experiment_path;  // the experiment file
  std::string robot_json;       // robot model options (tools' robot_json)
  std::string command_line;
  collide::RunOptions run_options;
  std::vector<std::string> data_files;  // result files written (relative)
  std::vector<std::string> notes;       // from check_report_tools
};

// Per-clip timing, for the tool's closing line.
struct ClipTiming {
  std::string row_name;
  int frames{0};
  double wall_s{0.0};
};

// Writes the plots, (with o.clips) the clips and stills, then report.md and report.html
// into out. runs[i] is the first repetition of rows[i], with series and state logs. The rig
// of each run is rebuilt from cfg exactly as the replay built it (perturbed_config of
// repetition 0 under --perturb). Throws std::runtime_error if gnuplot or ffmpeg fails.
std::vector<ClipTiming> write_run_report(const std::filesystem::path& out, const collide::ExperimentConfig& cfg,
                                         const Robot& robot, const std::vector<collide::RowSpec>& rows,
                                         const collide::Table1& table, const std::vector<collide::ReplayResult>& runs,
                                         const RunDescription& desc, const ReportOptions& o,
                                         std::vector<std::string>* explain_timings = nullptr);

}  // namespace mrms::report
