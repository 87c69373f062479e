#include "sim/studies/direction_map_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/common/text_file.h"
#include "src/io/yaml_file.h"
#include "src/io/yaml_section.h"

namespace mrms::studies {

namespace {

// ---- the map file: read with io::Section (every key read once, unknown keys named) ----

// An integer count in [lo, hi]
int count(io::Section& sec, const std::string& k, int lo, int hi) {
  const int n = sec.integer(k);
  if (n < lo || n > hi)
    sec.fail(sec.key(k), "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                             std::to_string(n));
  return n;
}


}  // namespace

DirectionMapConfig parse_direction_map_config(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = io::parse_yaml_text(yaml_text, source);  // duplicate keys, UTF-8
  DirectionMapConfig c;
  c.source = source;
  io::Section top(root, "", source);
  {
    io::Section g = top.sub("eq16_grid");
    c.eq16_latitudes = count(g, "latitudes", 3, 2001);
    c.eq16_longitudes = count(g, "longitudes", 4, 4000);
    g.finish();
  }
  {
    io::Section g = top.sub("sim_grid");
    // at least 2 x 2: the simulated map is drawn as a heat map of cells
    c.sim_latitudes = count(g, "latitudes", 2, 1000);
    c.sim_longitudes = count(g, "longitudes", 2, 4000);
    g.finish();
  }
  c.max_elevation_deg = top.in_range("max_elevation_deg", 0.0, 60.0, "deg");
  c.leading_tolerance_m = top.in_range("leading_tolerance_m", 0.0, 0.1, "m");
  c.match_tolerance = top.in_range("match_tolerance", 0.0, 1.0, "");
  {
    const YAML::Node l = top.take("points");
    if (!l.IsSequence() || l.size() == 0) top.fail("points", "expected a non-empty list of {name, point, note}");
    for (size_t i = 0; i < l.size(); ++i) {
      io::Section p(l[i], "points[" + std::to_string(i) + "]", source);
      MapPoint m;
      m.name = p.text("name");
      m.point = p.text("point");
      m.note = p.text("note");
      if (m.name.empty() || m.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        p.fail(p.key("name"), "expected lower-case letters, digits and '_' (it names files), got '" + m.name + "'");
      for (const auto& o : c.points)
        if (o.name == m.name) p.fail(p.key("name"), "'" + m.name + "' is given twice");
      p.finish();
      c.points.push_back(m);
    }
  }
  c.sim_point = top.text("sim_point");
  if (std::none_of(c.points.begin(), c.points.end(), [&](const MapPoint& p) { return p.name == c.sim_point; }))
    top.fail("sim_point", "expected the name of one of the points, got '" + c.sim_point + "'");
  top.finish();
  return c;
}

DirectionMapConfig load_direction_map_config(const std::string& path) {
  return parse_direction_map_config(read_text_file(path, "map file"), path);
}

std::string default_direction_map_path() {
  return data_file("experiments/direction_map.yaml").string();
}

std::string to_json_line(const DirectionMapConfig& c) {
  nlohmann::json j;
  j["eq16_grid"] = {{"latitudes", c.eq16_latitudes}, {"longitudes", c.eq16_longitudes}};
  j["sim_grid"] = {{"latitudes", c.sim_latitudes}, {"longitudes", c.sim_longitudes}};
  j["max_elevation_deg"] = c.max_elevation_deg;
  j["leading_tolerance_m"] = c.leading_tolerance_m;
  j["match_tolerance"] = c.match_tolerance;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : c.points) pts.push_back({{"name", p.name}, {"point", p.point}});
  j["points"] = pts;
  j["sim_point"] = c.sim_point;
  return j.dump();
}

}  // namespace mrms::studies
