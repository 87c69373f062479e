#pragma once
// The direction map's files: the eq. (16) map's CSV per point, and the simulated map's CSV
// with its "# key: value" header, read back, checked against an experiment's columns and
// merged from the parts of a split run (src/common/sharded_table.h).

#include <string>
#include <vector>

#include "sim/studies/direction_map.h"

namespace mrms::studies {

// CSV files (one line per direction, SI units and degrees in the headers).
std::string eq16_map_csv(const Eq16Map& map);
// The simulated map's CSV: "# key: value" header (format, directions, map config, experiment
// digest, shard K/N when split), a column line, one row per direction in index order.
std::string sim_map_csv(const std::vector<SimMapRow>& rows, const RatioRows& rr, const std::string& header_json,
                        int total_directions, int shard = 1, int shard_count = 1);

// A parsed simulated-map CSV: enough to merge and to plot.
struct SimMapCsv {
  std::string source;  // the file read (messages of the merger)
  std::string header_json;
  int total{0}, shard{1}, shard_count{1};
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // fields as written (merging is byte-exact)
};
SimMapCsv read_sim_map_csv(const std::string& path);
SimMapCsv parse_sim_map_csv(const std::string& text, const std::string& source);
// Column index by name and a field as a number; a missing column is an InputError naming the
// file (a map read from disk may come from another experiment).
int sim_column(const SimMapCsv& csv, const std::string& name);
// Every column this experiment's map has (its postures and scenarios), or InputError.
void check_sim_map_columns(const SimMapCsv& csv, const RatioRows& rr);
double sim_number(const SimMapCsv& csv, size_t row, const std::string& column);
// Combines the parts of a split map (src/common/sharded_table.h: same header, every shard
// once, each its complete range); throws InputError naming the part's file otherwise.
SimMapCsv merge_sim_map_parts(const std::vector<SimMapCsv>& parts);
std::string sim_map_csv_text(const SimMapCsv& csv);

}  // namespace mrms::studies
