// Tests src/common/utf8.h against the UTF-8 definition (RFC 3629): the boundary code
// points of every sequence length, and each way a sequence can be malformed.
#include "src/common/utf8.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "src/common/errors.h"

namespace mrms {
namespace {

TEST(Utf8Test, AcceptsTheBoundariesOfEachLength) {
  for (const char* ok : {"", "plain ascii", "\x7f",          // 1 byte up to U+007F
                         "\xc2\x80", "\xdf\xbf",             // 2 bytes: U+0080, U+07FF
                         "\xe0\xa0\x80", "\xef\xbf\xbf",     // 3 bytes: U+0800, U+FFFF
                         "\xed\x9f\xbf", "\xee\x80\x80",     // around the surrogates
                         "\xf0\x90\x80\x80", "\xf4\x8f\xbf\xbf"})  // 4 bytes: U+10000, U+10FFFF
    EXPECT_TRUE(is_valid_utf8(ok)) << escaped_bytes(ok);
}

TEST(Utf8Test, RejectsEachMalformation) {
  for (const char* bad : {"\x80",              // lone continuation byte
                          "\xc0\xaf", "\xc1\xbf",  // overlong 2-byte forms
                          "\xe0\x80\xaf",      // overlong 3-byte form
                          "\xf0\x80\x80\xaf",  // overlong 4-byte form
                          "\xed\xa0\x80",      // UTF-16 surrogate U+D800
                          "\xf4\x90\x80\x80",  // above U+10FFFF
                          "\xf5\x80\x80\x80", "\xff", "\xfe",
                          "\xc3",              // truncated
                          "a\xe2\x82",         // truncated at the end
                          "\xc3\x28"})         // continuation byte missing
    EXPECT_FALSE(is_valid_utf8(bad)) << escaped_bytes(bad);
}

TEST(Utf8Test, MessagesShowTheBytesEscaped) {
  EXPECT_EQ(escaped_bytes("a\xff\n"), "a\\xFF\\x0A");
  try {
    check_utf8("out\xfe", "--out");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--out: expected UTF-8 text, got 'out\\xFE'");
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
