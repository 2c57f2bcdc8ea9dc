// The runner's support for paths with discrete state (guidance/path.hpp, SwitchingPath): the
// zero crossing of the switching function is located inside the step, the path advances
// there, and the rest of the step is integrated with the new path state.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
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
  const trackline::Plant<trackline::Nomoto, TwoLegs> plant{trackline::Nomoto(sc.vessel.of<trackline::Nomoto>()),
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

// At the switch the SOLD restarts on the vessel's output (model.md M31): the tracking error
// e1 = w_e - w̄_e just after it is tiny, where the jump of w_e (the lines are 40 m apart,
// atan(k 40) = 0.2 rad) would otherwise be the error the stabiliser corrects at once.
TEST(SwitchingPath, SoldRestartsOnTheOutputAtTheSwitch) {
  const double switch_x = 123.4567;
  const SwitchRun r = run(switch_x, 0.0, 0.01);
  ASSERT_EQ(r.result.path_switches, 1);
  std::size_t after = 0;
  while (r.samples[after].vessel.x < switch_x) ++after;
  const trackline::Sample& before_switch = r.samples[after - 1];
  const trackline::Sample& after_switch = r.samples[after];
  const double jump = after_switch.control.output_we - before_switch.control.output_we;
  EXPECT_GT(std::abs(jump), 0.15);
  EXPECT_LT(std::abs(after_switch.control.output_we - after_switch.control.nominal_we), 1e-3 * std::abs(jump));
}

// Each controller's switch rule on its own state (M31).
TEST(PathSwitchRule, RestartsTheSoldAndKeepsTheObserversContinuous) {
  const trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::fdo_tlc);
  const trackline::ControllerParams p = sc.resolved_controller();
  const trackline::Measurement before{12.0, 0.3, 0.02, 0.0};
  const trackline::Measurement after{-28.0, 0.3 - 1.2, 0.02, 1.0 / 150.0};
  const trackline::FdoTlc fdo(trackline::params_for<trackline::FdoTlc>(p));
  auto s = fdo.initial_state(before);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] += 0.001 * static_cast<double>(i);  // some history
  const auto old_state = s;
  fdo.on_path_switch(s, before, after);
  const trackline::OutputRedefinition& o = fdo.law().redefinition();
  const double we_after = o.output(after.cross_track, after.heading);
  const double we_before = o.output(before.cross_track, before.heading);
  EXPECT_EQ(s[0], we_after);
  EXPECT_NEAR(s[1], after.yaw_rate + o.drift_at_heading(after.heading, after.cross_track, after.curvature).h, 1e-15);
  // chi1 = w_e - xi1 is continuous across the switch.
  EXPECT_NEAR(we_after - s[2], we_before - old_state[2], 1e-15);
  for (std::size_t i = 3; i < s.size(); ++i) EXPECT_EQ(s[i], old_state[i]) << "state " << i << " carries over";
  // Just after the switch both TLC errors vanish.
  const auto e = fdo.evaluate(after, s);
  EXPECT_NEAR(e.terms.error_we, 0.0, 1e-15);
  EXPECT_NEAR(e.terms.error_rate, 0.0, 1e-15);

  const trackline::NdoTlc ndo(trackline::params_for<trackline::NdoTlc>(p));
  auto n = ndo.initial_state(before);
  n[2] = 0.7;
  ndo.on_path_switch(n, before, after);
  EXPECT_EQ(n[0], we_after);
  EXPECT_EQ(n[2], 0.7);
}

// At a transition where the frame is continuous (a fillet's line/arc boundary: the same
// heading error and cross-track, only the curvature changes) `smooth`, the default, carries the
// SOLD over, so the nominal rate stays and r̄ = s2 - h takes the arc's turn rate; `restart`
// restarts it on the output as at a corner (M31). A corner restarts under both.
TEST(PathSwitchRule, SmoothCarriesTheSoldOverAContinuousFrame) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::tlc);
  const trackline::Measurement on_line{1.5, -0.01, 0.003, 0.0};
  const trackline::Measurement on_arc{1.5, -0.01, 0.003, 1.0 / 40.0};
  const std::array<double, 2> history{-0.002, 0.0007};
  for (const auto rule : trackline::all_values<trackline::SoldSwitch>) {
    sc.controller.tlc.sold_switch = rule;
    const trackline::Tlc tlc(sc.resolved_controller().tlc);
    const trackline::OutputRedefinition& o = tlc.law().redefinition();
    auto s = history;
    tlc.on_path_switch(s, on_line, on_arc);
    SCOPED_TRACE(std::string(to_string(rule)));
    if (rule == trackline::SoldSwitch::smooth) {
      EXPECT_EQ(s, history);  // w_e is the same in both frames: shifted by exactly 0
    } else {
      EXPECT_EQ(s[0], o.output(on_arc.cross_track, on_arc.heading));
      EXPECT_EQ(s[1], on_arc.yaw_rate + o.drift_at_heading(on_arc.heading, on_arc.cross_track, on_arc.curvature).h);
    }
    // A corner: the heading error jumps by the turn; both rules restart.
    const trackline::Measurement after_corner{1.5, -0.01 - 1.2, 0.003, 0.0};
    s = history;
    tlc.on_path_switch(s, on_line, after_corner);
    EXPECT_EQ(s[0], o.output(after_corner.cross_track, after_corner.heading));
  }
}

// The sampled mode switches at its samples: path_switched() rebases the state and returns
// the command for the new frame; the next update() integrates from the new frame's sample.
TEST(PathSwitchRule, SampledModeSwitchesAtASample) {
  const trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::tlc);
  trackline::Sampled<trackline::Tlc> c(sc.resolved_controller().tlc);
  EXPECT_EQ(c.path_switched({1.0, 0.0, 0.0, 0.0}, {2.0, 0.0, 0.0, 0.0}).status,
            trackline::UpdateStatus::invalid_measurement) << "nothing to rebase before the first update";
  (void)c.update({30.0, -0.1, 0.01, 0.0}, 0.1);
  const trackline::Measurement after{-10.0, 0.9, 0.01, 0.0};
  const trackline::ControlOutput out = c.path_switched({30.0, -0.1, 0.01, 0.0}, after);
  EXPECT_EQ(out.status, trackline::UpdateStatus::ok);
  EXPECT_EQ(out.output_we, out.nominal_we) << "the SOLD restarts on the output";
  EXPECT_EQ(c.state()[0], c.law().law().redefinition().output(after.cross_track, after.heading));
  EXPECT_EQ(c.update({-9.5, 0.88, 0.012, 0.0}, 0.1).status, trackline::UpdateStatus::ok);
}
