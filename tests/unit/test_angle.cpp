// ssa, the smallest signed angle (core/angle.hpp, model.md M29).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "trackline/core/angle.hpp"

namespace test_angle {

using trackline::ssa;
constexpr double pi = std::numbers::pi;

TEST(Ssa, InRangeAnglesAreReturnedBitForBit) {
  for (double a : {0.0, -0.0, 1e-300, -1.0, 3.0, -pi, std::nextafter(pi, 0.0)}) {
    EXPECT_EQ(std::signbit(ssa(a)), std::signbit(a));
    EXPECT_EQ(ssa(a), a);
  }
}

TEST(Ssa, WrapsIntoMinusPiToPi) {
  EXPECT_EQ(ssa(pi), -pi);
  for (double a : {pi + 0.1, 3 * pi / 2, -3 * pi / 2, 7.0, -7.0, 100.0, -1e6, 1e9, 2 * pi, -2 * pi}) {
    const double w = ssa(a);
    EXPECT_GE(w, -pi) << a;
    EXPECT_LT(w, pi) << a;
    // Same direction: equal sine and cosine.
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9 * std::max(1.0, std::abs(a) * 1e-7)) << a;
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9 * std::max(1.0, std::abs(a) * 1e-7)) << a;
  }
  EXPECT_NEAR(ssa(3 * pi / 2), -pi / 2, 1e-15);
  EXPECT_NEAR(ssa(-3 * pi / 2), pi / 2, 1e-15);
}

TEST(Ssa, NonFiniteGivesNaN) {
  EXPECT_TRUE(std::isnan(ssa(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(ssa(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(ssa(-std::numeric_limits<double>::infinity())));
}

}  // namespace test_angle
