#include "sim/workspace/cube_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "src/io/yaml_file.h"
#include "src/io/yaml_section.h"
#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/utf8.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/iso15066.h"

namespace mrms::workspace {

void validate(const CubeConfig& c) {
  // ranges and their reasons: cube_config.h
  for (int i = 0; i < 3; ++i) check_range(c.centre_m[i], "centre_m[" + std::to_string(i) + "]", -2.0, 2.0, "m");
  check_range(c.side_m, "side_m", 0.0, 2.0, "m");
  if (c.grid_points < 1 || c.grid_points > 1000) throw InputError("grid_points: expected 1..1000");
  check_range(c.tool_yaw_rad, "tool_yaw_rad", -2.0 * M_PI, 2.0 * M_PI, "rad");
  if (c.task != "fixed_yaw" && c.task != "tool_axis") {
    throw InputError("task: expected fixed_yaw or tool_axis, got '" + c.task + "'");
  }
  if (c.q7_samples < 2 || c.q7_samples > 100000) throw InputError("q7_samples: expected 2..100000");
  check_range(c.velocity_mps, "velocity_mps", 0.0, 5.0, "m/s");
  if (!(c.force_rel_tol >= 1e-13 && c.force_rel_tol < 1e-2)) throw InputError("force_rel_tol: expected 1e-13 <= tol < 1e-2");
  check_range(c.radial_bin_m, "radial_bin_m", 1e-4, 1.0, "m");
  check_utf8(c.point, "point");
  struck_body(c);  // validates the region key
}

CubeConfig load_cube_config(const std::string& path) {
  const YAML::Node root = io::load_yaml_file(path, "config file");
  CubeConfig c;
  if (root.IsNull()) return c;
  if (!root.IsMap()) throw InputError("config file '" + path + "': expected a mapping of settings");
  // every key optional: what the file leaves out keeps its default (cube_config.h)
  io::Section s(root, "", path);
  if (s.has("centre_m")) {
    const auto v = s.numbers("centre_m", 3);
    c.centre_m = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (s.has("side_m")) c.side_m = s.number("side_m");
  if (s.has("grid_points")) c.grid_points = s.integer("grid_points");
  if (s.has("tool_yaw_rad")) c.tool_yaw_rad = s.number("tool_yaw_rad");
  if (s.has("task")) c.task = s.text("task");
  if (s.has("q7_samples")) c.q7_samples = s.integer("q7_samples");
  if (s.has("point")) c.point = s.text("point");
  if (s.has("region")) c.region = s.text("region");
  if (s.has("velocity_mps")) c.velocity_mps = s.number("velocity_mps");
  if (s.has("force_rel_tol")) c.force_rel_tol = s.number("force_rel_tol");
  if (s.has("radial_bin_m")) c.radial_bin_m = s.number("radial_bin_m");
  s.finish();
  // the ranges (shared with the sweep file's config line) after the types
  try {
    validate(c);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  return c;
}

StruckBody struck_body(const CubeConfig& c) {
  if (c.region == "paper_head") return {"paper_head", PaperHeadExample::m_kg, PaperHeadExample::k_N_per_m};
  try {
    const BodyRegion& r = iso15066_body_region(c.region);
    return {std::string(r.key), r.m_kg, r.k_N_per_m};
  } catch (const InputError& e) {
    throw InputError("region: expected paper_head or an ISO/TS 15066 key (" + iso15066_region_keys() + "), got '" +
                     c.region + "'");
  }
}

Eigen::Matrix3d tool_orientation_W(double yaw) {
  return (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

int grid_size(const CubeConfig& c) { return c.grid_points * c.grid_points * c.grid_points; }

Eigen::Vector3d grid_point_W(const CubeConfig& c, int index) {
  const int n = c.grid_points;
  const int idx[3] = {index / (n * n), (index / n) % n, index % n};
  Eigen::Vector3d p = c.centre_m;
  if (n == 1) return p;
  for (int a = 0; a < 3; ++a) p[a] += c.side_m * (static_cast<double>(idx[a]) / (n - 1) - 0.5);
  return p;
}

CubeConfig cube_config_from_json_line(const std::string& line) {
  CubeConfig c;
  try {
    const auto j = nlohmann::json::parse(line);
    for (int i = 0; i < 3; ++i) c.centre_m[i] = j.at("centre_m").at(i).get<double>();
    c.side_m = j.at("side_m").get<double>();
    // integers as integers: nlohmann would cast a float or an out-of-range value silently
    auto integer_at = [&](const char* k) {
      const auto& v = j.at(k);
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000000)
        throw InputError(std::string("sweep file config line: ") + k + ": expected an integer in [0, 1e9]");
      return static_cast<int>(v.get<long long>());
    };
    c.grid_points = integer_at("grid_points");
    c.tool_yaw_rad = j.at("tool_yaw_rad").get<double>();
    c.task = j.at("task").get<std::string>();
    c.q7_samples = integer_at("q7_samples");
    c.point = j.at("point").get<std::string>();
    c.region = j.at("region").get<std::string>();
    c.velocity_mps = j.at("velocity_mps").get<double>();
    c.force_rel_tol = j.at("force_rel_tol").get<double>();
    c.radial_bin_m = j.at("radial_bin_m").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("sweep file config line: ") + e.what());
  }
  validate(c);
  return c;
}

std::string to_json_line(const CubeConfig& c) {
  nlohmann::ordered_json j;
  j["centre_m"] = {c.centre_m[0], c.centre_m[1], c.centre_m[2]};
  j["side_m"] = c.side_m;
  j["grid_points"] = c.grid_points;
  j["tool_yaw_rad"] = c.tool_yaw_rad;
  j["task"] = c.task;
  j["q7_samples"] = c.q7_samples;
  j["point"] = c.point;
  j["region"] = c.region;
  j["velocity_mps"] = c.velocity_mps;
  j["force_rel_tol"] = c.force_rel_tol;
  j["radial_bin_m"] = c.radial_bin_m;
  return j.dump();
}

}  // namespace mrms::workspace
