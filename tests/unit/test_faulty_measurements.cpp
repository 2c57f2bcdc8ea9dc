// Faulty measurements in the sampled mode (control/sampled.hpp): a NaN or infinite y, psi or
// r — one sample, a burst, or from some time on — is ignored: update() says so in its
// status, returns the last valid command, and leaves the internal state bit for bit as it
// was; when valid data returns, the closed loop converges again. The rudder reaches the
// vessel through a rate- and angle-limited steering machine, within its limits throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "support/line_plant.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/runner.hpp"
#include "support/registered_controllers.hpp"

namespace test_faulty_measurements {

using namespace trackline;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class State>
bool bitwise_equal(const State& a, const State& b) {
  return test::bitwise_equal_state(a, b);
}

// Corrupts field `which` (0: y, 1: psi, 2: r) of m with `bad`.
Measurement corrupt(Measurement m, int which, double bad) {
  (which == 0 ? m.cross_track : which == 1 ? m.heading : m.yaw_rate) = bad;
  return m;
}

// A closed loop in sampled mode at 100 Hz: the vessel of paper case 2 with a 35 deg,
// 10 deg/s steering machine that holds the rudder between samples; `faulty(n)` says whether
// sample n is replaced by a corrupted one. The rudder applied, the held command passed
// through the steering machine, is checked against the limits at every sample, and fed back
// to the controller (update(m, dt, applied_rudder)) so its observers do not wind up.
template <class C, class Faulty>
double run(C controller, Faulty&& faulty, int which, double bad, double seconds) {
  Scenario s = paper::case_scenario(2, ControllerType::fdo_tlc);
  s.rudder = RudderLimits{35.0 * std::numbers::pi / 180.0, 10.0 * std::numbers::pi / 180.0};
  const trackline::test::LinePlant plant = trackline::test::line_plant(s);
  const double dt = 0.01;
  VesselState x = s.initial;
  double last_valid_rudder = 0.0;
  double applied = 0.0;  // [rad]
  const long steps = std::lround(seconds / dt);
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    const Measurement good = plant.path.errors(x.x, x.y, x.psi, x.r);
    const bool bad_sample = faulty(n);
    const auto before = controller.state();
    // The steering machine's feedback: the rudder applied over the interval just past.
    const ControlOutput out = controller.update(bad_sample ? corrupt(good, which, bad) : good, dt, applied);
    EXPECT_TRUE(std::isfinite(out.rudder));
    if (bad_sample) {
      EXPECT_EQ(out.status, UpdateStatus::invalid_measurement);
      EXPECT_EQ(out.rudder, last_valid_rudder);  // the last valid command, held
      EXPECT_TRUE(bitwise_equal(controller.state(), before)) << "n = " << n;
    } else {
      EXPECT_EQ(out.status, UpdateStatus::ok);
      last_valid_rudder = out.rudder;
    }
    const double previous = applied;
    applied = plant.rudder.apply(out.rudder, previous, n == 0 ? kInf : dt);
    EXPECT_FALSE(check_rudder(plant.rudder, applied, previous, n == 0 ? kInf : dt)) << "n = " << n;
    x = rk4_step(
        [&](double f, const VesselState& z) {
          return plant.vessel.derivative(z, applied, plant.environment(t + f * dt), t + f * dt);
        },
        x, dt);
  }
  return std::abs(x.y);
}

template <class C>
class FaultyMeasurements : public ::testing::Test {};
TYPED_TEST_SUITE(FaultyMeasurements, test::RegisteredControllers);

template <class C>
Sampled<C> paper_controller() {
  return Sampled<C>(make_controller_of<C>(paper::case_scenario(2, controller_type_of<C>).controller));
}

TYPED_TEST(FaultyMeasurements, OneSampleAndBurstsAreIgnoredAndTheLoopConverges) {
  for (int which = 0; which < 3; ++which) {
    for (double bad : {kNaN, kInf, -kInf}) {
      // One bad sample at 5 s, a 2 s burst at 60 s; then 400 s of clean data.
      const double final_y = run(paper_controller<TypeParam>(),
                                 [](long n) { return n == 500 || (n >= 6000 && n < 6200); }, which, bad, 520.0);
      EXPECT_LT(final_y, 2.0) << "field " << which << " value " << bad;
    }
  }
}

TYPED_TEST(FaultyMeasurements, PermanentLossHoldsTheLastCommand) {
  // From 30 s on every sample is bad: every call must return the held command, finite.
  run(paper_controller<TypeParam>(), [](long n) { return n >= 3000; }, 1, kNaN, 60.0);
}

TYPED_TEST(FaultyMeasurements, BadDtIsIgnoredToo) {
  auto c = paper_controller<TypeParam>();
  const Measurement m{300.0, 0.0, 0.0};
  const ControlOutput first = c.update(m, 0.01);
  const auto state = c.state();
  for (double dt : {0.0, -0.01, kNaN, kInf}) {
    const ControlOutput out = c.update(m, dt);
    EXPECT_EQ(out.status, UpdateStatus::invalid_measurement) << dt;
    EXPECT_EQ(out.rudder, first.rudder);
    EXPECT_TRUE(bitwise_equal(c.state(), state));
  }
}

TYPED_TEST(FaultyMeasurements, BeforeAnyValidMeasurementTheCommandIsZero) {
  auto c = paper_controller<TypeParam>();
  const ControlOutput out = c.update(Measurement{kNaN, 0.0, 0.0}, 0.01);
  EXPECT_EQ(out.status, UpdateStatus::invalid_measurement);
  EXPECT_EQ(out.rudder, 0.0);
  // The first valid measurement then initialises the controller as after reset().
  auto fresh = paper_controller<TypeParam>();
  const Measurement m{300.0, 0.1, 0.0};
  EXPECT_EQ(c.update(m, 0.01).rudder, fresh.update(m, 0.01).rudder);
}

}  // namespace test_faulty_measurements
