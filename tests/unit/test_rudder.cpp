// Rudder angle and rate limits (plant/rudder.hpp, model.md M20).
#include <gtest/gtest.h>

#include <limits>

#include "trackline/core/error.hpp"
#include "trackline/plant/rudder.hpp"

namespace test_rudder {

using trackline::RudderLimits;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RudderLimits, DefaultIsNoLimit) {
  const RudderLimits none;
  EXPECT_EQ(none.apply(1.3, -1.3, 0.01), 1.3);
  EXPECT_EQ(none.apply(-100.0, 0.0, 0.0), -100.0);
}

// Rate limit relative to the previous rudder over the elapsed time, then the angle limit.
TEST(RudderLimits, RateThenAngle) {
  const RudderLimits lim{0.5, 2.0};
  EXPECT_DOUBLE_EQ(lim.apply(0.3, 0.0, 0.1), 0.2);    // rate: at most 2 rad/s * 0.1 s
  EXPECT_DOUBLE_EQ(lim.apply(-0.3, 0.0, 0.1), -0.2);
  EXPECT_DOUBLE_EQ(lim.apply(0.1, 0.0, 0.1), 0.1);    // within both
  EXPECT_DOUBLE_EQ(lim.apply(0.9, 0.45, 1.0), 0.5);   // the rate allows 2.45, the angle 0.5
  EXPECT_DOUBLE_EQ(lim.apply(0.9, 0.45, 0.0), 0.45);  // no time elapsed: no movement
  const RudderLimits angle_only{0.5, kInf};
  EXPECT_DOUBLE_EQ(angle_only.apply(-0.9, 0.0, 0.0), -0.5);
}

TEST(RudderLimits, Validation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {0.0, -0.1, nan}) {
    EXPECT_THROW(trackline::validate_params(RudderLimits{bad, kInf}, "rudder"), trackline::ParameterError) << bad;
    EXPECT_THROW(trackline::validate_params(RudderLimits{kInf, bad}, "rudder"), trackline::ParameterError) << bad;
  }
  try {
    trackline::validate_params(RudderLimits{kInf, -1.0}, "rudder");
    FAIL();
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "rudder.max_rate");
  }
  EXPECT_NO_THROW(trackline::validate_params(RudderLimits{kInf, kInf}, "rudder"));
  EXPECT_NO_THROW(trackline::validate_params(RudderLimits{0.61, 0.05}, "rudder"));
}

}  // namespace test_rudder
