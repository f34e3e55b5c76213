#include "core/util/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace automode {
namespace {

// ---- format_shortest: the shortest text that reads back to the same double ----------------------

TEST(NumberFormat, ShortestSimpleValues) {
  EXPECT_EQ(format_shortest(0.25), "0.25");
  EXPECT_EQ(format_shortest(5.0), "5");
  EXPECT_EQ(format_shortest(3.97), "3.97");
  EXPECT_EQ(format_shortest(0.1), "0.1");
  EXPECT_EQ(format_shortest(-2.5), "-2.5");
  EXPECT_EQ(format_shortest(10.5), "10.5");
  EXPECT_EQ(format_shortest(100.0), "100");
}

TEST(NumberFormat, ShortestZeroHasNoSign) {
  EXPECT_EQ(format_shortest(0.0), "0");
  EXPECT_EQ(format_shortest(-0.0), "0");
}

TEST(NumberFormat, ShortestUsesExponentForSmallValues) { EXPECT_EQ(format_shortest(1e-7), "1e-07"); }

TEST(NumberFormat, ShortestKeepsEveryDigitNeeded) {
  // 0.1 + 0.2 is not 0.3: 17 significant digits are needed
  EXPECT_EQ(format_shortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_shortest(1.0 / 3), "0.3333333333333333");
}

TEST(NumberFormat, ShortestRoundTrips) {
  const double values[] = {0.1 + 0.2, 1.0 / 3, 2.0 / 3, 1e-300, 123456789.125, 4.99, 0.35, 5.25,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                           -7.0 / 9, 1e22, 0.05};
  for (double v : values) {
    const std::string text = format_shortest(v);
    const auto back = parse_real(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_EQ(*back, v) << text;
  }
}

// ---- format_stream_default: what `std::cout << x` prints ("%g": 6 significant digits) ----------

TEST(NumberFormat, StreamDefault) {
  EXPECT_EQ(format_stream_default(0.25), "0.25");
  EXPECT_EQ(format_stream_default(10.5), "10.5");
  EXPECT_EQ(format_stream_default(5.0), "5");
  EXPECT_EQ(format_stream_default(0.0), "0");
  EXPECT_EQ(format_stream_default(3.97), "3.97");
  EXPECT_EQ(format_stream_default(1.0 / 3), "0.333333");         // 6 significant digits
  EXPECT_EQ(format_stream_default(2.0 / 3), "0.666667");         // rounded
  EXPECT_EQ(format_stream_default(100000.0), "100000");          // exponent 5 < 6: fixed
  EXPECT_EQ(format_stream_default(1234567.0), "1.23457e+06");    // exponent 6: scientific
  EXPECT_EQ(format_stream_default(0.0001), "0.0001");            // exponent −4: fixed
  EXPECT_EQ(format_stream_default(0.00001), "1e-05");            // exponent −5: scientific
  EXPECT_EQ(format_stream_default(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_stream_default(-0.35), "-0.35");
}

// ---- parse_real: VALUE = optional sign, digits, optional fraction, optional exponent ----------

TEST(NumberFormat, ParseRealAcceptsDecimalForms) {
  EXPECT_EQ(parse_real("1e3"), 1000.0);
  EXPECT_EQ(parse_real("1E3"), 1000.0);
  EXPECT_EQ(parse_real("2.5e-1"), 0.25);
  EXPECT_EQ(parse_real("0.25"), 0.25);
  EXPECT_EQ(parse_real("-0.25"), -0.25);
  EXPECT_EQ(parse_real("+0.25"), 0.25);
  EXPECT_EQ(parse_real("5"), 5.0);
  EXPECT_EQ(parse_real("007"), 7.0);
  EXPECT_EQ(parse_real("3.97"), 3.97);
  EXPECT_EQ(parse_real("1e+2"), 100.0);
}

TEST(NumberFormat, ParseRealRefusesNonNumbers) {
  EXPECT_FALSE(parse_real(""));
  EXPECT_FALSE(parse_real("abc"));
  EXPECT_FALSE(parse_real("1.2.3"));
  EXPECT_FALSE(parse_real("inf"));
  EXPECT_FALSE(parse_real("-inf"));
  EXPECT_FALSE(parse_real("nan"));
  EXPECT_FALSE(parse_real("infinity"));
  EXPECT_FALSE(parse_real("0x10"));
  EXPECT_FALSE(parse_real("+"));
  EXPECT_FALSE(parse_real("-"));
  EXPECT_FALSE(parse_real("1e"));
  EXPECT_FALSE(parse_real("e3"));
  EXPECT_FALSE(parse_real("1,5"));
}

TEST(NumberFormat, ParseRealRefusesTrailingOrLeadingText) {
  EXPECT_FALSE(parse_real("1.5x"));
  EXPECT_FALSE(parse_real("2abc"));
  EXPECT_FALSE(parse_real(" 1"));
  EXPECT_FALSE(parse_real("1 "));
  EXPECT_FALSE(parse_real("--s0"));
  EXPECT_FALSE(parse_real("1-2"));
}

TEST(NumberFormat, ParseRealAllowsOneSignOnly) {
  // "optional sign": a single + or −
  EXPECT_FALSE(parse_real("+-1"));
  EXPECT_FALSE(parse_real("-+1"));
  EXPECT_FALSE(parse_real("++1"));
  EXPECT_FALSE(parse_real("--1"));
}

TEST(NumberFormat, ParseRealRefusesOverflow) {
  // not a finite double
  EXPECT_FALSE(parse_real("1e999"));
}

// ---- parse_integral: "2.0" is 2, "2.5" is not an integer (modules-and-fsm.md §5.3) -------------

TEST(NumberFormat, ParseIntegral) {
  EXPECT_EQ(parse_integral("2"), 2L);
  EXPECT_EQ(parse_integral("2.0"), 2L);
  EXPECT_EQ(parse_integral("-3"), -3L);
  EXPECT_EQ(parse_integral("0"), 0L);
  EXPECT_EQ(parse_integral("1e2"), 100L);
  EXPECT_EQ(parse_integral("+4"), 4L);
}

TEST(NumberFormat, ParseIntegralRefusesFractionsAndNonNumbers) {
  EXPECT_FALSE(parse_integral("2.5"));
  EXPECT_FALSE(parse_integral("0.1"));
  EXPECT_FALSE(parse_integral("-1.5"));
  EXPECT_FALSE(parse_integral("abc"));
  EXPECT_FALSE(parse_integral(""));
  EXPECT_FALSE(parse_integral("2x"));
  EXPECT_FALSE(parse_integral("inf"));
}

TEST(NumberFormat, Uint64TakesDigitsOnlyWithinSixtyFourBits) {
  EXPECT_EQ(parse_uint64("0"), 0u);
  EXPECT_EQ(parse_uint64("18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"", "18446744073709551616", "99999999999999999999", "-1", "+1", " 1", "1 ", "1e3", "0x10"})
    EXPECT_FALSE(parse_uint64(bad)) << bad;
}

}  // namespace
}  // namespace automode
