// Tests src/io/yaml_file.h: every reader of user YAML refuses duplicate and complex
// keys, invalid UTF-8, directories and alias bombs with a message naming the file and the
// key path, never a crash or a silent first-or-last-wins.
#include "src/io/yaml_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "src/common/errors.h"
#include "tests/support/tool_run.h"

namespace mrms::io {
namespace {

std::string error_of_text(const std::string& text) {
  try {
    parse_yaml_text(text, "doc.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_file(const std::filesystem::path& p) {
  try {
    load_yaml_file(p.string(), "config file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct TextCase {
  const char* name;
  std::string text;
  std::string expected;  // substring of the message (key path and what is wrong)
};

TEST(YamlFileTest, HostileDocumentsAreRefusedNamingTheKeyPath) {
  const TextCase cases[] = {
      {"top-level duplicate", "a: 1\nb: 2\na: 3\n", "doc.yaml: a: duplicate key"},
      {"nested duplicate", "outer:\n  x: 1\n  x: 2\n", "doc.yaml: outer.x: duplicate key"},
      {"duplicate in a list item", "rows:\n  - {k: 1}\n  - {k: 1, k: 2}\n", "doc.yaml: rows[1].k: duplicate key"},
      {"flow mapping duplicate", "{p: 1, p: 1}\n", "doc.yaml: p: duplicate key"},
      {"complex key", "? [a, b]\n: 1\n", "doc.yaml: top level: complex mapping key"},
      {"complex key below", "s:\n  ? {x: 1}\n  : 2\n", "doc.yaml: s: complex mapping key"},
      {"invalid UTF-8 value", "name: \"ab\xff\"\n", "doc.yaml: name: expected UTF-8 text, got 'ab\\xFF'"},
      {"invalid UTF-8 key", "\"k\xc3\x28\": 1\n", "key 'k\\xC3(': expected UTF-8 text"},
      {"overlong UTF-8", "n: \"\xc0\xaf\"\n", "doc.yaml: n: expected UTF-8 text"},
      {"UTF-16 surrogate", "n: \"\xed\xa0\x80\"\n", "doc.yaml: n: expected UTF-8 text"},
      {"bad syntax", "a: [1, 2\n", "doc.yaml: not valid YAML"},
  };
  for (const TextCase& c : cases) EXPECT_NE(error_of_text(c.text).find(c.expected), std::string::npos) << c.name << ": " << error_of_text(c.text);
}

TEST(YamlFileTest, WellFormedDocumentsPass) {
  // valid multi-byte UTF-8, the same key in different mappings, anchors used a few times
  EXPECT_EQ(error_of_text("name: \"Kraft \xc3\xa4 \xe2\x82\xac \xf0\x9f\x98\x80\"\na: {x: 1}\nb: {x: 1}\n"), "");
  EXPECT_EQ(error_of_text("base: &b [1, 2]\nq: *b\nr: *b\n"), "");
  EXPECT_EQ(error_of_text(""), "");
}

TEST(YamlFileTest, FilesAreRefusedByName) {
  const auto dir = mrms::testing::fresh_temp_dir("yaml_file_test");
  std::filesystem::create_directories(dir);
  const struct {
    const char* name;
    std::filesystem::path path;
    std::string expected;
  } cases[] = {
      {"directory", dir, "config file '" + dir.string() + "' is a directory"},
      {"missing", dir / "missing.yaml", "cannot read config file '" + (dir / "missing.yaml").string() + "'"},
      {"complex key", mrms::testing::test_data("yaml/complex_key.yaml"), "complex_key.yaml: top level: complex mapping key"},
      {"nested duplicate", mrms::testing::test_data("yaml/nested_duplicate.yaml"), "nested_duplicate.yaml: outer.list[0].x: duplicate key"},
      {"alias bomb", mrms::testing::test_data("yaml/alias_bomb.yaml"), "alias_bomb.yaml: too many YAML nodes"},
  };
  for (const auto& c : cases) EXPECT_NE(error_of_file(c.path).find(c.expected), std::string::npos) << c.name << ": " << error_of_file(c.path);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrms::io
