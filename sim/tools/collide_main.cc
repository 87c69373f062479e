// collide: replays the paper's Table I pendulum experiment in MuJoCo and compares the
// measured, simulated and eq. (16)-predicted peak forces.
//
//   collide --scenario I                  # q_min and q_max at 300 mm/s
//   collide --scenario all --out DIR      # both scenarios, files in DIR
//   collide --scenario all --repeat 3 --perturb --seed 7
//   collide --print-mjcf --posture q_min  # the compiled rig's scene (for mujoco-testspeed)
//   collide --scenario I --render         # plus clips and stills (ffmpeg, gnuplot)
//   collide calibrate --fit I:q_min       # fit the free cover parameters on named rows
//   collide calibrate --free a,b --loo    # fit documented unknowns (NLopt), held-out rows
//   collide map --threads 2               # force ratio over striking directions and points
//   collide sensitivity                   # one-at-a-time + Morris over every unknown
//   collide check --region all --posture q_min --velocity 0.3   # ISO/TS 15066 body regions
//   collide vmax --region chest --posture q_max                 # largest safe speed
//
// The comparison is the tool's default job (no subcommand); every other job is a
// subcommand. Exit status and --version: sim/tools/tool_main.h.

#include "sim/tools/safety_commands.h"
#include "sim/tools/study_commands.h"
#include "sim/tools/collide_commands.h"
#include "sim/tools/map_command.h"
#include "sim/tools/tool_main.h"

int main(int argc, char** argv) {
  using namespace mrms::tools;
  ToolMain tool("collide", "collide: replay the paper's Table I pendulum collisions in MuJoCo and compare forces");
  CLI::App& app = tool.app();

  CompareArgs cmp;
  add_experiment_option(&app, &cmp.experiment);
  app.add_option("--scenario", cmp.scenario, "scenario to run: I, II or all (default all)");
  add_output_options(&app, &cmp.output, "output directory (default results/<scenario>/)");
  app.add_option("--repeat", cmp.repeat, "repetitions per row (mean +- sd)");
  app.add_flag("--perturb", cmp.perturb, "draw seeded perturbations of the uncertain parameters per repetition");
  app.add_option("--seed", cmp.seed, "seed of --perturb (default 1)");
  app.add_flag("--print-mjcf", cmp.print_mjcf, "print the rig's MJCF at --posture and exit");
  app.add_option("--save-mjcf", cmp.save_mjcf, "write the rig's MJCF at --posture to FILE and exit");
  app.add_option("--posture", cmp.posture, "posture for --print-mjcf / --save-mjcf (default q_min)");
  app.add_flag("--render", cmp.render, "also render per run an MP4 clip and a peak-force still (needs ffmpeg, gnuplot)");
  app.add_option("--clip-size", cmp.clip_size, "clip size WIDTHxHEIGHT, even, up to 1280x960 (default 640x480)");
  app.add_option("--fps", cmp.fps, "clip frame rate [frames/s] (default 30)");
  app.add_option("--slow-motion", cmp.slow_motion, "slow-motion factor around the contact (default 20)");
  app.add_flag("--no-plots", cmp.no_plots, "do not draw the plots (report.md without figures)");
  app.add_flag("--quiet", cmp.quiet, "print nothing on success");
  app.add_option("--explain", cmp.explain,
                 "report section on why the replay differs from Table I: none, fast (default: eq. (16) map at the TCP, "
                 "~1 s) or full (every map, sensitivity and candidate fits: minutes)");
  app.add_option("--threads", cmp.threads, "threads of --explain full (default 2)")->check(integer_in(1, 256));
  add_robot_options(app, &cmp.robot);

  CalibrateArgs cal;
  CLI::App* calibrate = app.add_subcommand("calibrate", "fit the free cover parameters on named Table I rows");
  calibrate->add_option("--fit", cal.fit, "rows to fit on, e.g. I:q_min (repeatable; default: the first paper row, I:q_min)")->delimiter(',');
  add_output_options(calibrate, &cal.output, "write calibration.json and fitted_cover.yaml to DIR");
  add_experiment_option(calibrate, &cal.experiment);
  add_robot_options(*calibrate, &cal.robot);
  mrms::tools::IdentifyArgs identify;
  mrms::tools::add_identify_options(calibrate, &identify);

  mrms::tools::MapCommand mapc;
  CLI::App* map = app.add_subcommand("map", "q_max/q_min force ratio over striking directions and points (report in --out)");
  add_experiment_option(map, &mapc.experiment);
  map->add_option("--map", mapc.map_config, "map file (default: experiments/direction_map.yaml)");
  map->add_option("--out", mapc.out, "output folder (default results/map); with --shard the folder of the part");
  map->add_option("--threads", mapc.threads, "threads of the simulated map (default: all cores)");
  map->add_option("--shard", mapc.shard, "simulate part K of N (1-based) into OUT/shard-K-of-N.csv; combine with --merge");
  map->add_option("--merge", mapc.merge, "shard-K-of-N.csv files (all N) to combine instead of simulating");
  map->add_flag("--no-sim", mapc.no_sim, "eq. (16) maps only");
  map->add_flag("--no-plots", mapc.no_plots, "do not draw the maps");
  map->add_flag("--force", mapc.force, "overwrite existing output files");
  map->add_flag("--quiet", mapc.quiet, "print nothing on success");
  for (int i = 0; i < argc; ++i) mapc.command_line += (i ? " " : "") + std::string(argv[i]);

  mrms::tools::SensitivityArgs sensitivity;
  CLI::App* sens = mrms::tools::add_sensitivity_command(app, &sensitivity);

  mrms::tools::SafetyArgs check_args, vmax_args;
  CLI::App* check = mrms::tools::add_check_command(app, &check_args);
  CLI::App* vmax = mrms::tools::add_vmax_command(app, &vmax_args);

  return tool.run(argc, argv, [&] {
    if (check->parsed()) return mrms::tools::run_check_command(check_args, argc, argv);
    if (vmax->parsed()) return mrms::tools::run_vmax_command(vmax_args, argc, argv);
    if (map->parsed()) return mrms::tools::run_map_command(mapc);
    if (sens->parsed()) return mrms::tools::run_sensitivity_command(sensitivity, argc, argv);
    if (calibrate->parsed() && identify.active())
      return mrms::tools::run_identify_command(identify, cal.experiment, cal.output.out, cal.output.force, cal.fit, argc,
                                                 argv);
    return calibrate->parsed() ? run_calibrate_command(cal) : run_compare_command(cmp, argc, argv);
  });
}
