// Hard scenarios (docs/reliability.md): far off the line, backwards, spinning, disturbed far
// beyond the observers' design, rudder saturated. Each must end cleanly, converged or
// not_converged, never non_finite; the invariant harness (on for the whole suite, see
// tests/unit/test_invariants.cpp) checks every step of every run on top of that.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_hard_scenarios {

using trackline::ControllerType;
using trackline::RunStatus;
using trackline::Scenario;
constexpr double deg = std::numbers::pi / 180.0;

/// What a run did beyond its metrics, sampled at every step.
struct Trace {
  double duration = 0.0;             ///< [s] of the run, to find its second half
  double max_abs_y = 0.0;            ///< [m]
  double max_abs_r = 0.0;            ///< [rad/s]
  double max_abs_estimate = 0.0;     ///< max |eta_hat| [rad/s^2]
  double tail_estimate_error = 0.0;  ///< max |eta_hat - eta| over the second half [rad/s^2]
  double final_y = 0.0;              ///< [m]
  void operator()(const trackline::Sample& s) {
    max_abs_y = std::max(max_abs_y, std::abs(s.vessel.y));
    max_abs_r = std::max(max_abs_r, std::abs(s.vessel.r));
    max_abs_estimate = std::max(max_abs_estimate, std::abs(s.control.disturbance_estimate));
    if (s.time >= 0.5 * duration)
      tail_estimate_error = std::max(tail_estimate_error, std::abs(s.control.disturbance_estimate - s.eta));
    final_y = s.vessel.y;
  }
};

struct Outcome {
  trackline::RunResult result;
  Trace trace;
};

Outcome run(const Scenario& scenario) {
  Outcome o;
  o.trace.duration = scenario.simulation.duration;
  o.result = trackline::simulate(scenario, std::ref(o.trace), 1);
  return o;
}

std::string label(const Scenario& s) {
  return std::string(trackline::display_name(s.controller.type)) + " " + s.name;
}

Scenario paper(int paper_case, ControllerType type) { return trackline::paper::case_scenario(paper_case, type); }

// ---- far from the line, backwards, spinning ---------------------------------------------

TEST(HardScenario, KilometreOffsetConverges) {
  for (ControllerType type : trackline::paper::table2_controllers) {
    for (double y0 : {1e3, -1e3}) {
      Scenario s = paper(1, type);
      s.initial.y = y0;
      const Outcome o = run(s);
      SCOPED_TRACE(label(s) + " y0 = " + std::to_string(y0));
      EXPECT_EQ(o.result.status, RunStatus::converged);
      EXPECT_LE(o.trace.max_abs_y, std::abs(y0) * (1 + 1e-12));  // never moves away first
    }
  }
}

// 1e5 m at 5 m/s cannot be closed in 520 s: the run ends not_converged, finite, having run
// straight at the line (atan(k y) = 89.9 deg) for most of the way.
TEST(HardScenario, HundredKilometreOffsetHeadsStraightForTheLine) {
  for (ControllerType type : trackline::paper::table2_controllers) {
    Scenario s = paper(3, type);
    s.initial.y = 1e5;
    const Outcome o = run(s);
    SCOPED_TRACE(label(s));
    EXPECT_EQ(o.result.status, RunStatus::not_converged);
    const double at_full_speed = s.vessel.of<trackline::Nomoto>().speed * s.simulation.duration;  // [m]
    EXPECT_LT(o.trace.final_y, 1e5 - 0.95 * at_full_speed);
    EXPECT_GT(o.trace.final_y, 1e5 - at_full_speed);
  }
}

// ... and given the time it needs, it arrives: 2.4e6 steps.
TEST(HardScenario, HundredKilometreOffsetConvergesGivenTime) {
  Scenario s = paper(3, ControllerType::fdo_tlc);
  s.initial.y = 1e5;
  s.simulation.duration = 24000.0;  // 1e5 m / 5 m/s = 20000 s, plus the slower final approach
  const Outcome o = run(s);
  EXPECT_EQ(o.result.status, RunStatus::converged) << o.trace.final_y << " " << o.result.metrics.tail_max_abs_y;
  EXPECT_EQ(o.result.steps, 2400000);
  EXPECT_LT(std::abs(o.trace.final_y), 1.0);
}

TEST(HardScenario, HeadingPlusMinusPiEndsAsThePaperCase) {
  for (int paper_case = 1; paper_case <= trackline::paper::case_count; ++paper_case) {
    for (ControllerType type : trackline::paper::table2_controllers) {
      const RunStatus as_published = run(paper(paper_case, type)).result.status;
      for (double psi0 : {std::numbers::pi, -std::numbers::pi, 0.999 * std::numbers::pi}) {
        Scenario s = paper(paper_case, type);
        s.initial.psi = psi0;
        const Outcome o = run(s);
        SCOPED_TRACE(label(s) + " psi0 = " + std::to_string(psi0));
        EXPECT_EQ(o.result.status, as_published);
      }
    }
  }
}

// 20 rad/s (1146 deg/s) is far beyond any USV; the cubic damping alpha r^3 and the
// controller bring it down within seconds and the run ends as the paper case does.
TEST(HardScenario, LargeInitialYawRateEndsAsThePaperCase) {
  for (ControllerType type : trackline::paper::table2_controllers) {
    const RunStatus as_published = run(paper(3, type)).result.status;
    for (double r0 : {20.0, -20.0}) {
      Scenario s = paper(3, type);
      s.initial.r = r0;
      const Outcome o = run(s);
      SCOPED_TRACE(label(s) + " r0 = " + std::to_string(r0));
      EXPECT_EQ(o.result.status, as_published);
      EXPECT_LE(o.trace.max_abs_r, std::abs(r0));
    }
  }
}

// ---- disturbances beyond the observers' design ------------------------------------------

// eta = 20 rad/s^2 constant, plus a 5 rad/s^2 sine at 2 rad/s: 40x the paper's and twice
// FDO-TLC's ||theta|| <= M_theta = 10 range. Unlimited rudder can still cancel it.
TEST(HardScenario, DisturbanceFarBeyondDesignEndsCleanly) {
  for (ControllerType type : trackline::paper::table2_controllers) {
    Scenario s = paper(3, type);
    s.disturbance.constant = 20.0;
    s.disturbance.sine.push_back({5.0, 2.0, 0.0});
    const Outcome o = run(s);
    SCOPED_TRACE(label(s));
    EXPECT_NE(o.result.status, RunStatus::non_finite);
    EXPECT_TRUE(std::isfinite(o.result.metrics.itae_we));
    if (type == ControllerType::fdo_tlc) {  // its estimate saturates at M_theta, never beyond
      EXPECT_LE(o.trace.max_abs_estimate, s.controller.fdo.theta_bound * (1 + 1e-9));
    }
  }
}

// The same disturbance with a 35 deg rudder: no rudder can hold the course, the vessel
// turns in circles; the yaw rate stays bounded by the cubic damping and the run ends
// not_converged, with every state finite and the observers' estimates bounded.
TEST(HardScenario, UnbeatableDisturbanceWithSaturatedRudderEndsNotConverged) {
  for (ControllerType type : trackline::paper::table2_controllers) {
    Scenario s = paper(3, type);
    s.disturbance.constant = 20.0;
    s.rudder.max_angle = 35.0 * deg;
    s.rudder.max_rate = 10.0 * deg;
    const Outcome o = run(s);
    SCOPED_TRACE(label(s));
    EXPECT_EQ(o.result.status, RunStatus::not_converged);
    EXPECT_LT(o.trace.max_abs_r, 100.0);
  }
}

// ---- rudder limits on the paper's cases -------------------------------------------------

struct LimitCase {
  double max_angle_deg;
  double max_rate_deg_s;
};

// 35 deg and 10 deg/s is a typical steering machine; 5 deg/s is a slow, harsh one. Limits
// change how the vessel turns in, not whether it converges, and the observers, which see
// the rudder actually applied, do not wind up: after the saturated start their estimate
// error is as small as without limits.
TEST(HardScenario, PaperCasesWithRudderLimitsConvergeWithoutWindUp) {
  for (const LimitCase limits : {LimitCase{35.0, 10.0}, LimitCase{35.0, 5.0}}) {
    for (int paper_case = 1; paper_case <= trackline::paper::case_count; ++paper_case) {
      for (ControllerType type : trackline::paper::table2_controllers) {
        const Outcome free = run(paper(paper_case, type));
        Scenario s = paper(paper_case, type);
        s.rudder.max_angle = limits.max_angle_deg * deg;
        s.rudder.max_rate = limits.max_rate_deg_s * deg;
        const Outcome limited = run(s);
        SCOPED_TRACE(label(s) + " limits " + std::to_string(limits.max_angle_deg) + " deg, " +
                     std::to_string(limits.max_rate_deg_s) + " deg/s");
        EXPECT_EQ(limited.result.status, free.result.status);
        if (type == ControllerType::fdo_tlc || paper_case == 1) {
          EXPECT_EQ(limited.result.status, RunStatus::converged);
        }
        EXPECT_LE(limited.result.metrics.max_abs_rudder, s.rudder.max_angle);
        // Wind-up would show as an estimate error that outlives the saturated start, or an
        // estimate pushed beyond the free run's: the error over the second half must be the
        // free run's (1e-9 rad/s^2 absorbs round-off where both are ~0), and the peak estimate
        // within 0.05 rad/s^2 (a tenth of the paper's largest disturbance) of the free run's.
        EXPECT_LE(limited.trace.tail_estimate_error, 1.01 * free.trace.tail_estimate_error + 1e-9);
        EXPECT_LE(limited.trace.max_abs_estimate, free.trace.max_abs_estimate + 0.05);
      }
    }
  }
}

}  // namespace test_hard_scenarios
