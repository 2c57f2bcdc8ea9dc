// Numbers written with a unit (core/quantity.hpp): every spelling, the units a field takes
// from its SI unit, and each refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "trackline/core/quantity.hpp"

namespace trackline {
namespace test_quantity {

/// The value `text` reads as for a field in `si`, NaN with the test failed if it reads as none.
double value_of(const std::string& text, std::string_view si = "rad") {
  const QuantityRead read = parse_quantity(text, si);
  EXPECT_TRUE(read.quantity.has_value()) << text << ": " << read.problem;
  return read.quantity ? read.quantity->value : std::numeric_limits<double>::quiet_NaN();
}

std::string problem_of(const std::string& text, std::string_view si = "rad") {
  const QuantityRead read = parse_quantity(text, si);
  EXPECT_FALSE(read.quantity.has_value()) << text;
  return read.problem;
}

TEST(Quantity, EverySpellingOfDegrees) {
  const double expected = 35.0 * (std::numbers::pi / 180.0);
  for (const std::string text : {"35 deg", "35deg", "35°", "35 °", " 35 deg ", "35\tdeg", "35  deg", "+35 deg",
                                 "35.0 deg", "3.5e1 deg", "3.5E+1deg", "350e-1 °"})
    EXPECT_EQ(value_of(text), expected) << text;
  EXPECT_EQ(value_of("-35 deg"), -expected);
  EXPECT_EQ(value_of(".5 deg"), 0.5 * degree);
  EXPECT_EQ(value_of("0 deg"), 0.0);
  // The number and the unit as written, for the writer.
  const Quantity q = *parse_quantity("35°", "rad").quantity;
  EXPECT_EQ(q.number, 35.0);
  EXPECT_EQ(q.unit, "°");
  EXPECT_EQ(quantity_text(q.number, q.unit), "35°");
  EXPECT_EQ(quantity_text(35.0, "deg"), "35 deg");
  EXPECT_EQ(quantity_text(-0.1, "deg/s"), "-0.1 deg/s");
}

TEST(Quantity, RadiansAndRatesInTheirOwnUnit) {
  EXPECT_EQ(value_of("0.61 rad"), 0.61);
  EXPECT_EQ(value_of("0.61rad"), 0.61);
  EXPECT_EQ(value_of("5 deg/s", "rad/s"), 5.0 * degree);
  EXPECT_EQ(value_of("5°/s", "rad/s"), 5.0 * degree);
  EXPECT_EQ(value_of("0.1 rad/s", "rad/s"), 0.1);
}

TEST(Quantity, ABareNumberOrAWordIsNoQuantity) {
  for (const std::string text : {"35", "-1e3", "deg", "", "  ", "abc", "e5 deg", "- deg", ". deg"}) {
    const QuantityRead read = parse_quantity(text, "rad");
    EXPECT_FALSE(read.quantity.has_value()) << text;
    EXPECT_EQ(read.problem, "") << text;
  }
}

TEST(Quantity, AUnitThatDoesNotFitNamesTheFieldsUnit) {
  EXPECT_EQ(
      problem_of("35 m"),
      "'35 m': the unit m does not fit this key, whose unit is rad (write deg, ° or rad, or a bare number in rad)");
  EXPECT_EQ(problem_of("35 DEG"),
            "'35 DEG': the unit DEG does not fit this key, whose unit is rad (write deg, ° or "
            "rad, or a bare number in rad)");
  EXPECT_EQ(problem_of("3 deg", "m"),
            "'3 deg': the unit deg does not fit this key, whose unit is m (write a bare "
            "number in m)");
  EXPECT_EQ(problem_of("3 deg", "\u2013"),
            "'3 deg': the unit deg does not fit this key, which has no unit (write a "
            "bare number)");
  EXPECT_NE(problem_of("5 deg", "rad/s").find("whose unit is rad/s (write deg/s, °/s or rad/s"), std::string::npos);
  EXPECT_NE(problem_of("5 deg/s", "rad").find("the unit deg/s does not fit"), std::string::npos);
  EXPECT_NE(problem_of("1 rad", "rad/s").find("the unit rad does not fit"), std::string::npos);
}

TEST(Quantity, NonFiniteAndOverflowingNumbersAreRefused) {
  for (const std::string text : {"nan deg", ".nan deg", "NaN°", "inf deg", "-.inf deg", "+inf rad", "Infinity deg"})
    EXPECT_EQ(problem_of(text), "'" + text + "': a number with a unit must be finite") << text;
  EXPECT_EQ(problem_of("1e400 deg"), "'1e400' is out of range for a double");
  EXPECT_EQ(problem_of("-1e999°"), "'-1e999' is out of range for a double");
  // The largest double in degrees converts to a finite value (every factor is <= 1).
  EXPECT_TRUE(std::isfinite(value_of("1.7976931348623157e308 deg")));
}

TEST(Quantity, TheDegreeSpellingOfEachSIUnit) {
  EXPECT_EQ(degree_spelling("rad"), "deg");
  EXPECT_EQ(degree_spelling("rad/s"), "deg/s");
  EXPECT_EQ(degree_spelling("m"), "");
  EXPECT_EQ(degree_spelling("rad/s²"), "");
}

}  // namespace test_quantity
}  // namespace trackline
