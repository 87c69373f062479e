// Tests src/common/sharded_table.h: the reader and merger of sharded result tables that
// `cube merge` and `collide map --merge` share. Parts written by hand here (not by the
// tools), so the expected merge is known independently: the single table's rows in order.
#include "src/common/sharded_table.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/common/errors.h"

namespace mrms {
namespace {

ShardedFormat test_format() {
  ShardedFormat f;
  f.format = "test-table-1";
  f.kind = "test table";
  f.total_key = "items";
  f.max_total = 100;
  f.columns = {"index", "value"};
  return f;
}

const MergeWords kWords{"merge", "run (config differs)", "item"};

// the table of items [begin, end) of a total of n, value = 10 * index
std::string table_text(int begin, int end, int n, const std::string& shard = "", const std::string& config = "{}") {
  std::string s = "# format: test-table-1\n# items: " + std::to_string(n) + "\n# config: " + config + "\n";
  if (!shard.empty()) s += "# shard: " + shard + "\n";
  s += "index,value\n";
  for (int i = begin; i < end; ++i) s += std::to_string(i) + "," + std::to_string(10 * i) + "\n";
  return s;
}

ShardedTable part(int k, int n_shards, int n, const std::string& config = "{}") {
  const ShardRange r = shard_range(n, k, n_shards);
  return parse_sharded_table(table_text(r.begin, r.end, n, std::to_string(k) + "/" + std::to_string(n_shards), config),
                             "part" + std::to_string(k) + ".csv", test_format());
}

std::string error_of(const std::vector<ShardedTable>& parts) {
  try {
    merge_sharded_tables(parts, kWords);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string parse_error(const std::string& text) {
  try {
    parse_sharded_table(text, "t.csv", test_format());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ShardedTableTest, ShardRangesPartitionEveryTotal) {
  for (int total : {0, 1, 7, 10, 729}) {
    for (int n : {1, 2, 3, 7, 16}) {
      int next = 0;
      for (int k = 1; k <= n; ++k) {
        const ShardRange r = shard_range(total, k, n);
        EXPECT_EQ(r.begin, next);
        // sizes differ by at most one: floor or ceil of total / n
        EXPECT_GE(r.end - r.begin, total / n);
        EXPECT_LE(r.end - r.begin, (total + n - 1) / n);
        next = r.end;
      }
      EXPECT_EQ(next, total);
    }
  }
  EXPECT_THROW(shard_range(10, 0, 3), InputError);
  EXPECT_THROW(shard_range(10, 4, 3), InputError);
}

TEST(ShardedTableTest, ShardOptionIsStrict) {
  EXPECT_EQ(parse_shard_option("3/8").index, 3);
  EXPECT_EQ(parse_shard_option("3/8").count, 8);
  EXPECT_EQ(shard_file_name({3, 8}), "shard-3-of-8.csv");
  for (const char* bad : {"3", "0/8", "9/8", "1.5/8", "a/8", "3/8/2"}) {
    EXPECT_THROW(parse_shard_option(bad), InputError) << bad;
  }
}

TEST(ShardedTableTest, PartsInAnyOrderMergeToTheSingleTable) {
  const std::string single = table_text(0, 10, 10);
  for (const std::vector<int>& order : {std::vector<int>{1, 2, 3}, {3, 1, 2}, {2, 3, 1}}) {
    std::vector<ShardedTable> parts;
    for (int k : order) parts.push_back(part(k, 3, 10));
    const ShardedTable merged = merge_sharded_tables(parts, kWords);
    EXPECT_EQ(sharded_table_text(merged), single);
    EXPECT_EQ(merged.shard.count, 1);
  }
  // the reader gives back the text it read
  EXPECT_EQ(sharded_table_text(parse_sharded_table(single, "s.csv", test_format())), single);
}

TEST(ShardedTableTest, MissingDuplicateAndForeignPartsAreNamed) {
  // a shard missing: fewer files than the split
  EXPECT_NE(error_of({part(1, 3, 10), part(3, 3, 10)}).find("shard(s) missing: the parts are of a 3-way split, 2 file(s)"),
            std::string::npos);
  // as many files as shards, one given twice: both files named
  const std::string twice = error_of({part(1, 3, 10), part(2, 3, 10), part(2, 3, 10)});
  EXPECT_NE(twice.find("shard 2/3 given twice (part2.csv and part2.csv)"), std::string::npos) << twice;
  // another run's part, and another split
  const std::string other = error_of({part(1, 2, 10), part(2, 2, 10, "{\"other\":1}")});
  EXPECT_NE(other.find("shard 2 (part2.csv) comes from a different run (config differs) than part1.csv"), std::string::npos)
      << other;
  const std::string split = error_of({part(1, 2, 10), part(2, 3, 10), part(3, 3, 10)});
  EXPECT_NE(split.find("parts of different splits (2 shards in part1.csv, 3 in part2.csv)"), std::string::npos) << split;
  EXPECT_NE(error_of({}).find("at least one part"), std::string::npos);
}

TEST(ShardedTableTest, IncompleteOrMisplacedRowsAreNamed) {
  // shard 2 of 2 of 10 items holds 5..9: drop its last row
  std::string text = table_text(5, 9, 10, "2/2");
  const std::string incomplete = error_of({part(1, 2, 10), parse_sharded_table(text, "p2.csv", test_format())});
  EXPECT_NE(incomplete.find("shard 2 (p2.csv) is incomplete (4 of 5 items)"), std::string::npos) << incomplete;
  // rows of shard 1 in shard 2's file
  text = table_text(0, 5, 10, "2/2");
  const std::string misplaced = error_of({part(1, 2, 10), parse_sharded_table(text, "p2.csv", test_format())});
  EXPECT_NE(misplaced.find("shard 2 (p2.csv) has item 0 where 5 belongs (p2.csv:6)"), std::string::npos) << misplaced;
}

TEST(ShardedTableTest, MalformedFilesNameTheLine) {
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 2\nindex,value\n0,1\n1\n").find("t.csv:5: expected 2 fields, got 1"),
            std::string::npos);
  EXPECT_NE(parse_error("# format: other\n# items: 1\nindex,value\n0,1\n").find("expected '# format: test-table-1'"),
            std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 1\nindex,other\n").find("t.csv:3: unexpected column names"),
            std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items 1\n").find("t.csv:2: expected '# key: value'"), std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 1\n# items: 2\nindex,value\n").find("t.csv:3: '# items:' given twice"),
            std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 1000\nindex,value\n").find("items"), std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 4\n# shard: 3/2\nindex,value\n").find("shard"), std::string::npos);
  EXPECT_NE(parse_error("# format: test-table-1\n# items: 4\n").find("no column line"), std::string::npos);
  EXPECT_EQ(parse_error(table_text(0, 2, 2)), "no error");
}

}  // namespace
}  // namespace mrms
