// Numerical faults in the sampled mode (control/sampled.hpp, UpdateStatus::numerical_fault),
// found by the controller_step fuzz target (fuzz/README.md, docs/reliability.md): finite
// measurements whose law overflows (|r| = 1e200 makes r^3 infinite) used to come back with
// status ok and a NaN rudder, and the NaN entered the state for good. Now such a step is
// refused like an invalid measurement: state unchanged bit for bit, last valid output held.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "support/registered_controllers.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/sim/invariants.hpp"

namespace test_sampled_faults {

using namespace trackline;

template <class State>
bool bitwise_equal(const State& a, const State& b) {
  return test::bitwise_equal_state(a, b);
}

bool bitwise_equal_output(const ControlOutput& a, const ControlOutput& b) {
  return std::memcmp(&a.rudder, &b.rudder, sizeof(double)) == 0 &&
         std::memcmp(&a.output_we, &b.output_we, sizeof(double)) == 0 &&
         std::memcmp(&a.nominal_we, &b.nominal_we, sizeof(double)) == 0 &&
         std::memcmp(&a.disturbance_estimate, &b.disturbance_estimate, sizeof(double)) == 0;
}

template <class C>
class SampledFaults : public ::testing::Test {
 protected:
  Sampled<C> controller{make_controller_of<C>(ControllerParams{})};
};
TYPED_TEST_SUITE(SampledFaults, test::RegisteredControllers);

constexpr double kMax = std::numeric_limits<double>::max();

// Finite yaw rates [rad/s] whose step overflows: r^3 of |r| = 1e200 in the NDO's p(r) and
// the FDO observer's f2(r); a controller without an observer (plain TLC) has no cubic in the
// measured r, so 1e200 gives it a huge but finite command and only |r| near DBL_MAX
// overflows (its stabiliser gain > 1).
template <class C>
std::vector<double> overflowing_yaw_rates() {
  if constexpr (!C::estimates_disturbance) return {kMax, -kMax};
  else return {1e200, -1e200, kMax};
}

// Whether r = +-DBL_MAX overflows C's first command at all. The LOS-PID baselines are linear
// in r with the gain K_p T_d < 1 (0.56 at the defaults) and have no cubic, so no finite
// measurement overflows them: the two tests below have nothing to refuse there.
template <class C>
bool overflows_at_max_yaw_rate() {
  const C law = make_controller_of<C>(ControllerParams{});
  for (const double r : {kMax, -kMax}) {
    const Measurement m{0.0, 0.0, r};
    if (!std::isfinite(law.evaluate(m, law.initial_state(m)).output.rudder)) return true;
  }
  return false;
}

// The fuzzer's reproducer (fuzz/corpus/controller_step/seed-*-absurd-finite): valid samples,
// then a finite yaw rate whose cube overflows.
TYPED_TEST(SampledFaults, OverflowingMeasurementIsRefusedAndTheStateKept) {
  if (!overflows_at_max_yaw_rate<TypeParam>()) GTEST_SKIP() << "no finite yaw rate overflows this controller";
  auto& c = this->controller;
  ControlOutput last{};
  for (int n = 0; n < 20; ++n) {
    last = c.update(Measurement{300.0 - n, -0.1, 0.01}, 0.01);
    ASSERT_EQ(last.status, UpdateStatus::ok);
  }
  const auto before = c.state();
  for (const double r : overflowing_yaw_rates<TypeParam>()) {
    const ControlOutput out = c.update(Measurement{280.0, -0.1, r}, 0.01);
    EXPECT_EQ(out.status, UpdateStatus::numerical_fault) << r;
    EXPECT_TRUE(bitwise_equal_output(out, last)) << r;
    EXPECT_TRUE(bitwise_equal(c.state(), before)) << r;
  }
  // Valid data again: used, finite, and the same as if the faulty samples never came.
  Sampled<TypeParam> reference{make_controller_of<TypeParam>(ControllerParams{})};
  for (int n = 0; n < 20; ++n) (void)reference.update(Measurement{300.0 - n, -0.1, 0.01}, 0.01);
  const ControlOutput resumed = c.update(Measurement{279.0, -0.1, 0.01}, 0.01);
  const ControlOutput expected = reference.update(Measurement{279.0, -0.1, 0.01}, 0.01);
  EXPECT_EQ(resumed.status, UpdateStatus::ok);
  EXPECT_FALSE(check_output(resumed).has_value());
  EXPECT_TRUE(bitwise_equal_output(resumed, expected));
  EXPECT_TRUE(bitwise_equal(c.state(), reference.state()));
}

// A fault on the first call after reset leaves the controller unset: rudder 0 held, and the
// next valid sample initialises it exactly as on a fresh controller.
TYPED_TEST(SampledFaults, FaultOnTheFirstCallLeavesTheControllerUnset) {
  if (!overflows_at_max_yaw_rate<TypeParam>()) GTEST_SKIP() << "no finite yaw rate overflows this controller";
  auto& c = this->controller;
  const auto fresh_state = c.state();
  const ControlOutput out = c.update(Measurement{0.0, 0.0, kMax}, 0.01);
  EXPECT_EQ(out.status, UpdateStatus::numerical_fault);
  EXPECT_TRUE(bitwise_equal_output(out, ControlOutput{}));
  EXPECT_TRUE(bitwise_equal(c.state(), fresh_state));
  Sampled<TypeParam> reference{make_controller_of<TypeParam>(ControllerParams{})};
  const ControlOutput first = c.update(Measurement{300.0, 0.0, 0.0}, 0.01);
  const ControlOutput expected = reference.update(Measurement{300.0, 0.0, 0.0}, 0.01);
  EXPECT_EQ(first.status, UpdateStatus::ok);
  EXPECT_TRUE(bitwise_equal_output(first, expected));
  EXPECT_TRUE(bitwise_equal(c.state(), reference.state()));
}

// Sampling periods far beyond the RK4 bound (model.md section 5.1) make the observers grow
// each call until they would overflow; the result is then refused, never adopted: every ok
// output and every kept state is finite, and the refusal does happen.
TYPED_TEST(SampledFaults, HugeSamplingPeriodNeverYieldsNonFiniteOutput) {
  auto& c = this->controller;
  int faults = 0;
  ControlOutput last{};
  for (int n = 0; n < 400; ++n) {
    const double sign = n % 2 == 0 ? 1.0 : -1.0;
    const auto before = c.state();
    const ControlOutput out = c.update(Measurement{sign * 1e6, sign * 3.0, sign * 0.9}, 1e3);
    ASSERT_FALSE(check_controller_state(c.law(), c.state()).has_value()) << "n = " << n;
    if (out.status == UpdateStatus::numerical_fault) {
      ++faults;
      EXPECT_TRUE(bitwise_equal(c.state(), before));
      EXPECT_TRUE(bitwise_equal_output(out, last));
    } else {
      ASSERT_EQ(out.status, UpdateStatus::ok);
      ASSERT_FALSE(check_output(out).has_value()) << "n = " << n;
      last = out;
    }
  }
  EXPECT_GT(faults, 0);
}

}  // namespace test_sampled_faults
