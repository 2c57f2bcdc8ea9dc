// The invariant harness (sim/invariants.hpp): its checks catch what they claim to, the runner
// applies them at every step when enabled, and the suite runs with them on.
#include <gtest/gtest.h>

#include <cstdlib>

#include <array>
#include <cmath>
#include <limits>

#include "support/line_plant.hpp"
#include "support/invariant_checks.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/runner.hpp"

namespace test_invariants {

using trackline::ControllerType;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ctest runs every test of the suite with TRACKLINE_CHECK_INVARIANTS=1 (tests/CMakeLists.txt),
// which turns the harness on from the start: every simulation is checked at every step. A
// test that turns it off (InvariantChecksOff) must have restored it before the next.
TEST(InvariantHarness, IsOnForTheWholeSuite) {
  const char* environment = std::getenv("TRACKLINE_CHECK_INVARIANTS");
  if (environment == nullptr) GTEST_SKIP() << "run by hand, without ctest's TRACKLINE_CHECK_INVARIANTS=1";
  EXPECT_STREQ(environment, "1");
  EXPECT_TRUE(trackline::invariant_checks_enabled());
}

TEST(InvariantHarness, GuardsRestore) {
  const bool before = trackline::invariant_checks_enabled();
  {
    const trackline::test::InvariantChecksOn on;
    EXPECT_TRUE(trackline::invariant_checks_enabled());
    {
      const trackline::test::InvariantChecksOff off;
      EXPECT_FALSE(trackline::invariant_checks_enabled());
    }
    EXPECT_TRUE(trackline::invariant_checks_enabled());
  }
  EXPECT_EQ(trackline::invariant_checks_enabled(), before);
}

TEST(InvariantChecks, OutputMustBeFinite) {
  EXPECT_FALSE(trackline::check_output(trackline::ControlOutput{0.1, 0.2, 0.3, 0.4}));
  for (int field = 0; field < 4; ++field) {
    for (double bad : {nan, inf, -inf}) {
      trackline::ControlOutput out{0.1, 0.2, 0.3, 0.4};
      (field == 0 ? out.rudder : field == 1 ? out.output_we : field == 2 ? out.nominal_we : out.disturbance_estimate) =
          bad;
      const auto v = trackline::check_output(out);
      ASSERT_TRUE(v) << "field " << field << " = " << bad;
      EXPECT_NE(v->rule.find("finite"), std::string_view::npos);
    }
  }
}

TEST(InvariantChecks, RudderAngleAndRate) {
  const trackline::RudderLimits limits{0.6, 0.2};  // [rad], [rad/s]
  const double h = 0.01;
  // At the bounds exactly, as apply() clamps, is fine; past them is not.
  EXPECT_FALSE(trackline::check_rudder(limits, limits.apply(1.0, 0.59, h), 0.59, h));
  EXPECT_FALSE(trackline::check_rudder(limits, limits.apply(-5.0, 0.3, h), 0.3, h));
  const auto angle = trackline::check_rudder(limits, 0.61, 0.609, h);
  ASSERT_TRUE(angle);
  EXPECT_EQ(angle->rule, "|rudder| <= rudder.max_angle");
  EXPECT_EQ(angle->bound, 0.6);
  const auto rate = trackline::check_rudder(limits, 0.3, 0.297, h);  // 0.3 rad/s > 0.2
  ASSERT_TRUE(rate);
  EXPECT_EQ(rate->rule, "|rudder change| <= rudder.max_rate * step");
  // The first instant has no previous rudder: no rate bound.
  EXPECT_FALSE(trackline::check_rudder(limits, 0.5, 0.0, inf));
  EXPECT_TRUE(trackline::check_rudder(limits, nan, 0.0, h));
  EXPECT_FALSE(trackline::check_rudder(trackline::RudderLimits{}, 3.0, -3.0, h));  // no limits
}

TEST(InvariantChecks, FdoThetaBallAndEstimate) {
  const trackline::FdoTlc fdo(trackline::FdoTlcParams{});
  const double bound = fdo.theta_bound();
  trackline::FdoTlc::State s{};
  EXPECT_FALSE(trackline::check_controller_state(fdo, s));
  s[trackline::FdoTlc::theta_offset] = bound;  // on the sphere: allowed
  EXPECT_FALSE(trackline::check_controller_state(fdo, s));
  s[trackline::FdoTlc::theta_offset + 7] = 1e-3 * bound;  // outside
  const auto v = trackline::check_controller_state(fdo, s);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->rule, "||theta|| <= controller.fdo.theta_bound");
  s = {};
  s[2] = nan;
  EXPECT_TRUE(trackline::check_controller_state(fdo, s));
  trackline::ControlOutput out;
  out.disturbance_estimate = 1.01 * bound;
  EXPECT_TRUE(trackline::check_estimate(fdo, out));
  out.disturbance_estimate = -bound;
  EXPECT_FALSE(trackline::check_estimate(fdo, out));
  // NDO-TLC's estimate has no a-priori bound.
  out.disturbance_estimate = 1e6;
  EXPECT_FALSE(trackline::check_estimate(trackline::NdoTlc(trackline::NdoTlcParams{}), out));
}

// A broken controller: from t = 0.5 s of its clock it reports a NaN estimate (which the loop
// does not use, so the state stays finite) or, with nan_rudder, a NaN command (which makes
// the state non-finite).
struct NanAfterHalfSecond {
  bool nan_rudder = false;
  static constexpr std::size_t state_size = 1;
  using State = std::array<double, 1>;
  struct Evaluation {
    trackline::ControlOutput output;
  };
  [[nodiscard]] State initial_state(const trackline::Measurement&) const noexcept { return {0.0}; }
  [[nodiscard]] Evaluation evaluate(const trackline::Measurement& m, const State& s) const noexcept {
    const double bad = s[0] < 0.5 ? 0.0 : nan;
    return {trackline::ControlOutput{0.01 + (nan_rudder ? bad : 0.0), m.heading, 0.0, nan_rudder ? 0.0 : bad}};
  }
  [[nodiscard]] State derivative(const trackline::Measurement&, const State&, const Evaluation&, double) const noexcept {
    return {1.0};
  }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const trackline::Measurement&, const trackline::Measurement&) const noexcept {}
};

TEST(InvariantHarnessDeathTest, RunnerAbortsOnAViolation) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const trackline::test::InvariantChecksOn on;
  const trackline::test::LinePlant plant =
      trackline::test::line_plant(trackline::paper::case_scenario(1, ControllerType::tlc));
  trackline::SimulationParams sim;
  sim.duration = 2.0;
  sim.step = 0.01;
  EXPECT_DEATH((void)trackline::simulate(plant, NanAfterHalfSecond{}, {0, 10, 0, 0}, sim),
               "invariant violated at step 5[01] .*eta_hat finite");
  EXPECT_DEATH((void)trackline::simulate(plant, NanAfterHalfSecond{true}, {0, 10, 0, 0}, sim),
               "invariant violated at step 5[01] .*run ends finite");
}

TEST(InvariantHarness, OffTheSameRunEndsNonFinite) {
  const trackline::test::InvariantChecksOff off;
  const trackline::test::LinePlant plant =
      trackline::test::line_plant(trackline::paper::case_scenario(1, ControllerType::tlc));
  trackline::SimulationParams sim;
  sim.duration = 2.0;
  sim.step = 0.01;
  EXPECT_EQ(trackline::simulate(plant, NanAfterHalfSecond{true}, {0, 10, 0, 0}, sim).status,
            trackline::RunStatus::non_finite);
}

}  // namespace test_invariants
