#include "sim/tools/map_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/render/plot.h"
#include "sim/report/map_report.h"
#include "sim/studies/unknowns.h"
#include "sim/tools/tool_common.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/sharded_table.h"
#include "src/common/staged_output.h"

namespace mrms::tools {
namespace {
namespace fs = std::filesystem;
using studies::DirectionMapConfig;

// the simulated map's threads and shard from the options, checked against each other
studies::SimMapOptions sim_map_options(const MapCommand& a) {
  studies::SimMapOptions so;
  so.threads = a.threads > 0 ? a.threads : hardware_threads();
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
  return so;
}

// the identity of a map run that the parts of a split map must share
std::string map_header(const collide::ExperimentConfig& cfg, const DirectionMapConfig& mc, const Robot& robot) {
  return "{\"map\":" + studies::to_json_line(mc) + ",\"experiment\":" +
         nlohmann::json(fs::path(cfg.source).filename().string()).dump() + ",\"robot\":" + robot_json(robot).dump() + "}";
}

// a part of a split map: only its CSV
int run_map_part(const MapCommand& a, const collide::ExperimentConfig& cfg, const Robot& robot,
                 const DirectionMapConfig& mc, const studies::RatioRows& rr, const std::string& header,
                 const studies::SimMapOptions& so, const fs::path& out) {
  const fs::path part_path = out / shard_file_name({so.shard, so.shard_count});
  refuse_existing_outputs(out, {part_path.filename().string()}, a.force);
  const report::SimMapPart part = report::simulate_map_part(cfg, robot, mc, rr, header, so);
  write_output_files(out, {{part_path.filename().string(), part.csv}}, a.force);
  if (!a.quiet)
    std::printf("collide map: %zu directions x %zu rows simulated in %.1f s with %d threads -> %s\n", part.directions,
                2 * rr.scenarios.size(), part.wall_s, so.threads, part_path.string().c_str());
  return 0;
}

void print_map_summary(const MapCommand& a, const report::DirectionMaps& maps, const studies::RatioRows& rr,
                       const studies::SimMapOptions& so, const fs::path& out,
                       std::chrono::steady_clock::time_point wall0) {
  for (const auto& m : maps.eq16)
    std::printf("eq. (16) map, point %s: %zu directions in %.3f s (%d rig builds)\n", m.point.name.c_str(),
                m.cells.size(), m.wall_s, m.rig_builds);
  if (maps.have_sim && a.merge.empty())
    std::printf("simulated map: %zu directions x %zu rows in %.1f s with %d threads\n", maps.sim_dirs.size(),
                2 * rr.scenarios.size(), maps.sim_s, so.threads);
  std::printf("map written to %s (%.1f s)\n", out.string().c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
}

}  // namespace

int run_map_command(const MapCommand& a) {
  const auto wall0 = std::chrono::steady_clock::now();
  const collide::ExperimentConfig cfg =
      studies::load_experiment(a.experiment.empty() ? default_experiment_path() : a.experiment);
  const DirectionMapConfig mc =
      studies::load_direction_map_config(a.map_config.empty() ? studies::default_direction_map_path() : a.map_config);
  const Robot robot(cfg.robot);
  for (const auto& p : mc.points) robot.point(p.point);  // validate every point before the long run
  const studies::SimMapOptions so = sim_map_options(a);
  const fs::path out = a.out.empty() ? fs::path("results") / "map" : fs::path(a.out);
  const studies::RatioRows rr = studies::ratio_rows(cfg);
  const std::string header = map_header(cfg, mc, robot);
  if (so.shard_count > 1) return run_map_part(a, cfg, robot, mc, rr, header, so, out);

  const bool plots = !a.no_plots;
  if (plots) {
    const render::ToolStatus st = render::check_plotter_available();
    if (!st.available) throw InputError("collide map draws its maps with gnuplot: " + st.message + " (or pass --no-plots)");
  }
  refuse_replacing_folder(out, a.force, "summary.json");
  const report::DirectionMaps maps = report::compute_direction_maps(cfg, robot, mc, rr, header, a.merge, !a.no_sim, so);
  refuse_replacing_folder(out, a.force, "summary.json");
  report::write_direction_map_folder(out, cfg, mc, maps, plots, a.command_line);
  if (!a.quiet) print_map_summary(a, maps, rr, so, out, wall0);
  return 0;
}

}  // namespace mrms::tools
