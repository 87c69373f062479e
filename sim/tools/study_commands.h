#pragma once
// The identification subcommands of the collide tool: `collide sensitivity` and the
// registry route of `collide calibrate` (--free, --free-set, --loo, --synthetic). Each
// registers its options on a CLI11 (sub)command and runs from the parsed values.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace mrms::tools {

struct SensitivityArgs {
  std::string experiment, out;
  bool force{false}, no_plots{false}, no_oat{false}, no_morris{false}, quiet{false};
  std::vector<std::string> params;
  int trajectories{10}, levels{4}, threads{2};
  std::string seed{"1"};  // parsed strictly: "-1" must not wrap to 2^64 - 1
};
CLI::App* add_sensitivity_command(CLI::App& app, SensitivityArgs* a);
int run_sensitivity_command(const SensitivityArgs& a, int argc, char** argv);

struct IdentifyArgs {
  std::vector<std::string> free;       // --free: one parameter set
  std::vector<std::string> free_sets;  // --free-set NAME=a,b (repeatable)
  bool loo{false}, global{false}, no_plots{false};
  int starts{6}, max_evals{60}, threads{2};
  std::string seed{"1"};  // parsed strictly: "-1" must not wrap to 2^64 - 1
  std::vector<std::string> synthetic;  // name=value: replace the paper rows by the model's
  bool active() const { return !free.empty() || !free_sets.empty() || loo || global || !synthetic.empty(); }
};
// Adds the registry route's options to the calibrate subcommand.
void add_identify_options(CLI::App* calibrate, IdentifyArgs* a);
// experiment/out/force/fit as the calibrate subcommand parsed them.
int run_identify_command(const IdentifyArgs& a, const std::string& experiment, const std::string& out, bool force,
                         const std::vector<std::string>& fit, int argc, char** argv);

}  // namespace mrms::tools
