// Fuzz target: the shard merger of `cube merge` (sim/workspace/cube_results): the input is
// one or more part files separated by a line "@@@"; each is written to a file and read
// with read_cube_csv, then merged, and the merged result goes through everything
// `cube merge` computes from it before writing (the config JSON line, cube.csv,
// minima.csv, radial averages, summary.json; not the plots).
#include <vector>

#include "sim/workspace/cube_config.h"
#include "sim/workspace/cube_results.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/temp_file.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  constexpr size_t kMaxParts = 8;
  const std::string sep = "\n@@@\n";
  std::vector<workspace::CubeCsv> parts;
  size_t begin = 0;
  while (parts.size() < kMaxParts) {
    const size_t end = input.find(sep, begin);
    const std::string text = input.substr(begin, end == std::string::npos ? std::string::npos : end - begin + 1);
    const std::string path = write_temp_file("part-" + std::to_string(parts.size()) + ".csv", text);
    parts.push_back(workspace::read_cube_csv(path));
    if (end == std::string::npos) break;
    begin = end + sep.size();
  }
  const workspace::CubeCsv merged = workspace::merge_cube_parts(parts);
  const workspace::CubeConfig config = workspace::cube_config_from_json_line(merged.header.config_json);
  (void)workspace::cube_csv(merged.header, merged.rows);
  (void)workspace::minima_csv(config, merged.rows);
  (void)workspace::radial_csv(workspace::radial_averages(merged.rows, config.radial_bin_m));
  (void)workspace::summary_json(merged.header, merged.rows);
  return true;
}

}  // namespace mrms::fuzz
