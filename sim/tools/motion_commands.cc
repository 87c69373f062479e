#include "sim/tools/motion_commands.h"

#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "sim/collide/experiment_config.h"
#include "sim/motion/motion_clip.h"
#include "sim/motion/motion_execution.h"
#include "sim/motion/motion_planner.h"
#include "sim/motion/motion_report.h"
#include "sim/motion/motion_strikes.h"
#include "sim/render/offscreen_context.h"
#include "sim/render/plot.h"
#include "sim/render/video_encoder.h"
#include "sim/tools/trajectory_file.h"
#include "src/common/build_info.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/staged_output.h"
#include "src/common/utf8.h"
#include "src/robot/trajectory_check.h"

namespace mrms::tools {

namespace fs = std::filesystem;
using namespace mrms::motion;

namespace {

std::vector<Strategy> parse_strategies(const std::string& spec) {
  if (spec.empty()) return {Strategy::kBaseline, Strategy::kLocal, Strategy::kDatabase};
  std::vector<Strategy> out;
  std::stringstream ss(spec);
  std::string key;
  while (std::getline(ss, key, ',')) {
    bool found = false;
    for (const Strategy s : kAllStrategies) {
      if (key != to_string(s)) continue;
      for (const Strategy o : out)
        if (o == s) throw InputError("--strategies: '" + key + "' is given twice");
      out.push_back(s);
      found = true;
    }
    if (!found) throw InputError("--strategies: unknown strategy '" + key + "'; expected baseline, local, database");
  }
  return out;
}

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char f[16], b[64];
  std::snprintf(f, sizeof f, "%%.%df", decimals);
  std::snprintf(b, sizeof b, f, x);
  return b;
}

// Route 1 in process: the planned file read back as `mrm --trajectory` reads it and checked
// at the plan's first point against every region of the plan
FileCheck check_file(const Robot& robot, const MotionPlan& plan, const StrategyPlan& sp, const std::string& csv_text,
                     const std::string& name) {
  FileCheck f;
  f.run = true;
  f.point = plan.point_labels.front();
  const JointTrajectory traj = parse_trajectory_csv(csv_text, name, robot);
  const TrajectoryCheck c = check_trajectory(robot, plan.limits.points.front(), traj, plan.limits.regions);
  std::vector<char> any(c.t_s.size(), 0);
  for (const RegionTrack& r : c.regions) {
    f.worst_ratio = std::max(f.worst_ratio, r.worst_ratio);
    for (size_t i = 0; i < r.violation.size(); ++i) any[i] |= r.violation[i];
  }
  for (const char v : any) f.violations += v;
  const PointTrack& planned = sp.timed.points.front();
  for (size_t i = 0; i < c.speed_mps.size() && i < planned.speed_mps.size(); ++i)
    if (std::isfinite(planned.limit_mps[i]) && planned.limit_mps[i] > 0.0)
      f.max_speed_difference = std::max(f.max_speed_difference, std::abs(c.speed_mps[i] - planned.speed_mps[i]) / planned.limit_mps[i]);
  return f;
}

void print_summary(const MotionPlan& plan, const std::vector<StrategyChecks>& checks, const fs::path& out) {
  std::printf("%s: %.3f m, %zu samples, regions %s, mass %s, human speed %.3g m/s\n", plan.task.name.c_str(),
              plan.path.length_m(), plan.grid.s.size(), plan.task.regions_spec.c_str(), to_string(plan.limits.mass),
              plan.limits.human_speed_mps);
  std::printf("  %-9s %12s %12s %10s %12s  %s\n", "strategy", "cycle [s]", "vs baseline", "MRM [kg]", "margin [m/s]",
              "checks");
  for (size_t i = 0; i < plan.strategies.size(); ++i) {
    const StrategyPlan& sp = plan.strategies[i];
    if (!sp.ok()) {
      std::printf("  %-9s %s\n", to_string(sp.strategy), sp.failure().c_str());
      continue;
    }
    std::string ck;
    const StrategyChecks& c = checks[i];
    if (c.file.run) ck += "file: " + std::to_string(c.file.violations) + " violations";
    if (c.executed) ck += "; executed: speed/limit " + fixed(c.execution.worst_ratio, 4);
    if (c.struck) {
      int fails = 0, findings = 0;
      for (const MotionStrike& s : c.strikes) fails += s.struck && !s.check.pass, findings += s.finding;
      ck += "; strikes: " + std::to_string(c.strikes.size()) + ", " + std::to_string(fails) + " fail (" +
            std::to_string(findings) + " findings)";
    }
    const double red = cycle_time_reduction(plan, sp);
    std::printf("  %-9s %12.4f %11s%% %10.3f %12.4f  %s\n", to_string(sp.strategy), sp.timed.cycle_time_s(),
                std::isfinite(red) ? fixed(0.0 - 100.0 * red, 1).c_str() : "-", sp.mean_mrm_kg, sp.worst.margin_mps, ck.c_str());
  }
  std::printf("results written to %s\n", out.string().c_str());
}

}  // namespace

void add_motion_options(CLI::App* cmd, MotionArgs* a, MotionJob job) {
  cmd->add_option("--task", a->task, "task file (experiments/motions/*.yaml)")->required();
  add_output_options(cmd, &a->output, "result folder (default results/motion/TASK-NAME)");
  cmd->add_option("--region", a->region,
                  "body regions at risk, replacing the task's: all (every region permitting transient contact), a key, or keys "
                  "separated by commas: " + iso15066_region_keys());
  cmd->add_option("--mass", a->mass, "robot mass of the speed limit: directional (m_u along the motion, default), mrm, max");
  cmd->add_option("--strategies", a->strategies, "strategies to plan, comma-separated (default baseline,local,database)");
  cmd->add_flag("--no-plots", a->no_plots, "skip the gnuplot figures");
  cmd->add_flag("--quiet", a->quiet, "print nothing on success");
  if (job == MotionJob::kPlan) return;
  add_experiment_option(cmd, &a->experiment);
  cmd->add_flag("--no-clip", a->no_clip, "do not render the clips of the executed motions");
  cmd->add_option("--clip-size", a->clip_size, "clip size WIDTHxHEIGHT, even, up to 1280x960 (default 640x480)");
  if (job == MotionJob::kExecute) return;
  cmd->add_option("--tightest", a->tightest, "strikes at the tightest margins per strategy (default 3)")
      ->check(CLI::Range(0, 50));
  cmd->add_option("--evenly", a->evenly, "strikes evenly spaced in time per strategy (default 3)")->check(CLI::Range(0, 50));
  cmd->add_flag("--no-vmax", a->no_vmax, "no bisection of the simulated safe speed for strikes that fail");
}

int run_motion_command(const MotionArgs& a, const RobotArgs& robot_args, MotionJob job, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  check_utf8(a.output.out, "--out");
  PlanOptions po;
  po.strategies = parse_strategies(a.strategies);
  if (!a.region.empty()) po.regions = a.region;
  if (!a.mass.empty()) po.mass = parse_mass_mode(a.mass, "--mass");
  const MotionTask task = load_motion_task(a.task);
  const fs::path out = a.output.out.empty() ? fs::path("results") / "motion" / task.name : fs::path(a.output.out);
  // the folder: locked and staged before the work, committed whole at the end (or nothing)
  OutputFolder dir(out, a.output.force, {"motion.json"});
  std::vector<std::string> notes;
  bool plots = !a.no_plots;
  if (plots) {
    const render::ToolStatus st = render::check_plotter_available();
    if (!st.available) plots = false, notes.push_back("plots not drawn: " + st.message);
  }
  bool clips = job != MotionJob::kPlan && !a.no_clip;
  if (clips && !render::offscreen_rendering_built())
    clips = false, notes.push_back("clips not rendered: this build has no off-screen renderer (-DMRMS_WITH_RENDERING=OFF)");
  if (clips) {
    const render::ToolStatus st = render::VideoEncoder::check_encoder_available();
    if (!st.available) clips = false, notes.push_back("clips not rendered: " + st.message);
  }
  MotionClipOptions clip_options;
  if (!a.clip_size.empty()) {
    const size_t x = a.clip_size.find('x');
    try {
      if (x == std::string::npos) throw InputError("");
      clip_options.width_px = static_cast<int>(parse_integer(a.clip_size.substr(0, x), "--clip-size", 2, 1280));
      clip_options.height_px = static_cast<int>(parse_integer(a.clip_size.substr(x + 1), "--clip-size", 2, 960));
      if (clip_options.width_px % 2 || clip_options.height_px % 2) throw InputError("");
    } catch (const InputError&) {
      throw InputError("--clip-size: expected an even WIDTHxHEIGHT up to 1280x960, got '" + a.clip_size + "'");
    }
  }
  collide::ExperimentConfig cfg;
  if (job != MotionJob::kPlan) cfg = collide::load_experiment(a.experiment.empty() ? default_experiment_path() : a.experiment);

  const Robot robot(robot_options(robot_args));
  print_robot_warnings("motion", robot);
  const MotionPlan plan = plan_motion(robot, task, po);

  // the independent routes
  std::vector<StrategyChecks> checks(plan.strategies.size());
  for (size_t i = 0; i < plan.strategies.size(); ++i) {
    const StrategyPlan& sp = plan.strategies[i];
    if (!sp.ok()) continue;
    const std::string dir = to_string(sp.strategy);
    const auto files = motion_result_files(plan, robot, {}, robot_json(robot).dump());
    for (const auto& [name, text] : files)
      if (name == dir + "/joint_trajectory.csv") checks[i].file = check_file(robot, plan, sp, text, name);
    if (job == MotionJob::kPlan) continue;
    checks[i].execution = execute_motion(robot, cfg, plan, sp);
    checks[i].executed = true;
    if (job != MotionJob::kStrike) continue;
    StrikeSelection sel;
    sel.tightest = a.tightest;
    sel.evenly_spaced = a.evenly;
    sel.vmax_for_findings = !a.no_vmax;
    checks[i].strikes = strike_motion(cfg, robot, plan, checks[i].execution, sel);
    checks[i].struck = true;
  }

  // the folder's files, all or none
  for (const StrategyPlan& sp : plan.strategies) fs::create_directories(dir.file(to_string(sp.strategy)));
  fs::create_directories(dir.file("plots"));
  if (clips) {
    for (size_t i = 0; i < plan.strategies.size(); ++i) {
      if (!checks[i].executed) continue;
      const std::string d = to_string(plan.strategies[i].strategy);
      try {
        render_motion_clip(plan, plan.strategies[i], checks[i].execution, dir.file(d + "/clip.mp4"), dir.file(d + "/still.png"),
                           clip_options);
      } catch (const std::runtime_error& e) {
        throw ExternalToolError(std::string("the clip of ") + d + " failed (nothing written): " + e.what());
      }
      checks[i].clip_mp4 = d + "/clip.mp4";
      checks[i].still_png = d + "/still.png";
    }
  }
  for (const auto& [name, text] : motion_result_files(plan, robot, checks, robot_json(robot).dump())) dir.write(name, text);
  if (plots) {
    for (const NamedPlot& p : motion_plots(plan, robot, checks)) {
      try {
        render::write_force_time_plot(p.plot, dir.file(p.stem));
      } catch (const std::runtime_error& e) {
        throw ExternalToolError("plot " + p.stem + " failed (nothing written): " + e.what());
      }
    }
  }
  const std::string cmd = command_line(argc, argv);
  ReportContext ctx{cmd, suite_version(), mj_versionString(), notes, plots};
  const report::ReportDocument doc = motion_report(plan, robot, checks, ctx);
  dir.write("report.md", report::document_markdown(doc));
  dir.write("report.html", report::document_html(doc));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  commit_results(dir, "motion", cmd, wall);
  if (!a.quiet) {
    print_summary(plan, checks, out);
    for (const std::string& n : notes) std::printf("note: %s\n", n.c_str());
  }
  return kExitOk;
}

}  // namespace mrms::tools
