#include "sim/tools/tool_main.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>

#include "src/common/build_info.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/utf8.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms::tools {

void add_output_options(CLI::App* cmd, OutputArgs* a, const std::string& what) {
  cmd->add_option("--out", a->out, what);
  cmd->add_flag("--force", a->force, "overwrite existing output files");
}

void add_experiment_option(CLI::App* cmd, std::string* path) {
  cmd->add_option("--experiment", *path, "experiment file (default: experiments/table1.yaml)");
}

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        try {
          parse_integer(text, "", lo, hi);
        } catch (const InputError& e) {
          // parse_integer's message after its empty name and ": " (CLI11 names the option)
          return std::string(e.what() + 2);
        }
        return std::string();
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

namespace {

// How a message names argv[i]: the option it is the value of ("--robot", also for
// "--robot=FILE"), else its position.
std::string argument_name(int argc, char** argv, int i) {
  const std::string a = argv[i];
  if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) return a.substr(0, a.find('='));
  if (i > 1 && i < argc) {
    const std::string prev = argv[i - 1];
    if (prev.size() > 1 && prev[0] == '-' && prev.find('=') == std::string::npos && is_valid_utf8(prev))
      return "value of " + prev + " (argument " + std::to_string(i) + ")";
  }
  return "argument " + std::to_string(i);
}

}  // namespace

ToolMain::ToolMain(const std::string& name, const std::string& description) : app_(description, name) {
  app_.set_version_flag("--version", name + " " + suite_version_number() + " (MuJoCo " + mj_versionString() + ")",
                        "print the version and exit");
}

int ToolMain::run(int argc, char** argv, const std::function<int()>& body) {
  // the tool, not the library, decides what a MuJoCo error does to the process
  install_mujoco_handlers();  // before anything can reach MuJoCo's stdin-waiting default
  const std::string name = app_.get_name().empty() ? std::filesystem::path(argv[0]).filename().string() : app_.get_name();
  try {
    // every argument may end up in a result file (command lines, file names, posture
    // names) and the JSON writer throws on invalid UTF-8: refuse such bytes up front
    for (int i = 1; i < argc; ++i) check_utf8(argv[i], argument_name(argc, argv, i));
    try {
      app_.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app_.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app_.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app_.exit(e);
    } catch (const CLI::ParseError& e) {
      std::fprintf(stderr, "%s: error: %s (see --help)\n", name.c_str(), e.what());
      return kExitBadInput;
    }
    return body();
  } catch (...) {
    // one policy for every tool (errors.h): nothing escapes as an uncaught exception
    return report_current_exception(name);
  }
}

}  // namespace mrms::tools
