// The runner's support for paths with discrete state (guidance/path.hpp, SwitchingPath): the
// zero crossing of the switching function is located inside the step, the path advances
// there, and the rest of the step is integrated with the new path state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

namespace {

using trackline::PathFrame;
using trackline::Pose;

// Two parallel northbound lines: y = 0 until the vessel passes x = switch_x, then
// y = offset.
struct TwoLegs {
  double switch_x = 0.0;
  double offset = 0.0;
  int leg = 0;

  [[nodiscard]] PathFrame frame(const Pose& pose) const noexcept {
    const double y0 = leg == 0 ? 0.0 : offset;
    return PathFrame{pose.y - y0, pose.x, 0.0, 0.0, 1.0, 0.0};
  }
  [[nodiscard]] double switching_function(const Pose& pose) const noexcept {
    return leg == 0 ? pose.x - switch_x : -std::numeric_limits<double>::infinity();
  }
  void advance() noexcept { ++leg; }
};
static_assert(trackline::SwitchingPath<TwoLegs>);

struct SwitchRun {
  trackline::RunResult result;
  std::vector<trackline::Sample> samples;
};

SwitchRun run(double switch_x, double y0, double step) {
  trackline::Scenario sc = trackline::paper::case_scenario(1, trackline::ControllerType::tlc);
  sc.simulation.step = step;
  sc.simulation.duration = 60.0;
  sc.initial = {0.0, y0, 0.0, 0.0};
  SwitchRun out;
  const trackline::Plant<trackline::Nomoto, TwoLegs> plant{trackline::Nomoto(sc.vessel),
                                                          trackline::Disturbance(sc.disturbance, step),
                                                          TwoLegs{switch_x, 40.0, 0}, sc.rudder,
                                                          sc.metrics};
  const trackline::Tlc controller(sc.resolved_controller().tlc);
  out.result = trackline::simulate(plant, controller, sc.initial, sc.simulation,
                                   [&](const trackline::Sample& s) { out.samples.push_back(s); }, 1);
  return out;
}

}  // namespace

// The paper's vessel moves north at about 5 m/s: it passes x = 123.4567 m inside a step of
// 0.1 s. The advance happens within 2^-40 of a step of the crossing, not at a step boundary.
TEST(SwitchingPath, AdvancesAtTheCrossingInsideTheStep) {
  const double switch_x = 123.4567;
  const SwitchRun r = run(switch_x, 0.0, 0.1);
  ASSERT_EQ(r.result.status, trackline::RunStatus::not_converged) << "converged to the new line needs longer";
  ASSERT_EQ(r.result.path_switches, 1);
  // The crossing: the last sample before it and the first after bracket switch_x, and the
  // measured cross-track error jumps by the lines' offset (40 m) between them.
  std::size_t after = 0;
  while (after < r.samples.size() && r.samples[after].vessel.x < switch_x) ++after;
  ASSERT_GT(after, 0u);
  ASSERT_LT(after, r.samples.size());
  const trackline::Sample& before_switch = r.samples[after - 1];
  const trackline::Sample& after_switch = r.samples[after];
  EXPECT_LT(before_switch.vessel.x, switch_x);
  EXPECT_GE(after_switch.vessel.x, switch_x);
  EXPECT_NEAR(before_switch.measurement.cross_track, before_switch.vessel.y, 1e-12);
  EXPECT_NEAR(after_switch.measurement.cross_track, after_switch.vessel.y - 40.0, 1e-12);
  EXPECT_EQ(after_switch.step, before_switch.step + 1);
  EXPECT_EQ(after_switch.time, static_cast<double>(after_switch.step) * 0.1);  // time stays n h
}

// Locating the crossing inside the step makes the run independent of where the step grid
// falls: halving the step changes the state after the switch at RK4's order (the error of a
// switch taken at the next step boundary instead would be first order in h, ~h U = 0.5 m).
TEST(SwitchingPath, CrossingLocatedInsideTheStepKeepsFourthOrder) {
  const double switch_x = 101.0;
  const SwitchRun coarse = run(switch_x, 0.0, 0.02);
  const SwitchRun fine = run(switch_x, 0.0, 0.01);
  ASSERT_EQ(coarse.result.path_switches, 1);
  ASSERT_EQ(fine.result.path_switches, 1);
  const trackline::Sample& a = coarse.samples.back();
  const trackline::Sample& b = fine.samples.back();
  ASSERT_EQ(a.time, b.time);
  std::printf("y(60 s): h = 0.02 s %.12f m, h = 0.01 s %.12f m\n", a.vessel.y, b.vessel.y);
  EXPECT_NEAR(a.vessel.y, b.vessel.y, 1e-6) << "y(60 s) with h = 0.02 and 0.01 s";
  EXPECT_NEAR(a.vessel.psi, b.vessel.psi, 1e-8);
}

// A vessel that starts past the switching point starts on the next leg.
TEST(SwitchingPath, StartPastTheSwitchAdvancesFirst) {
  const SwitchRun r = run(-10.0, 5.0, 0.1);
  EXPECT_EQ(r.result.path_switches, 1);
  EXPECT_NEAR(r.samples.front().measurement.cross_track, 5.0 - 40.0, 1e-12);
}
