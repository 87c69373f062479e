// Tests src/io/yaml_section.h: each read names the file and the key path, a missing key
// lists the keys not read yet, finish() rejects unread keys listing the valid ones (read
// or asked about), integers are whole numbers.
#include "src/io/yaml_section.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "src/common/errors.h"

namespace mrms::io {
namespace {

const std::string kSource = "doc.yaml";

// The InputError message of f on a Section over text ("" when nothing is thrown).
std::string error_of(const std::string& text, const std::function<void(Section&)>& f) {
  try {
    Section s(YAML::Load(text), "top", kSource);
    f(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlSectionTest, IntegerAcceptsWholeNumbersOnly) {
  int got = 0;
  EXPECT_EQ(error_of("n: 3\n", [&](Section& s) { got = s.integer("n"); }), "");
  EXPECT_EQ(got, 3);
  EXPECT_EQ(error_of("n: 1e3\n", [&](Section& s) { got = s.integer("n"); }), "");
  EXPECT_EQ(got, 1000);
  EXPECT_EQ(error_of("n: 2.5\n", [](Section& s) { s.integer("n"); }), "doc.yaml: top.n: expected an integer, got 2.5");
  EXPECT_EQ(error_of("n: 2e9\n", [](Section& s) { s.integer("n"); }), "doc.yaml: top.n: expected an integer, got 2e9");
  EXPECT_EQ(error_of("n: three\n", [](Section& s) { s.integer("n"); }), "doc.yaml: top.n: expected a number, got 'three'");
}

TEST(YamlSectionTest, FinishListsTheKeysReadAndTheOptionalOnesAskedAbout) {
  // an optional key that is absent still counts as valid: the typo's message names it
  const auto f = [](Section& s) {
    if (s.has("grid_points")) s.integer("grid_points");
    s.number("side_m");
    s.finish();
  };
  EXPECT_EQ(error_of("side_m: 1\ngrid_point: 3\n", f),
            "doc.yaml: top.grid_point: unknown key (valid here: grid_points, side_m)");
  EXPECT_EQ(error_of("side_m: 1\ngrid_points: 3\n", f), "");
}

TEST(YamlSectionTest, MissingKeyListsTheKeysNotReadYet) {
  EXPECT_EQ(error_of("sied_m: 1\n", [](Section& s) { s.number("side_m"); }),
            "doc.yaml: top.side_m: missing (required); not yet read here: top.sied_m");
}

}  // namespace
}  // namespace mrms::io
