// The short-precision number texts of core/error.hpp (issue 22): each one the text printf
// gave where a copy of it used to live, so that replacing the copies changed no output.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"

namespace test_format {

std::string printf_text(const char* format, int precision, double value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, precision, value);
  return buffer;
}

const std::vector<double>& samples() {
  static const std::vector<double> values = [] {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> v = {0.0,    -0.0,   1.0,     -1.0,     0.5,   0.1,     1.0 / 3.0, 2.0 / 3.0, 9.9995, 99999.5,
                             123456, 1e-5,   1.5e-5,  0.000123, 1e15,  1e16,    1e100,     1e-300,    5e-324, 1.7e308,
                             inf,    -inf,   0.99995, 12.345,   0.125, 1234.5,  -987.654,  2.5,       3.5,    1e-4};
    for (double x = 1e-7; x < 1e9; x *= 1.37) {
      v.push_back(x);
      v.push_back(-x * 1.0001);
    }
    return v;
  }();
  return values;
}

TEST(FormatShort, IsPrintfPercentG) {
  for (int significant : {1, 2, 3, 4, 5, 6, 17})
    for (double value : samples())
      EXPECT_EQ(trackline::format_short(value, significant), printf_text("%.*g", significant, value))
          << "value " << trackline::format_number(value) << ", " << significant << " digits";
  EXPECT_EQ(trackline::format_short(std::nan(""), 4), "nan");
}

TEST(FormatFixed, IsPrintfPercentF) {
  for (int decimals : {0, 1, 2, 3, 6})
    for (double value : samples())
      EXPECT_EQ(trackline::format_fixed(value, decimals), printf_text("%.*f", decimals, value))
          << "value " << trackline::format_number(value) << ", " << decimals << " decimals";
}

TEST(FormatBoundDown, RoundsDownSoThePrintedBoundIsAccepted) {
  EXPECT_EQ(trackline::format_bound_down(0.123456, 4), "0.1234");
  EXPECT_EQ(trackline::format_bound_down(9.99999, 4), "9.999");
  EXPECT_EQ(trackline::format_bound_down(12345.0, 4), "1.234e+04");
  EXPECT_EQ(trackline::format_bound_down(2.0, 4), "2");
  for (double value : samples())
    if (std::isfinite(value) && value > 1e-300) {
      const std::string text = trackline::format_bound_down(value, 4);
      EXPECT_LE(std::stod(text), value) << text;
    }
  // Not a positive finite number: the exact text, nothing rounded.
  EXPECT_EQ(trackline::format_bound_down(0.0, 4), "0");
  EXPECT_EQ(trackline::format_bound_down(-1.5, 4), "-1.5");
  EXPECT_EQ(trackline::format_bound_down(std::numeric_limits<double>::infinity(), 4), "inf");
}

}  // namespace test_format
