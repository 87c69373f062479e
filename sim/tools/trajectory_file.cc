#include "sim/tools/trajectory_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/io/yaml_file.h"
#include "src/io/yaml_section.h"
#include "src/common/errors.h"
#include "src/common/text_file.h"
#include "src/common/utf8.h"
#include "src/common/number_format.h"

namespace mrms::tools {
namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t a = 0;
  while (true) {
    const size_t b = line.find(',', a);
    out.push_back(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  return out;
}

// column j of the file -> robot joint index, from the joint names
std::vector<int> joint_columns(const std::vector<std::string>& names, const Robot& robot, const std::string& where) {
  std::map<std::string, int> index;
  std::string valid;
  for (int i = 0; i < robot.dof(); ++i) {
    index[robot.joints()[i].name] = i;
    valid += (valid.empty() ? "" : ", ") + robot.joints()[i].name;
  }
  std::vector<int> col(names.size(), -1);
  std::vector<bool> seen(robot.dof(), false);
  for (size_t j = 0; j < names.size(); ++j) {
    check_utf8(names[j], where + ": joint name");
    const auto it = index.find(names[j]);
    for (const JointLock& l : robot.options().locked_joints)
      if (it == index.end() && l.joint == names[j])
        throw InputError(where + ": joint '" + names[j] + "' is locked (--lock); expected the robot's other joints: " + valid +
                         " (drop its column, or do not lock it)");
    if (it == index.end())
      throw InputError(where + ": unknown joint '" + names[j] + "'; expected the robot's joints: " + valid);
    if (seen[it->second]) throw InputError(where + ": joint '" + names[j] + "' appears twice");
    seen[it->second] = true;
    col[j] = it->second;
  }
  for (int i = 0; i < robot.dof(); ++i)
    if (!seen[i]) throw InputError(where + ": joint '" + robot.joints()[i].name + "' is missing (every joint needs a column)");
  return col;
}

// a finite number, strictly (from_chars: no locale, no spaces inside)
double number(std::string_view field, const std::string& where) {
  const std::string t = trim(field);
  double x = 0.0;
  const char* end = t.data() + t.size();
  const auto r = std::from_chars(t.data(), end, x);
  if (t.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(x))
    throw InputError(where + ": expected a finite number, got '" + escaped_bytes(t) + "'");
  return x;
}

nlohmann::json num_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

}  // namespace

JointTrajectory parse_trajectory_csv(const std::string& text, const std::string& source, const Robot& robot) {
  JointTrajectory traj;
  std::vector<int> col;
  std::vector<double> values;  // sample-major, robot joint order
  size_t line_no = 0, pos = 0;
  bool header = true;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    const std::string_view line(text.data() + pos, (nl == std::string::npos ? text.size() : nl) - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    if (trim(line).empty()) continue;
    const std::string where = source + ": line " + std::to_string(line_no);
    const auto fields = split_commas(line);
    if (header) {
      if (fields.size() < 2) throw InputError(where + ": expected a header TIME,JOINT,... naming the robot's joints");
      std::vector<std::string> names;
      for (size_t j = 1; j < fields.size(); ++j) names.push_back(trim(fields[j]));
      col = joint_columns(names, robot, where);
      header = false;
      continue;
    }
    if (fields.size() != col.size() + 1)
      throw InputError(where + ": expected " + std::to_string(col.size() + 1) + " comma-separated values, got " +
                       std::to_string(fields.size()));
    traj.t_s.push_back(number(fields[0], where + ", time"));
    const size_t base = values.size();
    values.resize(base + col.size());
    for (size_t j = 0; j < col.size(); ++j) values[base + col[j]] = number(fields[j + 1], where + ", column " + std::to_string(j + 1));
  }
  if (header) throw InputError(source + ": empty; expected a header TIME,JOINT,... and samples");
  traj.q = Eigen::Map<const Eigen::MatrixXd>(values.data(), robot.dof(), static_cast<Eigen::Index>(traj.t_s.size()));
  return traj;
}

JointTrajectory parse_trajectory_yaml(const std::string& text, const std::string& source, const Robot& robot) {
  // yaml-cpp builds a node per number (~500 bytes each): a long YAML trajectory is refused before
  // parsing. Every scalar follows one of these characters, so their count bounds the nodes.
  size_t separators = 0;
  for (const char ch : text) separators += ch == ',' || ch == '\n' || ch == '[' || ch == '{' || ch == '-' || ch == ':';
  if (text.size() > kMaxYamlTrajectoryBytes || separators > kMaxYamlTrajectoryValues) {
    throw InputError(source + ": a YAML trajectory is limited to " + std::to_string(kMaxYamlTrajectoryBytes >> 20) +
                     " MiB and " + std::to_string(kMaxYamlTrajectoryValues) + " values (50 000 to 100 000 samples of a 7-joint arm); this one has " +
                     std::to_string(text.size()) + " bytes and up to " + std::to_string(separators) +
                     " values: give it as CSV (a header TIME,JOINT,... then one line per sample), which is read "
                     "without that limit");
  }
  const YAML::Node root = io::parse_yaml_text(text, source);
  io::Section top(root, "", source);  // a mapping with exactly joints and samples
  const std::vector<std::string> names = top.strings("joints");
  const YAML::Node s = top.take("samples");
  top.finish();
  if (!s.IsSequence()) top.fail("samples", "expected a list of [t, q...] rows");
  const std::vector<int> col = joint_columns(names, robot, source + ": joints");
  JointTrajectory traj;
  std::vector<double> values;
  for (size_t i = 0; i < s.size(); ++i) {
    const std::string where = source + ": samples[" + std::to_string(i) + "]";
    if (!s[i].IsSequence() || s[i].size() != col.size() + 1)
      throw InputError(where + ": expected a list of " + std::to_string(col.size() + 1) + " numbers (t, then the joints)");
    auto scalar = [&](size_t k) {
      if (!s[i][k].IsScalar()) throw InputError(where + "[" + std::to_string(k) + "]: expected a number");
      return number(s[i][k].Scalar(), where + "[" + std::to_string(k) + "]");
    };
    traj.t_s.push_back(scalar(0));
    const size_t base = values.size();
    values.resize(base + col.size());
    for (size_t k = 0; k < col.size(); ++k) values[base + col[k]] = scalar(k + 1);
  }
  traj.q = Eigen::Map<const Eigen::MatrixXd>(values.data(), robot.dof(), static_cast<Eigen::Index>(traj.t_s.size()));
  return traj;
}

JointTrajectory load_trajectory(const std::string& path, const Robot& robot) {
  check_utf8(path, "--trajectory");
  const std::string text = read_text_file(path, "trajectory file", kMaxTrajectoryBytes);
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".yaml" || ext == ".yml") return parse_trajectory_yaml(text, path, robot);
  return parse_trajectory_csv(text, path, robot);
}

std::vector<std::pair<double, double>> violation_intervals(const TrajectoryCheck& c, size_t r) {
  std::vector<std::pair<double, double>> out;
  const auto& v = c.regions[r].violation;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i]) continue;
    if (i > 0 && v[i - 1]) {
      out.back().second = c.t_s[i];
    } else {
      out.emplace_back(c.t_s[i], c.t_s[i]);
    }
  }
  return out;
}

std::string trajectory_csv(const TrajectoryCheck& c) {
  std::string s = "t_s,mrm_kg,speed_mps,reflected_mass_along_velocity_kg";
  for (const auto& r : c.regions) s += ",limit_" + std::string(r.region->key) + "_mps,violation_" + std::string(r.region->key);
  s += "\n";
  s.reserve(c.t_s.size() * (80 + 30 * c.regions.size()));
  auto opt = [](double x) { return std::isfinite(x) ? exact_number(x) : std::string(); };
  for (size_t i = 0; i < c.t_s.size(); ++i) {
    // appended piece by piece: GCC 12 warns (-Wrestrict, a false positive of its inlined
    // std::string operator+) on the chained form
    for (const std::string& f : {exact_number(c.t_s[i]), opt(c.mrm_kg[i]), exact_number(c.speed_mps[i])}) {
      s += f;
      s += ',';
    }
    s += opt(c.m_v_kg[i]);
    for (const auto& r : c.regions) {
      s += ',';
      s += exact_number(r.limit_mps[i]);
      s += r.violation[i] ? ",1" : ",0";
    }
    s += '\n';
  }
  return s;
}

std::string trajectory_json(const TrajectoryCheck& c, const std::string& trajectory_path, const std::string& point) {
  nlohmann::json j;
  j["trajectory"] = trajectory_path;
  j["point"] = point;
  j["samples"] = c.t_s.size();
  j["duration_s"] = c.t_s.back() - c.t_s.front();
  j["singular_samples"] = c.singular_samples;
  double vmax = 0.0;
  for (double v : c.speed_mps) vmax = std::max(vmax, v);
  j["max_speed_mps"] = vmax;
  j["limit"] = "ISO/TS 15066 Annex A transient v_max = 2 F_qs / sqrt(mu k), mu with the reflected mass along the velocity";
  j["regions"] = nlohmann::json::array();
  bool any = false;
  for (size_t r = 0; r < c.regions.size(); ++r) {
    const RegionTrack& t = c.regions[r];
    nlohmann::json e;
    e["region"] = std::string(t.region->key);
    e["name"] = std::string(t.region->name);
    e["transient_permitted"] = t.region->transient_permitted;
    e["violations"] = t.violations;
    e["first_violation_t_s"] = t.violations > 0 ? nlohmann::json(t.first_violation_t_s) : nlohmann::json(nullptr);
    e["worst_speed_over_limit"] = num_or_null(t.worst_ratio);
    nlohmann::json iv = nlohmann::json::array();
    for (const auto& [a, b] : violation_intervals(c, r)) iv.push_back({a, b});
    e["violation_intervals_s"] = iv;
    e["pass"] = t.violations == 0;
    any = any || t.violations > 0;
    j["regions"].push_back(e);
  }
  j["pass"] = !any;
  return j.dump(2) + "\n";
}

}  // namespace mrms::tools
