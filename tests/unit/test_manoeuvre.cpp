// The standard manoeuvres (sim/manoeuvre.hpp, docs/vessels.md "Manoeuvres") against the closed
// forms of the linear first-order Nomoto model, and their validation.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "trackline/core/error.hpp"
#include "trackline/sim/manoeuvre.hpp"

namespace {

using trackline::ManoeuvreParams;
using trackline::ManoeuvreType;
using trackline::Scenario;

constexpr double degree = std::numbers::pi / 180.0;

/// A linear Nomoto vessel (alpha = 0) with a short time constant T [s], so that the
/// transient terms e^{-t/T} of the closed forms below vanish to rounding.
Scenario linear_vessel(double T, double step) {
  Scenario s;
  s.vessel.of<trackline::Nomoto>() = {0.707, T, 0.0, 5.0};
  s.initial = {0.0, 0.0, 0.0, 0.0};
  s.simulation.step = step;
  s.simulation.duration = 100.0;
  return s;
}

// The linear first-order model turning from rest with rudder delta: r(t) = r_ss (1 - e^{-t/T}),
// psi(t) = r_ss (t - T + T e^{-t/T}). Once t >> T the ship moves on the circle of radius
// R = U / r_ss that an instantaneous turn started U T further along the approach would give,
// so: transfer at 90° = R, tactical diameter = 2 R, advance at 90° = R + U T (up to terms of
// order U r_ss T^2, 2e-4 m here), the 180° position U T along (the circle's centre), steady
// radius R.
TEST(Manoeuvre, TurningCircleOfTheLinearNomotoModelIsItsClosedForm) {
  const double T = 0.01;
  const Scenario s = linear_vessel(T, 0.001);
  ManoeuvreParams p;
  p.rudder = 20.0 * degree;
  p.execute_time = 2.0;
  p.duration = 30.0;
  const trackline::ManoeuvreResult r = trackline::run_manoeuvre(s, p);
  const double r_ss = 0.707 * p.rudder;
  const double R = 5.0 / r_ss;
  EXPECT_NEAR(r.turning_circle.steady_yaw_rate, r_ss, 1e-12 * r_ss);
  EXPECT_NEAR(r.turning_circle.steady_turning_radius, R, 1e-9 * R);
  EXPECT_NEAR(r.turning_circle.transfer, R, 1e-4 * R);
  EXPECT_NEAR(r.turning_circle.tactical_diameter, 2.0 * R, 1e-4 * R);
  EXPECT_NEAR(r.turning_circle.advance, R + 5.0 * T, 1e-4 * R);
  EXPECT_NEAR(r.turning_circle.advance_at_180, 5.0 * T, 1e-4 * R);
  // The origin the indices are measured from: the execute sample, the heading at t = 0, starboard.
  EXPECT_EQ(r.origin.time, 2.0);
  EXPECT_EQ(r.origin.x, r.samples[2000].x);
  EXPECT_EQ(r.origin.y, r.samples[2000].y);
  EXPECT_EQ(r.origin.original_heading, 0.0);
  EXPECT_EQ(r.origin.side, 1.0);
  // 90° of heading change takes (pi/2)/r_ss + T.
  EXPECT_NEAR(r.turning_circle.time_to_90, 0.5 * std::numbers::pi / r_ss + T, 1e-5);
  EXPECT_NEAR(r.turning_circle.time_to_180, std::numbers::pi / r_ss + T, 1e-5);
  EXPECT_EQ(r.samples.size(), 30001u);
}

TEST(Manoeuvre, PortRudderMirrorsTheTurningCircle) {
  const Scenario s = linear_vessel(0.332, 0.01);
  ManoeuvreParams p;
  p.duration = 60.0;
  const auto starboard = trackline::run_manoeuvre(s, p).turning_circle;
  p.rudder = -p.rudder;
  const trackline::ManoeuvreResult port_trial = trackline::run_manoeuvre(s, p);
  const auto& port = port_trial.turning_circle;
  EXPECT_EQ(port_trial.origin.side, -1.0);
  EXPECT_DOUBLE_EQ(port.advance_at_180, starboard.advance_at_180);
  EXPECT_DOUBLE_EQ(port.advance, starboard.advance);
  EXPECT_DOUBLE_EQ(port.transfer, starboard.transfer);
  EXPECT_DOUBLE_EQ(port.tactical_diameter, starboard.tactical_diameter);
}

// After a reversal from the steady rate r_ss to -r_ss the linear model's rate is
// r(t) = -r_ss + 2 r_ss e^{-t/T}: zero at t* = T ln 2, and the heading goes on by
// r_ss T (1 - ln 2) past the heading change. The rudder reverses at the first step past the
// crossing, which adds up to r_ss h: h = 1e-4 s keeps that below 0.1 % of the overshoot.
TEST(Manoeuvre, ZigzagOvershootOfTheLinearNomotoModelIsItsClosedForm) {
  const double T = 0.332;
  const Scenario s = linear_vessel(T, 1e-4);
  ManoeuvreParams p;
  p.type = ManoeuvreType::zigzag;
  p.rudder = 10.0 * degree;
  p.heading_change = 40.0 * degree;  // reached long after the transient (6 s >> T)
  p.execute_time = 1.0;
  p.duration = 40.0;
  const trackline::ZigzagIndices z = trackline::run_manoeuvre(s, p).zigzag;
  const double r_ss = 0.707 * p.rudder;
  const double overshoot = r_ss * T * (1.0 - std::numbers::ln2);
  EXPECT_NEAR(z.first_overshoot, overshoot, 2e-3 * overshoot);
  EXPECT_NEAR(z.second_overshoot, overshoot, 2e-3 * overshoot);
  // The first reversal: psi_s = r_ss (t - T) once the transient has gone.
  EXPECT_NEAR(z.initial_turning_time, p.heading_change / r_ss + T, 1e-4);
  EXPECT_NEAR(z.first_overshoot_time - z.first_reversal_time, T * std::numbers::ln2, 2e-4);
  // After the reversal psi = psi_s - r_ss tau + 2 r_ss T (1 - e^{-tau/T}): back at -psi_s when
  // r_ss tau = 2 psi_s + 2 r_ss T (the lag costs 2 T).
  EXPECT_NEAR(z.second_reversal_time - z.first_reversal_time, 2.0 * p.heading_change / r_ss + 2.0 * T, 2e-3);
}

TEST(Manoeuvre, ATrialThatEndsEarlyReportsTheMissingIndicesAsNaN) {
  const Scenario s = linear_vessel(0.332, 0.01);
  ManoeuvreParams p;
  p.rudder = 1.0 * degree;  // 90° takes 127 s
  p.duration = 20.0;
  const auto t = trackline::run_manoeuvre(s, p).turning_circle;
  EXPECT_TRUE(std::isnan(t.advance));
  EXPECT_TRUE(std::isnan(t.tactical_diameter));
  EXPECT_TRUE(std::isfinite(t.steady_turning_radius));
}

TEST(Manoeuvre, ParametersAreValidated) {
  const Scenario s = linear_vessel(0.332, 0.01);
  const auto refused = [&](auto change, const char* key) {
    ManoeuvreParams p;
    change(p);
    try {
      (void)trackline::run_manoeuvre(s, p);
      ADD_FAILURE() << key << " accepted";
    } catch (const trackline::ParameterError& e) {
      EXPECT_EQ(e.where(), key);
    }
  };
  refused([](ManoeuvreParams& p) { p.rudder = 0.0; }, "manoeuvre.rudder");
  refused([](ManoeuvreParams& p) { p.rudder = std::nan(""); }, "manoeuvre.rudder");
  refused([](ManoeuvreParams& p) { p.heading_change = -0.1; }, "manoeuvre.heading_change");
  refused([](ManoeuvreParams& p) { p.execute_time = 0.005; }, "manoeuvre.execute_time");
  refused([](ManoeuvreParams& p) { p.duration = 5.0; }, "manoeuvre.duration");
  refused([](ManoeuvreParams& p) { p.duration = 1e12; }, "manoeuvre.duration");
}

}  // namespace
