// A 10^7-step run (issue 4, item 8): the clock is exactly n h at every step, the ITAE the
// runner integrates (an RK4 state, model.md M21-M22) does not drift against an independent
// long-double quadrature of the same integrand, and the loop allocates nothing.
//
// Scenario: the paper's case 3 (eq. 66 disturbance) with TLC, h = 1e-3 s for 1e4 s. TLC is
// the cheapest controller (~250 ns a step in Release, ~3 s for the run); a sanitizer build is
// 5-20x slower and an unoptimised build ~10x, so there the run is cut to 10^6 steps (1e3 s),
// which still exercises every check (see kSteps below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "support/line_plant.hpp"
#include "support/allocation_counter.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TRACKLINE_LONG_RUN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define TRACKLINE_LONG_RUN_SANITIZED 1
#endif
#endif

#if defined(TRACKLINE_LONG_RUN_SANITIZED) || !defined(__OPTIMIZE__)
constexpr std::int64_t kSteps = 1'000'000;  // sanitizer or -O0: keep the test under ~20 s
#else
constexpr std::int64_t kSteps = 10'000'000;
#endif
constexpr double kStep = 1e-3;  // [s]

/// Watches every step-boundary sample (record_every = 1). Plain arithmetic on members: it
/// allocates nothing and cannot throw.
struct LongRunRecorder {
  double h;
  std::int64_t samples = 0;
  std::int64_t expected_step = 0;   // the step the next sample must carry
  std::int64_t bad_times = 0;       // samples whose time is not exactly step * h
  std::int64_t first_bad_step = -1;
  std::int64_t last_step = -1;
  double last_time = -1.0;

  // f_n = t_n |w_e(t_n)|, the ITAE integrand (M22) at the step boundaries.
  bool have_previous = false;
  double f_previous = 0.0;
  double f_before_previous = 0.0;
  long double itae_long_double = 0.0L;  // composite trapezoid rule, long-double sum
  float itae_float = 0.0F;              // the same rule, summed naively in float
  long double second_differences = 0.0L;  // sum over n of |f_{n+1} - 2 f_n + f_{n-1}|

  void operator()(const trackline::Sample& s) noexcept {
    ++samples;
    if (s.step != expected_step || s.time != static_cast<double>(s.step) * h) {
      if (first_bad_step < 0) first_bad_step = s.step;
      ++bad_times;
    }
    expected_step = s.step + 1;
    last_step = s.step;
    last_time = s.time;

    const double f = s.time * std::abs(s.control.output_we);
    if (have_previous) {
      const long double panel = 0.5L * static_cast<long double>(h) *
                                (static_cast<long double>(f_previous) + static_cast<long double>(f));
      itae_long_double += panel;
      itae_float += static_cast<float>(panel);
      if (samples >= 3) {
        second_differences += std::abs(static_cast<long double>(f) - 2.0L * f_previous + f_before_previous);
      }
    }
    f_before_previous = f_previous;
    f_previous = f;
    have_previous = true;
  }
};

TEST(LongRun, TenMillionStepsExactClockNoDriftNoAllocation) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::tlc);
  sc.simulation.step = kStep;
  sc.simulation.duration = static_cast<double>(kSteps) * kStep;
  sc.validate();
  ASSERT_EQ(sc.simulation.steps(), kSteps);
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  const trackline::Tlc controller(sc.resolved_controller().tlc);

  LongRunRecorder recorder{kStep};
  const long allocations_before = trackline::test::allocations();
  const trackline::RunResult result =
      trackline::simulate(plant, controller, sc.initial, sc.simulation, recorder, /*record_every=*/1);
  const long allocations_during = trackline::test::allocations() - allocations_before;

  ASSERT_NE(result.status, trackline::RunStatus::non_finite);
  EXPECT_EQ(result.steps, kSteps);

  // (a) The clock: every sample, in order, at exactly n h (no running sum), to the last one.
  EXPECT_EQ(recorder.samples, kSteps + 1);
  EXPECT_EQ(recorder.bad_times, 0) << "first at step " << recorder.first_bad_step;
  EXPECT_EQ(recorder.last_step, kSteps);
  EXPECT_EQ(recorder.last_time, static_cast<double>(kSteps) * kStep);
  // 1e7 * 1e-3 rounds to exactly 1e4 in binary64 (likewise 1e6 * 1e-3 to 1e3).
  EXPECT_EQ(recorder.last_time, kSteps == 10'000'000 ? 1e4 : 1e3);

  // (b) The ITAE. The runner's RK4 rule and the trapezoid rule are both exact for an integrand
  // linear over a step, so on step n they differ by the RK4 rule applied to g = f - chord_n
  // (the trapezoid of g is 0): at most h max|g|. For f of bounded second derivative
  // max|g| <= h^2 |f''| / 8; where w_e changes sign inside the step, f = t |w_e| has a kink
  // whose slope jump J gives max|g| <= J h / 4. Both are at most (h / 4) times the variation
  // of f' over the step, and the variation of f' summed over all steps is estimated by
  // sum_n |f_{n+1} - 2 f_n + f_{n-1}| / h. Hence
  //   |ITAE_RK4 - ITAE_trapezoid| <= (h / 4) * sum_n |Delta^2 f_n|   (+ round-off),
  // which we double to cover the estimate of f' from samples and the O(h^2) error of RK4's
  // predicted stage states across a kink. Round-off: RK4 sums 1e7 double increments (at most
  // 1e7 * 2^-53 ~ 1.1e-9 relative if every rounding went one way; ~sqrt(1e7) * 2^-53 ~ 4e-13
  // typically); the long-double sum adds ~1e7 * 2^-64 ~ 5e-13. A naive float sum instead
  // stalls: once the sum S ~ 1e5 rad s^2, ulp(S)/2 ~ 4e-3 exceeds a typical panel h t|w_e|.
  const double itae_runner = result.metrics.itae_we;
  const double itae_reference = static_cast<double>(recorder.itae_long_double);
  ASSERT_GT(itae_runner, 0.0);
  const double quadrature_bound = static_cast<double>(2.0L * (kStep / 4.0L) * recorder.second_differences);
  const double roundoff_bound = 1e-9 * itae_reference;
  const double bound = quadrature_bound + roundoff_bound;
  const double long_double_error = std::abs(itae_runner - itae_reference);
  const double float_error = std::abs(itae_runner - static_cast<double>(recorder.itae_float));
  RecordProperty("itae_runner", std::to_string(itae_runner));
  std::printf("ITAE w_e over %lld steps: RK4 (runner) %.17g, long-double trapezoid %.17g, float trapezoid %.9g\n"
              "  |RK4 - long double| = %.3g (relative %.3g), bound %.3g (relative %.3g); |RK4 - float| = %.3g "
              "(relative %.3g)\n",
              static_cast<long long>(kSteps), itae_runner, itae_reference, static_cast<double>(recorder.itae_float),
              long_double_error, long_double_error / itae_reference, bound, bound / itae_reference, float_error,
              float_error / itae_reference);
  EXPECT_LE(long_double_error, bound);
  // The bound is tight enough to be meaningful: a relative 1e-6 would already show drift.
  EXPECT_LT(bound, 1e-6 * itae_reference);
  // Naive float accumulation is visibly worse: its drift exceeds the bound many times over.
  EXPECT_GT(float_error, 100.0 * bound);
  EXPECT_GT(float_error, 100.0 * long_double_error);

  // (c) Not one operator new in 10^7 steps and 10^7 + 1 recorded samples: the loop and the
  // recorder allocate nothing, kept or freed again (allocation_counter.hpp counts every
  // call; test_allocation.cpp shows it sees them).
  EXPECT_EQ(allocations_during, 0);
}

}  // namespace
