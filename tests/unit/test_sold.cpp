// The second-order linear differentiator (control/sold.hpp, paper eq. 25-26):
// T_s^2 s1'' + 2 T_s s1' + s1 = w_e*, a critically damped double pole at -1/T_s.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "trackline/control/sold.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/rk4.hpp"

namespace test_sold {

using trackline::Sold;
using trackline::SoldParams;
using State3 = std::array<double, 3>;  // (s1, s2, t)

constexpr double kTs = 2.3885;  // the calibrated default [s]

template <class Command>
State3 step(const Sold& sold, const State3& x, double h, Command&& command) {
  auto f = [&](double, const State3& s) { return State3{s[1], sold.acceleration(s[0], s[1], command(s[2])), 1.0}; };
  return trackline::rk4_step(f, x, h);
}

TEST(Sold, DefaultTimeConstant) {
  EXPECT_EQ(SoldParams{}.time_constant, kTs);
  EXPECT_EQ(Sold(SoldParams{}).time_constant(), kTs);
}

TEST(Sold, SteadyStateFollowsTheCommand) {
  const Sold sold(SoldParams{});
  State3 x{0.5, 0.1, 0.0};
  const double command = -0.3;
  for (int n = 0; n < 8000; ++n) x = step(sold, x, 0.01, [&](double) { return command; });
  // 80 s = 33 T_s: the transient (1 + t/T_s) exp(-t/T_s) is below 2e-13.
  EXPECT_NEAR(x[0], command, 1e-10);
  EXPECT_NEAR(x[1], 0.0, 1e-10);
  // The equilibrium is exact: s2' = 0 at (w_e*, 0).
  EXPECT_EQ(sold.acceleration(command, 0.0, command), 0.0);
}

// From s1(0) = w0, s2(0) = 0 with command 0: s1 = w0 (1 + t/T_s) e^{-t/T_s},
// s2 = s1' = -w0 t/T_s^2 e^{-t/T_s}. Also the ITAE of s1, int t s1 dt = 3 w0 T_s^2, which is
// Table 2's case 1 (the error e stays 0 there, so w_e = s1).
TEST(Sold, FreeResponseIsCriticallyDamped) {
  const Sold sold(SoldParams{});
  const double w0 = std::atan(1.5);
  const double h = 0.01;
  State3 x{w0, 0.0, 0.0};
  double worst1 = 0.0;
  double worst2 = 0.0;
  std::array<double, 2> itae{0.0, 0.0};  // (integral, t) integrated by RK4 alongside
  for (int n = 1; n <= 52000; ++n) {
    // Simpson on t s1(t) with the exact s1: isolates the quadrature, checked below.
    const double t0 = (n - 1) * h;
    auto s1_exact = [&](double t) { return w0 * (1.0 + t / kTs) * std::exp(-t / kTs); };
    itae[0] += h / 6.0 * (t0 * s1_exact(t0) + 4.0 * (t0 + h / 2) * s1_exact(t0 + h / 2) + (t0 + h) * s1_exact(t0 + h));
    x = step(sold, x, h, [](double) { return 0.0; });
    const double t = n * h;
    const double decay = std::exp(-t / kTs);
    worst1 = std::max(worst1, std::abs(x[0] - w0 * (1.0 + t / kTs) * decay));
    worst2 = std::max(worst2, std::abs(x[1] + w0 * t / (kTs * kTs) * decay));
  }
  // (h/T_s)^5 / 120 per step on an O(w0) transient: the global error is far below 1e-11.
  EXPECT_LT(worst1, 1e-11);
  EXPECT_LT(worst2, 1e-11);
  EXPECT_NEAR(itae[0], 3.0 * w0 * kTs * kTs, 1e-9);
  EXPECT_NEAR(3.0 * w0 * kTs * kTs, 16.82, 0.005);  // the calibration of T_s
}

// Unit step of the command from rest: s1 = 1 - (1 + t/T_s) e^{-t/T_s} and
// s2 = t/T_s^2 e^{-t/T_s}, the impulse response of 1/(T_s s + 1)^2, i.e. the step response
// of s/(T_s s + 1)^2: the SOLD differentiates its input.
TEST(Sold, StepResponseOfDerivativeChannel) {
  const Sold sold(SoldParams{});
  State3 x{0.0, 0.0, 0.0};
  const double h = 0.01;
  double worst1 = 0.0;
  double worst2 = 0.0;
  double peak = 0.0;
  double peak_time = 0.0;
  for (int n = 1; n <= 3000; ++n) {
    x = step(sold, x, h, [](double) { return 1.0; });
    const double t = n * h;
    const double decay = std::exp(-t / kTs);
    worst1 = std::max(worst1, std::abs(x[0] - (1.0 - (1.0 + t / kTs) * decay)));
    worst2 = std::max(worst2, std::abs(x[1] - t / (kTs * kTs) * decay));
    if (x[1] > peak) {
      peak = x[1];
      peak_time = t;
    }
  }
  EXPECT_LT(worst1, 1e-11);
  EXPECT_LT(worst2, 1e-11);
  // t e^{-t/T_s} / T_s^2 peaks at t = T_s with value 1/(e T_s): no overshoot in s1.
  EXPECT_NEAR(peak_time, kTs, h);
  // The grid misses the peak by at most h/2, costing |s2''(T_s)| (h/2)^2 / 2 = h^2/(8 e T_s^3).
  EXPECT_NEAR(peak, 1.0 / (std::exp(1.0) * kTs), h * h / (8.0 * std::exp(1.0) * kTs * kTs * kTs) + 1e-11);
}

// Frequency response at one frequency: s1/w_e* = 1/(1 + j w T_s)^2, amplitude
// 1/(1 + w^2 T_s^2), phase -2 atan(w T_s). The command is evaluated at each RK4 stage's time.
TEST(Sold, FrequencyResponse) {
  const Sold sold(SoldParams{});
  const double omega = 0.3;
  const double h = 0.01;
  State3 x{0.0, 0.0, 0.0};
  const double gain = 1.0 / (1.0 + omega * omega * kTs * kTs);
  const double phase = -2.0 * std::atan(omega * kTs);
  double worst = 0.0;
  for (int n = 1; n <= 20000; ++n) {
    x = step(sold, x, h, [&](double t) { return std::sin(omega * t); });
    const double t = n * h;
    if (t > 100.0) worst = std::max(worst, std::abs(x[0] - gain * std::sin(omega * t + phase)));  // 42 T_s
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(SoldValidation, RejectsBadTimeConstant) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(SoldParams{bad}.validate(), trackline::ParameterError) << bad;
    EXPECT_THROW(Sold{SoldParams{bad}}, trackline::ParameterError) << bad;
  }
}

}  // namespace test_sold
