#include "src/common/utf8.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "src/common/errors.h"

namespace mrms {
namespace {

TEST(Utf8Test, TableOfWellAndIllFormedSequences) {
  struct Case {
    std::string text;
    bool valid;
  };
  // boundary cases of RFC 3629 / Unicode table 3-7
  const std::vector<Case> cases = {
      {"", true},
      {"panda_link7", true},
      {"gr\xC3\xBC\xC3\x9F", true},           // U+00FC U+00DF
      {"\xE2\x82\xAC", true},                 // U+20AC, 3 bytes
      {"\xF0\x9F\xA4\x96", true},             // U+1F916, 4 bytes
      {"\xF4\x8F\xBF\xBF", true},             // U+10FFFF, the last code point
      {"\xED\x9F\xBF", true},                 // U+D7FF, just below the surrogates
      {"\xEE\x80\x80", true},                 // U+E000, just above them
      {"\x80", false},                        // lone continuation byte
      {"\xC3", false},                        // truncated 2-byte sequence
      {"\xC0\xAF", false},                    // overlong '/'
      {"\xC1\xBF", false},                    // overlong
      {"\xE0\x80\xAF", false},                // overlong 3-byte
      {"\xED\xA0\x80", false},                // U+D800, a surrogate
      {"\xF0\x80\x80\xAF", false},            // overlong 4-byte
      {"\xF4\x90\x80\x80", false},            // U+110000, beyond Unicode
      {"\xF5\x80\x80\x80", false},            // lead byte never used
      {"\xFF", false},
      {"link\xE2\x82", false},                // truncated at the end
      {"\xE2\x28\xA1", false},                // bad continuation
  };
  for (const Case& c : cases) {
    EXPECT_EQ(is_valid_utf8(c.text), c.valid) << ::testing::PrintToString(c.text);
    if (c.valid) {
      EXPECT_NO_THROW(require_utf8(c.text, "name"));
    } else {
      EXPECT_THROW(require_utf8(c.text, "name"), InputError);
    }
  }
}

TEST(Utf8Test, MessageNamesTheInputAndTheByte) {
  try {
    require_utf8("ab\xFF", "URDF link name");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("URDF link name"), std::string::npos) << m;
    EXPECT_NE(m.find("0xFF at byte 3"), std::string::npos) << m;
  }
}

// An independent route: nlohmann's JSON writer has its own UTF-8 decoder, and it is the
// writer these checks protect. Random short strings over the bytes that matter (ASCII,
// continuation bytes, every lead byte), fixed seed.
TEST(Utf8Test, AgreesWithTheJsonWriterOnRandomBytes) {
  std::mt19937_64 rng(11);
  const std::string alphabet = std::string("a/") + "\x80\x8F\x90\x9F\xA0\xBF\xC0\xC1\xC2\xDF\xE0\xE1\xED\xEE\xEF\xF0\xF1\xF4\xF5\xFF";
  std::uniform_int_distribution<size_t> pick(0, alphabet.size() - 1), length(0, 6);
  int valid = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string s(length(rng), ' ');
    for (char& ch : s) ch = alphabet[pick(rng)];
    bool json_ok = true;
    try {
      (void)nlohmann::json(s).dump();
    } catch (const nlohmann::json::type_error&) {
      json_ok = false;
    }
    ASSERT_EQ(is_valid_utf8(s), json_ok) << ::testing::PrintToString(s);
    valid += json_ok;
  }
  // both outcomes must be exercised for the agreement to mean anything
  EXPECT_GT(valid, 1000);
  EXPECT_LT(valid, 19000);
}

}  // namespace
}  // namespace mrms
