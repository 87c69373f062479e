#pragma once
// The one shape of every command-line tool (mrm, collide, cube, render_bench): a CLI11 app
// with the same --version, the same --out/--force options on every command that writes a
// result folder, and one error policy (src/common/errors.h) mapping what went wrong to the
// exit status:
//   0 ok, 2 bad input or an output that cannot be written (InputError, OutputError, a
//   command-line error, an argument that is not UTF-8), 3 MuJoCo error (the handlers print
//   "mujoco error: ..." and exit), 4 an external program (ffmpeg, gnuplot) failed,
//   1 anything else (a bug, reported instead of an uncaught exception).
// A tool's main declares its options and subcommands on app(), then returns run(), whose
// body only calls library functions: adding a subcommand is one add_subcommand() and one
// branch of the body.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace mrms::tools {

// --out DIR and --force of a command that writes files.
struct OutputArgs {
  std::string out;     // empty: the command's default folder (or an error where it has none)
  bool force{false};   // replace existing result files
};

// Declares --out (help text `what`) and --force on cmd, the same for every tool.
void add_output_options(CLI::App* cmd, OutputArgs* args, const std::string& what);

// Declares --experiment FILE (default experiments/table1.yaml) on cmd.
void add_experiment_option(CLI::App* cmd, std::string* path);

// A CLI11 check of an integer option: a decimal integer in [lo, hi], else the message of
// parse_integer, which CLI11 prefixes with the option ("--threads: expected an integer in
// [1, 256], got '0'"); help shows "INT in [lo - hi]".
CLI::Validator integer_in(long long lo, long long hi);

class ToolMain {
 public:
  // name is what messages start with ("collide: error: ..."); --version prints
  // "NAME VERSION (MuJoCo X)".
  ToolMain(const std::string& name, const std::string& description);

  CLI::App& app() { return app_; }

  // Installs the MuJoCo handlers, checks that every argument is UTF-8, parses the command
  // line and runs body(), mapping every exception to the exit status above; --help and
  // --version return 0.
  int run(int argc, char** argv, const std::function<int()>& body);

 private:
  CLI::App app_;
};

}  // namespace mrms::tools
