// MSS's Otter demo reproduced (issue 23 requirement 7): the shipped scenarios
// scenarios/otter-simotter-{alos,ilos}.yaml switch waypoints within 0.5 s of SIMotter.m, and
// the heading steps of scenarios/otter-simotter-heading.yaml rise as SIMotter's mode 1.
//
// The reference times are MSS's own: SIMotter.m at MSS 736a3d1 (cybergalactic/MSS), modes 2
// (ALOS) and 3 (ILOS) with the sensor noise off, run headless under GNU Octave 7.3 outside
// this project (the original script, its menu and plots stubbed; bit-identical to a driver of
// its loop): the first sample at which ALOSpsi.m/ILOSpsi.m report the next waypoint active.
// docs/vessels.md, "SIMotter reproduced", gives the other numbers beside MSS's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "trackline/guidance/spline_path.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/study/recorded_run.hpp"

namespace test_simotter {

namespace fs = std::filesystem;

/// The instants [s] at which the active segment changed, from a trajectory recorded every step.
std::vector<double> switch_times(const std::vector<trackline::Sample>& samples) {
  std::vector<double> times;
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (samples[i].segment != samples[i - 1].segment) times.push_back(samples[i].time);
  return times;
}

void expect_switches_as_mss(const std::string& file, const std::array<double, 10>& mss) {
  SCOPED_TRACE(file);
  trackline::Scenario scenario =
      trackline::io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / file).scenario;
  scenario.output.interval = scenario.simulation.step;  // every step, as SIMotter logs
  const trackline::io::RecordedRun run = trackline::io::simulate_recorded(trackline::Validated(scenario));
  const std::vector<double> times = switch_times(run.samples);
  ASSERT_EQ(times.size(), mss.size());
  for (std::size_t k = 0; k < mss.size(); ++k) {
    EXPECT_NEAR(times[k], mss[k], 0.5) << "switch " << k + 1;
    std::printf("  switch %zu: trackline %.2f s, MSS %.2f s\n", k + 1, times[k], mss[k]);
  }
}

TEST(SimOtter, AlosSwitchesWithinHalfASecondOfMss) {
  expect_switches_as_mss("otter-simotter-alos.yaml",
                         {68.4, 139.3, 188.1, 236.9, 349.5, 461.9, 583.2, 705.7, 811.75, 917.95});
}

TEST(SimOtter, IlosSwitchesWithinHalfASecondOfMss) {
  expect_switches_as_mss("otter-simotter-ilos.yaml",
                         {68.3, 139.05, 186.9, 235.55, 347.9, 460.2, 583.1, 705.55, 810.7, 916.9});
}

// Mode 4, ALOS on SIMotter's Hermite spline (scenarios/otter-simotter-spline.yaml): the times of
// closest approach to the first four knots within 0.7 s of MSS's. From the 90-degree corner at
// the fourth knot on, the runs part by design (docs/vessels.md, "SIMotter reproduced": beyond a
// corner MSS's nearest sample is the corner's, with the incoming leg's direction).
TEST(SimOtter, SplineKnotApproachesAsMssUpToTheFourthKnot) {
  trackline::Scenario scenario =
      trackline::io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / "otter-simotter-spline.yaml")
          .scenario;
  scenario.output.interval = scenario.simulation.step;
  const trackline::io::RecordedRun run = trackline::io::simulate_recorded(trackline::Validated(scenario));
  const std::vector<std::array<double, 2>>& knots = scenario.path.of<trackline::SplinePath>().spline_points;
  const std::array<double, 4> mss = {71.95, 142.80, 196.10, 244.85};
  std::size_t from = 0;
  for (std::size_t k = 0; k < mss.size(); ++k) {
    // The closest approach to knot k + 1 after the previous one's.
    std::size_t best = from;
    double closest = INFINITY;
    for (std::size_t i = from; i < run.samples.size(); ++i) {
      const double d = std::hypot(run.samples[i].vessel.x - knots[k + 1][0], run.samples[i].vessel.y - knots[k + 1][1]);
      if (d < closest) closest = d, best = i;
    }
    EXPECT_NEAR(run.samples[best].time, mss[k], 0.7) << "knot " << k + 1;
    std::printf("  knot %zu: trackline %.2f s (%.2f m), MSS %.2f s\n", k + 1, run.samples[best].time, closest, mss[k]);
    from = best;
  }
}

// Mode 1, the PID autopilot's heading steps (90 -> 0 deg after 100 s, -> -90 deg after 500 s) in
// the 0.3 m/s current. MSS's numbers, from its every-step log with the definitions of
// sim/manoeuvre.hpp: rise time (10 % to 90 %) 7.8454 s and 90 % at 9.160 s after each step; the
// heading 4.5970 deg at t = 110 s and -85.4030 deg at 510 s; at t = 1000 s the boat is at
// (778.568, -353.288) m. The bounds: 0.5 s on times. The overshoot and settling differ
// by more (1.0 against 1.6 deg): docs/vessels.md, "Heading steps", measures why.
TEST(SimOtter, HeadingStepsRiseAsMss) {
  trackline::Scenario scenario =
      trackline::io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / "otter-simotter-heading.yaml")
          .scenario;
  trackline::ManoeuvreParams trial;
  trial.type = trackline::ManoeuvreType::heading_steps;
  trial.steps = {{100.05, 0.0}, {500.05, -0.5 * std::numbers::pi}};
  trial.execute_time = 100.05;
  trial.duration = 1000.0;
  const trackline::ManoeuvreResult r = trackline::run_manoeuvre(scenario, trial);
  ASSERT_EQ(r.heading_steps.size(), 2u);
  for (const trackline::HeadingStepIndices& step : r.heading_steps) {
    EXPECT_NEAR(step.rise_time, 7.8454, 0.5);
    EXPECT_NEAR(step.time_to_90_percent, 9.160, 0.5);
    std::printf(
        "  step at %.2f s: rise %.3f s (MSS 7.845), 90 %% at %.3f s (MSS 9.160), overshoot %.3f deg (MSS 1.578)\n",
        step.time, step.rise_time, step.time_to_90_percent, step.overshoot * 180.0 / std::numbers::pi);
  }
  const auto at = [&](double t) { return r.samples[static_cast<std::size_t>(std::llround(t / 0.05))]; };
  EXPECT_NEAR(at(110.0).heading * 180.0 / std::numbers::pi, 4.5970, 1.0);
  EXPECT_NEAR(at(510.0).heading * 180.0 / std::numbers::pi, -85.4030, 1.0);
  const trackline::ManoeuvreSample& last = r.samples.back();
  EXPECT_EQ(last.time, 1000.0);
  EXPECT_LT(std::hypot(last.x - 778.568, last.y + 353.288), 1.0) << last.x << ", " << last.y;
}

}  // namespace test_simotter
