#pragma once
// Result files of the cube sweep: the per-point CSV (also each shard's part), merging the
// parts of a sharded run, the averages over the radial distance (Figs. 6 and 7) and the
// database of MRM minima (Sec. V) that the posture optimiser reads as seeds.
//
// CSV layout: comment lines "# key: value" (format, config JSON, robot JSON and, for a
// part, "shard: K/N"), one column-name line, one row per point in index order. Numbers
// are printed with 17 significant digits, so parsing a row gives back the same doubles
// and a merged file is byte-identical to the single-run file.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/workspace/cube_sweep.h"
#include "src/common/sharded_table.h"

namespace mrms::workspace {

// Header facts every part of one sweep shares.
struct SweepHeader {
  std::string config_json;  // to_json_line(config)
  std::string robot_json;   // tools::robot_json(robot).dump()
  int total_points{0};
};

// The per-point CSV text. shard/shard_count 1/1 is the complete file.
std::string cube_csv(const SweepHeader& header, const std::vector<CubePointResult>& rows, int shard = 1,
                     int shard_count = 1);

// A parsed CSV (a part or a complete file).
struct CubeCsv {
  std::string source;  // the file read
  SweepHeader header;
  int shard{1}, shard_count{1};
  std::vector<CubePointResult> rows;
  ShardedTable table;  // the text as read, what the merger combines
};
// Throws InputError naming the file and line for anything malformed.
CubeCsv read_cube_csv(const std::filesystem::path& path);

// Combines the parts of one sweep (src/common/sharded_table.h): all must carry the same
// header and shard count, every shard exactly once, and together every point exactly once.
// Throws InputError naming the part's file otherwise.
CubeCsv merge_cube_parts(const std::vector<CubeCsv>& parts);

// Averages over the radial distance from the z axis (bins of config.radial_bin_m; only
// points with a configuration). One row per non-empty bin, ascending.
struct RadialBin {
  double radius_m{0};  // mean radius of the points in the bin [m]
  int points{0};
  double force_min_N{0}, force_at_mrm_min_N{0}, force_at_gim_min_N{0}, force_max_N{0};
  double mrm_min_kg{0}, mrm_at_gim_min_kg{0}, mrm_max_kg{0};
};
std::vector<RadialBin> radial_averages(const std::vector<CubePointResult>& rows, double bin_m);
std::string radial_csv(const std::vector<RadialBin>& bins);

// Whole-cube summary (JSON text): counts, means of the minima.
std::string summary_json(const SweepHeader& header, const std::vector<CubePointResult>& rows);

// Database of minima: per reachable point, TCP position, flange orientation and the
// MRM-minimal configuration with its MRM.
struct MinimaEntry {
  Eigen::Vector3d p_tcp_W{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R_WF{Eigen::Matrix3d::Identity()};
  Vector7d q{Vector7d::Zero()};
  double mrm_kg{0};
};
std::string minima_csv(const CubeConfig& config, const std::vector<CubePointResult>& rows);
// Reads minima.csv of a cube sweep; its result folder must be complete (manifest.json
// listing it: src/io/result_manifest.h). Throws InputError naming the file and line.
std::vector<MinimaEntry> read_minima_csv(const std::filesystem::path& path);

}  // namespace mrms::workspace
