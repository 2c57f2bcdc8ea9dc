// Performance indices (metrics/metrics.hpp, paper eq. 64): the ITAE integral carried as a
// closed-loop state, the sampled rudder indices, and the route indices (M38, M39).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "support/line_plant.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_metrics {

// ITAE of e0 exp(-t/tau): int_0^inf t |e0| exp(-t/tau) dt = |e0| tau^2. Over 40 tau the
// neglected tail is |e0| tau^2 (1 + 40) e^-40 ~ 2e-16 of it.
TEST(Itae, ExponentialDecayThroughRk4Integrand) {
  for (double e0 : {0.98, -0.4}) {
    const double tau = 3.0;
    const double h = 0.01;
    // (ITAE, t): the same integrand as ClosedLoop, t |w_e|, with w_e given in closed form.
    std::array<double, 2> x{0.0, 0.0};
    auto f = [&](double, const std::array<double, 2>& s) {
      return std::array<double, 2>{s[1] * std::abs(e0 * std::exp(-s[1] / tau)), 1.0};
    };
    for (int n = 0; n < 12000; ++n) x = trackline::rk4_step(f, x, h);
    EXPECT_NEAR(x[0], std::abs(e0) * tau * tau, 1e-10) << "e0 = " << e0;
  }
}

// A stand-in controller that makes the real closed loop (ClosedLoop + simulate) produce
// w_e(t) = e0 exp(-t/tau) exactly: with k = 0 in the scored output, w_e = psi, and the
// rudder delta(r) = (T/K) (r (1/T - 1/tau) + alpha r^3/T) turns the plant's yaw row into
// r' = -r/tau; from r(0) = -e0/tau, psi(0) = e0 that gives psi = e0 exp(-t/tau).
struct ExponentialHeadingServo {
  static constexpr std::size_t state_size = 1;
  using State = std::array<double, 1>;
  struct Evaluation {
    trackline::ControlOutput output;
  };
  trackline::NomotoParams vessel;
  double tau;
  [[nodiscard]] State initial_state(const trackline::Measurement&) const noexcept { return {0.0}; }
  [[nodiscard]] Evaluation evaluate(const trackline::Measurement& m, const State&) const noexcept {
    const double r = m.yaw_rate;
    const double rudder = vessel.T / vessel.K * (r * (1.0 / vessel.T - 1.0 / tau) + vessel.alpha * r * r * r / vessel.T);
    return {trackline::ControlOutput{rudder, m.heading, 0.0, 0.0}};
  }
  [[nodiscard]] State derivative(const trackline::Measurement&, const State&, const Evaluation&, double) const noexcept {
    return {0.0};
  }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const trackline::Measurement&, const trackline::Measurement&) const noexcept {}
};
static_assert(trackline::ContinuousController<ExponentialHeadingServo>);

TEST(Itae, ExponentialDecayThroughTheClosedLoop) {
  const trackline::NomotoParams vessel;
  const double tau = 4.0;
  const double e0 = 0.6;
  // The scored output is w_e = psi + atan(k_m y) from the vessel and the path; with
  // k_m = 1e-18 1/m the atan term (y stays within a few hundred metres) adds under 1e-11 to
  // the ITAE, so the score is that of psi = e0 exp(-t/tau) alone.
  const trackline::test::LinePlant plant{trackline::Nomoto(vessel), trackline::Disturbance(trackline::DisturbanceParams{}, 0.01),
                                 trackline::StraightLine(trackline::StraightLinePath{}), trackline::RudderLimits{},
                                 trackline::MetricsParams{1e-18}};
  trackline::SimulationParams sim;
  sim.duration = 160.0;  // 40 tau
  sim.step = 0.01;
  const ExponentialHeadingServo servo{vessel, tau};
  const trackline::RunResult r = trackline::simulate(plant, servo, trackline::VesselState{0.0, 0.0, e0, -e0 / tau}, sim);
  EXPECT_NEAR(r.metrics.itae_we, e0 * tau * tau, 1e-9);
  EXPECT_NEAR(r.metrics.final_abs_we, e0 * std::exp(-sim.duration / tau), 1e-15);
}

// The sampled indices: max |delta| and the total variation sum |delta_{n+1} - delta_n|,
// which starts at the first sample (no jump from an implicit 0).
trackline::Metrics sampled_result(const trackline::SampledMetrics& m) {
  trackline::Metrics out;
  m.result(out);
  return out;
}

// The boundary indices of a synthetic run of 7 samples (h = 0.5 s, limit 0.6 rad, band 1 m),
// each against its value worked by hand (M24, M82-M84).
TEST(SampledMetrics, IndicesOfAKnownSequence) {
  const std::array<double, 7> rudder{0.5, 0.4, -0.2, -0.2, 0.3, -0.6, 0.1};
  const std::array<double, 7> command{0.7, 0.4, -0.3, -0.2, 0.3, -0.8, 0.1};
  const std::array<double, 7> y{3.0, -2.0, 1.5, 0.5, -1.0, 0.25, 0.0};
  trackline::MetricsParams params;
  params.oscillation_window = 1.0;  // every boundary after n = 0 ... (the window starts at N - floor(w N) = 0)
  trackline::SampledMetrics m(0.5, 6, 0.6, 1.0, params);
  for (std::size_t n = 0; n < 7; ++n) m.add(static_cast<std::int64_t>(n), y[n], rudder[n], command[n]);
  const trackline::Metrics r = sampled_result(m);
  EXPECT_DOUBLE_EQ(r.max_abs_rudder, 0.6);
  EXPECT_NEAR(r.total_rudder_variation, 0.1 + 0.6 + 0.0 + 0.5 + 0.9 + 0.7, 1e-15);
  EXPECT_DOUBLE_EQ(r.max_abs_rudder_command, 0.8);
  EXPECT_NEAR(r.total_rudder_command_variation, 0.3 + 0.7 + 0.1 + 0.5 + 1.1 + 0.9, 1e-15);
  // sum y^2 = 9 + 4 + 2.25 + 0.25 + 1 + 0.0625 = 16.5625 over 7 samples.
  EXPECT_NEAR(r.rms_y, std::sqrt(16.5625 / 7.0), 1e-15);
  // |y| > 1 last at n = 2 (|-1.0| is not outside the band): settled from t_3 = 1.5 s.
  EXPECT_EQ(r.settling_time_y, 1.5);
  // sum delta^2 = 0.25 + 0.16 + 0.04 + 0.04 + 0.09 + 0.36 + 0.01 = 0.95.
  EXPECT_NEAR(r.rms_rudder, std::sqrt(0.95 / 7.0), 1e-15);
  // sum of squared changes 0.01 + 0.36 + 0 + 0.25 + 0.81 + 0.49 = 1.92 over 6 intervals of 0.5 s.
  EXPECT_NEAR(r.rms_rudder_rate, std::sqrt(1.92 / 6.0) / 0.5, 1e-14);
  // Only |-0.6| is within 1 % of the limit.
  EXPECT_NEAR(r.rudder_at_limit_share, 1.0 / 7.0, 1e-15);
  // The window (every sample): band b = 0.5 * 0.6 = 0.3. Sides: 0.5 -> +1, 0.4 +1,
  // -0.2 keeps +1, 0.3 keeps +1 (not > b), -0.6 -> -1 (a reversal at n = 5), 0.1 keeps -1.
  EXPECT_EQ(m.reversals(), 1);
  EXPECT_NEAR(r.tail_rudder_amplitude, 0.5 * (0.5 - -0.6), 1e-15);
  EXPECT_NEAR(r.tail_rudder_at_limit_share, 1.0 / 7.0, 1e-15);
  EXPECT_NEAR(r.tail_rudder_reversals_per_minute, 1.0 / (7.0 * 0.5 / 60.0), 1e-12);
  EXPECT_TRUE(std::isnan(r.tail_rudder_period));  // one reversal has no period
  EXPECT_TRUE(m.has_limit());
  EXPECT_FALSE(trackline::is_limit_cycle(m, params));
}

// A square wave between the limits, period 10 s, in the last quarter of a 100 s run: its
// reversals, period, amplitude and share at the limit, and the limit cycle they make (M80-M81).
TEST(SampledMetrics, ASquareWaveInTheWindowIsALimitCycle) {
  const double h = 0.1, limit = 0.5;
  const std::int64_t steps = 1000;
  trackline::MetricsParams params;  // window 0.25: n >= 750
  trackline::SampledMetrics m(h, steps, limit, 1.0, params);
  for (std::int64_t n = 0; n <= steps; ++n) {
    // Quiet (0.1 rad) before t = 70 s, then +-limit, switching every 5 s from t = 70 s.
    const double delta = n < 700 ? 0.1 : ((n - 700) / 50) % 2 == 0 ? limit : -limit;
    m.add(n, 0.0, delta, delta);
  }
  const trackline::Metrics r = sampled_result(m);
  // The window opens at n = 750 on -limit (its first side, no reversal: the window knows
  // nothing before it); the switches at n = 800, 850, ..., 1000 are five reversals.
  EXPECT_EQ(m.reversals(), 5);
  EXPECT_NEAR(r.tail_rudder_period, 2.0 * (1000 - 800) * h / 4.0, 1e-12);  // 10 s
  EXPECT_EQ(r.tail_rudder_amplitude, limit);
  EXPECT_EQ(r.tail_rudder_at_limit_share, 1.0);
  EXPECT_NEAR(r.tail_rudder_reversals_per_minute, 5.0 / (251 * h / 60.0), 1e-12);
  EXPECT_TRUE(trackline::is_limit_cycle(m, params));
  // The same swings with the rudder unlimited: reported, not judged a limit cycle.
  trackline::SampledMetrics unlimited(h, steps, std::numeric_limits<double>::infinity(), 1.0, params);
  for (std::int64_t n = 0; n <= steps; ++n) {
    const double delta = n < 700 ? 0.1 : ((n - 700) / 50) % 2 == 0 ? limit : -limit;
    unlimited.add(n, 0.0, delta, delta);
  }
  EXPECT_EQ(unlimited.reversals(), 5);  // b = 0.5 * max |delta| before the window = 0.25
  EXPECT_FALSE(trackline::is_limit_cycle(unlimited, params));
  EXPECT_EQ(sampled_result(unlimited).rudder_at_limit_share, 0.0);
  // One reversal fewer than asked for: not a limit cycle.
  params.limit_cycle_reversals = 6.0;
  EXPECT_FALSE(trackline::is_limit_cycle(m, params));
}

// A run that ends outside the band never settled; one that never left it settled at 0.
TEST(SampledMetrics, SettlingTimeAtTheEnds) {
  const trackline::MetricsParams params;
  trackline::SampledMetrics outside(1.0, 2, 1.0, 1.0, params);
  for (std::int64_t n = 0; n <= 2; ++n) outside.add(n, n == 2 ? 1.5 : 0.0, 0.0, 0.0);
  EXPECT_TRUE(std::isnan(sampled_result(outside).settling_time_y));
  trackline::SampledMetrics inside(1.0, 2, 1.0, 1.0, params);
  for (std::int64_t n = 0; n <= 2; ++n) inside.add(n, -1.0, 0.0, 0.0);
  EXPECT_EQ(sampled_result(inside).settling_time_y, 0.0);
}

// The runner's metrics agree with the samples it records: peak and variation of the rudder
// over every step boundary, final |y|, tail max |y|, and the integral of |y| against Simpson's
// rule on the recorded samples (fourth order, so 1e-7 relative at h = 0.01 s).
TEST(RunnerMetrics, ConsistentWithRecordedSamples) {
  const trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::ndo_tlc);
  std::vector<trackline::Sample> samples;
  samples.reserve(52001);
  const trackline::RunResult r = trackline::simulate(sc, [&](const trackline::Sample& s) { samples.push_back(s); }, 1);
  ASSERT_EQ(samples.size(), 52001u);
  ASSERT_EQ(r.steps, 52000);
  double peak = 0.0, variation = 0.0, tail = 0.0, simpson = 0.0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    peak = std::max(peak, std::abs(samples[n].rudder));
    if (n > 0) variation += std::abs(samples[n].rudder - samples[n - 1].rudder);
    if (n >= 52000 - 5200) tail = std::max(tail, std::abs(samples[n].measurement.cross_track));
    EXPECT_EQ(samples[n].step, static_cast<std::int64_t>(n));
    EXPECT_EQ(samples[n].time, static_cast<double>(n) * 0.01);  // n h, never a running sum
  }
  for (std::size_t n = 0; n + 2 < samples.size(); n += 2)
    simpson += 0.01 / 3.0 * (std::abs(samples[n].measurement.cross_track) + 4.0 * std::abs(samples[n + 1].measurement.cross_track) +
                             std::abs(samples[n + 2].measurement.cross_track));
  EXPECT_EQ(r.metrics.max_abs_rudder, peak);
  EXPECT_NEAR(r.metrics.total_rudder_variation, variation, 1e-12 * variation);
  // The Nomoto model has no servo: its actual rudder is the command, index for index (M84).
  EXPECT_EQ(r.metrics.max_abs_rudder_command, r.metrics.max_abs_rudder);
  EXPECT_EQ(r.metrics.total_rudder_command_variation, r.metrics.total_rudder_variation);
  double sum_y2 = 0.0, sum_rudder2 = 0.0, sum_rate2 = 0.0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    sum_y2 += samples[n].measurement.cross_track * samples[n].measurement.cross_track;
    sum_rudder2 += samples[n].rudder_angle * samples[n].rudder_angle;
    if (n > 0) {
      const double rate = (samples[n].rudder_angle - samples[n - 1].rudder_angle) / 0.01;
      sum_rate2 += rate * rate;
    }
  }
  EXPECT_NEAR(r.metrics.rms_y, std::sqrt(sum_y2 / 52001.0), 1e-12 * r.metrics.rms_y);
  EXPECT_NEAR(r.metrics.rms_rudder, std::sqrt(sum_rudder2 / 52001.0), 1e-12 * r.metrics.rms_rudder);
  EXPECT_NEAR(r.metrics.rms_rudder_rate, std::sqrt(sum_rate2 / 52000.0), 1e-9 * r.metrics.rms_rudder_rate);
  std::size_t last_outside = 0;
  for (std::size_t n = 0; n < samples.size(); ++n)
    if (std::abs(samples[n].measurement.cross_track) > sc.simulation.converged_cross_track) last_outside = n;
  EXPECT_EQ(r.metrics.settling_time_y, static_cast<double>(last_outside + 1) * 0.01);
  EXPECT_EQ(r.metrics.tail_max_abs_y, tail);
  EXPECT_EQ(r.metrics.final_abs_y, std::abs(samples.back().measurement.cross_track));
  EXPECT_NEAR(r.metrics.iae_y, simpson, 1e-7 * simpson);
  std::printf("NDO-TLC case 3: peak rudder %.2f deg, iae_y %.6f m s\n", peak * 180 / 3.141592653589793, r.metrics.iae_y);
}

}  // namespace test_metrics

// ---- route metrics (M38, M39) -------------------------------------------------------------

namespace route_metrics {

using trackline::CirclePath;
using trackline::CirclePathParams;
using trackline::Pose;
using trackline::WaypointRoute;
using trackline::WaypointRoutePath;

Pose pose_at(double x, double y) {
  Pose p;
  p.x = x;
  p.y = y;
  return p;
}

// A lawn-mower route whose last leg runs north to (100, 100): leg 0 reaches the same normal
// x = 100 at its own end, which must not end the route.
WaypointRoute lawn_mower() {
  return WaypointRoute(
      WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 50.0}, {0.0, 50.0}, {0.0, 100.0}, {100.0, 100.0}}, 0.0});
}

TEST(RouteEndTime, OnlyTheLastLegsNormalEndsAWaypointRoute) {
  WaypointRoute route = lawn_mower();
  WaypointRoute::EndClock clock;
  // Along leg 0 past x = 100 (the last waypoint's normal), still on leg 0.
  for (int n = 0; n <= 130; ++n) {
    const Pose p = pose_at(static_cast<double>(n), 0.0);
    clock.observe(route, p, route.frame(p), static_cast<double>(n));
  }
  EXPECT_TRUE(std::isnan(clock.end_time()));
}

TEST(RouteEndTime, InterpolatesTheCrossingOfTheLastNormal) {
  WaypointRoute route = lawn_mower();
  while (route.active_segment() + 1 < route.segment_count()) route.advance();
  WaypointRoute::EndClock clock;
  // North along the last leg at 3 m/s from x = 50, sampled every 0.7 s: x = 100 at 50/3 s.
  // The end function is linear in t, so the interpolation is exact to round-off.
  for (int n = 0; n <= 40; ++n) {
    const double t = 0.7 * n;
    const Pose p = pose_at(50.0 + 3.0 * t, 100.0);
    clock.observe(route, p, route.frame(p), t);
  }
  EXPECT_NEAR(clock.end_time(), 50.0 / 3.0, 1e-12);
}

TEST(RouteEndTime, AStartPastTheNormalIsNotAnEnd) {
  WaypointRoute route(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}}, 0.0});
  WaypointRoute::EndClock clock;
  for (int n = 0; n <= 10; ++n) {
    const Pose p = pose_at(120.0 + n, 0.0);
    clock.observe(route, p, route.frame(p), n);
  }
  EXPECT_TRUE(std::isnan(clock.end_time()));
}

TEST(RouteEndTime, OneLapOfACircleInEitherDirection) {
  for (const auto direction : trackline::all_values<trackline::CircleDirection>) {
    const CirclePath circle(CirclePathParams{{10.0, -20.0}, 50.0, direction});
    const double d = circle.direction_sign();
    CirclePath::EndClock clock;
    // phi(t) = 0.4 + d omega t about the centre, sampled every 0.25 s, on and off the circle;
    // the swept angle is linear in t: one lap at 2 pi / omega.
    const double omega = 0.05;  // [rad/s]
    for (int n = 0; n <= 600; ++n) {
      const double t = 0.25 * n, phi = 0.4 + d * omega * t, rho = 50.0 + 5.0 * std::sin(t);
      const Pose p = pose_at(10.0 + rho * std::cos(phi), -20.0 + rho * std::sin(phi));
      clock.observe(circle, p, circle.frame(p), t);
    }
    EXPECT_NEAR(clock.end_time(), 2.0 * std::numbers::pi / omega, 1e-9) << to_string(direction);
  }
}

TEST(RouteEndTime, ALineNeverEnds) {
  const trackline::Scenario s = trackline::paper::case_scenario(1, trackline::ControllerType::tlc);
  EXPECT_TRUE(std::isnan(trackline::simulate(s).metrics.route_end_time));
}

// M38 against the recorded samples: the maximum over the boundaries at t >= t_s, t_s = 100 s
// a whole number of 0.01 s steps (step 10000 included), and missing when the run is shorter.
TEST(SettledMaxCrossTrack, IsTheMaximumOverTheSamplesAfterTheSettlingTime) {
  trackline::Scenario s = trackline::paper::case_scenario(3, trackline::ControllerType::fdo_tlc);
  s.metrics.settling_time = 100.0;
  double expected = 0.0, before = 0.0;
  const trackline::RunResult r = trackline::simulate(
      s,
      [&](const trackline::Sample& x) {
        (x.step >= 10000 ? expected : before) =
            std::max(x.step >= 10000 ? expected : before, std::abs(x.measurement.cross_track));
      },
      1);
  EXPECT_GT(before, expected);  // the approach from 300 m is excluded
  EXPECT_EQ(r.metrics.settled_max_abs_y, expected);
  s.metrics.settling_time = 0.0;
  EXPECT_EQ(trackline::simulate(s).metrics.settled_max_abs_y, before);
  s.metrics.settling_time = s.simulation.duration + 0.005;
  EXPECT_TRUE(std::isnan(trackline::simulate(s).metrics.settled_max_abs_y));
}

TEST(SettledMaxCrossTrack, FirstStepAtAWholeNumberOfSteps) {
  EXPECT_EQ(trackline::first_step_at(100.0, 0.01), 10000);
  EXPECT_EQ(trackline::first_step_at(0.3, 0.1), 3);  // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_EQ(trackline::first_step_at(0.35, 0.1), 4);
  EXPECT_EQ(trackline::first_step_at(0.0, 0.01), 0);
  EXPECT_EQ(trackline::first_step_at(1e300, 0.01), std::numeric_limits<std::int64_t>::max());
}

}  // namespace route_metrics
