#include "sim/tools/safety_commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "sim/safety/regions.h"
#include "sim/safety/strike_check.h"
#include "sim/safety/vmax_search.h"
#include "sim/studies/unknowns.h"
#include "sim/render/plot.h"
#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "src/common/parse.h"

namespace mrms::tools {
namespace {

namespace fs = std::filesystem;
using namespace mrms::collide;
using namespace mrms::safety;

// speeds as the experiment file's scenarios accept them (experiment_config.h)
constexpr double kMinSpeed_mps = 1e-3, kMaxSpeed_mps = 2.0;

double speed(const std::string& text, const std::string& flag) {
  const double v = parse_number(text, flag);
  if (!(v >= kMinSpeed_mps && v <= kMaxSpeed_mps))
    throw InputError(flag + ": expected a speed in [0.001, 2] m/s, got " + text);
  return v;
}

void add_common(CLI::App* c, SafetyArgs* a) {
  c->add_option("--region", a->region, "body region key (" + iso15066_region_keys() + ") or all")->required();
  c->add_option("--posture", a->posture, "contact posture: a name of the experiment's postures (default q_min)");
  c->add_option("--direction", a->direction, "direction of motion x,y,z in the base frame (default: the experiment's)");
  c->add_option("--point", a->point, "striking point: tcp, flange, LINK or LINK:x,y,z (default: the experiment's)");
  c->add_flag("--clamped", a->clamped, "the region backed by a fixed wall (quasi-static case)");
  c->add_option("--experiment", a->experiment, "experiment file (default: experiments/table1.yaml)");
  c->add_option("--out", a->out, "output folder");
  c->add_flag("--force", a->force, "overwrite existing output files");
  c->add_option("--threads", a->threads, "threads for several regions (default 2)");
  c->add_flag("--quiet", a->quiet, "print nothing on success");
  tools::add_robot_options(*c, &a->robot);
}

struct Prepared {
  ExperimentConfig cfg;
  StrikeCase strike;
  std::vector<std::string> regions;
  fs::path out;
};

Prepared prepare(const SafetyArgs& a, const std::string& command, bool with_speed) {
  Prepared p;
  if (a.threads < 1 || a.threads > 256) throw InputError("--threads: expected 1..256, got " + std::to_string(a.threads));
  p.regions = region_keys(a.region);
  p.cfg = studies::load_experiment(a.experiment.empty() ? tools::default_experiment_path() : a.experiment);
  if (!p.cfg.postures.count(a.posture)) {
    std::string names;
    for (const auto& [n, q] : p.cfg.postures) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--posture: unknown posture '" + a.posture + "'; expected one of: " + names);
  }
  p.strike.posture = a.posture;
  p.strike.q_contact = p.cfg.postures.at(a.posture);
  p.strike.clamped = a.clamped;
  if (with_speed) p.strike.v_mps = speed(a.velocity, "--velocity");
  if (!a.direction.empty()) {
    const auto v = parse_number_list(a.direction, "--direction");
    if (v.size() != 3) throw InputError("--direction: expected 3 comma-separated numbers x,y,z, got " + std::to_string(v.size()));
    const Eigen::Vector3d u(v[0], v[1], v[2]);
    if (!(u.norm() > 1e-6) || !u.allFinite() || u.cwiseAbs().maxCoeff() > 1e6)
      throw InputError("--direction: expected a finite non-zero vector, got " + a.direction);
    p.cfg.strike.direction_mode = DirectionMode::kVector;
    p.cfg.strike.direction_W = u.normalized();
  }
  if (!a.point.empty()) p.cfg.strike.point = a.point;
  p.out = a.out.empty() ? fs::path("results") / command : fs::path(a.out);
  return p;
}


}  // namespace

RobotOptions collide_robot_options(const ExperimentConfig& cfg, const tools::RobotArgs& a) {
  const RobotOptions given = tools::robot_options(a);  // validates every flag
  RobotOptions o = cfg.robot;
  if (!a.urdf.empty()) o.urdf_path = given.urdf_path;
  if (a.no_hand) o.hand = false;
  if (!a.armature.empty()) o.armature_kgm2 = given.armature_kgm2;
  if (!a.flange.empty()) o.flange_link = given.flange_link;
  if (!a.tcp_offset.empty()) o.tcp_offset_F = given.tcp_offset_F;
  return o;
}

CLI::App* add_check_command(CLI::App& app, SafetyArgs* a) {
  CLI::App* c = app.add_subcommand("check", "strike an ISO/TS 15066 body region: peak force vs the permissible force, PASS/FAIL");
  add_common(c, a);
  c->add_option("--velocity", a->velocity, "speed of the striking point [m/s], 0.001..2 (default 0.3)");
  return c;
}

CLI::App* add_vmax_command(CLI::App& app, SafetyArgs* a) {
  CLI::App* c = app.add_subcommand("vmax", "largest safe speed per body region: simulated (bisection) and eq. (16)");
  add_common(c, a);
  c->add_option("--max-speed", a->max_speed, "top of the search [m/s], 0.001..2 (default 2)");
  c->add_flag("--no-plots", a->no_plots, "do not draw the bar chart");
  return c;
}

int run_check_command(const SafetyArgs& a, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared p = prepare(a, "check", true);
  const std::vector<std::string> names = {"check.json", "check.csv", "check.md", "manifest.json"};
  refuse_existing_outputs(p.out, names, a.force);
  const Robot robot(collide_robot_options(p.cfg, a.robot));
  const auto rows = check_regions(p.cfg, robot, p.strike, p.regions, a.threads);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_output_files(p.out,
                            {{"check.json", check_json(rows, p.strike)},
                             {"check.csv", check_csv(rows, p.strike)},
                             {"check.md", check_md(rows, p.strike)},
                             {"manifest.json", tools::run_manifest_json("collide", argc, argv, wall)}},
                            a.force);
  if (!a.quiet) {
    std::cout << check_text(rows, p.strike);
    for (const auto& k : rows)
      for (const auto& w : k.warnings) std::fprintf(stderr, "collide: WARNING: %s: %s\n", k.region_key.c_str(), w.c_str());
    std::printf("%zu strikes in %.2f s; results written to %s\n", rows.size(), wall, p.out.string().c_str());
  }
  return 0;
}

int run_vmax_command(const SafetyArgs& a, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared p = prepare(a, "vmax", false);
  VmaxOptions vo;
  vo.max_speed_mps = speed(a.max_speed, "--max-speed");
  std::vector<std::string> names = {"vmax.json", "vmax.csv", "vmax.md", "manifest.json"};
  bool plots = !a.no_plots;
  std::string note;
  if (plots) {
    const auto st = render::check_plotter_available();
    if (!st.available) plots = false, note = "bar chart not drawn: " + st.message;
  }
  if (plots) names.insert(names.end(), {"vmax_limits.png", "vmax_limits.svg"});
  refuse_existing_outputs(p.out, names, a.force);
  const Robot robot(collide_robot_options(p.cfg, a.robot));
  const auto rows = find_vmax_regions(p.cfg, robot, p.strike, p.regions, vo, a.threads);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_output_files(p.out,
                            {{"vmax.json", vmax_json(rows, p.strike)},
                             {"vmax.csv", vmax_csv(rows, p.strike)},
                             {"vmax.md", vmax_md(rows, p.strike)},
                             {"manifest.json", tools::run_manifest_json("collide", argc, argv, wall)}},
                            a.force);
  int replays = 0;
  for (const auto& v : rows) replays += v.replays;
  if (!a.quiet) {
    std::cout << vmax_text(rows, p.strike);
    std::printf("%d strikes on %d threads in %.2f s; results written to %s\n", replays, a.threads, wall,
                p.out.string().c_str());
    if (!note.empty()) std::printf("note: %s\n", note.c_str());
  }
  const bool any_speed = std::any_of(rows.begin(), rows.end(), [](const VmaxResult& v) {
    return std::isfinite(v.v_sim_mps) || std::isfinite(v.v_eq16_mu_mps) || std::isfinite(v.v_eq16_mrm_mps);
  });
  if (plots && !any_speed)
    std::fprintf(stderr, "collide: note: no bar chart: no region has a safe speed to draw (no transient contact permitted)\n");
  if (plots && any_speed) {
    render::BarChart chart;
    chart.title = "Largest safe speed, posture " + p.strike.posture + (p.strike.clamped ? ", clamped" : ", free region");
    chart.y_label = "largest safe speed [m/s]";
    chart.show_values = false;
    render::BarSeries sim{"simulated (controller in the loop)", {}, {}}, mu{"eq. (16) with m_u", {}, {}},
        mrm{"eq. (16) with the MRM", {}, {}};
    bool capped = false;
    for (const auto& v : rows) {
      // short labels: twelve groups side by side
      const std::string k = v.region_key;
      chart.groups.push_back(k == "upper_arm" ? "up. arm" : k == "lower_arm" ? "low. arm" : k == "lower_leg" ? "low. leg" : k);
      capped = capped || v.capped;
      sim.values.push_back(v.v_sim_mps);
      mu.values.push_back(v.v_eq16_mu_mps);
      mrm.values.push_back(v.v_eq16_mrm_mps);
    }
    chart.series = {sim, mu, mrm};
    if (capped) chart.title += " (some simulated bars: the fastest plannable approach, safe up to it)";
    render::PlotOutputOptions po;
    po.png_width_px = 1600;
    po.svg_width = 1200;
    try {
      render::write_bar_chart(chart, p.out / "vmax_limits", po);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "collide: error: bar chart failed (results are written): %s\n", e.what());
      return kExitExternalTool;
    }
  }
  return 0;
}

}  // namespace mrms::tools
