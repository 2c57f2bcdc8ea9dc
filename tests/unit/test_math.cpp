// core/math.hpp: the simulation's elementary functions (docs/model.md M0a) are SLEEF's
// deterministic ones, within SLEEF's stated bound of the exact value, and the one-value form
// the scalar code calls gives bitwise what SLEEF's portable one-lane form gives, on every
// input class (the property the lanes rely on, issue 26 requirement 2).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "trackline/core/math.hpp"

namespace test_math {

using namespace trackline;

/// Error of `value` against the exact `reference` in units of the last place of the reference
/// (the reference in long double: 64 bits of mantissa, 11 more than a double).
double ulp_error(double value, long double reference) {
  const double rounded = static_cast<double>(reference);
  if (std::isinf(rounded)) return value == rounded ? 0.0 : std::numeric_limits<double>::infinity();
  const double ulp = std::nextafter(std::abs(rounded), std::numeric_limits<double>::infinity()) - std::abs(rounded);
  return static_cast<double>(std::abs(static_cast<long double>(value) - reference) / ulp);
}

/// Random arguments of many magnitudes: |x| from 2^-20 to 2^max_exponent, both signs.
std::vector<double> arguments(int max_exponent, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-20, max_exponent);
  std::vector<double> x(count);
  for (double& v : x) v = (random() & 1 ? -1.0 : 1.0) * std::ldexp(mantissa(random), exponent(random));
  return x;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

constexpr std::size_t count = 200000;

TEST(Math, WithinSleefsBoundOfTheExactValue) {
  double worst_sin = 0, worst_cos = 0, worst_tan = 0, worst_sincos = 0, worst_atan = 0, worst_exp = 0, worst_tanh = 0;
  for (double x : arguments(10, count, 1)) {
    const long double lx = x;
    worst_sin = std::max(worst_sin, ulp_error(math::sin(x), std::sin(lx)));
    worst_cos = std::max(worst_cos, ulp_error(math::cos(x), std::cos(lx)));
    worst_tan = std::max(worst_tan, ulp_error(math::tan(x), std::tan(lx)));
    const math::SineCosine sc = math::sincos(x);
    worst_sincos = std::max({worst_sincos, ulp_error(sc.sin, std::sin(lx)), ulp_error(sc.cos, std::cos(lx))});
    worst_atan = std::max(worst_atan, ulp_error(math::atan(x), std::atan(lx)));
    worst_tanh = std::max(worst_tanh, ulp_error(math::tanh(x), std::tanh(lx)));
  }
  for (double x : arguments(9, count, 2)) {  // up to |x| = 1024: e^x finite down to the subnormals
    if (std::abs(x) > 700.0) continue;
    worst_exp = std::max(worst_exp, ulp_error(math::exp(x), std::exp(static_cast<long double>(x))));
  }
  // SLEEF's documented bounds: its u35 forms 3.5 ulp, its u10 exp 1.0 ulp (core/math.hpp).
  EXPECT_LE(worst_sin, 3.5);
  EXPECT_LE(worst_cos, 3.5);
  EXPECT_LE(worst_tan, 3.5);
  EXPECT_LE(worst_sincos, 3.5);
  EXPECT_LE(worst_atan, 3.5);
  EXPECT_LE(worst_exp, 1.0);
  EXPECT_LE(worst_tanh, 3.5);
  std::printf("worst ulp: sin %.2f cos %.2f tan %.2f sincos %.2f atan %.2f exp %.2f tanh %.2f\n", worst_sin, worst_cos,
              worst_tan, worst_sincos, worst_atan, worst_exp, worst_tanh);
  // And not the exact value by accident of a test that measures nothing.
  EXPECT_GT(worst_sin + worst_cos + worst_atan + worst_exp, 0.5);
}

TEST(Math, TwoArgumentFunctionsWithinTheirBounds) {
  const std::vector<double> a = arguments(10, count, 3), b = arguments(10, count, 4);
  double worst_atan2 = 0, worst_hypot = 0, worst_pow = 0, worst_acos = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst_atan2 =
        std::max(worst_atan2, ulp_error(math::atan2(a[i], b[i]), std::atan2(static_cast<long double>(a[i]), b[i])));
    worst_hypot =
        std::max(worst_hypot, ulp_error(math::hypot(a[i], b[i]), std::hypot(static_cast<long double>(a[i]), b[i])));
    const double base = std::abs(a[i]), power = b[i] / 64.0;
    worst_pow = std::max(worst_pow, ulp_error(math::pow(base, power), std::pow(static_cast<long double>(base), power)));
    const double c = std::remainder(a[i], 1.0);  // in [-1/2, 1/2]
    worst_acos = std::max(worst_acos, ulp_error(math::acos(c), std::acos(static_cast<long double>(c))));
  }
  EXPECT_LE(worst_atan2, 3.5);
  EXPECT_LE(worst_hypot, 3.5);
  EXPECT_LE(worst_pow, 1.0);
  EXPECT_LE(worst_acos, 3.5);
  std::printf("worst ulp: atan2 %.2f hypot %.2f pow %.2f acos %.2f\n", worst_atan2, worst_hypot, worst_pow, worst_acos);
}

TEST(Math, TheScalarFormIsSleefsPortableOneLaneFormBitForBit) {
  // The one-value functions call SLEEF's SSE2 two-lane form; the portable C form is what any
  // other width reproduces (tests/unit/test_lanes.cpp compares the vector widths).
  for (double x : arguments(12, count, 5)) {
    ASSERT_TRUE(same_bits(math::sin(x), Sleef_cinz_sind1_u35purec(x))) << x;
    ASSERT_TRUE(same_bits(math::cos(x), Sleef_cinz_cosd1_u35purec(x))) << x;
    const Sleef_double_2 sc = Sleef_cinz_sincosd1_u35purec(x);
    ASSERT_TRUE(same_bits(math::sincos(x).sin, sc.x) && same_bits(math::sincos(x).cos, sc.y)) << x;
    ASSERT_TRUE(same_bits(math::atan(x), Sleef_cinz_atand1_u35purec(x))) << x;
    ASSERT_TRUE(same_bits(math::exp(x / 4096.0), Sleef_cinz_expd1_u10purec(x / 4096.0))) << x;
    ASSERT_TRUE(same_bits(math::tanh(x), Sleef_cinz_tanhd1_u35purec(x))) << x;
    ASSERT_TRUE(same_bits(math::atan2(x, 1.5 - x), Sleef_cinz_atan2d1_u35purec(x, 1.5 - x))) << x;
    ASSERT_TRUE(same_bits(math::hypot(x, 0.25), Sleef_cinz_hypotd1_u35purec(x, 0.25))) << x;
  }
}

TEST(Math, SpecialValuesAsIeeeAndLibmGiveThem) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(math::sin(inf)));
  EXPECT_TRUE(std::isnan(math::cos(nan)));
  EXPECT_TRUE(std::isnan(math::atan(nan)));
  EXPECT_EQ(math::atan(inf), std::atan(inf));
  EXPECT_EQ(math::exp(-inf), 0.0);
  EXPECT_EQ(math::exp(1000.0), inf);
  EXPECT_EQ(math::exp(0.0), 1.0);
  EXPECT_EQ(math::sin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(math::sin(-0.0)));
  EXPECT_EQ(math::cos(0.0), 1.0);
  EXPECT_EQ(math::atan2(0.0, -1.0), std::atan2(0.0, -1.0));  // π, the branch cut's side
  EXPECT_EQ(math::hypot(3.0, 4.0), 5.0);
  EXPECT_EQ(math::tanh(inf), 1.0);
}

}  // namespace test_math
