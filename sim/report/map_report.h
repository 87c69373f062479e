#pragma once
// The folder `collide map` writes (the command is sim/tools/map_command.h): the eq. (16) map per striking point and the simulated map
// as CSV, their latitude-longitude heat maps (gnuplot) with the paper's ratio as a contour
// and our default direction marked, summary.json with the verdicts, and report.md/.html whose
// section "Why the replay differs from Table I" holds the maps and the conclusion.
//
// Layout (relative to the output folder):
//   map_eq16_<point>.csv, map_sim.csv, summary.json, report.md, report.html
//   plots/map_eq16_<point>_<scenario>.png|svg, plots/map_mu_ratio_<point>.png|svg,
//   plots/map_sim_<scenario>.png|svg
// A sharded run (--shard K/N, N > 1) writes only OUT/shard-K-of-N.csv; `--merge` combines
// the parts into the same folder a single run writes (byte-identical map_sim.csv).

#include <filesystem>
#include <string>
#include <vector>

#include "sim/studies/direction_map.h"
#include "sim/studies/direction_map_files.h"
#include "sim/report/report_writer.h"
#include "src/robot/robot.h"

namespace mrms::report {

// The eq. (16) map of each point on the directions of fine (mc's limits).
std::vector<studies::Eq16Map> compute_eq16_maps(const collide::ExperimentConfig& cfg, const Robot& robot,
                                                const studies::DirectionMapConfig& mc,
                                                const std::vector<studies::MapPoint>& points,
                                                const std::vector<studies::MapDirection>& fine);

// One part of a split simulated map (so.shard of so.shard_count on mc's simulated grid):
// the part's CSV text (header_json: the run's identity, compared by the merge), its
// direction count and the seconds spent simulating.
struct SimMapPart {
  std::string csv;
  size_t directions{0};
  double wall_s{0.0};
};
SimMapPart simulate_map_part(const collide::ExperimentConfig& cfg, const Robot& robot,
                             const studies::DirectionMapConfig& mc, const studies::RatioRows& rr,
                             const std::string& header_json, const studies::SimMapOptions& so);

// The maps of a `collide map` folder: the eq. (16) map of every point of mc and the
// simulated map, when there is one.
struct DirectionMaps {
  std::vector<studies::MapDirection> fine;      // the eq. (16) grid
  std::vector<studies::MapDirection> sim_dirs;  // the simulated grid
  std::vector<studies::Eq16Map> eq16;           // one per point of mc
  bool have_sim{false};
  studies::SimMapCsv sim;
  double sim_s{0.0};  // seconds spent simulating (0 when merged or not simulated)
};
// The simulated map comes from the part files merge (when given: InputError if a part is
// not of this run's header_json), else is simulated on so.threads threads when simulate,
// else there is none; checked against mc's grid either way.
DirectionMaps compute_direction_maps(const collide::ExperimentConfig& cfg, const Robot& robot,
                                     const studies::DirectionMapConfig& mc, const studies::RatioRows& rr,
                                     const std::string& header_json, const std::vector<std::string>& merge,
                                     bool simulate, const studies::SimMapOptions& so);

// Writes the folder of the maps into out, all files or none (replacing out): the CSV files,
// with plots the heat maps (gnuplot; ExternalToolError if it fails), summary.json and
// report.md/.html (command_line: the tool's, for the report).
void write_direction_map_folder(const std::filesystem::path& out, const collide::ExperimentConfig& cfg,
                                const studies::DirectionMapConfig& mc, const DirectionMaps& maps, bool plots,
                                const std::string& command_line);

// The simulated map's directions as its CSV records them, checked against the map config's
// grid (InputError otherwise).
std::vector<studies::MapDirection> check_sim_dirs(const studies::SimMapCsv& csv,
                                                  const std::vector<studies::MapDirection>& dirs);

// summary.json of a map folder: the map config, the experiment and every map's verdicts.
std::string map_summary_json(const collide::ExperimentConfig& cfg, const studies::DirectionMapConfig& mc,
                             const std::vector<studies::Eq16Map>& eq16, const studies::SimMapCsv* sim,
                             const std::vector<studies::MapDirection>& sim_dirs);

// The map report's parameter table: files, grids and points.
std::vector<std::pair<std::string, std::string>> map_parameters(const collide::ExperimentConfig& cfg,
                                                                const studies::DirectionMapConfig& mc,
                                                                size_t eq16_directions, size_t sim_directions);

// The "Why the replay differs from Table I" part of the direction map, from the maps (pure
// text; figure paths relative to the folder). sim may be empty (no simulated map).
ExplanationSection map_explanation(const studies::DirectionMapConfig& mc, const std::vector<studies::Eq16Map>& eq16,
                                   const studies::SimMapCsv* sim, const std::vector<studies::MapDirection>& sim_dirs,
                                   const std::vector<ReportFigure>& figures);

// The verdict of an eq. (16) map (leading: the named point must lead, else the rig check
// only) and of the simulated map (leading: every check, else the rig and replay checks).
studies::MapVerdict eq16_verdict(const studies::Eq16Map& m, bool leading, double tol);
studies::MapVerdict sim_verdict(const studies::SimMapCsv& csv, const std::vector<studies::MapDirection>& dirs,
                                const studies::RatioRows& rr, bool leading, double tol);

// Draws the heat maps of the eq. (16) maps (per scenario; the m_u ratio at mc.sim_point) and,
// when sim is given, of the simulated map, into root/plots/ (gnuplot, PNG + SVG); returns
// the figures with paths relative to root. Throws ExternalToolError if gnuplot fails.
std::vector<ReportFigure> draw_map_figures(const std::filesystem::path& root, const studies::DirectionMapConfig& mc,
                                           const std::vector<studies::Eq16Map>& eq16, const studies::SimMapCsv* sim,
                                           const std::vector<studies::MapDirection>& sim_dirs);

}  // namespace mrms::report
