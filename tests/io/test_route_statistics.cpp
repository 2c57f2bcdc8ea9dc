// A run's statistics per piece of its route and per corner (study/route_statistics.hpp,
// docs/metrics.md M86-M87) against hand-computed values on synthetic trajectories, and
// simulation.stop route_end (M85): the run cut at the route's end is the whole run's
// trajectory up to there, its indices those of a run of that duration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/study/recorded_run.hpp"
#include "trackline/study/route_statistics.hpp"

namespace trackline::route_statistics_test {
namespace {

PathParams route(std::vector<std::array<double, 2>> points, double turn_radius = 0.0) {
  PathParams p;
  p.type = path_type_of<WaypointRoute>;
  p.of<WaypointRoute>().points = std::move(points);
  p.of<WaypointRoute>().turn_radius = turn_radius;
  return p;
}

Sample row(double time, std::int64_t segment, double y, double tangent = 0.0) {
  Sample s{};
  s.time = time;
  s.segment = segment;
  s.measurement.cross_track = y;
  s.frame.tangent = tangent;
  return s;
}

TEST(RouteStatistics, LegsAndTheCornerOfAStarboardTurnByHand) {
  // North 100 m, then east: a 90-degree turn to starboard at WP1, no fillets.
  const PathParams path = route({{0, 0}, {100, 0}, {100, 100}});
  const std::vector<Sample> rows{row(0, 0, 1.0), row(1, 0, -2.0), row(2, 1, 3.0), row(3, 1, -4.0), row(4, 1, 0.5)};
  const RouteStatistics s = route_statistics(path, rows);
  ASSERT_EQ(s.pieces.size(), 2u);
  const RoutePieceStatistics& leg0 = s.pieces[0];
  EXPECT_EQ(leg0.kind, RoutePieceKind::leg);
  EXPECT_EQ(leg0.from, 0);
  EXPECT_EQ(leg0.to, 1);
  EXPECT_EQ(leg0.samples, 2);
  EXPECT_DOUBLE_EQ(leg0.start_time, 0.0);
  EXPECT_DOUBLE_EQ(leg0.duration, 2.0);  // to the first row on leg 1
  // Trapezoids (1 + 2)/2 and (2 + 3)/2: the interval from its last row is leg 0's.
  EXPECT_DOUBLE_EQ(leg0.iae_y, 4.0);
  EXPECT_DOUBLE_EQ(leg0.rms_y, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(leg0.max_abs_y, 2.0);
  EXPECT_FALSE(leg0.unfinished);
  const RoutePieceStatistics& leg1 = s.pieces[1];
  EXPECT_EQ(leg1.index, 1);
  EXPECT_EQ(leg1.samples, 3);
  EXPECT_DOUBLE_EQ(leg1.duration, 2.0);
  EXPECT_DOUBLE_EQ(leg1.iae_y, 3.5 + 2.25);
  EXPECT_DOUBLE_EQ(leg1.rms_y, std::sqrt((9.0 + 16.0 + 0.25) / 3.0));
  EXPECT_DOUBLE_EQ(leg1.max_abs_y, 4.0);
  EXPECT_TRUE(leg1.unfinished);
  // The pieces' IAE add up to the trapezoids of the whole trajectory.
  EXPECT_DOUBLE_EQ(leg0.iae_y + leg1.iae_y, 1.5 + 2.5 + 3.5 + 2.25);
  // The outside of a turn to starboard is port, y < 0: the excursion -y peaks at 4 m, t = 3 s.
  ASSERT_EQ(s.corners.size(), 1u);
  EXPECT_EQ(s.corners[0].waypoint, 1);
  EXPECT_DOUBLE_EQ(s.corners[0].turn, std::numbers::pi / 2);
  EXPECT_TRUE(s.corners[0].reached);
  EXPECT_DOUBLE_EQ(s.corners[0].overshoot, 4.0);
  EXPECT_DOUBLE_EQ(s.corners[0].time, 3.0);
  EXPECT_DOUBLE_EQ(s.max_overshoot(), 4.0);
}

TEST(RouteStatistics, APortTurnsOutsideIsStarboardAndAFilletIsItsOwnPiece) {
  // North, then west (a port turn) with a fillet: segments line 0, arc 1, line 1.
  const PathParams path = route({{0, 0}, {100, 0}, {100, -100}, {200, -100}}, 10.0);
  const std::vector<Sample> rows{row(0, 0, 0.0), row(1, 1, 1.5), row(2, 2, -0.5), row(3, 2, 0.7), row(4, 3, -3.0)};
  const RouteStatistics s = route_statistics(path, rows);
  ASSERT_EQ(s.pieces.size(), 4u);
  EXPECT_EQ(s.pieces[1].kind, RoutePieceKind::turn);
  EXPECT_EQ(s.pieces[1].from, 1);
  EXPECT_EQ(s.pieces[2].kind, RoutePieceKind::leg);
  EXPECT_EQ(s.pieces[2].index, 1);
  EXPECT_EQ(s.pieces[3].kind, RoutePieceKind::turn);
  EXPECT_EQ(s.pieces[3].from, 2);
  ASSERT_EQ(s.corners.size(), 2u);
  EXPECT_DOUBLE_EQ(s.corners[0].turn, -std::numbers::pi / 2);
  // Corner WP1's span is its arc and leg 1: the largest y > 0 there, 1.5 m on the arc.
  EXPECT_DOUBLE_EQ(s.corners[0].overshoot, 1.5);
  // Corner WP2 (a starboard turn back north): outside is y < 0, 3 m on its arc.
  EXPECT_DOUBLE_EQ(s.corners[1].turn, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.corners[1].overshoot, 3.0);
}

TEST(RouteStatistics, ACornerNotReachedAndAVesselThatStaysInside) {
  const PathParams path = route({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  // On leg 1 always to starboard (inside of WP1's starboard turn): overshoot 0; WP2 never reached.
  const std::vector<Sample> rows{row(0, 0, 0.0), row(1, 1, 2.0), row(2, 1, 1.0)};
  const RouteStatistics s = route_statistics(path, rows);
  ASSERT_EQ(s.corners.size(), 2u);
  EXPECT_TRUE(s.corners[0].reached);
  EXPECT_EQ(s.corners[0].overshoot, 0.0);
  EXPECT_FALSE(s.corners[1].reached);
  EXPECT_EQ(s.max_overshoot(), 0.0);
}

TEST(RouteStatistics, ACircleIsCutIntoLapsAndALineHasNoPieces) {
  PathParams circle;
  circle.type = path_type_of<CirclePath>;
  // Counter-clockwise (d = +1): the tangent turns by 2 rad a row; 8 rad is past one lap.
  const std::vector<Sample> rows{row(0, 0, 1.0, 0.0), row(1, 0, 1.0, 2.0), row(2, 0, 1.0, 4.0),
                                 row(3, 0, 1.0, 6.0), row(4, 0, 2.0, 8.0), row(5, 0, 2.0, 10.0)};
  const RouteStatistics s = route_statistics(circle, rows);
  ASSERT_EQ(s.pieces.size(), 2u);
  EXPECT_EQ(s.pieces[0].kind, RoutePieceKind::lap);
  EXPECT_EQ(s.pieces[0].samples, 4);
  EXPECT_DOUBLE_EQ(s.pieces[0].duration, 4.0);
  EXPECT_EQ(s.pieces[1].index, 1);
  EXPECT_TRUE(s.corners.empty());
  EXPECT_TRUE(std::isnan(s.max_overshoot()));
  EXPECT_TRUE(route_statistics(PathParams{}, rows).empty());
  // A run stopped at the lap's end (simulation.stop route_end) has its last row just past it,
  // alone on the next lap: the lap is whole, and no piece of one instant follows.
  const std::vector<Sample> to_the_end{row(0, 0, 1.0, 0.0), row(1, 0, 1.0, 2.0), row(2, 0, 1.0, 4.0),
                                       row(3, 0, 1.0, 6.0), row(3.5, 0, 2.0, 6.4)};
  const RouteStatistics one_lap = route_statistics(circle, to_the_end);
  ASSERT_EQ(one_lap.pieces.size(), 1u);
  EXPECT_FALSE(one_lap.pieces[0].unfinished);
  EXPECT_DOUBLE_EQ(one_lap.pieces[0].duration, 3.5);
  EXPECT_DOUBLE_EQ(one_lap.pieces[0].iae_y, 3.0 + 0.5 * 1.5);
}

TEST(RouteStatistics, ARunStoppedAtALapsEndEndsWithThatLapWhole) {
  const io::LoadedScenario loaded = io::parse_scenario(
      "path: {type: circle, center: [0, 400], radius: 400, direction: ccw}\ninitial: {x: 0, y: -20, psi: 0, r: 0}\n"
      "controller: {type: tlc}\nsimulation: {duration: 1000, stop: route_end}\n",
      "circle.yaml");
  const io::RecordedRun run = io::simulate_recorded(Validated<Scenario>(loaded.scenario));
  ASSERT_TRUE(std::isfinite(run.result.metrics.route_end_time));
  ASSERT_EQ(run.route.pieces.size(), 1u);
  EXPECT_EQ(run.route.pieces[0].kind, RoutePieceKind::lap);
  EXPECT_FALSE(run.route.pieces[0].unfinished);
  EXPECT_DOUBLE_EQ(run.route.pieces[0].start_time + run.route.pieces[0].duration, run.samples.back().time);
}

TEST(RouteStatistics, TheCsvAndJsonCarryEveryPiece) {
  const PathParams path = route({{0, 0}, {100, 0}, {100, 100}});
  const std::vector<Sample> rows{row(0, 0, 1.0), row(1, 1, -2.0)};
  const RouteStatistics s = route_statistics(path, rows);
  const io::NamedRouteStatistics named[] = {{"tlc", &s}};
  const std::string csv = io::route_pieces_csv(named);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "run,kind,index,from,to,start_time_s,duration_s,samples,iae_y_m_s,rms_y_m,max_abs_y_m,unfinished");
  EXPECT_NE(csv.find("tlc,leg,0,0,1,0,1,1,1.5,1,1,0\n"), std::string::npos) << csv;
  EXPECT_NE(io::route_corners_csv(named).find("tlc,1,"), std::string::npos);
  const io::Json j = io::route_statistics_json(s);
  EXPECT_EQ(j["pieces"].size(), 2u);
  EXPECT_EQ(j["corners"][0]["overshoot"].get<double>(), 2.0);
  EXPECT_EQ(j["max_corner_overshoot"].get<double>(), 2.0);
  EXPECT_NE(io::route_statistics_markdown(named).find("WP1"), std::string::npos);
}

TEST(RouteStatistics, TheRunnersOvershootIsTheCornersLargestFromEveryStep) {
  // A sharp corner without fillets (a switch radius) and one with: output.interval 0 records
  // every step, so the rows' largest overshoot is the runner's index exactly.
  for (const char* path :
       {"path: {type: waypoints, points: [[0, 0], [300, 0], [300, 200], [0, 200]], switch_radius: 30}\n",
        "path: {type: waypoints, points: [[0, 0], [300, 0], [300, -200]], turn_radius: 40}\n"}) {
    const io::LoadedScenario loaded = io::parse_scenario(
        std::string("initial: {x: 0, y: 20, psi: 0, r: 0}\ncontroller: {type: tlc}\nsimulation: {duration: 200}\n"
                    "output: {interval: 0}\n") +
            path,
        "corners.yaml");
    const io::RecordedRun run = io::simulate_recorded(Validated<Scenario>(loaded.scenario));
    ASSERT_FALSE(run.route.corners.empty()) << path;
    ASSERT_TRUE(run.route.corners[0].reached) << path;
    EXPECT_GT(run.route.max_overshoot(), 0.0) << path;
    EXPECT_EQ(run.route.max_overshoot(), run.result.metrics.max_corner_overshoot) << path;
  }
  // A line has no corner: NaN (null in the outputs).
  EXPECT_TRUE(std::isnan(
      simulate(io::parse_scenario("simulation: {duration: 10}\n", "line.yaml").scenario).metrics.max_corner_overshoot));
}

const char* const short_route =
    "initial: {x: 0, y: 20, psi: 0, r: 0}\n"
    "path: {type: waypoints, points: [[0, 0], [300, 0], [300, 200]], turn_radius: 40}\n"
    "controller: {type: tlc}\n"
    "simulation: {duration: 300, step: 0.01}\n";

TEST(RouteEnd, TheRunEndsAtTheRoutesEndPlusTheMarginAsARunOfThatDuration) {
  const io::LoadedScenario whole = io::parse_scenario(short_route, "route.yaml");
  const RunResult full = simulate(whole.scenario);
  const double end = full.metrics.route_end_time;
  ASSERT_TRUE(std::isfinite(end));
  ASSERT_LT(end, 280.0);
  const io::LoadedScenario cut =
      io::parse_scenario(short_route, "route.yaml", {"simulation.stop=route_end", "simulation.stop_margin=5"});
  const RunResult stopped = simulate(cut.scenario);
  const double h = 0.01;
  EXPECT_EQ(stopped.steps, step_reaching(end + 5.0, h));
  EXPECT_LT(stopped.steps, full.steps);
  EXPECT_EQ(stopped.metrics.route_end_time, end);
  // The same as a run told that duration.
  Scenario by_hand = whole.scenario;
  by_hand.simulation.duration = static_cast<double>(stopped.steps) * h;
  const RunResult reference = simulate(by_hand);
  EXPECT_EQ(stopped.steps, reference.steps);
  for (const MetricField& field : metric_fields) {
    const double a = field.get(stopped.metrics), b = field.get(reference.metrics);
    EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << field.key << ": " << a << " vs " << b;
  }
  EXPECT_EQ(stopped.status, reference.status);
  // Its IAE leaves out the overrun of the whole-duration run.
  EXPECT_LT(stopped.metrics.iae_y, full.metrics.iae_y);
  // No margin: the first step at or after the end.
  const RunResult at_end =
      simulate(io::parse_scenario(short_route, "route.yaml", {"simulation.stop=route_end"}).scenario);
  EXPECT_EQ(at_end.steps, step_reaching(end, h));
  // The recorded run ends there too, its last row the last step.
  const io::RecordedRun recorded = io::simulate_recorded(Validated<Scenario>(cut.scenario));
  ASSERT_FALSE(recorded.samples.empty());
  EXPECT_EQ(recorded.samples.back().step, stopped.steps);
  EXPECT_FALSE(recorded.route.empty());
}

TEST(RouteEnd, ARouteThatDoesNotEndInTimeRunsTheWholeDurationAndALineIsRefused) {
  const io::LoadedScenario early =
      io::parse_scenario(short_route, "route.yaml", {"simulation.stop=route_end", "simulation.duration=50"});
  const RunResult r = simulate(early.scenario);
  EXPECT_EQ(r.steps, 5000);
  EXPECT_TRUE(std::isnan(r.metrics.route_end_time));
  try {
    (void)io::parse_scenario("simulation: {stop: route_end}\n", "line.yaml");
    FAIL() << "a line with stop route_end was accepted";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.stop"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("never ends"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trackline::route_statistics_test
