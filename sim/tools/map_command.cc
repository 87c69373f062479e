#include "sim/tools/map_command.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/render/plot.h"
#include "sim/report/map_report.h"
#include "sim/tools/tool_common.h"
#include "src/common/errors.h"
#include "src/common/sharded_table.h"
#include "src/common/staged_output.h"

namespace mrms::tools {
namespace {
namespace fs = std::filesystem;
using collide::DirectionMapConfig;
using collide::Eq16Map;
using collide::MapDirection;
using collide::SimMapCsv;
}  // namespace

int run_map_command(const MapCommand& a) {
  const auto wall0 = std::chrono::steady_clock::now();
  const collide::ExperimentConfig cfg =
      collide::load_experiment(a.experiment.empty() ? default_experiment_path() : a.experiment);
  const DirectionMapConfig mc =
      collide::load_direction_map_config(a.map_config.empty() ? collide::default_direction_map_path() : a.map_config);
  const Robot robot(cfg.robot);
  for (const auto& p : mc.points) robot.point(p.point);  // validate every point before the long run
  collide::SimMapOptions so;
  so.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (a.threads < 0) throw InputError("--threads: expected a count >= 1, got " + std::to_string(a.threads));
  if (!a.shard.empty()) {
    const Shard sh = parse_shard_option(a.shard);
    so.shard = sh.index;
    so.shard_count = sh.count;
  }
  if (!a.merge.empty() && (so.shard_count > 1 || a.no_sim))
    throw InputError("--merge combines parts into the full folder: drop --shard and --no-sim");
  if (so.shard_count > 1 && a.no_sim) throw InputError("--shard splits the simulated map: drop --no-sim");
  so.progress = !a.quiet && isatty(2);
  const fs::path out = a.out.empty() ? fs::path("results") / "map" : fs::path(a.out);
  const std::vector<MapDirection> sim_dirs = collide::band_grid(mc.sim_latitudes, mc.sim_longitudes, mc.max_elevation_deg);
  const collide::RatioRows rr = collide::ratio_rows(cfg);
  const std::string header = "{\"map\":" + collide::to_json_line(mc) + ",\"experiment\":" +
                             nlohmann::json(fs::path(cfg.source).filename().string()).dump() + ",\"robot\":" +
                             robot_json(robot).dump() + "}";

  // a part of a split map: only its CSV
  if (so.shard_count > 1) {
    const fs::path part = out / shard_file_name({so.shard, so.shard_count});
    refuse_existing_outputs(out, {part.filename().string()}, a.force);
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = collide::compute_sim_map(cfg, robot, mc, sim_dirs, so);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_output_files(
        out,
        {{part.filename().string(),
          collide::sim_map_csv(rows, rr, header, static_cast<int>(sim_dirs.size()), so.shard, so.shard_count)}},
        a.force);
    if (!a.quiet)
      std::printf("collide map: %zu directions x %zu rows simulated in %.1f s with %d threads -> %s\n", rows.size(),
                  2 * rr.scenarios.size(), s, so.threads, part.string().c_str());
    return 0;
  }
  const bool plots = !a.no_plots;
  if (plots) {
    const render::ToolStatus st = render::check_plotter_available();
    if (!st.available) throw InputError("collide map draws its maps with gnuplot: " + st.message + " (or pass --no-plots)");
  }
  refuse_replacing_folder(out, a.force, "summary.json");

  // the simulated map: merged parts or a full run, both through the same CSV text
  SimMapCsv sim;
  bool have_sim = false;
  double sim_s = 0.0;
  if (!a.merge.empty()) {
    std::vector<SimMapCsv> parts;
    for (const auto& f : a.merge) parts.push_back(collide::read_sim_map_csv(f));
    sim = collide::merge_sim_map_parts(parts);
    if (sim.header_json != header)
      throw InputError("--merge: the parts come from another map config, experiment or robot than this run's");
    have_sim = true;
  } else if (!a.no_sim) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = collide::compute_sim_map(cfg, robot, mc, sim_dirs, so);
    sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim = collide::parse_sim_map_csv(collide::sim_map_csv(rows, rr, header, static_cast<int>(sim_dirs.size())), "simulated map");
    have_sim = true;
  }
  if (have_sim) report::check_sim_dirs(sim, sim_dirs);

  // the eq. (16) maps, one per point
  const std::vector<MapDirection> fine = collide::sphere_grid(mc.eq16_latitudes, mc.eq16_longitudes);
  std::vector<Eq16Map> eq16;
  for (const auto& p : mc.points)
    eq16.push_back(collide::compute_eq16_map(cfg, robot, p, fine, mc.max_elevation_deg, mc.leading_tolerance_m));

  refuse_replacing_folder(out, a.force, "summary.json");
  StagedFolder dir(out);
  std::vector<report::ReportFigure> figures;
  std::vector<std::string> files;
  for (const auto& m : eq16) {
    const std::string name = "map_eq16_" + m.point.name + ".csv";
    dir.write(name, collide::eq16_map_csv(m));
    files.push_back(name);
  }
  if (have_sim) {
    dir.write("map_sim.csv", collide::sim_map_csv_text(sim));
    files.push_back("map_sim.csv");
  }
  if (plots) figures = report::draw_map_figures(dir.file(""), mc, eq16, have_sim ? &sim : nullptr, sim_dirs);
  dir.write("summary.json", report::map_summary_json(cfg, mc, eq16, have_sim ? &sim : nullptr, sim_dirs));
  files.push_back("summary.json");
  report::ReportInputs in;
  in.title = "Why the replay differs from Table I: direction and point map";
  in.suite_version = report::suite_version();
  in.mujoco_version = mj_versionString();
  in.command_line = a.command_line;
  in.data_files = files;
  in.why = report::map_explanation(mc, eq16, have_sim ? &sim : nullptr, sim_dirs, figures);
  in.parameters = report::map_parameters(cfg, mc, fine.size(), sim_dirs.size());
  if (!plots) in.notes.push_back("maps not drawn (--no-plots)");
  if (!have_sim) in.notes.push_back("no simulated map (--no-sim): eq. (16) maps only");
  dir.write("report.md", report::report_markdown(in));
  dir.write("report.html", report::report_html(in));
  dir.commit();
  if (!a.quiet) {
    for (const auto& m : eq16)
      std::printf("eq. (16) map, point %s: %zu directions in %.3f s (%d rig builds)\n", m.point.name.c_str(),
                  m.cells.size(), m.wall_s, m.rig_builds);
    if (have_sim && a.merge.empty())
      std::printf("simulated map: %zu directions x %zu rows in %.1f s with %d threads\n", sim_dirs.size(),
                  2 * rr.scenarios.size(), sim_s, so.threads);
    std::printf("map written to %s (%.1f s)\n", out.string().c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  }
  return 0;
}

}  // namespace mrms::tools
