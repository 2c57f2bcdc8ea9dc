// Every registered controller on the Otter USV in current (issue 23, "done when"): a straight
// line, a filleted route and a spline, each with the gains of the shipped
// scenarios/otter-path-following.yaml (derived from the vessel, docs/vessels.md "The paper's
// controllers on the Otter") in its 0.3 m/s current towards 30 degrees.
//
// What is asserted is physical, not a recorded number: the run stays finite, every segment is
// switched once in order (routes and splines end: the last waypoint's normal is passed), and
// the Otter ends on the path, |y_e| within a quarter of its 2 m length at the end and within
// its length over the last 10 % of the run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_otter_paths {

namespace fs = std::filesystem;
using trackline::ControllerType;
using trackline::RunResult;
using trackline::Scenario;

// The shipped scenario with controller `type`; its path, start and duration are the case's.
Scenario otter(ControllerType type) {
  Scenario s =
      trackline::io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / "otter-path-following.yaml").scenario;
  s.controller.type = type;
  return s;
}

constexpr double boat_length = 2.0;  // [m] the Otter's length (docs/vessels.md M53a)

// Runs every registered controller on the shipped scenario with its path, start and duration
// set by `configure`, and checks each followed the path (`switches` segment switches; `ends`:
// whether the route ends, M39).
template <class Configure>
void every_controller_follows(const char* path, double switches, bool ends, Configure&& configure) {
  for (ControllerType type : trackline::all_controller_types) {
    SCOPED_TRACE(std::string(trackline::to_string(type)));
    Scenario s = otter(type);
    configure(s);
    const RunResult r = trackline::simulate(s);
    std::printf("%-7s %-8s switches %g final |y| %.3g m tail max |y| %.3g m IAE y %.4g m s end %.4g s\n", path,
                std::string(trackline::to_string(type)).c_str(), r.metrics.switches, r.metrics.final_abs_y,
                r.metrics.tail_max_abs_y, r.metrics.iae_y, r.metrics.route_end_time);
    // Not `converged`: w_e is scored on the heading, which the current's crab angle keeps off
    // the path's direction (M22); the cross-track error is what shows the path followed.
    EXPECT_NE(r.status, trackline::RunStatus::non_finite);
    EXPECT_EQ(r.metrics.switches, switches);
    EXPECT_LT(r.metrics.final_abs_y, boat_length / 4);
    EXPECT_LT(r.metrics.tail_max_abs_y, boat_length);
    EXPECT_EQ(std::isfinite(r.metrics.route_end_time), ends);
  }
}

// A line to the north, the Otter starting at rest 10 m east of it, heading north-east.
TEST(OtterPaths, EveryControllerFollowsALineInCurrent) {
  every_controller_follows("line", 0.0, false, [](Scenario& s) {
    s.path.type = trackline::path_type_of<trackline::StraightLine>;
    s.path.of<trackline::StraightLine>() = {};
    s.initial = {0.0, 10.0, std::atan(1.0), 0.0};
    s.simulation.duration = 300.0;
  });
}

// A lawn-mower survey scaled to the Otter: three 200 m legs 40 m apart, every corner a 10 m
// fillet (5 legs and 4 arcs: 8 switches), started at rest on the first waypoint.
TEST(OtterPaths, EveryControllerFollowsAFilletedRouteInCurrent) {
  every_controller_follows("fillets", 8.0, true, [](Scenario& s) {
    auto& route = s.path.of<trackline::WaypointRoute>();
    route.points = {{0, 0}, {200, 0}, {200, 40}, {0, 40}, {0, 80}, {200, 80}};
    route.switch_radius = 0.0;
    route.turn_radius = 10.0;
    s.initial = {0.0, 0.0, 0.0, 0.0};
    s.simulation.duration = 700.0;
  });
}

// A meander through seven knots 40 m apart along the north axis, 15 m either side (a MAKIMA
// spline, path.type spline: 6 knot intervals, 5 knot passages), started at rest on it.
TEST(OtterPaths, EveryControllerFollowsASplineInCurrent) {
  every_controller_follows("spline", 5.0, true, [](Scenario& s) {
    s.path.type = trackline::path_type_of<trackline::SplinePath>;
    s.path.of<trackline::SplinePath>().spline_points = {{0, 0},   {40, 15},  {80, 0}, {120, -15},
                                                        {160, 0}, {200, 15}, {240, 0}};
    s.initial = {0.0, 0.0, 0.0, 0.0};
    s.simulation.duration = 400.0;
  });
}

}  // namespace test_otter_paths
