#include "sim/workspace/cube_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/common/errors.h"
#include "src/io/result_manifest.h"
#include "src/common/number_format.h"
#include "src/common/parse.h"
#include "src/common/result_table.h"
#include "src/common/sharded_table.h"
#include "src/common/text_file.h"

namespace mrms::workspace {
namespace {

constexpr const char* kFormat = "mrms-cube-sweep-1";


// the row as numbers, in column order (one definition for writer and reader)
std::vector<std::string> column_names() {
  std::vector<std::string> c{"index", "x_m", "y_m", "z_m", "radius_m", "configurations", "singular",
                             "mrm_min_kg", "mrm_max_kg", "gim_min_kg1.5", "mrm_at_gim_min_kg", "force_min_N", "force_max_N",
                             "force_at_mrm_min_N", "force_at_gim_min_N", "mrm_at_force_min_kg",
                             "pose_error_max_m", "pose_error_max_rad"};
  for (const char* q : {"q_mrm_min", "q_gim_min", "q_force_min"}) {
    for (int j = 1; j <= 7; ++j) c.push_back(std::string(q) + "_" + std::to_string(j) + "_rad");
  }
  return c;
}

std::vector<double> row_values(const CubePointResult& r) {
  std::vector<double> v{static_cast<double>(r.index), r.p_tcp_W.x(), r.p_tcp_W.y(), r.p_tcp_W.z(), r.radius_m,
                        static_cast<double>(r.configurations), static_cast<double>(r.singular), r.mrm_min_kg,
                        r.mrm_max_kg, r.gim_min, r.mrm_at_gim_min_kg, r.force_min_N, r.force_max_N, r.force_at_mrm_min_N,
                        r.force_at_gim_min_N, r.mrm_at_force_min_kg, r.pose_error_max_m, r.pose_error_max_rad};
  for (const Vector7d* q : {&r.q_mrm_min, &r.q_gim_min, &r.q_force_min}) {
    for (int j = 0; j < 7; ++j) v.push_back((*q)[j]);
  }
  return v;
}

CubePointResult row_from_values(const std::vector<double>& v) {
  CubePointResult r;
  size_t k = 0;
  r.index = static_cast<int>(v[k++]);
  r.p_tcp_W = Eigen::Vector3d(v[k], v[k + 1], v[k + 2]);
  k += 3;
  r.radius_m = v[k++];
  r.configurations = static_cast<int>(v[k++]);
  r.singular = static_cast<int>(v[k++]);
  for (double* f : {&r.mrm_min_kg, &r.mrm_max_kg, &r.gim_min, &r.mrm_at_gim_min_kg, &r.force_min_N, &r.force_max_N,
                    &r.force_at_mrm_min_N, &r.force_at_gim_min_N, &r.mrm_at_force_min_kg, &r.pose_error_max_m,
                    &r.pose_error_max_rad}) {
    *f = v[k++];
  }
  for (Vector7d* q : {&r.q_mrm_min, &r.q_gim_min, &r.q_force_min}) {
    for (int j = 0; j < 7; ++j) (*q)[j] = v[k++];
  }
  return r;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

double parse_field(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw InputError(where + ": expected a number, got '" + s + "'");
  return x;
}

// the index and the two count columns of cube.csv
bool integral_column(size_t i) { return i == 0 || i == 5 || i == 6; }
constexpr long long kMaxPoints = 1000LL * 1000 * 1000;  // grid_points <= 1000 per axis

bool reachable(const CubePointResult& r) { return r.configurations - r.singular > 0; }

ShardedFormat cube_format() {
  ShardedFormat f;
  f.format = kFormat;
  f.kind = "cube sweep file";
  f.total_key = "points";
  f.max_total = kMaxPoints;
  f.columns = column_names();
  return f;
}

// the sweep's rows as the shared table of sharded results (src/common/sharded_table.h)
ShardedTable cube_table(const SweepHeader& h, const std::vector<CubePointResult>& rows, int shard, int shard_count) {
  ShardedTable t;
  t.meta = {{"format", kFormat}, {"points", std::to_string(h.total_points)}, {"config", h.config_json},
            {"robot", h.robot_json}};
  if (shard_count != 1) t.meta.emplace_back("shard", std::to_string(shard) + "/" + std::to_string(shard_count));
  t.columns = column_names();
  t.total = h.total_points;
  t.shard = {shard, shard_count};
  for (const CubePointResult& r : rows) {
    const auto v = row_values(r);
    std::vector<std::string> fields;
    // integral columns (index, counts) as integers
    for (size_t i = 0; i < v.size(); ++i)
      fields.push_back(integral_column(i) ? std::to_string(static_cast<long long>(v[i])) : exact_number(v[i]));
    t.rows.push_back(std::move(fields));
  }
  return t;
}

// the typed sweep of a parsed table, every field checked
CubeCsv cube_from_table(const ShardedTable& t) {
  CubeCsv csv;
  csv.source = t.source;
  csv.table = t;
  csv.shard = t.shard.index;
  csv.shard_count = t.shard.count;
  const auto names = column_names();
  for (size_t row = 0; row < t.rows.size(); ++row) {
    std::vector<double> v;
    for (size_t i = 0; i < names.size(); ++i) {
      const std::string what = t.where(row) + " column " + names[i];
      const std::string& field = t.rows[row][i];
      // integral columns (index, counts) are read as integers: a corrupt value must not
      // reach a cast to int
      v.push_back(integral_column(i) ? static_cast<double>(parse_integer(field, what, 0, kMaxPoints))
                                     : parse_field(field, what));
      // the grid point and its radius are always finite (radial bins are made from them)
      if (i >= 1 && i <= 4 && !std::isfinite(v.back())) throw InputError(what + ": expected a finite number");
    }
    csv.rows.push_back(row_from_values(v));
  }
  csv.header.config_json = t.value("config");
  csv.header.robot_json = t.value("robot");
  csv.header.total_points = t.total;
  try {
    const CubeConfig config = cube_config_from_json_line(csv.header.config_json);
    if (grid_size(config) != csv.header.total_points)
      throw InputError("points " + std::to_string(csv.header.total_points) + " do not match the config's grid of " +
                       std::to_string(grid_size(config)));
  } catch (const InputError& e) {
    throw InputError(t.source + ": header: " + e.what());
  }
  // summary.json embeds the robot record: it must be JSON (the config line is read back
  // and checked by cube_config_from_json_line)
  if (!nlohmann::json::accept(csv.header.robot_json)) throw InputError(t.source + ": '# robot:' is not a JSON record");
  for (const CubePointResult& r : csv.rows)
    if (r.index >= csv.header.total_points)
      throw InputError(t.source + ": point index " + std::to_string(r.index) + " beyond the grid's " +
                       std::to_string(csv.header.total_points) + " points");
  return csv;
}

}  // namespace

std::string cube_csv(const SweepHeader& h, const std::vector<CubePointResult>& rows, int shard, int shard_count) {
  return sharded_table_text(cube_table(h, rows, shard, shard_count));
}

CubeCsv read_cube_csv(const std::filesystem::path& path) {
  return cube_from_table(read_sharded_table(path, cube_format()));
}

CubeCsv merge_cube_parts(const std::vector<CubeCsv>& parts) {
  std::vector<ShardedTable> tables;
  for (const CubeCsv& p : parts) tables.push_back(p.table);
  return cube_from_table(merge_sharded_tables(tables, {"merge", "sweep (config or robot differ)", "point"}));
}

std::vector<RadialBin> radial_averages(const std::vector<CubePointResult>& rows, double bin_m) {
  std::map<long, RadialBin> bins;
  for (const CubePointResult& r : rows) {
    if (!reachable(r)) continue;
    const double bin = std::floor(r.radius_m / bin_m);
    if (!(std::abs(bin) < 1e15)) {
      throw InputError("point " + std::to_string(r.index) + ": radius " + exact_number(r.radius_m) + " m is out of range of bins of " +
                       exact_number(bin_m) + " m");
    }
    RadialBin& b = bins[static_cast<long>(bin)];
    ++b.points;
    b.radius_m += r.radius_m;
    b.force_min_N += r.force_min_N;
    b.force_max_N += r.force_max_N;
    b.mrm_max_kg += r.mrm_max_kg;
    b.force_at_mrm_min_N += r.force_at_mrm_min_N;
    b.force_at_gim_min_N += r.force_at_gim_min_N;
    b.mrm_min_kg += r.mrm_min_kg;
    b.mrm_at_gim_min_kg += r.mrm_at_gim_min_kg;
  }
  std::vector<RadialBin> out;
  for (auto& [key, b] : bins) {
    const double n = b.points;
    for (double* f : {&b.radius_m, &b.force_min_N, &b.force_max_N, &b.mrm_max_kg, &b.force_at_mrm_min_N, &b.force_at_gim_min_N, &b.mrm_min_kg,
                      &b.mrm_at_gim_min_kg}) {
      *f /= n;
    }
    out.push_back(b);
  }
  return out;
}

std::string radial_csv(const std::vector<RadialBin>& bins) {
  using B = RadialBin;
  const ResultTable<B> table({
      {.key = "radius_m", .value = number_of(&B::radius_m)},
      {.key = "points", .value = [](const B& b) { return Cell::integer(b.points); }},
      {.key = "force_min_N", .value = number_of(&B::force_min_N)},
      {.key = "force_at_mrm_min_N", .value = number_of(&B::force_at_mrm_min_N)},
      {.key = "force_at_gim_min_N", .value = number_of(&B::force_at_gim_min_N)},
      {.key = "force_max_N", .value = number_of(&B::force_max_N)},
      {.key = "mrm_min_kg", .value = number_of(&B::mrm_min_kg)},
      {.key = "mrm_at_gim_min_kg", .value = number_of(&B::mrm_at_gim_min_kg)},
      {.key = "mrm_max_kg", .value = number_of(&B::mrm_max_kg)},
  });
  return table.csv(bins);
}

std::string summary_json(const SweepHeader& h, const std::vector<CubePointResult>& rows) {
  int reachable_points = 0, mrm_is_force_min = 0, gim_is_force_min = 0;
  long configurations = 0;
  double s_mrm = 0, s_mrm_gim = 0, s_f = 0, s_f_mrm = 0, s_f_gim = 0, max_err_m = 0, max_err_rad = 0;
  for (const CubePointResult& r : rows) {
    configurations += r.configurations;
    max_err_m = std::max(max_err_m, r.pose_error_max_m);
    max_err_rad = std::max(max_err_rad, r.pose_error_max_rad);
    if (!reachable(r)) continue;
    ++reachable_points;
    s_mrm += r.mrm_min_kg;
    s_mrm_gim += r.mrm_at_gim_min_kg;
    s_f += r.force_min_N;
    s_f_mrm += r.force_at_mrm_min_N;
    s_f_gim += r.force_at_gim_min_N;
    mrm_is_force_min += r.q_mrm_min == r.q_force_min;
    gim_is_force_min += r.q_gim_min == r.q_force_min;
  }
  const double n = std::max(reachable_points, 1);
  nlohmann::ordered_json j;
  j["config"] = nlohmann::json::parse(h.config_json);
  j["robot"] = nlohmann::json::parse(h.robot_json);
  j["points"] = rows.size();
  j["reachable_points"] = reachable_points;
  j["configurations"] = configurations;
  j["mean_mrm_min_kg"] = s_mrm / n;
  j["mean_mrm_at_gim_min_kg"] = s_mrm_gim / n;
  j["mean_force_min_N"] = s_f / n;
  j["mean_force_at_mrm_min_N"] = s_f_mrm / n;
  j["mean_force_at_gim_min_N"] = s_f_gim / n;
  j["points_where_mrm_minimiser_is_force_minimiser"] = mrm_is_force_min;
  j["points_where_gim_minimiser_is_force_minimiser"] = gim_is_force_min;
  j["max_pose_error_m"] = max_err_m;
  j["max_pose_error_rad"] = max_err_rad;
  return j.dump(2) + "\n";
}

std::string minima_csv(const CubeConfig& config, const std::vector<CubePointResult>& rows) {
  // a reachable point with the flange orientation of its MRM minimiser
  struct Entry {
    const CubePointResult* point;
    Eigen::Matrix3d R_WF;
  };
  std::vector<TableColumn<Entry>> columns;
  const auto add = [&columns](std::string key, std::function<double(const Entry&)> value) {
    columns.push_back({.key = std::move(key), .value = [value](const Entry& e) { return Cell::number(value(e)); }});
  };
  add("x_m", [](const Entry& e) { return e.point->p_tcp_W.x(); });
  add("y_m", [](const Entry& e) { return e.point->p_tcp_W.y(); });
  add("z_m", [](const Entry& e) { return e.point->p_tcp_W.z(); });
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      add(std::string("R_WF_") + std::to_string(i) + std::to_string(j), [i, j](const Entry& e) { return e.R_WF(i, j); });
  for (int j = 0; j < 7; ++j)
    add(std::string("q") + std::to_string(j + 1) + "_rad", [j](const Entry& e) { return e.point->q_mrm_min[j]; });
  add("mrm_kg", [](const Entry& e) { return e.point->mrm_min_kg; });

  const Eigen::Matrix3d R_task = tool_orientation_W(config.tool_yaw_rad);
  std::vector<Entry> entries;
  for (const CubePointResult& r : rows) {
    if (!reachable(r)) continue;
    // the 5-D task leaves the yaw free: the minimiser's own flange orientation (DH model,
    // which the self-motion checked against the robot to 1e-7)
    const Eigen::Matrix3d R =
        config.task == "tool_axis" ? Eigen::Matrix3d(panda_flange_pose_W(PandaDh{}, r.q_mrm_min).linear()) : R_task;
    entries.push_back({&r, R});
  }
  return ResultTable<Entry>(std::move(columns)).csv(entries);
}

std::vector<MinimaEntry> read_minima_csv(const std::filesystem::path& path) {
  const std::string text = read_text_file(path, "minima database");
  if (text.rfind("x_m,y_m,z_m,R_WF_00", 0) != 0) throw InputError(path.string() + ": not a minima database");
  io::check_result_file(path, "minima database");  // a minima.csv, then its sweep's folder complete
  std::istringstream in(text);
  std::vector<MinimaEntry> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1) {
      if (line.rfind("x_m,y_m,z_m,R_WF_00", 0) != 0) throw InputError(path.string() + ": not a minima database");
      continue;
    }
    const auto f = split(line, ',');
    const std::string where = path.string() + ":" + std::to_string(line_no);
    if (f.size() != 20) throw InputError(where + ": expected 20 fields, got " + std::to_string(f.size()));
    std::vector<double> v;
    for (const auto& s : f) {
      v.push_back(parse_field(s, where));
      if (!std::isfinite(v.back())) throw InputError(where + ": expected finite numbers, got '" + s + "'");
    }
    MinimaEntry e;
    e.p_tcp_W = Eigen::Vector3d(v[0], v[1], v[2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) e.R_WF(i, j) = v[3 + 3 * i + j];
    for (int j = 0; j < 7; ++j) e.q[j] = v[12 + j];
    e.mrm_kg = v[19];
    out.push_back(e);
  }
  if (line_no == 0) throw InputError(path.string() + ": empty file, not a minima database");
  return out;
}

}  // namespace mrms::workspace
