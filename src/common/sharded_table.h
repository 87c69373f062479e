#pragma once
// Result tables of a run split into shards (`cube sweep --shard K/N`, `collide map
// --shard K/N`) and their merging: one reader and one merger for every sharded tool.
//
// File layout: comment lines "# key: value" (a format name, the total count of items, the
// facts every part of one run shares and, for a part, "shard: K/N"), one column-name line,
// one row per item in index order, the item's index in the first column. A part holds the
// contiguous range shard_range(total, K, N) of the items, so the parts of a run,
// concatenated in shard order, are the single run's rows.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mrms {

// Shard K (1-based) of N.
struct Shard {
  int index{1}, count{1};
};

// "--shard K/N" (integers 1 <= K <= N <= 1e6). Throws InputError naming --shard.
Shard parse_shard_option(const std::string& text);

// The part file of shard K/N: "shard-K-of-N.csv".
std::string shard_file_name(const Shard& s);

// A contiguous part of total items: [begin, end) of shard k (1-based) of n; the blocks'
// sizes differ by at most one. Throws InputError unless 1 <= shard <= count.
struct ShardRange {
  int begin{0}, end{0};
};
ShardRange shard_range(int total, int shard, int count);

// A parsed table: the comment lines' keys and values in file order, the column names and
// the rows' fields as written (so a merge reproduces the text byte for byte).
struct ShardedTable {
  std::string source;  // the file (or what the text came from), for messages
  std::vector<std::pair<std::string, std::string>> meta;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;  // line number of each row in the text (1-based)
  int total{0};
  Shard shard;

  // The value of "# key: value", or empty if absent.
  std::string value(const std::string& key) const;
  // "SOURCE:LINE" of row i, for messages.
  std::string where(std::size_t row) const;
};

// What the reader checks besides the layout.
struct ShardedFormat {
  std::string format;     // the value "# format:" must have, e.g. "mrms-cube-sweep-1"
  std::string kind;       // what the file is, for messages: "cube sweep file", "map part"
  std::string total_key;  // the comment key holding the item count: "points", "directions"
  long long max_total{1000000000};
  // the exact column names, or empty: the first column must be "index" and the columns
  // named in required_columns must be present
  std::vector<std::string> columns;
  std::vector<std::string> required_columns;
};

// Parses the text of one table. Throws InputError naming source and line for a comment
// line without ": ", a key given twice, wrong column names, a row with the wrong number of
// fields, a missing or wrong format line, and a count or shard header that is not an
// integer in range (1 <= total <= max_total, 1 <= K <= N).
ShardedTable parse_sharded_table(const std::string& text, const std::string& source, const ShardedFormat& format);
// As parse_sharded_table, reading the file at path (InputError naming it if unreadable).
ShardedTable read_sharded_table(const std::filesystem::path& path, const ShardedFormat& format);

// The text of a table: its comment lines (in order), column line and rows.
std::string sharded_table_text(const ShardedTable& t);

// Words of the merger's messages, e.g. {"merge", "sweep (config or robot differ)", "point"}.
struct MergeWords {
  std::string what;   // prefix of every message
  std::string other;  // what differs when a part comes from another run
  std::string item;   // singular name of a row
};

// Combines the parts of one run: every part must carry the same comment lines (but the
// shard line) and columns, the same split, every shard exactly once, and each its complete
// range of items in index order. Returns the complete table (no shard line). Throws
// InputError naming the offending part's file otherwise.
ShardedTable merge_sharded_tables(const std::vector<ShardedTable>& parts, const MergeWords& words);

}  // namespace mrms
