#include "src/common/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace mrms {
namespace {

TEST(NumberFormatTest, ExactNumberReadsBackAsTheSameDouble) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = exact_number(x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
  }
  EXPECT_EQ(exact_number(0.1), "0.10000000000000001");
  EXPECT_EQ(exact_number(-0.0), "-0");
  EXPECT_EQ(exact_number(std::numeric_limits<double>::denorm_min()), "4.9406564584124654e-324");
}

TEST(NumberFormatTest, DigitsAsPrintfCountsThem) {
  EXPECT_EQ(significant(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(significant(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(significant(123456.0, 3), "1.23e+05");
  EXPECT_EQ(fixed(2.25, 1), "2.2");  // 2.25 is exact: round half to even
  EXPECT_EQ(fixed(-1.0 / 3.0, 3), "-0.333");
  EXPECT_EQ(fixed(1e308, 0).size(), 309u);  // not cut short
  EXPECT_EQ(signed_percent(0.125), "+12.5%");
  EXPECT_EQ(signed_percent(-0.0421, 2), "-4.21%");
  EXPECT_EQ(formatted("%.2e", 12345.0), "1.23e+04");
  EXPECT_EQ(formatted("%.0f mm/s", 149.6), "150 mm/s");
  EXPECT_EQ(formatted("%+.1f %%", 0.25), "+0.2 %");  // 0.25 is exact: round half to even
}

TEST(NumberFormatTest, OneSpellingOfValuesThatAreNotFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double x : {nan, -nan, std::copysign(nan, -1.0)}) {
    EXPECT_EQ(exact_number(x), "nan");
    EXPECT_EQ(significant(x, 4), "nan");
    EXPECT_EQ(fixed(x, 2), "nan");
    EXPECT_EQ(signed_percent(x), "nan");
    EXPECT_EQ(fixed(x, 2, NonFinite::kNotAvailable), "n/a");
  }
  EXPECT_EQ(exact_number(inf), "inf");
  EXPECT_EQ(fixed(-inf, 3), "-inf");
  EXPECT_EQ(signed_percent(inf), "inf");
  EXPECT_EQ(significant(-inf, 9, NonFinite::kNotAvailable), "n/a");
  EXPECT_EQ(formatted("%.0f mm/s", -nan), "nan mm/s");  // the text around the number kept
  EXPECT_EQ(formatted("%+8.3e %% of it", inf, NonFinite::kNotAvailable), "n/a % of it");
  // what it writes reads back: strtod takes every spelling
  EXPECT_TRUE(std::isnan(std::strtod(exact_number(-nan).c_str(), nullptr)));
  EXPECT_EQ(std::strtod(exact_number(-inf).c_str(), nullptr), -inf);
}

}  // namespace
}  // namespace mrms
