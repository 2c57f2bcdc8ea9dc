// The lumped yaw uncertainty eta(t) (plant/disturbance.hpp, paper eq. 65-66).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/test_support.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/plant/disturbance.hpp"

namespace test_disturbance {

using trackline::Disturbance;
using trackline::DisturbanceParams;
using trackline::ParameterError;
using trackline::SineComponent;

TEST(Disturbance, ConstantPlusSumOfSines) {
  DisturbanceParams p;
  p.constant = 0.05;
  p.sine = {{0.2, 0.1, 0.0}, {0.3, 0.3, 0.5}, {-0.1, 2.0, -1.0}};
  const Disturbance eta(p);
  for (double t : {0.0, 0.7, 13.0, 519.99}) {
    const double expected = 0.05 + 0.2 * std::sin(0.1 * t) + 0.3 * std::sin(0.3 * t + 0.5) - 0.1 * std::sin(2.0 * t - 1.0);
    EXPECT_NEAR(eta(t), expected, 1e-15) << "t = " << t;
  }
}

TEST(Disturbance, EmptyIsZeroAndConstantIsConstant) {
  const Disturbance none{DisturbanceParams{}};
  EXPECT_EQ(none(0.0), 0.0);
  EXPECT_EQ(none(123.4), 0.0);
  const Disturbance c{DisturbanceParams{0.1, {}}};
  EXPECT_EQ(c(0.0), 0.1);
  EXPECT_EQ(c(1e6), 0.1);
  // A zero-frequency sine is the constant A sin(phi): frequency 0 is allowed.
  const Disturbance dc{DisturbanceParams{0.0, {{2.0, 0.0, 0.5}}}};
  EXPECT_DOUBLE_EQ(dc(77.0), 2.0 * std::sin(0.5));
}

// The paper's cases: 1 none, 2 eta = 0.2 sin(0.1 t), 3 adds 0.3 sin(0.3 t) (eq. 65-66).
TEST(Disturbance, PaperCases) {
  using trackline::ControllerType;
  const Disturbance c1(trackline::paper::case_scenario(1, ControllerType::tlc).disturbance);
  const Disturbance c2(trackline::paper::case_scenario(2, ControllerType::tlc).disturbance);
  const Disturbance c3(trackline::paper::case_scenario(3, ControllerType::tlc).disturbance);
  for (double t : {0.0, 5.0, 40.0, 300.0}) {
    EXPECT_EQ(c1(t), 0.0);
    EXPECT_NEAR(c2(t), 0.2 * std::sin(0.1 * t), 1e-15);
    EXPECT_NEAR(c3(t), 0.2 * std::sin(0.1 * t) + 0.3 * std::sin(0.3 * t), 1e-15);
  }
}

struct BadRow {
  const char* key;  // the expected where()
  DisturbanceParams params;
};

TEST(DisturbanceValidation, RejectsNonFiniteAndNegativeFrequency) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BadRow> rows = {
      {"disturbance.constant", {nan, {}}},
      {"disturbance.constant", {inf, {}}},
      {"disturbance.sine[0].frequency", {0.0, {{1.0, -0.1, 0.0}}}},
      {"disturbance.sine[1].frequency", {0.0, {{1.0, 0.1, 0.0}, {1.0, nan, 0.0}}}},
      {"disturbance.sine[0].amplitude", {0.0, {{nan, 0.1, 0.0}}}},
      {"disturbance.sine[0].amplitude", {0.0, {{-inf, 0.1, 0.0}}}},
      {"disturbance.sine[0].phase", {0.0, {{1.0, 0.1, nan}}}},
      {"disturbance.sine[0].frequency", {0.0, {{1.0, inf, 0.0}}}},
  };
  for (const BadRow& row : rows) {
    SCOPED_TRACE(row.key);
    trackline::test::expect_rejected([&] { row.params.validate("disturbance"); }, row.key, true);
    EXPECT_THROW(Disturbance{row.params}, ParameterError);
  }
  // Negative amplitude is a phase shift, not an error.
  EXPECT_NO_THROW(Disturbance(DisturbanceParams{-0.1, {{-0.2, 0.1, 0.0}}}));
}

}  // namespace test_disturbance
