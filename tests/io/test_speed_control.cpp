// Speed (issue 23 requirement 4; model.md section 12, docs/vessels.md "Speed control"): the
// Otter's speed PI holds its desired speed on the shipped route, saturates at the shafts'
// limits without winding up, is refused on a vessel without a surge input, and the TLC
// family with the measured speed U(t) is the paper's law bit for bit when U is constant.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "support/scenario_errors.hpp"
#include "trackline/plant/otter.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/recorded_run.hpp"

namespace trackline::io {
namespace test_speed_control {

namespace fs = std::filesystem;

Scenario shipped(const std::string& file) {
  return load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / file).scenario;
}

RecordedRun run_every_step(Scenario scenario) {
  scenario.output.interval = scenario.simulation.step;
  return simulate_recorded(Validated(scenario));
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// ---- with a constant U the measured speed is the design's, bit for bit (M75-M76) -----------

TEST(SpeedSource, MeasuredIsDesignBitForBitOnPaperCase3) {
  Scenario design = shipped("paper-case3.yaml");
  ASSERT_EQ(design.environment.current.speed, 0.0) << "the case must run without current (U(t) = U_n exactly)";
  Scenario measured = design;
  measured.controller.tlc.speed_source = SpeedSource::measured;
  for (const ControllerType type : {ControllerType::tlc, ControllerType::ndo_tlc, ControllerType::fdo_tlc}) {
    SCOPED_TRACE(std::string(to_string(type)));
    design.controller.type = type;
    measured.controller.type = type;
    const RecordedRun a = run_every_step(design);
    const RecordedRun b = run_every_step(measured);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    ASSERT_GT(a.samples.size(), 1000u);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
      const Sample& x = a.samples[i];
      const Sample& y = b.samples[i];
      // The Nomoto vessel reports U_n itself as its speed over ground: sqrt(U^2) = U, exactly.
      ASSERT_TRUE(same_bits(x.measurement.speed, design.vessel.of<Nomoto>().speed));
      const bool same = same_bits(x.vessel.x, y.vessel.x) && same_bits(x.vessel.y, y.vessel.y) &&
                        same_bits(x.vessel.psi, y.vessel.psi) && same_bits(x.vessel.r, y.vessel.r) &&
                        same_bits(x.rudder, y.rudder) && same_bits(x.control.rudder, y.control.rudder) &&
                        same_bits(x.control.nominal_we, y.control.nominal_we) &&
                        same_bits(x.control.disturbance_estimate, y.control.disturbance_estimate) &&
                        same_bits(x.scored_we, y.scored_we);
      if (!same) ++differing;
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_TRUE(same_bits(a.result.metrics.itae_we, b.result.metrics.itae_we));
    EXPECT_TRUE(same_bits(a.result.metrics.iae_y, b.result.metrics.iae_y));
    EXPECT_FALSE(a.result.speed_tracking.controlled);
  }
}

// ---- the shipped Otter scenario -------------------------------------------------------------

/// Whether sample i lies on a straight leg: at least `after` [s] since the last waypoint
/// switch (the turn and the speed's recovery from it) and `before` [s] before the next.
std::vector<bool> on_straight_legs(const std::vector<Sample>& samples, double after, double before) {
  std::vector<double> switches;
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (samples[i].segment != samples[i - 1].segment) switches.push_back(samples[i].time);
  std::vector<bool> straight(samples.size(), true);
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (const double s : switches)
      if (samples[i].time > s - before && samples[i].time < s + after) straight[i] = false;
  return straight;
}

TEST(SpeedControl, OtterSettlesWithinTwoPercentOnTheStraightLegs) {
  const Scenario scenario = shipped("otter-speed-control.yaml");
  ASSERT_EQ(scenario.controller.speed.type, SpeedControlType::pi);
  const double desired = scenario.controller.speed.desired;
  const RecordedRun run = run_every_step(scenario);
  ASSERT_EQ(run.result.status, RunStatus::converged);
  ASSERT_GE(run.result.path_switches, 10);
  // Straight legs: from 10 s after a switch to 5 s before the next (the turn's own speed
  // loss, Coriolis terms of the turn rate, is what the PI then recovers from).
  const std::vector<bool> straight = on_straight_legs(run.samples, 10.0, 5.0);
  double worst = 0.0, worst_time = 0.0, worst_anywhere = 0.0;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const Sample& s = run.samples[i];
    if (s.time < 10.0) continue;
    const double error = std::abs(s.surge_speed - desired);
    worst_anywhere = std::max(worst_anywhere, error);
    if (!straight[i]) continue;
    ++counted;
    if (error > worst) {
      worst = error;
      worst_time = s.time;
    }
  }
  ASSERT_GT(counted, run.samples.size() / 2);
  std::printf("  max |u - u_d| on straight legs %.3g m/s (t = %.2f s), anywhere after 10 s %.3g m/s\n", worst,
              worst_time, worst_anywhere);
  std::printf("  summary: mean |u - u_d| %.4g, max %.4g, rms %.4g m/s over %lld samples\n",
              run.result.speed_tracking.mean_abs_error, run.result.speed_tracking.max_abs_error,
              run.result.speed_tracking.rms_error, static_cast<long long>(run.result.speed_tracking.samples));
  EXPECT_LE(worst, 0.02 * desired) << "at t = " << worst_time << " s";
  // The summary's indices are over the same samples from metrics.speed_settling_time.
  const SpeedTracking& tracking = run.result.speed_tracking;
  ASSERT_TRUE(tracking.controlled);
  EXPECT_EQ(tracking.desired, desired);
  EXPECT_EQ(tracking.settling_time, scenario.metrics.speed_settling_time);
  EXPECT_NEAR(tracking.max_abs_error, worst_anywhere, 1e-15);
  EXPECT_LE(tracking.mean_abs_error, tracking.rms_error);
  EXPECT_LE(tracking.rms_error, tracking.max_abs_error);
}

TEST(SpeedControl, SaturatesAtTheShaftsAndTheIntegralDoesNotWindUp) {
  Scenario scenario = shipped("otter-speed-control.yaml");
  const Otter otter(scenario.vessel.of<Otter>());
  const SurgeForceLimits limits = otter.surge_force_limits();
  EXPECT_NEAR(limits.max, otter_max_surge_force, 1e-12 * otter_max_surge_force);
  EXPECT_LT(limits.min, 0.0);
  // 5 m/s is beyond the Otter's reach (tau_max / (-X_u) = U_max = 3.09 m/s): the command
  // saturates at once and for good, and the integral, which integrates only what the
  // propulsion can deliver (M79), never leaves 0.
  scenario.controller.speed.desired = 5.0;
  scenario.simulation.duration = 120.0;
  const RecordedRun run = run_every_step(scenario);
  ASSERT_NE(run.result.status, RunStatus::non_finite);
  double top_speed = 0.0;
  for (const Sample& s : run.samples) {
    ASSERT_LE(s.surge_force, limits.max) << "t = " << s.time;
    ASSERT_GE(s.surge_force, limits.min) << "t = " << s.time;
    ASSERT_EQ(s.speed_integral, 0.0) << "t = " << s.time;
    top_speed = std::max(top_speed, s.surge_speed);
  }
  EXPECT_EQ(run.samples.back().surge_force, limits.max);
  // Full thrust against the drag on u_r = u - u_c: at most U_max over the water, plus the
  // current's speed over ground.
  EXPECT_LT(top_speed, otter.constants().Umax + scenario.environment.current.speed);
  std::printf("  desired 5 m/s: tau_X held at %.6g N, top speed %.4g m/s\n", run.samples.back().surge_force, top_speed);

  // From rest to 1.5 m/s in still water the start saturates too (d(u_d) + k_p u_d = 256 N >
  // tau_max): the integral holds at 0 through it, and from the first unsaturated instant,
  // error e_1, the loop is the linear one of M78 from z = 0: e(t) = e_1 (1 - omega_s t)
  // e^(-omega_s t), whose overshoot is e^-2 e_1 (13.5 %). A wound-up integral would add to
  // it; the margin of 25 % is for the propeller lag (0.1 s) the design leaves out.
  scenario.controller.speed.desired = 1.5;
  scenario.environment.current.speed = 0.0;
  scenario.simulation.duration = 30.0;
  const RecordedRun start = run_every_step(scenario);
  double overshoot = 0.0;
  double first_error = -1.0;
  for (const Sample& s : start.samples) {
    ASSERT_LE(s.surge_force, limits.max);
    ASSERT_GE(s.surge_force, limits.min);
    if (first_error < 0.0) {
      if (s.surge_force < limits.max)
        first_error = 1.5 - s.surge_speed;
      else
        ASSERT_EQ(s.speed_integral, 0.0) << "t = " << s.time;  // held while saturated
    }
    overshoot = std::max(overshoot, s.surge_speed - 1.5);
  }
  ASSERT_GT(first_error, 0.0) << "the start saturates";
  ASSERT_LT(first_error, 1.5);
  const double linear = std::exp(-2.0) * first_error;
  std::printf("  from rest to 1.5 m/s, still water: e_1 = %.4g m/s, overshoot %.4g m/s (linear e^-2 e_1 = %.4g)\n",
              first_error, overshoot, linear);
  EXPECT_LE(overshoot, 1.25 * linear);
  EXPECT_GE(overshoot, 0.75 * linear);
}

TEST(SpeedControl, NoneIsTheConstantSurgeForceBitForBit) {
  // type none: the Otter's own tau_X, every sample as before the speed controller (the
  // integral a state that stays 0); the SIMotter tests pin the same runs against MSS.
  const Scenario scenario = shipped("otter-simotter-alos.yaml");
  ASSERT_EQ(scenario.controller.speed.type, SpeedControlType::none);
  Scenario shorter = scenario;
  shorter.simulation.duration = 50.0;
  const RecordedRun run = run_every_step(shorter);
  for (const Sample& s : run.samples) {
    ASSERT_EQ(s.surge_force, scenario.vessel.of<Otter>().surge_force);
    ASSERT_EQ(s.speed_integral, 0.0);
  }
  EXPECT_FALSE(run.result.speed_tracking.controlled);
}

// ---- validation -------------------------------------------------------------------------------

TEST(SpeedControl, RefusedOnAVesselWithoutASurgeInput) {
  for (const char* vessel : {"nomoto", "mariner", "container"}) {
    SCOPED_TRACE(vessel);
    const std::string message = test::scenario_error(std::string("vessel: {type: ") + vessel +
                                                     "}\ncontroller: {model: {K: 0.1, T: 10, alpha: 0, speed: 5}, "
                                                     "speed: {type: pi}}\n");
    EXPECT_NE(message.find("controller.speed.type"), std::string::npos) << message;
    EXPECT_NE(message.find("no surge input"), std::string::npos) << message;
  }
}

}  // namespace test_speed_control
}  // namespace trackline::io
