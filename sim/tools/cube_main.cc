// cube: the workspace study (paper Figs. 6 and 7) and MRM posture optimisation.
//
//   cube sweep --out results/cube                      # whole ISO 9283 cube, plots
//   cube sweep --shard 3/8 --out results/cube-parts    # one part of a split run
//   cube merge --out results/cube results/cube-parts/shard-*-of-8.csv
//   cube enumerate --posture q_min                     # self-motion at q_min's pose
//   cube optimise --posture q_max                      # null-space MRM descent
//   cube correlate --out results/correlate             # peak force vs. MRM (collide rig)
//
// Exit status and --version: sim/tools/tool_main.h.

#include "sim/tools/cube_commands.h"
#include "sim/tools/tool_main.h"
#include "src/common/errors.h"

int main(int argc, char** argv) {
  using namespace mrms::tools;
  ToolMain tool("cube", "cube: workspace study over the ISO 9283 cube (paper Figs. 6, 7) and MRM posture optimisation");
  CLI::App& app = tool.app();
  app.require_subcommand(1);
  RobotArgs robot_args;
  add_robot_options(app, &robot_args);

  SweepArgs sw;
  CLI::App* sweep = app.add_subcommand("sweep", "sweep the cube: MRM, GIM, mean collision force and their minimisers");
  sweep->add_option("--config", sw.config, "YAML config (default: experiments/cube.yaml)");
  sweep->add_option("--grid", sw.grid, "points per cube axis (overrides the config)");
  sweep->add_option("--q7-samples", sw.q7_samples, "self-motion samples per point (overrides the config)");
  sweep->add_option("--threads", sw.threads, "worker threads (default: all cores)");
  sweep->add_option("--shard", sw.shard, "compute part K of N (1-based) into OUT/shard-K-of-N.csv; merge with `cube merge`");
  add_output_options(sweep, &sw.output, "result folder (cube.csv, minima.csv, radial.csv, summary.json, fig6/fig7)");
  sweep->add_flag("--no-plots", sw.no_plots, "skip the gnuplot figures");
  sweep->add_flag("--no-progress", sw.no_progress, "no progress bar (it is shown only when stderr is a terminal)");

  MergeArgs mg;
  CLI::App* merge = app.add_subcommand("merge", "combine the parts of a sharded sweep into the single-run result");
  add_output_options(merge, &mg.output, "result folder");
  merge->add_option("parts", mg.parts, "shard-K-of-N.csv files, all N of them")->required();
  merge->add_flag("--no-plots", mg.no_plots, "skip the gnuplot figures");

  EnumerateArgs en;
  CLI::App* enumerate = app.add_subcommand(
      "enumerate", "list the self-motion manifold of a pose as q7 intervals per IK branch: ends and grid samples (CSV on stdout)");
  add_posture_options(enumerate, &en.pose);
  enumerate->add_option("--q7-samples", en.q7_samples, "q7 grid size (default 72)");
  enumerate->add_option("--point", en.point, "point of interest for the metrics (default tcp)");

  OptimiseArgs op;
  CLI::App* optimise = app.add_subcommand("optimise", "find the null-space posture of minimal MRM");
  add_posture_options(optimise, &op.pose);
  optimise->add_option("--database", op.database, "minima.csv of a cube sweep, used as seeds with --tcp");
  optimise->add_option("--manipulability-weight", op.manipulability_weight,
                       "weight w of the (15) term: minimise MRM - w * (15)");
  optimise->add_option("--point", op.point, "point of interest (default tcp)");
  optimise->add_flag("--json", op.json, "print one JSON object");

  CorrelateArgs co;
  CLI::App* correlate = app.add_subcommand("correlate", "replay N null-space postures with the collide rig: peak force vs. MRM");
  add_experiment_option(correlate, &co.experiment);
  correlate->add_option("--task", co.task, "posture whose TCP pose is the task point (default q_min)");
  correlate->add_option("--scenario", co.scenario, "scenario whose speed is used (default I: 0.3 m/s)");
  correlate->add_option("--n", co.n, "postures to replay (default 20)");
  correlate->add_option("--q7-samples", co.q7_samples, "manifold discretisation to pick them from (default 360)");
  add_output_options(correlate, &co.output, "result folder (correlate.csv, summary.json, scatter plots)");
  correlate->add_flag("--no-plots", co.no_plots, "skip the gnuplot figures");

  return tool.run(argc, argv, [&]() -> int {
    if (sweep->parsed()) return run_sweep_command(sw, robot_args, command_line(argc, argv));
    if (merge->parsed()) return run_merge_command(mg, command_line(argc, argv));
    if (enumerate->parsed()) return run_enumerate_command(en, robot_args);
    if (optimise->parsed()) return run_optimise_command(op, robot_args);
    if (correlate->parsed()) return run_correlate_command(co, robot_args, command_line(argc, argv));
    return mrms::kExitBadInput;
  });
}
