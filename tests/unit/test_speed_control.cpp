// The speed controller (control/speed.hpp; model.md M77-M79): the gains of the pole placement
// against values computed by hand, the saturation and the conditional-integration rule, the
// Otter's surge model, and the loop state's speed part (none for a vessel without a surge input).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "trackline/control/speed.hpp"
#include "trackline/plant/otter.hpp"
#include "trackline/sim/closed_loop.hpp"

namespace trackline {
namespace test_speed_control {

TEST(SpeedPiGains, PolePlacementByHand) {
  // m' = 100 kg, d(u) = 50 u + 10 |u| u, u_d = 2 m/s, omega_s = 0.5 rad/s:
  //   d(2) = 100 + 40 = 140 N, d'(2) = 50 + 2 * 10 * 2 = 90 kg/s,
  //   k_p = 2 * 0.5 * 100 - 90 = 10 N s/m, k_i = 0.25 * 100 = 25 N/m (all exact in binary).
  const SurgeModel model{100.0, 50.0, 10.0};
  EXPECT_EQ(model.drag(2.0), 140.0);
  EXPECT_EQ(model.drag(-2.0), -140.0);
  EXPECT_EQ(model.drag_slope(2.0), 90.0);
  const SpeedPiGains g = speed_pi_gains(model, 2.0, 0.5);
  EXPECT_EQ(g.feedforward, 140.0);
  EXPECT_EQ(g.proportional, 10.0);
  EXPECT_EQ(g.integral, 25.0);
  // The closed loop m' s^2 + (d' + k_p) s + k_i = 100 (s + 0.5)^2: a double root at -omega_s.
  EXPECT_EQ((model.drag_slope(2.0) + g.proportional) / model.mass, 2.0 * 0.5);
  EXPECT_EQ(g.integral / model.mass, 0.5 * 0.5);
  // Below d'/(2 m') the proportional gain is negative: the drag alone then damps the loop.
  EXPECT_EQ(speed_pi_gains(model, 2.0, 0.25).proportional, -40.0);
}

TEST(SpeedPiGains, OtterFromMssFormulas) {
  // otter.m (MSS 736a3d1): m = 55 kg, m_p = 25 kg (SIMotter), X_udot = -2.7 rho nabla^(5/3)/L^2 with
  // nabla = m/rho of the hull alone (otter.m:149), X_u = -24.4 g / U_max, U_max = 6 kn.
  const double rho = 1025.0, L = 2.0, m = 55.0, mp = 25.0, g = 9.81;
  const double Xudot = -2.7 * rho * std::pow(m / rho, 5.0 / 3.0) / (L * L);
  const double Xu = -24.4 * g / (6.0 * 0.5144);
  const Otter otter{OtterParams{}};
  const SurgeModel model = otter.surge_model();
  EXPECT_NEAR(model.mass, m + mp - Xudot, 1e-12 * model.mass);
  EXPECT_NEAR(model.mass, 85.2815210095764, 1e-12 * model.mass);  // 80 kg + 5.2815 kg of added mass
  EXPECT_NEAR(model.linear_drag, -Xu, 1e-12 * model.linear_drag);
  EXPECT_EQ(model.quadratic_drag, 0.0);
  // At u_d = 1.5 m/s, omega_s = 1 rad/s: d(u_d) = -X_u 1.5, k_p = 2 m' + X_u, k_i = m'.
  const SpeedPiGains gains = speed_pi_gains(model, 1.5, 1.0);
  EXPECT_NEAR(gains.feedforward, -Xu * 1.5, 1e-12 * 116.0);
  EXPECT_NEAR(gains.proportional, 2.0 * (m + mp - Xudot) + Xu, 1e-12 * 100.0);
  EXPECT_NEAR(gains.integral, m + mp - Xudot, 1e-12 * 100.0);
  EXPECT_NEAR(gains.feedforward, 116.33164852255055, 1e-9);
  EXPECT_NEAR(gains.proportional, 93.00860967078576, 1e-9);
  // The limits: both shafts at n_max give otter_max_surge_force (otter.m:134-136).
  EXPECT_NEAR(otter.surge_force_limits().max, otter_max_surge_force, 1e-12 * otter_max_surge_force);
}

TEST(SpeedController, SaturationAndConditionalIntegration) {
  const SurgeModel model{100.0, 50.0, 0.0};
  const SpeedController pi(SpeedControlParams{SpeedControlType::pi, 2.0, 0.5}, model, {-80.0, 200.0});
  ASSERT_TRUE(pi.active());
  // Inside the limits: tau = d(u_d) + k_p e + k_i z = 100 + 50 * 1 + 25 * 0.5 = 162.5 N.
  const SpeedController::Command inside = pi.command(1.0, 0.5);
  EXPECT_EQ(inside.error, 1.0);
  EXPECT_EQ(inside.wanted, 162.5);
  EXPECT_EQ(inside.force, 162.5);
  EXPECT_EQ(pi.integral_rate(inside, 162.5), 1.0);
  // Round-off of the allocation (below 1e-6 of the largest force) is no shortfall.
  EXPECT_EQ(pi.integral_rate(inside, 162.5 - 1e-5), 1.0);
  // Above the limit: clamped; the integral holds while the error asks for more ...
  const SpeedController::Command above = pi.command(0.0, 2.0);  // 100 + 100 + 50 = 250 N
  EXPECT_EQ(above.wanted, 250.0);
  EXPECT_EQ(above.force, 200.0);
  EXPECT_EQ(pi.integral_rate(above, 200.0), 0.0);
  // ... and integrates when the error drives the command back inside.
  const SpeedController::Command too_fast = pi.command(3.0, 10.0);  // 100 - 50 + 250 = 300 N, e = -1
  EXPECT_EQ(too_fast.force, 200.0);
  EXPECT_EQ(pi.integral_rate(too_fast, 200.0), -1.0);
  // Below the astern limit, symmetrically.
  const SpeedController::Command below = pi.command(6.0, -2.0);  // 100 - 200 - 50 = -150 N, e = -4
  EXPECT_EQ(below.force, -80.0);
  EXPECT_EQ(pi.integral_rate(below, -80.0), 0.0);
  // A shortfall of the allocation (a shaft clipped by the yaw demand) holds it as the clamp does.
  EXPECT_EQ(pi.integral_rate(inside, 150.0), 0.0);
  // Inactive by default.
  EXPECT_FALSE(SpeedController().active());
  EXPECT_FALSE(SpeedController(SpeedControlParams{}, model, {-80.0, 200.0}).active());
}

TEST(SpeedController, LoopStateHasASpeedPartOnlyForASurgeInput) {
  static_assert(VesselTakesSurge<Otter>);
  static_assert(!VesselTakesSurge<Nomoto>);
  using NomotoLoop = LoopState<Nomoto::State, std::array<double, 2>, SpeedStateOf<Nomoto>>;
  static_assert(NomotoLoop::speed_size == 0);
  static_assert(NomotoLoop::size == Nomoto::State::size + 2 + 3);
  using OtterLoop = LoopState<Otter::State, std::array<double, 2>, SpeedStateOf<Otter>>;
  static_assert(OtterLoop::speed_size == 1);
  OtterLoop x{};
  x.speed[0] = 7.0;
  x.metrics[2] = 3.0;
  EXPECT_EQ(x[14 + 2 + 3], 7.0);
  EXPECT_EQ(x[14 + 2 + 2], 3.0);
  EXPECT_TRUE(x.finite());
  x.speed[0] = std::nan("");
  EXPECT_FALSE(x.finite());
}

}  // namespace test_speed_control
}  // namespace trackline
