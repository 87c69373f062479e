#include "sim/studies/direction_map_files.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/common/parse.h"
#include "src/common/sharded_table.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {

constexpr const char* kSimFormat = "mrms-collide-sim-map-1";

// "nan" without a sign: the reader takes it as "no value"

}  // namespace

std::string eq16_map_csv(const Eq16Map& map) {
  std::ostringstream s;
  const std::string& lo = map.rows.low;
  const std::string& hi = map.rows.high;
  s << "index,lat_deg,lon_deg,u_x,u_y,u_z,rig_ok,leading_ok_" << lo << ",leading_ok_" << hi << ",lead_gap_" << lo
    << "_m,lead_gap_" << hi << "_m,lead_offset_" << lo << "_m,lead_offset_" << hi << "_m,m_u_" << lo << "_kg,m_u_" << hi
    << "_kg,m_u_ratio,m_pendulum_kg,linear_ratio_fixed_pendulum";
  for (const auto& sc : map.rows.scenarios) s << ",eq16_ratio_" << sc;
  s << "\n";
  for (const Eq16MapRow& c : map.cells) {
    s << c.dir.index << "," << significant(c.dir.lat_deg, 9) << "," << significant(c.dir.lon_deg, 9) << "," << significant(c.dir.u_W.x(), 9) << ","
      << significant(c.dir.u_W.y(), 9) << "," << significant(c.dir.u_W.z(), 9) << "," << c.rig_ok << "," << c.lead_min.ok << "," << c.lead_max.ok
      << "," << significant(c.lead_min.lead_gap_m, 9) << "," << significant(c.lead_max.lead_gap_m, 9) << "," << significant(c.lead_min.lead_offset_m, 9) << ","
      << significant(c.lead_max.lead_offset_m, 9) << "," << significant(c.m_u_min_kg, 9) << "," << significant(c.m_u_max_kg, 9) << ","
      << significant(c.m_u_max_kg / c.m_u_min_kg, 9) << "," << significant(c.m_pendulum_kg, 9) << "," << significant(c.linear_ratio_fixed, 9);
    for (double r : c.ratio) s << "," << significant(r, 9);
    s << "\n";
  }
  return s.str();
}

namespace {
std::vector<std::string> sim_columns(const RatioRows& rr) {
  std::vector<std::string> c{"index",          "lat_deg",          "lon_deg",         "u_x",
                             "u_y",            "u_z",              "rig_ok",          "leading_ok_" + rr.low,
                             "leading_ok_" + rr.high, "lead_gap_" + rr.low + "_m", "lead_gap_" + rr.high + "_m"};
  for (const auto& sc : rr.scenarios) {
    for (const std::string& conf : {rr.low, rr.high}) {
      const std::string p = sc + "_" + conf + "_";
      for (const char* f : {"ok", "peak_300hz_N", "peak_full_N", "eq16_mu_N", "m_u_kg", "m_pendulum_kg"})
        c.push_back(p + f);
    }
    for (const char* f : {"ratio_300hz_", "ratio_full_", "ratio_eq16_"}) c.push_back(f + sc);
  }
  c.push_back("status");
  return c;
}
std::string csv_text_field(std::string s) {
  for (char& ch : s)
    if (ch == ',' || ch == '\n' || ch == '\r') ch = ';';
  return s;
}
}  // namespace

std::string sim_map_csv(const std::vector<SimMapRow>& rows, const RatioRows& rr, const std::string& header_json,
                        int total, int shard, int shard_count) {
  SimMapCsv csv;
  csv.header_json = header_json;
  csv.total = total;
  csv.shard = shard;
  csv.shard_count = shard_count;
  csv.columns = sim_columns(rr);
  for (const SimMapRow& r : rows) {
    std::vector<std::string> f{std::to_string(r.dir.index), exact_number(r.dir.lat_deg), exact_number(r.dir.lon_deg), exact_number(r.dir.u_W.x()),
                               exact_number(r.dir.u_W.y()), exact_number(r.dir.u_W.z()), r.rig_ok ? "1" : "0", r.lead_min.ok ? "1" : "0",
                               r.lead_max.ok ? "1" : "0", exact_number(r.lead_min.lead_gap_m), exact_number(r.lead_max.lead_gap_m)};
    std::string status;
    for (size_t s = 0; s < rr.scenarios.size(); ++s) {
      for (const SimCell* c : {&r.q_min[s], &r.q_max[s]}) {
        f.push_back(c->ok ? "1" : "0");
        for (double x : {c->peak_300hz_N, c->peak_full_N, c->predicted_mu_N, c->m_u_kg, c->m_pendulum_kg}) f.push_back(exact_number(x));
        if (!c->ok && status.empty()) status = c->status;
      }
      // a ratio exists only where both replays ran and the q_min force is positive (a run
      // without contact or an unstable one has none); the reader takes "nan" as "no value"
      const SimCell &lo = r.q_min[s], &hi = r.q_max[s];
      const auto ratio = [&](double a, double b) {
        const double x = a / b;
        return lo.ran && hi.ran && b > 0.0 && std::isfinite(x) ? exact_number(x) : std::string("nan");
      };
      f.push_back(ratio(hi.peak_300hz_N, lo.peak_300hz_N));
      f.push_back(ratio(hi.peak_full_N, lo.peak_full_N));
      f.push_back(ratio(hi.predicted_mu_N, lo.predicted_mu_N));
    }
    f.push_back(csv_text_field(status.empty() ? "ok" : status));
    csv.rows.push_back(f);
  }
  return sim_map_csv_text(csv);
}

namespace {
// the simulated map as the shared table of sharded results (src/common/sharded_table.h)
ShardedFormat sim_map_format() {
  ShardedFormat f;
  f.format = kSimFormat;
  f.kind = "map part";
  f.total_key = "directions";
  // the columns named after the experiment's postures and scenarios are checked against the
  // experiment (check_sim_map_columns), which the file alone does not name
  f.required_columns = {"index", "lat_deg", "lon_deg", "rig_ok", "status"};
  return f;
}

ShardedTable sim_map_table(const SimMapCsv& csv) {
  ShardedTable t;
  t.source = csv.source;
  t.meta = {{"format", kSimFormat}, {"directions", std::to_string(csv.total)}, {"config", csv.header_json}};
  if (csv.shard_count != 1) t.meta.emplace_back("shard", std::to_string(csv.shard) + "/" + std::to_string(csv.shard_count));
  t.columns = csv.columns;
  t.rows = csv.rows;
  t.total = csv.total;
  t.shard = {csv.shard, csv.shard_count};
  return t;
}

SimMapCsv sim_map_from_table(const ShardedTable& t) {
  SimMapCsv csv;
  csv.source = t.source;
  csv.header_json = t.value("config");
  csv.total = t.total;
  csv.shard = t.shard.index;
  csv.shard_count = t.shard.count;
  csv.columns = t.columns;
  csv.rows = t.rows;
  return csv;
}
}  // namespace

std::string sim_map_csv_text(const SimMapCsv& csv) { return sharded_table_text(sim_map_table(csv)); }

SimMapCsv read_sim_map_csv(const std::string& path) { return sim_map_from_table(read_sharded_table(path, sim_map_format())); }

int sim_column(const SimMapCsv& csv, const std::string& name) {
  const auto it = std::find(csv.columns.begin(), csv.columns.end(), name);
  if (it == csv.columns.end())
    throw InputError(csv.source + ": the simulated map has no column '" + name +
                     "'; expected the columns of this experiment's map (its postures and scenarios): was it made with "
                     "another experiment file?");
  return static_cast<int>(it - csv.columns.begin());
}

void check_sim_map_columns(const SimMapCsv& csv, const RatioRows& rr) {
  for (const std::string& c : sim_columns(rr)) sim_column(csv, c);
}

double sim_number(const SimMapCsv& csv, size_t row, const std::string& column) {
  const std::string& f = csv.rows.at(row)[static_cast<size_t>(sim_column(csv, column))];
  if (f == "nan") return NAN;
  return parse_number(f, "simulated map column " + column);
}

SimMapCsv parse_sim_map_csv(const std::string& text, const std::string& path) {
  return sim_map_from_table(parse_sharded_table(text, path, sim_map_format()));
}

SimMapCsv merge_sim_map_parts(const std::vector<SimMapCsv>& parts) {
  std::vector<ShardedTable> tables;
  for (const SimMapCsv& p : parts) tables.push_back(sim_map_table(p));
  return sim_map_from_table(merge_sharded_tables(tables, {"map merge", "map (config differs)", "direction"}));
}

}  // namespace mrms::studies
