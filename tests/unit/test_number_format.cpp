// The shared number formats (lib/puma560/output/number_format.hpp) print what printf printed
// before them, byte for byte: every JSON, CSV and Markdown output depends on it.
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "puma560/output/number_format.hpp"

namespace puma {
namespace {

std::string printf_text(const char* format, double x) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// Values where printf and a shortest-round-trip formatter part ways: signed zero, extremes,
// subnormals, non-terminating binary fractions, halfway cases of rounding, exactly
// representable large integers, the exponent threshold of %g, and the non-finite values.
const std::vector<double>& tricky_values() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<double> v = {0.0,
                                        -0.0,
                                        1e-300,
                                        -1e-300,
                                        1e300,
                                        0.1,
                                        -0.1,
                                        1.0 / 3.0,
                                        2.0 / 3.0,
                                        0.5,
                                        2.5,
                                        1.25,
                                        0.125,
                                        0.0005,
                                        0.00015,
                                        1e-5,
                                        1e-4,
                                        123456.5,
                                        999999.5,
                                        1e15,
                                        1e16,
                                        1e17,
                                        1e21,
                                        9007199254740993.0,
                                        123456789012345678.0,
                                        4.9406564584124654e-324,
                                        2.2250738585072014e-308,
                                        1.7976931348623157e308,
                                        3.141592653589793,
                                        -2.718281828459045,
                                        inf,
                                        -inf,
                                        std::numeric_limits<double>::quiet_NaN()};
  return v;
}

TEST(NumberFormat, RoundTripIsPrintfPercentPoint17g) {
  for (double x : tricky_values()) EXPECT_EQ(round_trip(x), printf_text("%.17g", x)) << x;
  EXPECT_EQ(round_trip(0.1), "0.10000000000000001");
  EXPECT_EQ(round_trip(-0.0), "-0");
  EXPECT_EQ(round_trip(1e21), "1e+21");
}

TEST(NumberFormat, SignificantIsPrintfPercentG) {
  const char* formats[] = {"%.1g", "%.2g", "%.3g", "%.4g", "%.6g", "%.9g", "%.17g"};
  const int digits[] = {1, 2, 3, 4, 6, 9, 17};
  for (int k = 0; k < 7; ++k)
    for (double x : tricky_values())
      EXPECT_EQ(significant(x, digits[k]), printf_text(formats[k], x)) << formats[k] << " " << x;
  EXPECT_EQ(significant(0.000123456, 3), "0.000123");
  EXPECT_EQ(significant(999999.5, 6), "1e+06");
}

TEST(NumberFormat, FixedIsPrintfPercentF) {
  const char* formats[] = {"%.0f", "%.1f", "%.2f", "%.3f", "%.6f"};
  const int decimals[] = {0, 1, 2, 3, 6};
  for (int k = 0; k < 5; ++k)
    for (double x : tricky_values())
      EXPECT_EQ(fixed(x, decimals[k]), printf_text(formats[k], x)) << formats[k] << " " << x;
  EXPECT_EQ(fixed(2.5, 0), "2");  // round half to even, as printf
  EXPECT_EQ(fixed(-0.0001, 2), "-0.00");
}

TEST(NumberFormat, ScientificIsPrintfPercentE) {
  const char* formats[] = {"%.1e", "%.2e", "%.3e", "%.4e"};
  for (int k = 0; k < 4; ++k)
    for (double x : tricky_values())
      EXPECT_EQ(scientific(x, k + 1), printf_text(formats[k], x)) << formats[k] << " " << x;
  EXPECT_EQ(scientific(12345, 2), "1.23e+04");
  EXPECT_EQ(scientific(1e-300, 1), "1.0e-300");
}

TEST(NumberFormat, WithoutNegativeZeroTurnsOnlyMinusZeroIntoZero) {
  EXPECT_EQ(round_trip(without_negative_zero(-0.0)), "0");
  EXPECT_EQ(round_trip(without_negative_zero(-1e-300)), "-1e-300");
  EXPECT_EQ(round_trip(without_negative_zero(-0.1)), "-0.10000000000000001");
  EXPECT_EQ(round_trip(without_negative_zero(2.5)), "2.5");
}

}  // namespace
}  // namespace puma
