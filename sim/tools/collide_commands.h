#pragma once
// The jobs of the `collide` tool that are not study commands (sim/tools/study_commands.h,
// sim/report/map_report.h): the Table I comparison (the default job), the export of the
// rig's MJCF, and the fit of the free cover parameters. Each takes its parsed options and
// returns the exit status; the computing is the library's (sim/collide/table1.h,
// calibrate.h), the result texts are built first and written at the end in one piece.

#include <string>
#include <vector>

#include "sim/studies/identification.h"
#include "sim/tools/tool_common.h"
#include "sim/tools/tool_main.h"

namespace mrms::tools {

// The default job: replay the Table I rows of a scenario and compare forces.
struct CompareArgs {
  std::string experiment;       // empty: experiments/table1.yaml
  std::string scenario{"all"};  // I, II or all
  OutputArgs output;            // default folder results/<scenario>/
  int repeat{1};                // repetitions per row, 1..1000
  bool perturb{false};          // seeded perturbations per repetition
  std::string seed{"1"};        // parsed strictly: "-1" must not wrap to 2^64 - 1
  // the rig's MJCF at a posture instead of a comparison
  bool print_mjcf{false};
  std::string save_mjcf;        // FILE (refused if it exists, unless --force)
  std::string posture{"q_min"};
  // what is drawn besides the result files
  bool render{false}, no_plots{false}, quiet{false};
  std::string clip_size{"1280x480"};
  double fps{30.0}, slow_motion{20.0};
  // the report's section on why the replay differs from Table I (sim/report/explain_report.h)
  std::string explain{"fast"};  // none, fast or full
  int threads{2};               // of --explain full and of the clips
  RobotArgs robot;              // --robot, --no-hand, --armature, --tcp-offset, --flange: override robot:
};
int run_compare_command(const CompareArgs& a, int argc, char** argv);

// collide calibrate (the cover-law route; the registry route is study_commands.h).
struct CalibrateArgs {
  std::string experiment;
  OutputArgs output;              // empty out: print only
  std::vector<std::string> fit;   // rows, e.g. I:q_min (default: default_fit_row, I:q_min)
  RobotArgs robot;
};
// The cover fit with the identification's fitter and its options (--starts, --max-evals,
// --seed, --threads of the calibrate subcommand).
int run_calibrate_command(const CalibrateArgs& a, const studies::FitOptions& fit_options, int argc, char** argv);

}  // namespace mrms::tools
