// The standard manoeuvres (sim/manoeuvre.hpp, docs/vessels.md "Manoeuvres") against the closed
// forms of the linear first-order Nomoto model, and their validation; the heading autopilot's
// steps (docs/vessels.md, "Heading steps").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/sim/manoeuvre.hpp"

namespace test_manoeuvre {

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

// ---- heading steps --------------------------------------------------------------------------

ManoeuvreParams heading_steps(std::vector<trackline::HeadingStep> steps, double duration) {
  ManoeuvreParams p;
  p.type = ManoeuvreType::heading_steps;
  p.steps = std::move(steps);
  p.execute_time = p.steps.front().time;
  p.duration = duration;
  return p;
}

/// The largest |psi - psi_d| of a heading-steps trial [rad].
double largest_tracking_error(const trackline::ManoeuvreResult& r) {
  double e = 0.0;
  for (const trackline::ManoeuvreSample& s : r.samples) e = std::max(e, std::abs(s.heading - s.desired_heading));
  return e;
}

// On the linear Nomoto vessel that is its own design model the PID's feedforward (T/K) a_d +
// (1/K) r_d makes psi follow psi_d exactly in continuous time (the error equation is homogeneous
// from a zero error). The digital autopilot holds its command over each step, so what is left is
// the hold's lag, first order in h: halving the step halves the error. The integral removes any
// offset, and the reference model reaches each commanded heading.
TEST(Manoeuvre, HeadingStepsOnTheMatchedNomotoModelFollowTheReferenceToFirstOrderInTheStep) {
  const auto trial = [](double h) {
    Scenario s = linear_vessel(2.0, h);
    s.controller.tlc.omega_n = 1.0;
    s.controller.tlc.zeta = 1.0;
    s.controller.reference.omega = 0.5;
    return trackline::run_manoeuvre(s, heading_steps({{5.0, 30.0 * degree}, {60.0, -20.0 * degree}}, 120.0));
  };
  const trackline::ManoeuvreResult coarse = trial(0.02);
  const trackline::ManoeuvreResult fine = trial(0.01);
  const double e_coarse = largest_tracking_error(coarse), e_fine = largest_tracking_error(fine);
  EXPECT_GT(e_coarse, 0.0);
  EXPECT_NEAR(e_fine / e_coarse, 0.5, 0.05) << e_coarse << " " << e_fine;
  EXPECT_LT(e_coarse, 0.01 * degree * 30.0);  // a hundredth of the step
  ASSERT_EQ(fine.heading_steps.size(), 2u);
  EXPECT_EQ(fine.heading_steps[0].time, 5.0);
  EXPECT_EQ(fine.heading_steps[1].time, 60.0);
  EXPECT_NEAR(fine.samples.back().heading, -20.0 * degree, 1e-6);
  // The references recorded: psi_ref the step's heading from its instant on, psi_d beside psi.
  EXPECT_EQ(fine.samples[499].heading_reference, 0.0);
  EXPECT_EQ(fine.samples[500].heading_reference, 30.0 * degree);
  EXPECT_EQ(fine.samples[6000].heading_reference, -20.0 * degree);
  // A critically damped third-order reference does not overshoot, and psi follows it closely.
  for (const trackline::HeadingStepIndices& step : fine.heading_steps) {
    EXPECT_LT(step.overshoot, 0.01 * degree);
    EXPECT_TRUE(std::isfinite(step.settling_time));
    EXPECT_TRUE(std::isfinite(step.rise_time));
  }
  EXPECT_EQ(fine.origin.side, 1.0);
  EXPECT_EQ(fine.origin.time, 5.0);
}

// controller.reference.at_max_rate acts only at the rate bound: without one the trials are
// bit-identical; with one, keeping a_d there (MSS's refModel.m) feeds the PID an acceleration
// the clipped reference does not make, so the two differ.
TEST(Manoeuvre, TheAccelerationRuleAtTheReferenceRateBoundActsOnlyAtTheBound) {
  const auto trial = [](double max_rate, trackline::AtMaxRate rule) {
    Scenario s = linear_vessel(2.0, 0.02);
    s.controller.tlc.omega_n = 1.0;
    s.controller.tlc.zeta = 1.0;
    s.controller.reference.omega = 0.5;
    s.controller.reference.max_rate = max_rate;
    s.controller.reference.at_max_rate = rule;
    return trackline::run_manoeuvre(s, heading_steps({{5.0, 90.0 * degree}}, 60.0)).samples;
  };
  using enum trackline::AtMaxRate;
  const auto same = [](const std::vector<trackline::ManoeuvreSample>& a,
                       const std::vector<trackline::ManoeuvreSample>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].heading != b[i].heading || a[i].rudder_command != b[i].rudder_command) return false;
    return true;
  };
  EXPECT_TRUE(same(trial(0.0, stop_acceleration), trial(0.0, keep_acceleration)));
  const auto stop = trial(5.0 * degree, stop_acceleration), keep = trial(5.0 * degree, keep_acceleration);
  EXPECT_FALSE(same(stop, keep));
  // The reference's rate stays at the bound either way: psi_d moves at most 5 deg/s.
  for (const auto* run : {&stop, &keep})
    for (std::size_t i = 1; i < run->size(); ++i)
      EXPECT_LE(std::abs((*run)[i].desired_heading - (*run)[i - 1].desired_heading), 5.0 * degree * 0.02 * (1 + 1e-12));
}

// The indices of a ramp of the heading from 0 to 1 rad over 10 s, from t = 5 s, sampled every
// 0.1 s: 10 % to 90 % in 8 s, 90 % at 9 s, no overshoot, inside 1 degree of 1 rad from the
// first sample past 5 + 10 (1 - 1 deg/1 rad) = 14.8255 s, which is 14.9 s.
TEST(Manoeuvre, HeadingStepIndicesOfARampAreItsGeometry) {
  std::vector<trackline::ManoeuvreSample> samples;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.1 * k;
    const double psi = std::clamp((t - 5.0) / 10.0, 0.0, 1.0);
    samples.push_back({t, 0.0, 0.0, psi, 0.0, 1.0, psi, 0.0, 0.0, 1.0, psi - 0.01 * (t > 5.0 && t < 15.0)});
  }
  const std::vector<trackline::HeadingStepIndices> r = trackline::heading_step_indices(samples, {{5.0, 1.0}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].rise_time, 8.0, 1e-9);
  EXPECT_NEAR(r[0].time_to_90_percent, 9.0, 1e-9);
  EXPECT_EQ(r[0].overshoot, 0.0);
  EXPECT_NEAR(r[0].settling_time, 9.9, 1e-9);
  EXPECT_NEAR(r[0].max_tracking_error, 0.01, 1e-12);
  EXPECT_EQ(r[0].from_heading, 0.0);
  EXPECT_EQ(r[0].to_heading, 1.0);
}

TEST(Manoeuvre, HeadingStepsAreValidated) {
  const Scenario s = linear_vessel(0.332, 0.01);
  const auto refused = [&](std::vector<trackline::HeadingStep> steps, double duration, const char* key) {
    ManoeuvreParams p;
    p.type = ManoeuvreType::heading_steps;
    p.steps = std::move(steps);
    p.execute_time = 0.0;
    p.duration = duration;
    try {
      (void)trackline::run_manoeuvre(s, p);
      ADD_FAILURE() << key << " accepted";
    } catch (const trackline::ParameterError& e) {
      EXPECT_EQ(e.where(), key);
    }
  };
  refused({}, 10.0, "manoeuvre.steps");
  refused({{1.0, 0.1}, {1.0, 0.2}}, 10.0, "manoeuvre.steps[1].time");
  refused({{1.005, 0.1}}, 10.0, "manoeuvre.steps[0].time");
  refused({{10.0, 0.1}}, 10.0, "manoeuvre.steps[0].time");
  refused({{-1.0, 0.1}}, 10.0, "manoeuvre.steps[0].time");
  refused({{1.0, std::nan("")}}, 10.0, "manoeuvre.steps[0].heading");
  // A ship without a design model of its own needs controller.model for the autopilot's PID.
  Scenario ship = s;
  ship.vessel.type = trackline::vessel_type_of<trackline::Mariner>;
  ship.simulation.step = 0.1;
  try {
    (void)trackline::run_manoeuvre(ship, heading_steps({{1.0, 0.1}}, 10.0));
    ADD_FAILURE() << "the Mariner without controller.model accepted";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "controller.model");
  }
}

}  // namespace test_manoeuvre
