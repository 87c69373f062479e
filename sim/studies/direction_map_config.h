#pragma once
// The direction map's settings (experiments/direction_map.yaml): the eq. (16) and simulated
// grids, the rig's elevation band, the leading-point and match tolerances, the striking
// points. Read strictly (src/io/yaml_section.h); what the map computes is
// direction_map.h, its files direction_map_files.h.

#include <string>
#include <vector>

namespace mrms::studies {

// A striking point of the map (experiments/direction_map.yaml `points`).
struct MapPoint {
  std::string name;   // file-name safe label, e.g. "tcp"
  std::string point;  // Robot::point spec: "tcp", "flange", "LINK:x,y,z"
  std::string note;   // what it is (for the report)
};

struct DirectionMapConfig {
  std::string source;                          // file it came from (for messages)
  int eq16_latitudes{91}, eq16_longitudes{180};  // fine grid over the whole sphere
  int sim_latitudes{9}, sim_longitudes{24};      // coarse grid over the rig's band
  double max_elevation_deg{60.0};   // the rig's limit (pendulum_rig.h)
  double leading_tolerance_m{0.002};  // another part may lead the point by this much
  double match_tolerance{0.05};     // |ratio - paper ratio| that counts as reproducing it
  std::vector<MapPoint> points;     // eq. (16) map per point
  std::string sim_point{"tcp"};     // name of the point of the simulated map
};

// Reads and validates a map file (strict: unknown keys, wrong types, bad ranges throw
// InputError naming the key).
DirectionMapConfig load_direction_map_config(const std::string& path);
DirectionMapConfig parse_direction_map_config(const std::string& yaml_text, const std::string& source);
// The shipped experiments/direction_map.yaml of the data folder (src/common/data_path.h).
std::string default_direction_map_path();
// One-line JSON of all fields (recorded in the map files; shards must agree on it).
std::string to_json_line(const DirectionMapConfig& c);

}  // namespace mrms::studies
