#include "sim/tools/collide_commands.h"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/studies/calibrate.h"
#include "sim/collide/rig.h"
#include "sim/tools/safety_commands.h"
#include "sim/collide/table1.h"
#include "sim/studies/unknowns.h"
#include "sim/report/run_report.h"
#include "sim/tools/tool_common.h"
#include "src/common/errors.h"
#include "src/common/parse.h"

namespace mrms::tools {
namespace {

namespace fs = std::filesystem;
using namespace mrms::collide;
using namespace mrms::studies;
using Files = std::vector<std::pair<std::string, std::string>>;

std::string experiment_path(const std::string& given) { return given.empty() ? default_experiment_path() : given; }

std::string command_line(int argc, char** argv) {
  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
  return cmd;
}

// --clip-size WIDTHxHEIGHT, --fps, --slow-motion, --render, --no-plots -> report options
report::ReportOptions report_options(const CompareArgs& a) {
  report::ReportOptions o;
  o.clips = a.render;
  o.plots = !a.no_plots;
  o.plots_required = a.render;
  if (a.render && a.no_plots) throw InputError("--render draws plots too; drop --no-plots");
  const auto x = a.clip_size.find('x');
  try {
    std::size_t used_w = 0, used_h = 0;
    if (x == std::string::npos) throw std::invalid_argument("no x");
    o.clip.width_px = std::stoi(a.clip_size.substr(0, x), &used_w);
    o.clip.height_px = std::stoi(a.clip_size.substr(x + 1), &used_h);
    if (used_w != x || used_h != a.clip_size.size() - x - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--clip-size: expected WIDTHxHEIGHT such as 640x480, got '" + a.clip_size + "'");
  }
  o.clip.fps = a.fps;
  o.clip.slow_motion_factor = a.slow_motion;
  report::check_clip_options(o.clip);
  return o;
}

// --print-mjcf / --save-mjcf: the rig's scene at --posture, no replay
int export_rig_mjcf(const CompareArgs& a, const ExperimentConfig& cfg, const Robot& robot) {
  if (!cfg.postures.count(a.posture)) throw InputError("--posture: unknown posture '" + a.posture + "'");
  try {
    robot.check_posture(cfg.postures.at(a.posture), false);
  } catch (const InputError& e) {
    throw InputError("--posture " + a.posture + " (" + cfg.source + "): " + e.what());
  }
  const Rig rig = build_rig(cfg, robot, cfg.postures.at(a.posture));
  if (a.print_mjcf) std::cout << rig.mjcf;
  if (!a.save_mjcf.empty()) {
    const fs::path p(a.save_mjcf);
    write_output_files(p.parent_path().empty() ? fs::path(".") : p.parent_path(), {{p.filename().string(), rig.mjcf}},
                       a.output.force);
  }
  return 0;
}

// The result files of the rows (tables, per-run series and summaries), in writing order.
std::vector<std::string> result_file_names(const std::vector<RowSpec>& rows) {
  std::vector<std::string> names = {"table1.json", "table1.csv", "table1.md"};
  for (const auto& r : rows)
    for (const char* suffix : {"_series.csv", "_300hz.csv", ".json"})
      names.push_back("run_" + r.scenario + "_" + r.configuration + suffix);
  return names;
}

Files result_files(const Table1& t, const ExperimentConfig& cfg, const std::vector<RowSpec>& rows,
                   const std::vector<ReplayResult>& runs) {
  Files files = {{"table1.json", table1_json(t, cfg)}, {"table1.csv", table1_csv(t)}, {"table1.md", table1_md(t)}};
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string name = rows[i].scenario + "_" + rows[i].configuration;
    files.push_back({"run_" + name + "_series.csv", run_series_csv(runs[i])});
    files.push_back({"run_" + name + "_300hz.csv", run_samples_csv(runs[i])});
    files.push_back({"run_" + name + ".json", run_summary_json(runs[i], rows[i].name())});
  }
  return files;
}

void print_step_rate(const std::vector<ReplayResult>& runs) {
  long steps = 0;
  double loop_s = 0.0, mujoco_s = 0.0;
  for (const auto& r : runs) {
    steps += r.steps;
    loop_s += r.loop_wall_s;
    mujoco_s += r.mujoco_wall_s;
  }
  std::printf("simulation: %ld steps in %.3f s of stepping = %.0f steps/s (first repetition of each row)\n", steps,
              loop_s, steps / loop_s);
  std::printf("            of which %.3f s inside mj_step1/mj_step2 (%.0f steps/s): our overhead %.1f %%\n", mujoco_s,
              steps / mujoco_s, 100.0 * (loop_s - mujoco_s) / mujoco_s);
}

}  // namespace

int run_compare_command(const CompareArgs& a, int argc, char** argv) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (a.repeat < 1 || a.repeat > 1000) throw InputError("--repeat: expected a count in [1, 1000], got " + std::to_string(a.repeat));
  const auto seed = static_cast<std::uint64_t>(parse_integer(a.seed, "--seed", 0, INT64_MAX));
  ExperimentConfig cfg = studies::load_experiment(experiment_path(a.experiment));
  // the robot flags go into the config: the explanation's studies build their robot from it
  // (replay_peak_model), so the table and the explanation strike with the same robot
  cfg.robot = collide_robot_options(cfg, a.robot);
  const Robot robot(cfg.robot);
  print_robot_warnings("collide", robot);
  if (a.print_mjcf || !a.save_mjcf.empty()) return export_rig_mjcf(a, cfg, robot);
  const std::vector<RowSpec> rows = scenario_rows(cfg, a.scenario);
  const fs::path out = a.output.out.empty() ? fs::path("results") / a.scenario : fs::path(a.output.out);
  // external programs first, then every output file: refuse before spending time
  report::ReportOptions ro = report_options(a);
  const std::vector<std::string> notes = report::check_report_tools(&ro);
  std::vector<std::string> planned = result_file_names(rows);
  planned.push_back("manifest.json");
  for (const auto& f : report::report_output_files(rows, ro)) planned.push_back(f);
  ro.explain.level = report::parse_explain_level(a.explain);
  ro.explain.threads = a.threads;
  ro.explain.seed = seed;
  ro.explain.progress = !a.quiet && isatty(2);
  report::check_explain_inputs(cfg, ro.explain);
  for (const auto& f : report::explanation_output_files(cfg, ro.explain)) planned.push_back(f);
  refuse_existing_outputs(out, planned, a.output.force);

  RunOptions o;
  o.repeat = a.repeat;
  o.perturb = a.perturb;
  o.seed = seed;
  std::vector<ReplayResult> runs;
  const Table1 t = run_table1(cfg, robot, rows, o, &runs);
  for (size_t i = 0; i < runs.size(); ++i)
    for (const auto& w : runs[i].warnings)
      std::fprintf(stderr, "collide: WARNING: %s: %s\n", rows[i].name().c_str(), w.c_str());

  Files files = result_files(t, cfg, rows, runs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  files.push_back({"manifest.json", run_manifest_json("collide", argc, argv, wall)});
  write_output_files(out, files, a.output.force);
  if (!a.quiet) {
    std::cout << table1_text(t);
    print_step_rate(runs);
    std::printf("results written to %s\n", out.string().c_str());
  }

  // plots, clips and the report; the results above are complete even if this fails
  report::RunDescription desc;
  desc.scenario = a.scenario;
  desc.experiment_path = experiment_path(a.experiment);
  desc.robot_json = robot_json(robot).dump();
  desc.command_line = command_line(argc, argv);
  desc.run_options = o;
  desc.data_files = result_file_names(rows);
  desc.data_files.push_back("manifest.json");
  desc.notes = notes;
  try {
    std::vector<std::string> explain_timings;
    const auto timings = report::write_run_report(out, cfg, robot, rows, t, runs, desc, ro, &explain_timings);
    if (!a.quiet) {
      for (const auto& line : explain_timings) std::printf("why the replay differs: %s\n", line.c_str());
      for (const auto& c : timings)
        std::printf("clip %s: %d frames %dx%d rendered and encoded in %.2f s = %.1f frames/s\n", c.row_name.c_str(),
                    c.frames, ro.clip.width_px, ro.clip.height_px, c.wall_s, c.frames / c.wall_s);
      std::printf("report written to %s\n", (out / "report.md").string().c_str());
    }
  } catch (const ExternalToolError& e) {
    std::fprintf(stderr, "collide: error: plots/clips/report failed (results are written): %s\n", e.what());
    return kExitExternalTool;
  }
  for (const auto& n : notes)
    if (!a.quiet) std::printf("note: %s\n", n.c_str());
  return 0;
}

int run_calibrate_command(const CalibrateArgs& a) {
  const ExperimentConfig cfg = studies::load_experiment(experiment_path(a.experiment));
  const Robot robot(collide_robot_options(cfg, a.robot));
  print_robot_warnings("collide", robot);
  std::vector<RowSpec> fit;
  for (const auto& f : a.fit) fit.push_back(parse_row(cfg, f));
  if (fit.empty()) fit.push_back(default_fit_row(cfg));
  if (fit.size() == cfg.paper.size())
    std::fprintf(stderr, "collide: WARNING: fitting on all %zu rows leaves nothing held out: this is not a validation\n",
                 fit.size());
  const fs::path out(a.output.out);
  if (!a.output.out.empty()) refuse_existing_outputs(out, {"calibration.json", "fitted_cover.yaml"}, a.output.force);
  const CalibrationResult c = calibrate(cfg, robot, fit);
  std::printf("fitted (%d replays):", c.evaluations);
  for (size_t i = 0; i < c.free.size(); ++i) std::printf(" %s = %.6g", c.free[i].c_str(), c.values[i]);
  std::printf("\n\n== rows fitted on (not a validation) ==\n%s", table1_text(c.fit_table).c_str());
  if (!c.held_out_rows.empty()) std::printf("\n== held-out rows (the validation) ==\n%s", table1_text(c.held_out_table).c_str());
  std::printf("\nfitted cover section (paste into rig: of an experiment file):\n%s", fitted_cover_yaml(c).c_str());
  if (a.output.out.empty()) return 0;
  nlohmann::json j;
  j["free"] = c.free;
  j["values"] = c.values;
  j["fit_rows"] = nlohmann::json::parse(table1_json(c.fit_table, c.fitted))["rows"];
  j["held_out_rows"] =
      c.held_out_rows.empty() ? nlohmann::json::array() : nlohmann::json::parse(table1_json(c.held_out_table, c.fitted))["rows"];
  write_output_files(out, {{"calibration.json", j.dump(2) + "\n"}, {"fitted_cover.yaml", fitted_cover_yaml(c)}},
                     a.output.force);
  return 0;
}

}  // namespace mrms::tools
