#include "src/common/sharded_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/errors.h"
#include "src/common/parse.h"
#include "src/common/text_file.h"

namespace mrms {
namespace {

constexpr long long kMaxShards = 1000000;

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

// the comment lines that every part of one run shares: all but the shard line
std::vector<std::pair<std::string, std::string>> shared_meta(const ShardedTable& t) {
  std::vector<std::pair<std::string, std::string>> m;
  for (const auto& kv : t.meta)
    if (kv.first != "shard") m.push_back(kv);
  return m;
}

}  // namespace

Shard parse_shard_option(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard: expected K/N (e.g. 3/8), got '" + text + "'");
  const double k = parse_number(text.substr(0, slash), "--shard K");
  const double n = parse_number(text.substr(slash + 1), "--shard N");
  if (k != std::floor(k) || n != std::floor(n) || n < 1 || k < 1 || k > n || n > kMaxShards)
    throw InputError("--shard: expected integers 1 <= K <= N, got '" + text + "'");
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::string shard_file_name(const Shard& s) {
  return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".csv";
}

ShardRange shard_range(int total, int shard, int count) {
  if (count < 1 || shard < 1 || shard > count) {
    throw InputError("--shard: expected K/N with 1 <= K <= N, got " + std::to_string(shard) + "/" +
                     std::to_string(count));
  }
  const auto edge = [&](int k) { return static_cast<int>(static_cast<long long>(total) * k / count); };
  return {edge(shard - 1), edge(shard)};
}

std::string ShardedTable::value(const std::string& key) const {
  for (const auto& [k, v] : meta)
    if (k == key) return v;
  return {};
}

std::string ShardedTable::where(std::size_t row) const { return source + ":" + std::to_string(row_lines.at(row)); }

ShardedTable parse_sharded_table(const std::string& text, const std::string& source, const ShardedFormat& f) {
  ShardedTable t;
  t.source = source;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_columns = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no);
    if (line.rfind("# ", 0) == 0) {
      const size_t colon = line.find(": ");
      if (colon == std::string::npos) throw InputError(where + ": expected '# key: value'");
      std::string key = line.substr(2, colon - 2);
      if (std::any_of(t.meta.begin(), t.meta.end(), [&](const auto& kv) { return kv.first == key; }))
        throw InputError(where + ": '# " + key + ":' given twice");
      t.meta.emplace_back(std::move(key), line.substr(colon + 2));
      continue;
    }
    auto fields = split_fields(line);
    if (!have_columns) {
      if (!f.columns.empty() && fields != f.columns)
        throw InputError(where + ": unexpected column names (not a " + f.kind + " of this version)");
      if (f.columns.empty() && (fields.empty() || fields[0] != "index"))
        throw InputError(where + ": expected the column line (starting with 'index')");
      t.columns = std::move(fields);
      have_columns = true;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw InputError(where + ": expected " + std::to_string(t.columns.size()) + " fields, got " +
                       std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
    t.row_lines.push_back(line_no);
  }
  if (t.value("format") != f.format)
    throw InputError(source + ": expected '# format: " + f.format + "' (not a " + f.kind + "?)");
  if (!have_columns) throw InputError(source + ": no column line");
  for (const auto& c : f.required_columns)
    if (std::find(t.columns.begin(), t.columns.end(), c) == t.columns.end())
      throw InputError(source + ": expected a column '" + c + "' (not a " + f.kind + " of this version)");
  t.total = static_cast<int>(parse_integer(t.value(f.total_key), source + ": " + f.total_key, 1, f.max_total));
  const std::string shard = t.value("shard");
  if (!shard.empty()) {
    const size_t slash = shard.find('/');
    if (slash == std::string::npos) throw InputError(source + ": expected '# shard: K/N', got '" + shard + "'");
    t.shard.count = static_cast<int>(parse_integer(shard.substr(slash + 1), source + ": shard N", 1, kMaxShards));
    t.shard.index = static_cast<int>(parse_integer(shard.substr(0, slash), source + ": shard K", 1, t.shard.count));
  }
  return t;
}

ShardedTable read_sharded_table(const std::filesystem::path& path, const ShardedFormat& f) {
  return parse_sharded_table(read_text_file(path, f.kind), path.string(), f);
}

std::string sharded_table_text(const ShardedTable& t) {
  std::ostringstream out;
  for (const auto& [k, v] : t.meta) out << "# " << k << ": " << v << "\n";
  for (size_t i = 0; i < t.columns.size(); ++i) out << (i ? "," : "") << t.columns[i];
  out << "\n";
  for (const auto& r : t.rows) {
    for (size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
    out << "\n";
  }
  return out.str();
}

ShardedTable merge_sharded_tables(const std::vector<ShardedTable>& parts, const MergeWords& w) {
  if (parts.empty()) throw InputError(w.what + ": expected at least one part file");
  const ShardedTable& first = parts[0];
  const int count = first.shard.count;
  if (static_cast<size_t>(count) > parts.size()) {
    throw InputError(w.what + ": shard(s) missing: the parts are of a " + std::to_string(count) + "-way split, " +
                     std::to_string(parts.size()) + " file(s) given");
  }
  const auto shared = shared_meta(first);
  std::vector<const ShardedTable*> by_shard(static_cast<size_t>(count) + 1, nullptr);
  for (const ShardedTable& p : parts) {
    const std::string name = "shard " + std::to_string(p.shard.index) + " (" + p.source + ")";
    if (shared_meta(p) != shared || p.columns != first.columns || p.total != first.total)
      throw InputError(w.what + ": " + name + " comes from a different " + w.other + " than " + first.source);
    if (p.shard.count != count) {
      throw InputError(w.what + ": parts of different splits (" + std::to_string(count) + " shards in " + first.source +
                       ", " + std::to_string(p.shard.count) + " in " + p.source + ")");
    }
    const ShardedTable*& slot = by_shard[static_cast<size_t>(p.shard.index)];
    if (slot) {
      throw InputError(w.what + ": shard " + shard_text(p.shard) + " given twice (" + slot->source + " and " + p.source +
                       ")");
    }
    slot = &p;
    const ShardRange range = shard_range(p.total, p.shard.index, count);
    if (static_cast<int>(p.rows.size()) != range.end - range.begin) {
      throw InputError(w.what + ": " + name + " is incomplete (" + std::to_string(p.rows.size()) + " of " +
                       std::to_string(range.end - range.begin) + " " + w.item + "s)");
    }
    for (size_t i = 0; i < p.rows.size(); ++i) {
      const std::string expected = std::to_string(range.begin + static_cast<int>(i));
      if (p.rows[i][0] != expected) {
        throw InputError(w.what + ": " + name + " has " + w.item + " " + p.rows[i][0] + " where " + expected +
                         " belongs (" + p.where(i) + ")");
      }
    }
  }
  for (int k = 1; k <= count; ++k) {
    if (!by_shard[static_cast<size_t>(k)])
      throw InputError(w.what + ": shard " + shard_text({k, count}) + " is missing");
  }
  // contiguous ranges in shard order are the items in index order
  ShardedTable out;
  out.source = "merged parts";
  out.meta = shared;
  out.columns = first.columns;
  out.total = first.total;
  for (int k = 1; k <= count; ++k) {
    const ShardedTable& p = *by_shard[static_cast<size_t>(k)];
    out.rows.insert(out.rows.end(), p.rows.begin(), p.rows.end());
    out.row_lines.insert(out.row_lines.end(), p.row_lines.begin(), p.row_lines.end());
  }
  return out;
}

}  // namespace mrms
