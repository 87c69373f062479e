// Tests src/common/parse.h: integers are parsed strictly (no wrap-around of "-1" into an
// unsigned, no overflow, no exponent or fraction), numbers must be finite, ranges are
// closed and exclude NaN.
#include "src/common/parse.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <string>

#include "src/common/errors.h"

namespace mrms {
namespace {

std::string error_of_integer(const std::string& text, long long lo, long long hi) {
  try {
    parse_integer(text, "--n", lo, hi);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseTest, IntegersWithinTheirRange) {
  EXPECT_EQ(parse_integer("0", "x", 0, 10), 0);
  EXPECT_EQ(parse_integer("10", "x", 0, 10), 10);
  EXPECT_EQ(parse_integer("-5", "x", -5, 5), -5);
  EXPECT_EQ(parse_integer("9223372036854775807", "x", 0, LLONG_MAX), LLONG_MAX);
}

TEST(ParseTest, HostileIntegersAreRefusedNamingTheOption) {
  for (const char* bad : {"-1", "11", "", "-", "1e9", "1.0", " 1", "1 ", "+1", "0x10", "nan", "inf",
                          "18446744073709551615", "9223372036854775808", "99999999999999999999999"}) {
    const std::string e = error_of_integer(bad, 0, 10);
    EXPECT_NE(e.find("--n: expected an integer in [0, 10], got '" + std::string(bad) + "'"), std::string::npos)
        << bad << ": " << e;
  }
}

TEST(ParseTest, RangesAreClosedAndExcludeNan) {
  EXPECT_EQ(check_range(1.0, "x", 1.0, 2.0, "m"), 1.0);
  EXPECT_EQ(check_range(2.0, "x", 1.0, 2.0, "m"), 2.0);
  EXPECT_THROW(check_range(std::nextafter(2.0, 3.0), "x", 1.0, 2.0, "m"), InputError);
  EXPECT_THROW(check_range(std::nan(""), "x", -1e300, 1e300, "m"), InputError);
  try {
    check_range(1e9, "velocity_mps", 0.0, 5.0, "m/s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "velocity_mps: expected a value in [0, 5] m/s, got 1e+09");
  }
}

TEST(ParseTest, NumbersMustBeFinite) {
  for (const char* bad : {"nan", "inf", "-inf", "1e400", "", "1,", "abc"}) EXPECT_THROW(parse_number(bad, "x"), InputError) << bad;
  EXPECT_EQ(parse_number("1e-300", "x"), 1e-300);
}

}  // namespace
}  // namespace mrms
