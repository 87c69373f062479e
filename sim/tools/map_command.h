#pragma once
// `collide map`: the direction and point map of the Table I ratio (the folder's layout and
// its report: sim/report/map_report.h). A sharded run (--shard K/N, N > 1) writes only
// OUT/shard-K-of-N.csv; --merge combines the parts into the folder a single run writes
// (byte-identical map_sim.csv).

#include <string>
#include <vector>

#include "sim/tools/tool_main.h"

namespace mrms::tools {

struct MapCommand {
  std::string experiment;    // experiment file (empty: the shipped table1.yaml)
  std::string map_config;    // map file (empty: the shipped direction_map.yaml)
  OutputArgs output;         // --out (empty: results/map), --force
  std::string shard;         // "K/N" or empty
  std::vector<std::string> merge;  // part files to merge instead of simulating
  int threads{0};            // 0: hardware concurrency
  bool no_sim{false};        // eq. (16) maps only
  bool no_plots{false};
  bool quiet{false};
  std::string command_line;
};

// Runs `collide map`. Throws InputError for bad input before anything is written.
int run_map_command(const MapCommand& c);

}  // namespace mrms::tools
