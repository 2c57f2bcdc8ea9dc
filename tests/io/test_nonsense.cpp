// No silent nonsense, round three (issue 21 item 5; docs/reliability.md section 19): a scenario
// far from the origin or at a crawl, a route whose legs are shorter than a step, a switch
// radius longer than the last leg, a radius whose curvature is infinite and a container shaft
// with no straight-running speed are refused at load with the key and its place, or run as
// the switching rule says; a sweep's case warnings reach its summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support/scenario_errors.hpp"
#include "support/sweep_specs.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace test_nonsense {

const std::filesystem::path kFixtures = test::cli_fixtures();
using test::scenario_error;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- far from the origin ----------------------------------------------------------------------

TEST(Nonsense, CoordinatesBeyondTheStepsResolutionAreRefused) {
  // At 1e15 m the vessel never moved and "converged" with ITAE 0; at 1e13 m the route's end
  // was off by 1.5 %. U h = 5 m/s x 0.01 s: the largest coordinate is 0.05 x 2^32 = 2.1e8 m.
  const std::string base = "simulation: {duration: 10, step: 0.01}\n";
  EXPECT_TRUE(has(scenario_error(base + "initial: {x: 1e15}\n"), "case.yaml:2:11: initial.x: 1e+15 is too far from the origin"))
      << scenario_error(base + "initial: {x: 1e15}\n");
  EXPECT_TRUE(has(scenario_error(base + "initial: {y: -1e13}\npath: {y0: -1e13}\n"), "initial.y: 1e+13 is too far"));
  EXPECT_TRUE(has(scenario_error(base + "path: {x0: 1e13}\n"), "case.yaml:2:8: path.x0: 1e+13 is too far"));
  EXPECT_TRUE(has(scenario_error(base + "path: {type: waypoints, points: [[0, 0], [1e9, 0], [1e9, 100]]}\n"),
                  "path.points[1]: 1e+09 is too far"));
  EXPECT_TRUE(has(scenario_error(base + "path: {type: circle, center: [3e8, 0], radius: 100}\n"), "path.center:"));
  // The bound is the documented one: 2^20 units in the last place of the coordinate.
  const double limit = 5.0 * 0.01 * std::ldexp(1.0, 52 - min_step_increment_ulps_log2);
  EXPECT_EQ(scenario_error(base + "initial: {x: " + format_number(0.999 * limit) + "}\npath: {x0: " +
                           format_number(0.999 * limit) + "}\n"),
            "");
  EXPECT_NE(scenario_error(base + "initial: {x: " + format_number(1.001 * limit) + "}\n"), "");
  // A slower vessel or a shorter step moves the bound with U h.
  EXPECT_NE(scenario_error(base + "initial: {x: 1e8}\nvessel: {speed: 0.1}\n"), "");
  EXPECT_EQ(scenario_error(base + "initial: {x: 1e6}\npath: {x0: 1e6}\n"), "");
}

TEST(Nonsense, ASpeedBelowOneMillimetrePerSecondIsRefused) {
  for (const double speed : {1e-300, 1e-4, 0.00099}) {
    const std::string message = scenario_error("vessel: {speed: " + format_number(speed) + "}\n");
    EXPECT_TRUE(has(message, "vessel.speed: " + format_number(speed) + " must be finite and >= 0.001 m/s")) << message;
  }
  EXPECT_TRUE(has(scenario_error("controller: {model: {K: 0.707, T: 0.332, alpha: 0, speed: 1e-300}}\n"),
                  "controller.model.speed: 1e-300 must be finite and >= 0.001"));
  EXPECT_EQ(scenario_error("vessel: {speed: 0.001}\ninitial: {y: 1}\nsimulation: {duration: 1}\n"), "");
}

// ---- routes ----------------------------------------------------------------------------------

/// How far past the corner at (corner, 0) a vessel on the line x, turning east, goes [m].
double overshoot(const Scenario& scenario, double corner, RunResult* out = nullptr) {
  double farthest = -1e300;
  const RunResult result =
      simulate(scenario, [&](const Sample& s) { farthest = std::max(farthest, s.vessel.x - corner); }, 1);
  if (out != nullptr) *out = result;
  return farthest;
}

TEST(Nonsense, ARouteAdvancesThroughEveryLegItsStepPasses) {
  // 20,001 collinear points at 1 mm spacing before a corner: at 5 m/s and h = 0.01 s a step
  // passes 50 legs. The runner advanced at most 16 per step, so the route fell behind the
  // vessel, which overshot the corner by 65 m instead of the 26 m of the same route in 3 points.
  Scenario sparse = paper::case_scenario(1, ControllerType::fdo_tlc);
  sparse.simulation.step = 0.01;
  sparse.simulation.duration = 40.0;
  sparse.initial = {0.0, 0.0, 0.0, 0.0};
  sparse.path.type = trackline::path_type_of<trackline::WaypointRoute>;
  sparse.path.of<trackline::WaypointRoute>().points = {{0.0, 0.0}, {20.0, 0.0}, {20.0, 1000.0}};
  Scenario dense = sparse;
  dense.path.of<trackline::WaypointRoute>().points.clear();
  for (int i = 0; i <= 20000; ++i) dense.path.of<trackline::WaypointRoute>().points.push_back({0.001 * i, 0.0});
  dense.path.of<trackline::WaypointRoute>().points.push_back({20.0, 1000.0});
  RunResult sparse_result, dense_result;
  const double sparse_overshoot = overshoot(sparse, 20.0, &sparse_result);
  const double dense_overshoot = overshoot(dense, 20.0, &dense_result);
  std::printf("overshoot past the corner: 3 points %.3f m, 20,002 points %.3f m\n", sparse_overshoot, dense_overshoot);
  EXPECT_EQ(sparse_result.path_switches, 1);
  EXPECT_EQ(dense_result.path_switches, 20000);  // every leg, none left behind
  EXPECT_GT(sparse_overshoot, 1.0);
  EXPECT_NEAR(dense_overshoot, sparse_overshoot, 0.5);
}

TEST(Nonsense, ASwitchRadiusThatDoesNotFitTheLastLegIsRefused) {
  // route_end_time came while the vessel was 40 m short of the last waypoint: it reached the
  // 10 m last leg 50 m before its start, already past the normal through its end.
  const std::string message =
      scenario_error("path:\n  type: waypoints\n  points: [[0, 0], [1000, 0], [990, 0.001]]\n  switch_radius: 50\n");
  EXPECT_TRUE(has(message, "case.yaml:4:3: path.switch_radius: 50 must be < the length")) << message;
  EXPECT_TRUE(has(message, "of leg 1 (path.points[1] to path.points[2]), the last")) << message;
  EXPECT_EQ(scenario_error("path:\n  type: waypoints\n  points: [[0, 0], [1000, 0], [990, 0.001]]\n  switch_radius: 9\n"),
            "");
  // Two points: no switch, so the radius is unused.
  EXPECT_EQ(scenario_error("path:\n  type: waypoints\n  points: [[0, 0], [10, 0]]\n  switch_radius: 50\n"), "");
}

TEST(Nonsense, ARadiusWhoseCurvatureIsInfiniteIsRefused) {
  EXPECT_TRUE(has(scenario_error("path: {type: circle, radius: 1e-310}\n"),
                  "case.yaml:1:22: path.radius: 1e-310 must be large enough that the curvature 1/R is finite"));
  EXPECT_TRUE(has(scenario_error("path: {type: waypoints, points: [[0, 0], [100, 0], [100, 100]], turn_radius: 1e-310}\n"),
                  "path.turn_radius: 1e-310 must be 0 or large enough"));
  EXPECT_EQ(scenario_error("path: {type: circle, radius: 1e-300}\ninitial: {x: 0, y: 1}\n"), "");
}

// ---- check validates as run does --------------------------------------------------------------

TEST(Nonsense, AContainerShaftWithoutASteadySpeedIsRefusedAtItsKey) {
  // `check` accepted it; `run` refused it naming vessel.shaft_speed, with no position.
  const std::string message =
      scenario_error("vessel:\n  type: container\n  container:\n    shaft_speed: 0.001\n"
                     "controller: {model: {K: 0.1, T: 20, alpha: 0, speed: 7}}\n");
  EXPECT_TRUE(has(message, "case.yaml:4:5: vessel.container.shaft_speed: 0.001 gives no straight-running speed"))
      << message;
  ContainerParams slow;
  slow.shaft_speed = 0.001;
  EXPECT_TRUE(std::isnan(Container::steady_speed_of(slow)));
  EXPECT_GT(Container::steady_speed_of(ContainerParams{}), 7.0);
}

// ---- a sweep's case warnings -----------------------------------------------------------------

TEST(Nonsense, ASweepCountsItsCasesWarningsByKey) {
  const SweepSpec spec = load_sweep_spec(kFixtures / "sweep_degrees.yaml");
  EXPECT_TRUE(spec.warnings.empty());
  const std::vector<CaseRow> rows = run_sweep(spec, Shard{}, 2);
  ASSERT_EQ(rows.size(), 200U);
  for (const CaseRow& row : rows) EXPECT_EQ(row.warnings, std::vector<std::string>{"initial.psi"});
  const SweepInfo info = sweep_info(spec, Shard{}, "test");
  const Json summary = sweep_summary(info, rows);
  ASSERT_TRUE(summary.contains("warnings"));
  EXPECT_EQ(summary["warnings"]["initial.psi"]["runs"], 200);
  EXPECT_EQ(summary["warnings"]["initial.psi"]["cases"].size(), 200U);
  // rows.json carries them, so that a merge gives the same summary.
  const std::vector<CaseRow> back = parse_rows_json(rows_json(info, rows).dump(), "rows.json", info);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(back[i].warnings, rows[i].warnings) << i;
  EXPECT_EQ(sweep_summary(info, back).dump(), summary.dump());
  // Without warnings, neither file has the key.
  std::vector<CaseRow> quiet = rows;
  for (CaseRow& row : quiet) row.warnings.clear();
  EXPECT_FALSE(sweep_summary(info, quiet).contains("warnings"));
  EXPECT_EQ(rows_json(info, quiet).dump().find("warnings"), std::string::npos);
}

}  // namespace test_nonsense
}  // namespace trackline::io
