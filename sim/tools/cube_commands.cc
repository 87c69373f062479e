#include "sim/tools/cube_commands.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <thread>

#include "sim/collide/experiment_config.h"
#include "sim/studies/unknowns.h"
#include "sim/workspace/correlation_study.h"
#include "sim/workspace/cube_config.h"
#include "sim/render/plot.h"
#include "sim/workspace/cube_results.h"
#include "sim/workspace/cube_sweep.h"
#include "sim/workspace/posture_optimiser.h"
#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/parse.h"
#include "src/common/result_table.h"
#include "src/common/sharded_table.h"
#include "src/common/staged_output.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/self_motion.h"

namespace mrms::tools {
namespace {

namespace fs = std::filesystem;
using namespace mrms::workspace;

std::string default_cube_config() {
  return mrms::data_file("experiments/cube.yaml").string();
}

// the cube's figures: the sizes they always had, in the render layer's look and palette
render::PlotOutputOptions cube_plot_options() {
  render::PlotOutputOptions o;
  o.png_width_px = 1200;
  o.png_height_px = 800;
  o.png_font_pt = 16;
  o.svg_width = 900;
  o.svg_height = 600;
  o.svg_font_pt = 13;
  return o;
}

void write_figure(const render::XyPlot& plot, const fs::path& stem) { render::write_xy_plot(plot, stem, cube_plot_options()); }

void require_gnuplot(const char* hint) {
  if (!render::check_plotter_available().available) throw InputError(std::string("gnuplot with pngcairo/svg not found; ") + hint);
}

// ---- sweep and merge ------------------------------------------------------------------


// Figs. 6 and 7 of the paper from the radial averages, into the staged folder.
void write_cube_figures(const CubeConfig& config, const std::vector<RadialBin>& bins, const StagedFolder& dir) {
  render::XyCurve f_min{"minimum over the null space", {}, {}}, f_mrm{"at the MRM minimiser", {}, {}},
      f_gim{"at the GIM minimiser", {}, {}}, f_max{"maximum over the null space", {}, {}}, m_max{"maximum MRM", {}, {}},
      m_min{"minimum MRM", {}, {}}, m_gim{"MRM at the GIM minimiser", {}, {}};
  for (const RadialBin& b : bins) {
    for (render::XyCurve* c : {&f_min, &f_mrm, &f_gim, &f_max, &m_min, &m_gim, &m_max}) c->x.push_back(b.radius_m);
    f_min.y.push_back(b.force_min_N);
    f_mrm.y.push_back(b.force_at_mrm_min_N);
    f_gim.y.push_back(b.force_at_gim_min_N);
    m_min.y.push_back(b.mrm_min_kg);
    m_gim.y.push_back(b.mrm_at_gim_min_kg);
    f_max.y.push_back(b.force_max_N);
    m_max.y.push_back(b.mrm_max_kg);
  }
  const StruckBody body = struck_body(config);
  char title[200];
  std::snprintf(title, sizeof title, "Mean collision force (16) over the ISO 9283 cube (%s, %.3g m/s)", body.key.c_str(),
                config.velocity_mps);
  const std::string radius = "radial distance from the base z axis [m]";
  write_figure({title, radius, "mean collision force [N]", {f_min, f_mrm, f_gim, f_max}}, dir.file("fig6"));
  // the minimisers' curves lie within a few N of the minimum: their excess, magnified
  render::XyCurve e_mrm{"at the MRM minimiser", f_mrm.x, {}}, e_gim{"at the GIM minimiser", f_gim.x, {}};
  for (size_t i = 0; i < bins.size(); ++i) {
    e_mrm.y.push_back(f_mrm.y[i] - f_min.y[i]);
    e_gim.y.push_back(f_gim.y[i] - f_min.y[i]);
  }
  write_figure({"Excess of the mean collision force over its null-space minimum", radius,
                 "mean collision force - minimum [N]", {e_mrm, e_gim}},
                dir.file("fig6_excess"));
  write_figure({"MRM over the ISO 9283 cube", radius, "MRM [kg]", {m_min, m_gim, m_max}}, dir.file("fig7"));
}

// Writes the complete result folder from a complete sweep (single run or merged parts).
void write_results(const fs::path& out, bool force, bool plots, const CubeCsv& csv) {
  const CubeConfig config = cube_config_from_json_line(csv.header.config_json);
  const std::vector<RadialBin> bins = radial_averages(csv.rows, config.radial_bin_m);
  refuse_replacing_folder(out, force, "cube.csv");
  StagedFolder dir(out);
  dir.write("cube.csv", cube_csv(csv.header, csv.rows));
  dir.write("minima.csv", minima_csv(config, csv.rows));
  dir.write("radial.csv", radial_csv(bins));
  dir.write("summary.json", summary_json(csv.header, csv.rows));
  if (plots && !bins.empty()) write_cube_figures(config, bins, dir);
  dir.commit();
}

// Refuses existing output (or a missing parent folder) before the long run.
void check_sweep_output(const SweepArgs& a, const SweepOptions& o, const fs::path& part) {
  if (o.shard_count > 1) {
    refuse_existing_outputs(part.parent_path(), {part.filename().string()}, a.output.force);
  } else {
    refuse_replacing_folder(a.output.out, a.output.force, "cube.csv");
  }
  const fs::path out_dir = o.shard_count > 1 ? fs::path(a.output.out) : fs::path(a.output.out).parent_path();
  const fs::path must_exist = o.shard_count > 1 ? out_dir.parent_path() : out_dir;
  if (!must_exist.empty() && !fs::is_directory(must_exist)) {
    throw InputError("output folder '" + must_exist.string() + "' does not exist");
  }
}

// ---- postures -------------------------------------------------------------------------

// q from --q/--posture, or false if --tcp is used instead
bool posture_from_args(const PostureArgs& a, const Robot& robot, Vector7d* q) {
  const int given = !a.q_text.empty() + !a.posture.empty() + !a.tcp_text.empty();
  if (given != 1) throw InputError("give exactly one of --q, --posture" + std::string(a.tcp_text.empty() ? "" : ", --tcp"));
  if (!a.tcp_text.empty()) return false;
  Eigen::VectorXd v;
  if (!a.q_text.empty()) {
    const auto list = parse_number_list(a.q_text, "--q");
    v = Eigen::Map<const Eigen::VectorXd>(list.data(), static_cast<Eigen::Index>(list.size()));
  } else {
    v = load_named_posture(a.postures_file.empty() ? default_experiment_path() : a.postures_file, a.posture);
  }
  robot.check_posture(v, false);
  *q = v;
  return true;
}

EndEffectorPose tcp_pose(const PostureArgs& a) {
  const auto v = parse_number_list(a.tcp_text, "--tcp");
  if (v.size() != 3) throw InputError("--tcp: expected x,y,z [m], got " + std::to_string(v.size()) + " numbers");
  // the Panda reaches 0.855 m: beyond 2 m a point is a typo, not a task
  for (int i = 0; i < 3; ++i) check_range(v[i], "--tcp (item " + std::to_string(i + 1) + ")", -2.0, 2.0, "m");
  EndEffectorPose pose;
  pose.p_tcp_W = Eigen::Vector3d(v[0], v[1], v[2]);
  pose.R_WF = tool_orientation_W(check_range(parse_number(a.tool_yaw, "--tool-yaw"), "--tool-yaw", -2.0 * std::numbers::pi,
                                             2.0 * std::numbers::pi, "rad"));
  return pose;
}

std::vector<double> vec(const Vector7d& q) { return {q.data(), q.data() + 7}; }

void print_optimiser_result(const OptimiserResult& r, const std::string& mode, double weight, bool json_out) {
  if (json_out) {
    nlohmann::ordered_json j;
    j["mode"] = mode;
    j["status"] = to_string(r.status);
    j["q_start_rad"] = vec(r.q_start);
    j["q_rad"] = vec(r.q);
    j["mrm_start_kg"] = r.mrm_start_kg;
    j["mrm_kg"] = r.mrm_kg;
    j["objective_start"] = r.objective_start;
    j["objective"] = r.objective;
    j["manipulability_weight"] = weight;
    j["iterations"] = r.iterations;
    j["pose_error_m"] = r.pose_error.position_m;
    j["pose_error_rad"] = r.pose_error.rotation_rad;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("mode        %s\nstatus      %s after %d iterations\n", mode.c_str(), to_string(r.status), r.iterations);
  std::printf("q start     ");
  for (int j = 0; j < 7; ++j) std::printf("%+.4f ", r.q_start[j]);
  std::printf("rad\nq optimum   ");
  for (int j = 0; j < 7; ++j) std::printf("%+.4f ", r.q[j]);
  std::printf("rad\nMRM         %.6g kg -> %.6g kg (%.1f %%)\n", r.mrm_start_kg, r.mrm_kg,
              100.0 * (r.mrm_kg - r.mrm_start_kg) / r.mrm_start_kg);
  if (weight > 0) std::printf("objective   %.6g -> %.6g\n", r.objective_start, r.objective);
  std::printf("pose error  %.3g m, %.3g rad\n", r.pose_error.position_m, r.pose_error.rotation_rad);
}

// ---- correlation with the collide rig ---------------------------------------------------

void check_correlate_args(const CorrelateArgs& a, const RobotArgs& robot_args) {
  if (!robot_args.urdf.empty() || robot_args.no_hand || !robot_args.armature.empty() || !robot_args.tcp_offset.empty() ||
      !robot_args.flange.empty()) {
    throw InputError("correlate uses the robot of the experiment file (its 'robot' section); drop the robot options");
  }
  if (a.output.out.empty()) throw InputError("--out is required");
  if (a.n < 3 || a.n > 1000) throw InputError("--n: expected a count in [3, 1000], got " + std::to_string(a.n));
  if (a.q7_samples < 2 || a.q7_samples > 100000)
    throw InputError("--q7-samples: expected a count in [2, 100000], got " + std::to_string(a.q7_samples));
  refuse_replacing_folder(a.output.out, a.output.force, "correlate.csv");
  if (!a.no_plots) require_gnuplot("pass --no-plots");
}

std::string correlate_csv(const CorrelationResult& r) {
  using S = CorrelationSample;
  std::vector<TableColumn<S>> columns;
  const auto add = [&columns](std::string key, std::function<Cell(const S&)> value) {
    columns.push_back({.key = std::move(key), .value = std::move(value)});
  };
  add("branch", [](const S& s) { return Cell::integer(s.branch); });
  for (int j = 0; j < 7; ++j)
    add(std::string("q") + std::to_string(j + 1) + "_rad", [j](const S& s) { return Cell::number(s.q[j]); });
  add("mrm_kg", number_of(&S::mrm_kg));
  add("reflected_mass_normal_kg", number_of(&S::reflected_mass_normal_kg));
  add("gim_kg1.5", number_of(&S::gim_kg32));
  add("peak_force_300hz_N", number_of(&S::peak_force_300hz_N));
  add("peak_force_full_rate_N", number_of(&S::peak_force_N));
  add("velocity_ok", [](const S& s) { return Cell::flag(s.velocity_ok); });
  add("posture_ok", [](const S& s) { return Cell::flag(s.posture_ok); });
  return ResultTable<S>(std::move(columns), 10).csv(r.samples);  // "%.10g", as the file always had
}

std::string correlate_summary_json(const CorrelateArgs& a, const std::string& experiment, const CorrelationOptions& o,
                                   const CorrelationResult& r) {
  nlohmann::ordered_json j;
  j["experiment"] = fs::path(experiment).filename().string();
  j["task_posture"] = a.task;
  j["scenario"] = a.scenario;
  j["velocity_mps"] = o.velocity_mps;
  j["manifold_q7_samples"] = o.q7_samples;
  j["manifold_configurations"] = r.candidates;
  j["replays_tried"] = r.tried;
  j["postures"] = r.samples.size();
  j["skipped"] = r.skipped;
  j["spearman_peak_300hz"] = {{"mrm", r.rho_mrm}, {"reflected_mass_normal", r.rho_mu}, {"gim", r.rho_gim}};
  j["spearman_peak_full_rate"] = {{"mrm", r.rho_mrm_full}, {"reflected_mass_normal", r.rho_mu_full}, {"gim", r.rho_gim_full}};
  return j.dump(2) + "\n";
}

void write_correlate_figures(const CorrelationResult& r, const StagedFolder& dir) {
  render::XyCurve c_mrm{"MRM", {}, {}}, c_mu{"reflected mass along the contact normal", {}, {}}, c_gim{"GIM", {}, {}};
  for (const auto& smp : r.samples) {
    c_mrm.x.push_back(smp.mrm_kg);
    c_mu.x.push_back(smp.reflected_mass_normal_kg);
    c_gim.x.push_back(smp.gim_kg32);
    for (render::XyCurve* c : {&c_mrm, &c_mu, &c_gim}) c->y.push_back(smp.peak_force_300hz_N);
  }
  char title[200];
  std::snprintf(title, sizeof title, "Simulated peak force (300 Hz) vs mass, %zu postures: rho MRM %.2f, m_u %.2f",
                r.samples.size(), r.rho_mrm, r.rho_mu);
  write_figure({title, "mass at the TCP [kg]", "peak force, 300 Hz sensor [N]", {c_mrm, c_mu}, true},
                dir.file("scatter_mass"));
  std::snprintf(title, sizeof title, "Simulated peak force (300 Hz) vs GIM: rho %.2f", r.rho_gim);
  write_figure({title, "GIM [kg^1.5]", "peak force, 300 Hz sensor [N]", {c_gim}, true}, dir.file("scatter_gim"));
}

}  // namespace

int run_sweep_command(const SweepArgs& a, const RobotArgs& robot_args) {
  CubeConfig config = load_cube_config(a.config.empty() ? default_cube_config() : a.config);
  if (!a.grid.empty()) config.grid_points = static_cast<int>(parse_integer(a.grid, "--grid", 1, 1000));
  if (!a.q7_samples.empty()) config.q7_samples = static_cast<int>(parse_integer(a.q7_samples, "--q7-samples", 2, 100000));
  validate(config);
  SweepOptions o;
  o.threads = !a.threads.empty() ? static_cast<int>(parse_integer(a.threads, "--threads", 1, 1024))
                                 : hardware_threads();
  if (!a.shard.empty()) {
    const Shard sh = parse_shard_option(a.shard);
    o.shard = sh.index;
    o.shard_count = sh.count;
  }
  o.progress = !a.no_progress && isatty(2);
  if (a.output.out.empty()) throw InputError("--out is required");
  const bool plots = !a.no_plots && o.shard_count == 1;
  if (plots) require_gnuplot("install it or pass --no-plots");
  const Robot robot(robot_options(robot_args));
  print_robot_warnings("cube", robot);
  robot.point(config.point);  // validate before the long run
  const fs::path part =
      fs::path(a.output.out) / shard_file_name({o.shard, o.shard_count});
  check_sweep_output(a, o, part);

  const auto t0 = std::chrono::steady_clock::now();
  SweepTiming timing;
  std::vector<CubePointResult> rows = run_cube_sweep(robot, config, o, &timing);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SweepHeader h{to_json_line(config), robot_json(robot).dump(), grid_size(config)};
  long configurations = 0;
  for (const auto& r : rows) configurations += r.configurations;
  std::string cpu;
  for (double c : timing.thread_cpu_s) cpu += (cpu.empty() ? "" : ", ") + std::to_string(c).substr(0, 5);
  std::fprintf(stderr, "cube: %zu points, %ld configurations, %.2f s with %d threads (thread CPU s: %s)\n", rows.size(),
               configurations, seconds, o.threads, cpu.c_str());
  if (o.shard_count > 1) {
    write_output_files(a.output.out, {{part.filename().string(), cube_csv(h, rows, o.shard, o.shard_count)}},
                       a.output.force);
    std::printf("%s\n", part.string().c_str());
    return 0;
  }
  // the single run goes through the same text as a merge, so both give the same files
  CubeCsv csv;
  csv.header = h;
  csv.rows = rows;
  write_results(a.output.out, a.output.force, plots, csv);
  std::printf("%s\n", a.output.out.c_str());
  return 0;
}

int run_merge_command(const MergeArgs& a) {
  if (a.output.out.empty()) throw InputError("--out is required");
  if (!a.no_plots) require_gnuplot("pass --no-plots");
  refuse_replacing_folder(a.output.out, a.output.force, "cube.csv");
  std::vector<CubeCsv> parts;
  for (const auto& f : a.parts) parts.push_back(read_cube_csv(f));
  write_results(a.output.out, a.output.force, !a.no_plots, merge_cube_parts(parts));
  std::printf("%s\n", a.output.out.c_str());
  return 0;
}

void add_posture_options(CLI::App* app, PostureArgs* a) {
  app->add_option("--q", a->q_text, "joint angles, comma-separated [rad]");
  app->add_option("--posture", a->posture, "a named posture (e.g. q_min, q_max)");
  app->add_option("--postures", a->postures_file, "YAML file with a 'postures' mapping (default: experiments/table1.yaml)");
  app->add_option("--tcp", a->tcp_text, "TCP position x,y,z [m] with the cube's tool orientation (tool along -z0)");
  app->add_option("--tool-yaw", a->tool_yaw, "flange orientation Rx(pi) Rz(yaw) for --tcp [rad] (default pi/4)");
}

int run_enumerate_command(const EnumerateArgs& a, const RobotArgs& robot_args) {
  SelfMotionOptions smo;
  if (!a.q7_samples.empty()) smo.q7_samples = static_cast<int>(parse_integer(a.q7_samples, "--q7-samples", 2, 100000));
  const Robot robot(robot_options(robot_args));
  print_robot_warnings("cube", robot);
  const PandaSelfMotion sm(robot, smo);
  const PointOfInterest poi = robot.point(a.point);
  RobotKinematics kin(robot);
  Vector7d q;
  const EndEffectorPose pose = posture_from_args(a.pose, robot, &q) ? end_effector_pose(kin, q) : tcp_pose(a.pose);
  // the manifold as q7 intervals per IK branch: each interval's ends (why it ends) and the
  // q7 grid samples inside; mean collision force for the paper's head example (eq. 16)
  std::printf("interval,branch,point,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad,mrm_kg,gim_kg1.5,"
              "mean_force_paper_head_N,status\n");
  const auto end_name = [](const char* side, IntervalEnd e, int joint) {
    std::string s = std::string(side) + ":" + to_string(e);
    if (e == IntervalEnd::kJointLimit) s += "_q" + std::to_string(joint + 1);
    return s;
  };
  const Eigen::Isometry3d T_WF = sm.flange_pose_W(pose);
  const std::vector<SelfMotionInterval> intervals = sm.intervals(pose);
  for (size_t k = 0; k < intervals.size(); ++k) {
    const SelfMotionInterval& iv = intervals[k];
    std::vector<std::pair<std::string, Vector7d>> rows{{end_name("lo", iv.lo_end, iv.lo_joint), iv.q_lo}};
    for (int i = 0; i < sm.options().q7_samples; ++i) {
      const double t = sm.q7_at(i);
      Vector7d qs;
      if (t > iv.q7_lo_rad && t < iv.q7_hi_rad && sm.branch_feasibility(T_WF, iv.branch, t, &qs) >= 0.0) {
        rows.emplace_back("sample", qs);
      }
    }
    rows.emplace_back(end_name("hi", iv.hi_end, iv.hi_joint), iv.q_hi);
    for (const auto& [name, qr] : rows) {
      const PostureMetrics pm = posture_metrics(kin, qr, poi);
      std::printf("%zu,%d,%s", k, iv.branch, name.c_str());
      for (int j = 0; j < 7; ++j) std::printf(",%.10f", qr[j]);
      const double force = pm.status == MetricsStatus::kSingular
                               ? std::nan("")
                               : mean_collision_force_N(pm.principal.masses_kg, PaperHeadExample::m_kg,
                                                        PaperHeadExample::k_N_per_m, PaperHeadExample::v_mps);
      std::printf(",%.10g,%.10g,%.10g,%s\n", pm.mrm_kg, pm.gim_kg32, force, to_string(pm.status));
    }
  }
  return 0;
}

int run_optimise_command(const OptimiseArgs& a, const RobotArgs& robot_args) {
  check_range(a.manipulability_weight, "--manipulability-weight", 0.0, 1e3, "");
  const Robot robot(robot_options(robot_args));
  print_robot_warnings("cube", robot);
  const PointOfInterest poi = robot.point(a.point);
  PostureOptimiserOptions oo;
  oo.manipulability_weight = a.manipulability_weight;
  const PostureOptimiser opt(robot, poi, oo);
  RobotKinematics kin(robot);
  Vector7d q;
  OptimiserResult r;
  std::string mode;
  if (posture_from_args(a.pose, robot, &q)) {
    if (!a.database.empty()) throw InputError("--database seeds the --tcp mode only");
    r = opt.from_posture(kin, q);
    mode = "local descent from the start posture";
  } else {
    std::vector<MinimaEntry> db;
    if (!a.database.empty()) db = read_minima_csv(a.database);
    const PandaSelfMotion sm(robot);
    r = opt.for_pose(kin, sm, tcp_pose(a.pose), a.database.empty() ? nullptr : &db);
    mode = a.database.empty() ? "best self-motion sample, then descent" : "self-motion sample and database seeds, then descent";
    if (r.status == OptimiserStatus::kLostPose) throw InputError("--tcp: the pose is not reachable within the joint limits");
  }
  print_optimiser_result(r, mode, a.manipulability_weight, a.json);
  return 0;
}

int run_correlate_command(const CorrelateArgs& a, const RobotArgs& robot_args) {
  check_correlate_args(a, robot_args);
  const std::string path = a.experiment.empty() ? default_experiment_path() : a.experiment;
  const collide::ExperimentConfig cfg = studies::load_experiment(path);
  const auto task = cfg.postures.find(a.task);
  if (task == cfg.postures.end()) {
    std::string names;
    for (const auto& [k, v] : cfg.postures) names += (names.empty() ? "" : ", ") + k;
    throw InputError("--task: unknown posture '" + a.task + "' in " + path + "; expected one of: " + names);
  }
  const auto scen = cfg.scenario_velocity_mps.find(a.scenario);
  if (scen == cfg.scenario_velocity_mps.end()) throw InputError("--scenario: unknown scenario '" + a.scenario + "' in " + path);
  const Robot robot(cfg.robot);
  robot.check_posture(task->second, false);
  CorrelationOptions o;
  o.postures = a.n;
  o.q7_samples = a.q7_samples;
  o.velocity_mps = scen->second;
  const CorrelationResult r = run_correlation_study(cfg, robot, task->second, o);

  refuse_replacing_folder(a.output.out, a.output.force, "correlate.csv");
  StagedFolder dir(a.output.out);
  dir.write("correlate.csv", correlate_csv(r));
  dir.write("summary.json", correlate_summary_json(a, path, o, r));
  if (!a.no_plots) write_correlate_figures(r, dir);
  dir.commit();
  std::printf("%zu postures; Spearman rho of the 300 Hz peak force with MRM %.3f, m_u %.3f, GIM %.3f\n", r.samples.size(),
              r.rho_mrm, r.rho_mu, r.rho_gim);
  std::printf("%s\n", a.output.out.c_str());
  return 0;
}

}  // namespace mrms::tools
