#include "sim/tools/study_commands.h"

#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/studies/identification.h"
#include "sim/studies/sensitivity.h"
#include "sim/studies/unknowns.h"
#include "sim/report/identification_report.h"
#include "sim/render/plot.h"
#include "sim/tools/tool_common.h"
#include "sim/tools/tool_main.h"
#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "src/common/parse.h"

namespace mrms::tools {
namespace {

namespace fs = std::filesystem;
using namespace mrms::collide;
using namespace mrms::studies;



std::string manifest(int argc, char** argv, double wall_s) { return tools::run_manifest_json("collide", argc, argv, wall_s); }

std::string experiment_path(const std::string& e) { return e.empty() ? mrms::tools::default_experiment_path() : e; }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t a = 0;
  while (a <= s.size()) {
    const size_t b = s.find(sep, a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

}  // namespace

CLI::App* add_sensitivity_command(CLI::App& app, SensitivityArgs* a) {
  CLI::App* s = app.add_subcommand("sensitivity", "vary every documented unknown: one-at-a-time and Morris elementary effects");
  s->add_option("--experiment", a->experiment, "experiment file (default: experiments/table1.yaml)");
  s->add_option("--out", a->out, "output directory (default results/sensitivity)");
  s->add_flag("--force", a->force, "overwrite existing output files");
  s->add_option("--params", a->params, "parameters to vary (default: every documented unknown)")->delimiter(',');
  s->add_option("--trajectories", a->trajectories, "Morris trajectories r (default 10): r (k + 1) model runs")->check(tools::integer_in(1, 1000));
  s->add_option("--levels", a->levels, "Morris grid levels p, even (default 4)")->check(tools::integer_in(2, 100));
  s->add_option("--seed", a->seed, "seed of the Morris design (default 1)");
  s->add_option("--threads", a->threads, "worker threads (default 2)")->check(tools::integer_in(1, 256));
  s->add_flag("--no-oat", a->no_oat, "skip the one-at-a-time study (and the tornado charts)");
  s->add_flag("--no-morris", a->no_morris, "skip the Morris study");
  s->add_flag("--no-plots", a->no_plots, "do not draw the tornado charts");
  s->add_flag("--quiet", a->quiet, "print nothing on success");
  return s;
}

int run_sensitivity_command(const SensitivityArgs& a, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  const ExperimentConfig cfg = studies::load_experiment(experiment_path(a.experiment));
  SensitivityOptions o;
  o.params = a.params;
  o.oat = !a.no_oat;
  o.morris = !a.no_morris;
  o.morris_trajectories = a.trajectories;
  o.morris_levels = a.levels;
  o.seed = static_cast<std::uint64_t>(parse_integer(a.seed, "--seed", 0, INT64_MAX));
  o.threads = a.threads;
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: expected 1..256, got " + std::to_string(o.threads));
  const fs::path out = a.out.empty() ? fs::path("results") / "sensitivity" : fs::path(a.out);
  const std::vector<std::string> names = {"sensitivity.json", "sensitivity_oat.csv", "sensitivity_morris.csv",
                                          "sensitivity_runs.csv", "sensitivity.md", "report.md", "manifest.json"};
  refuse_existing_outputs(out, names, a.force);
  bool plots = !a.no_plots && o.oat;
  std::string note;
  if (plots) {
    const auto st = render::check_plotter_available();
    if (!st.available) plots = false, note = "tornado charts not drawn: " + st.message;
  }
  const SensitivityResult s = run_sensitivity(cfg, replay_peak_model(), o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::string> pngs;
  int rc = 0;
  if (plots) {
    try {
      pngs = report::write_tornado_charts(out, s);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "collide: error: tornado charts failed (results are written): %s\n", e.what());
      rc = 4;
    }
  }
  std::string report = "# Sensitivity of the Table I replay to its unknowns\n\n" + report::sensitivity_report_part(s, pngs);
  if (!note.empty()) report += "Note: " + note + "\n";
  write_output_files(out,
            {{"sensitivity.json", sensitivity_json(s, cfg)},
             {"sensitivity_oat.csv", sensitivity_oat_csv(s)},
             {"sensitivity_morris.csv", sensitivity_morris_csv(s)},
             {"sensitivity_runs.csv", sensitivity_runs_csv(s)},
             {"sensitivity.md", sensitivity_md(s)},
             {"report.md", report},
             {"manifest.json", manifest(argc, argv, wall)}},
            a.force);
  if (!a.quiet) {
    std::cout << sensitivity_md(s);
    std::printf("\n%d model runs (all rows each) on %d threads: one-at-a-time %.1f s, Morris %.1f s, total %.1f s\n", s.runs,
                o.threads, s.oat_wall_s, s.morris_wall_s, wall);
    std::printf("results written to %s\n", out.string().c_str());
  }
  return rc;
}

void add_identify_options(CLI::App* cal, IdentifyArgs* a) {
  cal->add_option("--free", a->free, "fit these documented unknowns (registry route, NLopt multi-start)")->delimiter(',');
  cal->add_option("--free-set", a->free_sets, "a named parameter set NAME=a,b,... (repeatable): one candidate each");
  cal->add_flag("--global", a->global, "registry route with the experiment's unknowns.free");
  cal->add_flag("--loo", a->loo, "also leave-one-row-out: one fit per row on all the others");
  cal->add_option("--starts", a->starts, "multi-start count (default 6)")->check(tools::integer_in(1, 1000));
  cal->add_option("--max-evals", a->max_evals, "objective evaluations per start (default 60)")->check(tools::integer_in(1, 100000));
  cal->add_option("--seed", a->seed, "seed of the starts (default 1)");
  cal->add_option("--threads", a->threads, "worker threads (default 2)")->check(tools::integer_in(1, 256));
  cal->add_option("--synthetic", a->synthetic,
                  "name=value,...: replace the paper's forces by the model's at these values (a recovery test)")
      ->delimiter(',');
}

namespace {

// the parameter sets of --free, --free-set and --global (the experiment's unknowns.free,
// also when nothing is named), every parameter documented
std::vector<ParameterSet> parameter_sets(const IdentifyArgs& a, const ExperimentConfig& cfg) {
  std::vector<ParameterSet> sets;
  if (!a.free.empty()) sets.push_back({"free", a.free});
  for (const auto& fs_text : a.free_sets) {
    const size_t eq = fs_text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == fs_text.size())
      throw InputError("--free-set: expected NAME=a,b,..., got '" + fs_text + "'");
    sets.push_back({fs_text.substr(0, eq), split(fs_text.substr(eq + 1), ',')});
  }
  if (a.global || sets.empty()) {
    if (cfg.unknowns.free.empty())
      throw InputError(cfg.source + ": unknowns.free is empty; name the parameters with --free or --free-set");
    sets.push_back({"unknowns.free", cfg.unknowns.free});
  }
  for (const auto& [name, params] : sets)
    for (const auto& p : params) unknown_range(cfg, p);
  return sets;
}

// the row sets: the --fit rows (default: the first paper row, I:q_min) unless only --loo, then one per held-out row
std::vector<std::vector<RowSpec>> fit_row_sets(const ExperimentConfig& cfg, const std::vector<std::string>& fit, bool loo) {
  std::vector<std::vector<RowSpec>> row_sets;
  if (!fit.empty() || !loo) {
    std::vector<RowSpec> r;
    for (const auto& f : fit) r.push_back(parse_row(cfg, f));
    if (r.empty()) r.push_back(default_fit_row(cfg));
    row_sets.push_back(r);
  }
  if (loo)
    for (const auto& r : leave_one_out_row_sets(cfg)) row_sets.push_back(r);
  return row_sets;
}

FitOptions identify_fit_options(const IdentifyArgs& a) {
  FitOptions o;
  o.starts = a.starts;
  o.max_evals_per_start = a.max_evals;
  o.seed = static_cast<std::uint64_t>(parse_integer(a.seed, "--seed", 0, INT64_MAX));
  o.threads = a.threads;
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: expected 1..256, got " + std::to_string(o.threads));
  return o;
}

// --synthetic name=value,...: the names and values, each name documented
void parse_synthetic(const ExperimentConfig& cfg, const std::vector<std::string>& synthetic, std::vector<std::string>* names,
                     std::vector<double>* values) {
  for (const auto& kv : synthetic) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw InputError("--synthetic: expected name=value, got '" + kv + "'");
    names->push_back(kv.substr(0, eq));
    values->push_back(parse_number(kv.substr(eq + 1), "--synthetic " + kv.substr(0, eq)));
    unknown_range(cfg, names->back());
  }
}

}  // namespace

int run_identify_command(const IdentifyArgs& a, const std::string& experiment, const std::string& out_arg, bool force,
                         const std::vector<std::string>& fit, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentConfig cfg = studies::load_experiment(experiment_path(experiment));
  if (cfg.unknowns.ranges.empty()) throw InputError(cfg.source + ": no `unknowns` section: nothing is documented to fit");
  const std::vector<ParameterSet> sets = parameter_sets(a, cfg);
  const std::vector<std::vector<RowSpec>> row_sets = fit_row_sets(cfg, fit, a.loo);
  const FitOptions o = identify_fit_options(a);
  const fs::path out = out_arg.empty() ? fs::path("results") / "calibration" : fs::path(out_arg);
  const std::vector<std::string> names = {"candidates.csv", "candidates.json", "candidates.md", "report.md",
                                          "manifest.json"};
  refuse_existing_outputs(out, names, force);
  const PeakModel model = replay_peak_model();
  std::string synthetic_note;
  if (!a.synthetic.empty()) {
    std::vector<std::string> sn;
    std::vector<double> sv;
    parse_synthetic(cfg, a.synthetic, &sn, &sv);
    cfg = with_synthetic_rows(cfg, sn, sv, model);
    synthetic_note = "SYNTHETIC rows: the paper's forces are replaced by the model's at";
    for (const auto& kv : a.synthetic) synthetic_note += " " + kv;
  }
  const std::vector<FitResult> fits =
      fit_parameter_sets(cfg, sets, row_sets, model, o, [](const std::string& name, size_t rows, const FitResult& f) {
        std::fprintf(stderr, "collide: fitted %s on %zu rows: %d evaluations, %.1f s\n", name.c_str(), rows,
                     f.evaluations, f.wall_s);
      });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string md = candidates_md(fits, cfg);
  if (!synthetic_note.empty()) md = synthetic_note + "\n\n" + md;
  write_output_files(out,
            {{"candidates.csv", candidates_csv(fits)},
             {"candidates.json", candidates_json(fits, cfg, o)},
             {"candidates.md", md},
             {"report.md", "# Calibration candidates for Table I\n\n" +
                               (synthetic_note.empty() ? "" : synthetic_note + "\n\n") +
                               report::candidates_report_part(fits, cfg, o)},
             {"manifest.json", manifest(argc, argv, wall)}},
            force);
  std::cout << md;
  std::printf("\n%zu fits in %.1f s; results written to %s\n", fits.size(), wall, out.string().c_str());
  return 0;
}

}  // namespace mrms::tools
