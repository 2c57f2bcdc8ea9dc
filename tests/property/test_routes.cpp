// The paper's controllers on routes and circles through Scenario (issue 9): convergence on
// a circle, every segment of a route switched once in order, invariance under moving the
// whole scenario and under mirroring a circle, a two-point route equal to the line, and step
// independence with located switches (model.md section 1.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "support/registered_controllers.hpp"
#include "trackline/core/error.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

using trackline::ControllerType;
using trackline::PathType;
using trackline::RunResult;
using trackline::Scenario;

// The paper's vessel and controller tuning (case 1, no disturbance unless set), `type`.
Scenario base(ControllerType type, int paper_case = 1) {
  Scenario s = trackline::paper::case_scenario(paper_case, type);
  s.simulation.step = 0.01;
  return s;
}

// A circle of radius 400 m about (0, 400): the vessel starts at the origin heading north,
// 20 m outside the circle's tangent point (y = -20), so it must converge onto the circle.
Scenario on_circle(ControllerType type, int paper_case = 1) {
  Scenario s = base(type, paper_case);
  s.path.type = trackline::path_type_of<trackline::CirclePath>;
  s.path.of<trackline::CirclePath>().center = {0.0, 400.0};
  s.path.of<trackline::CirclePath>().radius = 400.0;
  s.initial = {0.0, -20.0, 0.0, 0.0};
  s.simulation.duration = 600.0;
  return s;
}

// A lawn-mower survey: 600 m legs 150 m apart, joined by fillets when `turn_radius` > 0.
Scenario lawn_mower(ControllerType type, double turn_radius, int paper_case = 1) {
  Scenario s = base(type, paper_case);
  s.path.type = trackline::path_type_of<trackline::WaypointRoute>;
  s.path.of<trackline::WaypointRoute>().points = {{0, 0}, {600, 0}, {600, 150}, {0, 150}, {0, 300}, {600, 300}};
  s.path.of<trackline::WaypointRoute>().switch_radius = 30.0;
  s.path.of<trackline::WaypointRoute>().turn_radius = turn_radius;
  s.initial = {0.0, 40.0, 0.0, 0.0};
  s.simulation.duration = 700.0;
  return s;
}

template <class F>
void for_each_controller_type(F&& f) {
  for (ControllerType type : trackline::all_controller_types) f(type);
}

}  // namespace

// On a circle the drift carries the curvature term (M30), so the nominal turns at U / R and
// every TLC controller converges onto the circle from 20 m off, as on the line; so do the
// baselines, ILOS-PID given the time its slower integral mode needs (convergence_duration).
TEST(Routes, EveryControllerConvergesOntoACircle) {
  for_each_controller_type([](ControllerType type) {
    Scenario s = on_circle(type);
    s.simulation.duration = trackline::test::convergence_duration(type, s.controller, s.simulation.duration);
    std::vector<trackline::Sample> samples;
    const RunResult r = trackline::simulate(s, [&](const trackline::Sample& x) { samples.push_back(x); }, 100);
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    ASSERT_EQ(r.status, trackline::RunStatus::converged);
    EXPECT_LT(r.metrics.final_abs_y, 0.05);
    // It went round: the heading grew by more than one lap (U T / R = 5 * 600 / 400 rad).
    EXPECT_GT(samples.back().vessel.psi, 2.0 * std::numbers::pi);
    std::printf("%s circle: final |y_e| %.3g m, IAE %.1f m s\n", std::string(trackline::to_string(type)).c_str(),
                r.metrics.final_abs_y, r.metrics.iae_y);
  });
}

// Every segment boundary of the route is crossed once, in order (5 legs: 4 switches; with
// fillets 5 lines and 4 arcs: 8 transitions), and the vessel ends on the last leg (given
// ILOS-PID's slower integral mode its time, convergence_duration).
TEST(Routes, LawnMowerSwitchesEverySegmentOnce) {
  for_each_controller_type([](ControllerType type) {
    for (double turn_radius : {0.0, 40.0}) {
      Scenario s = lawn_mower(type, turn_radius);
      s.simulation.duration = trackline::test::convergence_duration(type, s.controller, s.simulation.duration);
      const RunResult r = trackline::simulate(s);
      SCOPED_TRACE(::testing::Message() << trackline::to_string(type) << ", turn radius " << turn_radius);
      EXPECT_EQ(r.path_switches, turn_radius > 0.0 ? 8 : 4);
      EXPECT_EQ(r.status, trackline::RunStatus::converged);
      EXPECT_LT(r.metrics.final_abs_y, 1.0);
      std::printf("%s lawn-mower rho=%g: switches %lld, IAE %.1f m s, max |rudder| %.3f\n",
                  std::string(trackline::to_string(type)).c_str(), turn_radius,
                  static_cast<long long>(r.path_switches), r.metrics.iae_y, r.metrics.max_abs_rudder);
    }
  });
}

// Translating and rotating the whole scenario (route and initial pose) changes no metric
// beyond round-off: the path frame is all the controllers see.
TEST(Routes, MovingTheWholeScenarioLeavesTheMetricsUnchanged) {
  const double angle = 0.7, dx = -1234.5, dy = 987.25;
  const double c = std::cos(angle), s = std::sin(angle);
  const auto move = [&](std::array<double, 2> p) { return std::array<double, 2>{dx + c * p[0] - s * p[1], dy + s * p[0] + c * p[1]}; };
  for_each_controller_type([&](ControllerType type) {
    const Scenario a = lawn_mower(type, 40.0, 3);
    Scenario b = a;
    for (auto& p : b.path.of<trackline::WaypointRoute>().points) p = move(p);
    const auto start = move({a.initial.x, a.initial.y});
    b.initial = {start[0], start[1], a.initial.psi + angle, a.initial.r};
    const RunResult ra = trackline::simulate(a);
    const RunResult rb = trackline::simulate(b);
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    EXPECT_EQ(ra.path_switches, rb.path_switches);
    for (auto [x, y] : {std::pair{ra.metrics.itae_we, rb.metrics.itae_we}, std::pair{ra.metrics.iae_y, rb.metrics.iae_y},
                        std::pair{ra.metrics.itae_y, rb.metrics.itae_y},
                        std::pair{ra.metrics.max_abs_rudder, rb.metrics.max_abs_rudder}})
      EXPECT_NEAR(y, x, 1e-9 * std::abs(x));
  });
}

// Mirroring a circle scenario about the line along x (north) through the centre,
// y -> 2 c_y - y, gives the same problem seen in a mirror: the circle is followed the other
// way (ccw <-> cw), the heading and yaw rate change sign (psi -> -psi, r -> -r: in this
// clockwise-from-north frame the direction (cos psi, sin psi) becomes (cos psi, -sin psi)),
// and so must the disturbance (its constant and every sine amplitude). The closed loop is
// then the original's negative (y_e, psi_e, w_e, r and the rudder flip; M27 with d -> -d),
// so every metric is the same to round-off, for every controller (measured: within 4e-11
// relative).
TEST(Routes, MirroredCircleLeavesTheMetricsUnchanged) {
  for_each_controller_type([](ControllerType type) {
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    Scenario a = on_circle(type, 3);
    ASSERT_EQ(a.path.of<trackline::CirclePath>().direction, trackline::CircleDirection::ccw);
    a.disturbance.constant = 0.05;         // a constant part too, so both kinds flip
    a.initial = {30.0, -20.0, 0.3, -0.02};  // off the tangent and turning: every state moves
    Scenario b = a;
    const double cy = a.path.of<trackline::CirclePath>().center[1];
    b.path.of<trackline::CirclePath>().direction = trackline::CircleDirection::cw;
    b.initial = {a.initial.x, 2.0 * cy - a.initial.y, -a.initial.psi, -a.initial.r};
    b.disturbance.constant = -a.disturbance.constant;
    for (trackline::SineComponent& sine : b.disturbance.sine) sine.amplitude = -sine.amplitude;
    const RunResult ra = trackline::simulate(a);
    const RunResult rb = trackline::simulate(b);
    EXPECT_EQ(ra.status, rb.status);
    EXPECT_EQ(ra.steps, rb.steps);
    for (const trackline::MetricField& field : trackline::metric_fields) {
      const double x = field.get(ra.metrics), y = field.get(rb.metrics);
      if (std::isnan(x)) {
        EXPECT_TRUE(std::isnan(y)) << field.key << ": missing in one run only";  // never settled, in both
        continue;
      }
      EXPECT_NEAR(y, x, std::max(1e-9 * std::abs(x), 1e-9)) << field.key;
    }
  });
}

// A route of two points is the line through them, bit for bit, until its end is passed.
TEST(Routes, TwoPointRouteIsTheLineBitForBit) {
  for_each_controller_type([](ControllerType type) {
    Scenario line = base(type, 3);
    line.path.of<trackline::StraightLine>() = {100.0, -50.0, std::atan2(3000.0, 4000.0)};
    line.initial = {100.0, 250.0, 0.0, 0.0};
    Scenario route = line;
    route.path.type = trackline::path_type_of<trackline::WaypointRoute>;
    route.path.of<trackline::WaypointRoute>().points = {{100.0, -50.0}, {100.0 + 4000.0, -50.0 + 3000.0}};  // 5 km: never passed
    const RunResult a = trackline::simulate(line);
    const RunResult b = trackline::simulate(route);
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    EXPECT_EQ(a.metrics.itae_we, b.metrics.itae_we);
    EXPECT_EQ(a.metrics.iae_y, b.metrics.iae_y);
    EXPECT_EQ(a.metrics.final_abs_y, b.metrics.final_abs_y);
    EXPECT_EQ(a.metrics.total_rudder_variation, b.metrics.total_rudder_variation);
  });
}

// The switches are located inside the step, so halving the step changes the metrics of a
// route with sharp corners at RK4's order, not by the h U error of switching at a boundary.
TEST(Routes, StepIndependentWithLocatedSwitches) {
  for_each_controller_type([](ControllerType type) {
    Scenario coarse = lawn_mower(type, 0.0, 3);
    Scenario fine = coarse;
    coarse.simulation.step = 0.01;
    fine.simulation.step = 0.001;
    const RunResult a = trackline::simulate(coarse);
    const RunResult b = trackline::simulate(fine);
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    EXPECT_EQ(a.path_switches, b.path_switches);
    EXPECT_NEAR(a.metrics.iae_y, b.metrics.iae_y, 1e-3 * b.metrics.iae_y);
    EXPECT_NEAR(a.metrics.itae_we, b.metrics.itae_we, 1e-3 * b.metrics.itae_we);
  });
}

// A start within 1 % of the radius from a circle's centre is refused (the frame is undefined
// there, M27), naming the initial position.
TEST(Routes, StartAtTheCircleCentreIsRefused) {
  Scenario s = on_circle(ControllerType::tlc);
  s.initial.x = 0.0;
  s.initial.y = 402.0;
  try {
    s.validate();
    FAIL() << "accepted a start 2 m from the centre of a 400 m circle";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "initial.x");
  }
  s.initial.y = 405.0;
  EXPECT_NO_THROW(s.validate());
}

// A spline (issue 23 requirement 6) through points every 15 degrees of the circle above, as
// far as three quarters of it: every registered controller follows it from 20 m off, the
// runner advances its knot intervals in order, and the vessel ends near it.
TEST(Routes, EveryControllerFollowsASpline) {
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k <= 18; ++k) {
    const double a = k * std::numbers::pi / 12;
    points.push_back({400.0 * std::sin(a), 400.0 - 400.0 * std::cos(a)});
  }
  for_each_controller_type([&points](ControllerType type) {
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    Scenario s = base(type, 1);
    s.path.type = trackline::path_type_of<trackline::SplinePath>;
    s.path.of<trackline::SplinePath>().spline_points = points;
    s.initial = {0.0, -20.0, 0.0, 0.0};
    s.simulation.duration = 600.0;
    const RunResult r = trackline::simulate(s);
    std::printf("%s: status %d switches %g final |y| %.3g tail max |y| %.3g end %.4g\n",
                std::string(trackline::to_string(type)).c_str(), static_cast<int>(r.status), r.metrics.switches,
                r.metrics.final_abs_y, r.metrics.tail_max_abs_y, r.metrics.route_end_time);
    EXPECT_EQ(r.metrics.switches, 17.0);
    EXPECT_LT(r.metrics.final_abs_y, 1.0);
    // Ended (M39): the last waypoint's normal passed, after the 1.4 km of spline.
    EXPECT_TRUE(std::isfinite(r.metrics.route_end_time));
  });
}
