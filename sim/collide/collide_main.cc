// collide: replays the paper's Table I pendulum experiment in MuJoCo and compares the
// measured, simulated and eq. (16)-predicted peak forces.
//
//   collide --scenario I                  # q_min and q_max at 300 mm/s
//   collide --scenario all --out DIR      # both scenarios, files in DIR
//   collide --scenario all --repeat 3 --perturb --seed 7
//   collide --print-mjcf --posture q_min  # the compiled rig's scene (for mujoco-testspeed)
//   collide --scenario I --render         # plus clips and stills (ffmpeg, gnuplot)
//   collide calibrate --fit I:q_min       # fit the free cover parameters on named rows
//   collide map --threads 2               # force ratio over striking directions and points
//   collide calibrate --free a,b --loo    # fit documented unknowns (NLopt), held-out rows
//   collide sensitivity                   # one-at-a-time + Morris over every unknown
//
// Every compare run also writes plots (when gnuplot is present) and report.md/.html
// (sim/report/run_report.h).
//
// Exit status (src/common/errors.h): 0 ok, 2 bad input or an output that cannot be
// written (message on stderr, nothing written), 3 MuJoCo error, 4 an external program
// (ffmpeg, gnuplot) failed after the results were written, 1 internal error.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/collide/calibrate.h"
#include "sim/collide/safety_commands.h"
#include "sim/collide/study_commands.h"
#include "sim/collide/table1.h"
#include "sim/report/map_report.h"
#include "sim/report/run_report.h"
#include "sim/tools/tool_common.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/staged_output.h"

namespace {

namespace fs = std::filesystem;
using mrms::InputError;
using namespace mrms::collide;

struct Args {
  std::string experiment, scenario{"all"}, out, save_mjcf, posture{"q_min"};
  bool force{false}, perturb{false}, print_mjcf{false}, render{false}, quiet{false}, no_plots{false};
  std::string clip_size{"640x480"};
  double fps{30.0}, slow_motion{20.0};
  int repeat{1};
  std::string seed{"1"};  // parsed strictly: "-1" must not wrap to 2^64 - 1
  std::vector<std::string> fit;
  std::string explain{"fast"};
  int threads{2};
  mrms::tools::RobotArgs robot;  // --robot, --no-hand, --armature, --tcp-offset, --flange: override robot:
};

void write_files(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files, bool force) {
  mrms::tools::write_output_files(dir, files, force);
}

std::string manifest(int argc, char** argv, double wall_s) { return mrms::tools::run_manifest_json("collide", argc, argv, wall_s); }

mrms::RobotOptions robot_options(const ExperimentConfig& cfg, const Args& a) { return collide_robot_options(cfg, a.robot); }

// --clip-size WIDTHxHEIGHT, --fps, --slow-motion, --render, --no-plots -> report options
mrms::report::ReportOptions report_options(const Args& a) {
  mrms::report::ReportOptions o;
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
  mrms::report::check_clip_options(o.clip);
  return o;
}

int run_compare(const Args& a, int argc, char** argv) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (a.repeat < 1 || a.repeat > 1000) throw InputError("--repeat: expected a count in [1, 1000], got " + std::to_string(a.repeat));
  const auto seed = static_cast<std::uint64_t>(mrms::parse_integer(a.seed, "--seed", 0, INT64_MAX));
  const ExperimentConfig cfg = load_experiment(a.experiment.empty() ? mrms::tools::default_experiment_path() : a.experiment);
  const mrms::Robot robot(robot_options(cfg, a));
  if (a.print_mjcf || !a.save_mjcf.empty()) {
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
      write_files(p.parent_path().empty() ? fs::path(".") : p.parent_path(), {{p.filename().string(), rig.mjcf}}, a.force);
    }
    return 0;
  }
  const std::vector<RowSpec> rows = scenario_rows(cfg, a.scenario);
  const fs::path out = a.out.empty() ? fs::path("results") / a.scenario : fs::path(a.out);
  // external programs first, then every output file: refuse before spending time
  mrms::report::ReportOptions ro = report_options(a);
  const std::vector<std::string> notes = mrms::report::check_report_tools(&ro);
  std::vector<std::string> result_files = {"table1.json", "table1.csv", "table1.md"};
  for (const auto& r : rows)
    for (const char* suffix : {"_series.csv", "_300hz.csv", ".json"})
      result_files.push_back("run_" + r.scenario + "_" + r.configuration + suffix);
  std::vector<std::string> planned = result_files;
  planned.push_back("manifest.json");
  for (const auto& f : mrms::report::report_output_files(rows, ro)) planned.push_back(f);
  ro.explain.level = mrms::report::parse_explain_level(a.explain);
  ro.explain.threads = a.threads;
  ro.explain.seed = seed;
  ro.explain.progress = !a.quiet && isatty(2);
  mrms::report::check_explain_inputs(cfg, ro.explain);
  for (const auto& f : mrms::report::explanation_output_files(cfg, ro.explain)) planned.push_back(f);
  for (const auto& f : planned) {
    if (!a.force && fs::exists(out / f))
      throw InputError("output file '" + (out / f).string() + "' exists; use --force to overwrite or choose --out");
  }
  RunOptions o;
  o.repeat = a.repeat;
  o.perturb = a.perturb;
  o.seed = seed;
  std::vector<ReplayResult> runs;
  const Table1 t = run_table1(cfg, robot, rows, o, &runs);
  std::vector<std::pair<std::string, std::string>> files = {
      {"table1.json", table1_json(t, cfg)}, {"table1.csv", table1_csv(t)}, {"table1.md", table1_md(t)}};
  long steps = 0;
  double loop_s = 0.0, mujoco_s = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string name = rows[i].scenario + "_" + rows[i].configuration;
    files.push_back({"run_" + name + "_series.csv", run_series_csv(runs[i])});
    files.push_back({"run_" + name + "_300hz.csv", run_samples_csv(runs[i])});
    files.push_back({"run_" + name + ".json", run_summary_json(runs[i], rows[i].name())});
    steps += runs[i].steps;
    loop_s += runs[i].loop_wall_s;
    mujoco_s += runs[i].mujoco_wall_s;
    for (const auto& w : runs[i].warnings)
      std::fprintf(stderr, "collide: WARNING: %s: %s\n", rows[i].name().c_str(), w.c_str());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  files.push_back({"manifest.json", manifest(argc, argv, wall)});
  write_files(out, files, a.force);
  if (!a.quiet) {
    std::cout << table1_text(t);
    std::printf("simulation: %ld steps in %.3f s of stepping = %.0f steps/s (first repetition of each row)\n", steps,
                loop_s, steps / loop_s);
    std::printf("            of which %.3f s inside mj_step1/mj_step2 (%.0f steps/s): our overhead %.1f %%\n", mujoco_s,
                steps / mujoco_s, 100.0 * (loop_s - mujoco_s) / mujoco_s);
    std::printf("results written to %s\n", out.string().c_str());
  }
  // plots, clips and the report; the results above are complete even if this fails
  mrms::report::RunDescription desc;
  desc.scenario = a.scenario;
  desc.experiment_path = a.experiment.empty() ? mrms::tools::default_experiment_path() : a.experiment;
  desc.robot_json = mrms::tools::robot_json(robot).dump();
  for (int i = 0; i < argc; ++i) desc.command_line += (i ? " " : "") + std::string(argv[i]);
  desc.run_options = o;
  desc.data_files = result_files;
  desc.data_files.push_back("manifest.json");
  desc.notes = notes;
  try {
    std::vector<std::string> explain_timings;
    const auto timings = mrms::report::write_run_report(out, cfg, robot, rows, t, runs, desc, ro, &explain_timings);
    if (!a.quiet) {
      for (const auto& line : explain_timings) std::printf("why the replay differs: %s\n", line.c_str());
      for (const auto& c : timings)
        std::printf("clip %s: %d frames %dx%d rendered and encoded in %.2f s = %.1f frames/s\n", c.row_name.c_str(),
                    c.frames, ro.clip.width_px, ro.clip.height_px, c.wall_s, c.frames / c.wall_s);
      std::printf("report written to %s\n", (out / "report.md").string().c_str());
    }
  } catch (const mrms::ExternalToolError& e) {
    std::fprintf(stderr, "collide: error: plots/clips/report failed (results are written): %s\n", e.what());
    return mrms::kExitExternalTool;
  }
  for (const auto& n : notes)
    if (!a.quiet) std::printf("note: %s\n", n.c_str());
  return 0;
}

int run_calibrate(const Args& a) {
  const ExperimentConfig cfg = load_experiment(a.experiment.empty() ? mrms::tools::default_experiment_path() : a.experiment);
  const mrms::Robot robot(robot_options(cfg, a));
  std::vector<RowSpec> fit;
  for (const auto& f : a.fit) fit.push_back(parse_row(cfg, f));
  if (fit.empty()) fit.push_back(parse_row(cfg, "I:q_min"));
  if (fit.size() == cfg.paper.size())
    std::fprintf(stderr, "collide: WARNING: fitting on all %zu rows leaves nothing held out: this is not a validation\n",
                 fit.size());
  const fs::path out(a.out);
  if (!a.out.empty() && !a.force && fs::exists(out / "calibration.json"))
    throw InputError("output file '" + (out / "calibration.json").string() + "' exists; use --force to overwrite");
  const CalibrationResult c = calibrate(cfg, robot, fit);
  std::printf("fitted (%d replays):", c.evaluations);
  for (size_t i = 0; i < c.free.size(); ++i) std::printf(" %s = %.6g", c.free[i].c_str(), c.values[i]);
  std::printf("\n\n== rows fitted on (not a validation) ==\n%s", table1_text(c.fit_table).c_str());
  if (!c.held_out_rows.empty()) std::printf("\n== held-out rows (the validation) ==\n%s", table1_text(c.held_out_table).c_str());
  std::printf("\nfitted cover section (paste into rig: of an experiment file):\n%s", fitted_cover_yaml(c).c_str());
  if (!a.out.empty()) {
    nlohmann::json j;
    j["free"] = c.free;
    j["values"] = c.values;
    j["fit_rows"] = nlohmann::json::parse(table1_json(c.fit_table, c.fitted))["rows"];
    j["held_out_rows"] =
        c.held_out_rows.empty() ? nlohmann::json::array() : nlohmann::json::parse(table1_json(c.held_out_table, c.fitted))["rows"];
    write_files(out, {{"calibration.json", j.dump(2) + "\n"}, {"fitted_cover.yaml", fitted_cover_yaml(c)}}, a.force);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"collide: replay the paper's Table I pendulum collisions in MuJoCo and compare forces"};
  app.name("collide");
  Args a;
  app.add_option("--experiment", a.experiment, "experiment file (default: experiments/table1.yaml)");
  app.add_option("--scenario", a.scenario, "scenario to run: I, II or all (default all)");
  app.add_option("--out", a.out, "output directory (default results/<scenario>/)");
  app.add_flag("--force", a.force, "overwrite existing output files");
  app.add_option("--repeat", a.repeat, "repetitions per row (mean +- sd)");
  app.add_flag("--perturb", a.perturb, "draw seeded perturbations of the uncertain parameters per repetition");
  app.add_option("--seed", a.seed, "seed of --perturb (default 1)");
  app.add_flag("--print-mjcf", a.print_mjcf, "print the rig's MJCF at --posture and exit");
  app.add_option("--save-mjcf", a.save_mjcf, "write the rig's MJCF at --posture to FILE and exit");
  app.add_option("--posture", a.posture, "posture for --print-mjcf / --save-mjcf (default q_min)");
  app.add_flag("--render", a.render, "also render per run an MP4 clip and a peak-force still (needs ffmpeg, gnuplot)");
  app.add_option("--clip-size", a.clip_size, "clip size WIDTHxHEIGHT, even, up to 1280x960 (default 640x480)");
  app.add_option("--fps", a.fps, "clip frame rate [frames/s] (default 30)");
  app.add_option("--slow-motion", a.slow_motion, "slow-motion factor around the contact (default 20)");
  app.add_flag("--no-plots", a.no_plots, "do not draw the plots (report.md without figures)");
  app.add_flag("--quiet", a.quiet, "print nothing on success");
  app.add_option("--explain", a.explain,
                 "report section on why the replay differs from Table I: none, fast (default: eq. (16) map at the TCP, "
                 "~1 s) or full (every map, sensitivity and candidate fits: minutes)");
  app.add_option("--threads", a.threads, "threads of --explain full (default 2)")->check(CLI::Range(1, 256));
  mrms::tools::add_robot_options(app, &a.robot);
  CLI::App* cal = app.add_subcommand("calibrate", "fit the free cover parameters on named Table I rows");
  cal->add_option("--fit", a.fit, "rows to fit on, e.g. I:q_min (repeatable; default I:q_min)")->delimiter(',');
  cal->add_option("--out", a.out, "write calibration.json and fitted_cover.yaml to DIR");
  cal->add_option("--experiment", a.experiment, "experiment file (default: experiments/table1.yaml)");
  cal->add_flag("--force", a.force, "overwrite existing output files");
  mrms::tools::add_robot_options(*cal, &a.robot);
  mrms::report::MapCommand mapc;
  CLI::App* map = app.add_subcommand("map", "q_max/q_min force ratio over striking directions and points (report in --out)");
  map->add_option("--experiment", mapc.experiment, "experiment file (default: experiments/table1.yaml)");
  map->add_option("--map", mapc.map_config, "map file (default: experiments/direction_map.yaml)");
  map->add_option("--out", mapc.out, "output folder (default results/map); with --shard the folder of the part");
  map->add_option("--threads", mapc.threads, "threads of the simulated map (default: all cores)");
  map->add_option("--shard", mapc.shard, "simulate part K of N (1-based) into OUT/shard-K-of-N.csv; combine with --merge");
  map->add_option("--merge", mapc.merge, "shard-K-of-N.csv files (all N) to combine instead of simulating");
  map->add_flag("--no-sim", mapc.no_sim, "eq. (16) maps only");
  map->add_flag("--no-plots", mapc.no_plots, "do not draw the maps");
  map->add_flag("--force", mapc.force, "replace existing output");
  map->add_flag("--quiet", mapc.quiet, "print nothing on success");
  for (int i = 0; i < argc; ++i) mapc.command_line += (i ? " " : "") + std::string(argv[i]);
  IdentifyArgs identify;
  add_identify_options(cal, &identify);
  SensitivityArgs sensitivity;
  CLI::App* sens = add_sensitivity_command(app, &sensitivity);
  SafetyArgs check_args, vmax_args;
  CLI::App* check = add_check_command(app, &check_args);
  CLI::App* vmax = add_vmax_command(app, &vmax_args);
  return mrms::tools::run_tool(app, argc, argv, [&] {
    if (check->parsed()) return run_check_command(check_args, argc, argv);
    if (vmax->parsed()) return run_vmax_command(vmax_args, argc, argv);
    if (map->parsed()) return mrms::report::run_map_command(mapc);
    if (sens->parsed()) return run_sensitivity_command(sensitivity, argc, argv);
    if (cal->parsed() && identify.active())
      return run_identify_command(identify, a.experiment, a.out, a.force, a.fit, argc, argv);
    return cal->parsed() ? run_calibrate(a) : run_compare(a, argc, argv);
  });
}
