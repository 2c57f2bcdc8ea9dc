// The RK4 step (core/rk4.hpp): fourth-order convergence on smooth ODEs, polynomial
// exactness, the stage fractions, and the amplification polynomial.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <cmath>
#include <vector>

#include "trackline/core/rk4.hpp"

namespace test_rk4 {

using State2 = std::array<double, 2>;

// x' = -x + sin t with the time carried as a state (t' = 1), so time-dependence goes through
// the stages exactly as the closed loop's does. Exact solution from x(0) = x0:
//   x(t) = (x0 + 1/2) exp(-t) + (sin t - cos t)/2.
double forced_decay_error(double h, double t_end) {
  const double x0 = 1.0;
  auto f = [](double, const State2& s) { return State2{-s[0] + std::sin(s[1]), 1.0}; };
  State2 s{x0, 0.0};
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) s = trackline::rk4_step(f, s, h);
  const double exact = (x0 + 0.5) * std::exp(-t_end) + 0.5 * (std::sin(t_end) - std::cos(t_end));
  return std::abs(s[0] - exact);
}

TEST(Rk4, GlobalErrorShrinks16xPerHalvingAgainstClosedForm) {
  const std::vector<double> steps = {0.1, 0.05, 0.025, 0.0125};
  std::vector<double> errors;
  for (double h : steps) errors.push_back(forced_decay_error(h, 4.0));
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double ratio = errors[i] / errors[i + 1];
    RecordProperty("ratio_" + std::to_string(i), std::to_string(ratio));
    std::printf("forced decay: h = %.4f -> %.5f, error ratio %.3f\n", steps[i], steps[i + 1], ratio);
    EXPECT_GE(ratio, 14.0);
    EXPECT_LE(ratio, 18.0);
  }
  // The errors must be truncation errors, well above round-off, or the ratios mean nothing.
  EXPECT_GT(errors.back(), 1e-13);
}

// The nonlinear Nomoto yaw with a sine rudder has no closed form, so the convergence order
// comes from successive differences: (x_h - x_{h/2}) / (x_{h/2} - x_{h/4}) -> 2^4.
// alpha is large (0.5 s^2) so the cubic term is exercised, not just the linear part.
double nonlinear_yaw_final(double h) {
  const double K = 0.707, T = 0.332, alpha = 0.5, amplitude = 0.3, omega = 1.3;
  auto f = [&](double, const State2& s) {  // s = (r, t)
    const double r = s[0];
    return State2{-(r + alpha * r * r * r) / T + K / T * amplitude * std::sin(omega * s[1]), 1.0};
  };
  State2 s{0.5, 0.0};
  const long n = std::lround(5.0 / h);
  for (long i = 0; i < n; ++i) s = trackline::rk4_step(f, s, h);
  return s[0];
}

TEST(Rk4, NonlinearNomotoYawConvergesAtFourthOrder) {
  const double h = 0.04;
  const double x1 = nonlinear_yaw_final(h);
  const double x2 = nonlinear_yaw_final(h / 2);
  const double x3 = nonlinear_yaw_final(h / 4);
  const double x4 = nonlinear_yaw_final(h / 8);
  const double ratio1 = (x1 - x2) / (x2 - x3);
  const double ratio2 = (x2 - x3) / (x3 - x4);
  std::printf("nonlinear yaw: successive-difference ratios %.3f, %.3f\n", ratio1, ratio2);
  EXPECT_GE(ratio1, 14.0);
  EXPECT_LE(ratio1, 18.0);
  EXPECT_GE(ratio2, 14.0);
  EXPECT_LE(ratio2, 18.0);
}

// RK4's quadrature weights are Simpson's rule, exact for cubics in t: x' = t^3 (t carried as a
// state) is integrated exactly, whatever the step. A quartic is not, which shows the test can
// tell the difference.
TEST(Rk4, ExactForCubicInTime) {
  auto cubic = [](double, const State2& s) { return State2{1.0, s[0] * s[0] * s[0] - 2.0 * s[0] + 0.5}; };
  State2 s{0.0, 0.0};  // (t, x)
  const double h = 0.37;
  for (int i = 0; i < 10; ++i) s = trackline::rk4_step(cubic, s, h);
  const double t = s[0];
  EXPECT_NEAR(t, 3.7, 1e-14);
  const double exact = t * t * t * t / 4.0 - t * t + 0.5 * t;
  EXPECT_NEAR(s[1], exact, 1e-12 * std::abs(exact));

  auto quartic = [](double, const State2& q) { return State2{1.0, q[0] * q[0] * q[0] * q[0]}; };
  State2 q{0.0, 0.0};
  for (int i = 0; i < 10; ++i) q = trackline::rk4_step(quartic, q, h);
  const double exact4 = std::pow(q[0], 5) / 5.0;
  // Simpson's error for t^4 over one step is h^5/120 per step: 10 steps give ~5.8e-5.
  EXPECT_NEAR(std::abs(q[1] - exact4), 10.0 * std::pow(h, 5) / 120.0, 1e-9);
}

// One step on x' = lambda x multiplies by the degree-4 Taylor polynomial of exp(lambda h):
// this fixes the weights (1, 2, 2, 1)/6 and the stage nodes together.
TEST(Rk4, LinearAmplificationIsTaylorPolynomial) {
  for (double z : {-2.5, -1.0, -0.1, 0.3, 1.0}) {
    auto f = [](double, const std::array<double, 1>& x) { return std::array<double, 1>{-1.7 * x[0]}; };
    const double h = z / -1.7;
    const auto x = trackline::rk4_step(f, std::array<double, 1>{1.0}, h);
    const double expected = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    EXPECT_NEAR(x[0], expected, 1e-15 * std::max(1.0, std::abs(expected))) << "z = " << z;
  }
}

// The stage fractions passed to f are 0, 1/2, 1/2, 1 in this order: the closed loop relies on
// them to evaluate eta(t + c h) and the runner on "fraction == 0" to reuse stage 1.
TEST(Rk4, StageFractionsInOrder) {
  std::vector<double> seen;
  auto f = [&](double c, const std::array<double, 1>&) {
    seen.push_back(c);
    return std::array<double, 1>{c};
  };
  const auto x = trackline::rk4_step(f, std::array<double, 1>{0.0}, 1.0);
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], 0.0);
  EXPECT_EQ(seen[1], 0.5);
  EXPECT_EQ(seen[2], 0.5);
  EXPECT_EQ(seen[3], 1.0);
  // x' = c integrates to (0 + 2 * 0.5 + 2 * 0.5 + 1)/6 = 1/2: the integral of t over [0, 1].
  EXPECT_DOUBLE_EQ(x[0], 0.5);
}

TEST(Rk4, AxpyAndBitReproducibility) {
  constexpr std::array<double, 3> a{1.0, -2.0, 3.0};
  constexpr std::array<double, 3> d{0.5, 0.25, -1.0};
  constexpr auto out = trackline::axpy(a, 2.0, d);  // constexpr: usable at compile time
  static_assert(out[0] == 2.0 && out[1] == -1.5 && out[2] == 1.0);
  auto f = [](double, const State2& s) { return State2{std::sin(s[1]) * s[0], std::cos(s[0])}; };
  const State2 x0{0.3, 0.7};
  const State2 first = trackline::rk4_step(f, x0, 0.013);
  const State2 second = trackline::rk4_step(f, x0, 0.013);
  EXPECT_EQ(first, second);  // same inputs, same bits
  static_assert(noexcept(trackline::rk4_step(f, x0, 0.1)));
}

}  // namespace test_rk4
