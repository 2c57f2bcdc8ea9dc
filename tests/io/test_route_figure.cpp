// The route figure draws a waypoint route as the runner follows it: with fillets, the lines
// and the circular arcs of WaypointRoute's segments, each arc sampled at least every 2
// degrees; without them, the polyline through the waypoints; and the last leg on beyond the
// last waypoint as far as the tracks went along it. The switch circles are drawn only where
// the switch radius is used (no fillets).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/output/plot.hpp"

namespace trackline::io {
namespace test_route_figure {

using Point = std::array<double, 2>;

/// The lawn-mower of scenarios/route-lawn-mower*.yaml.
PathParams lawn_mower(double turn_radius, double switch_radius) {
  PathParams path;
  path.type = trackline::path_type_of<trackline::WaypointRoute>;
  path.of<trackline::WaypointRoute>().points = {{0, 0}, {600, 0}, {600, 150}, {0, 150}, {0, 300}, {600, 300}};
  path.of<trackline::WaypointRoute>().turn_radius = turn_radius;
  path.of<trackline::WaypointRoute>().switch_radius = switch_radius;
  return path;
}

/// A route 3 km east and 200 m north: a wide plan view.
PathParams zigzag_wide() {
  PathParams path;
  path.type = trackline::path_type_of<trackline::WaypointRoute>;
  path.of<trackline::WaypointRoute>().points = {{0, 0}, {200, 1000}, {0, 2000}, {200, 3000}};
  return path;
}

std::string script_of(const PathParams& path, const TrackExtent& extent = {}) {
  const RouteFigure figure{"route", "test", {{"TLC", "tlc.csv"}}, path, extent, 1};
  return gnuplot_route_script(figure, "out");
}

/// The extent of tracks of the lawn-mower that went on along its last leg (y = 300 m) to
/// x = `reach_x` [m], as the 700 s run of scenarios/route-lawn-mower.yaml does (to 2050 m):
/// the box from (0, -10) to (max(reach_x, 630), 330) and x_e on the last segment.
TrackExtent lawn_mower_tracks(const WaypointRoute& route, double reach_x) {
  const std::size_t last = route.segment_count() - 1;
  TrackExtent extent;
  extent.plane.add(0.0, -10.0);
  extent.plane.add(std::max(reach_x, 630.0), 330.0);
  extent.last_segment = static_cast<std::int64_t>(last);
  extent.last_along_track = reach_x - route.segment(last).start[0];
  return extent;
}

/// The (x, y) rows of the inline data block `$name` of `script`, without the blank rows that
/// separate its polylines; empty if it has none.
std::vector<Point> block(const std::string& script, const std::string& name) {
  const std::string head = "$" + name + " << EOD\nx,y\n";
  const std::size_t at = script.find(head);
  if (at == std::string::npos) return {};
  std::istringstream rows(script.substr(at + head.size()));
  std::vector<Point> points;
  for (std::string row; std::getline(rows, row) && row != "EOD";) {
    if (row.empty()) continue;
    const std::size_t comma = row.find(',');
    points.push_back({std::stod(row.substr(0, comma)), std::stod(row.substr(comma + 1))});
  }
  return points;
}

/// The swept angle sigma [rad] of `p` on arc `s`, wrapped to (-pi, pi] about the arc's start.
double swept(const RouteSegment& s, const Point& p) {
  return std::remainder(s.direction * (std::atan2(p[1] - s.center[1], p[0] - s.center[0]) - s.start_angle),
                        2.0 * std::numbers::pi);
}

/// The distance [m] from `p` to segment `s` (a line piece or an arc, not beyond its ends).
double distance_to(const RouteSegment& s, const Point& p) {
  const auto distance = [](const Point& a, const Point& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); };
  if (s.kind == RouteSegment::Kind::line) {
    const double along =
        std::clamp((p[0] - s.start[0]) * s.cos_tangent + (p[1] - s.start[1]) * s.sin_tangent, 0.0, s.length);
    return distance(p, {s.start[0] + along * s.cos_tangent, s.start[1] + along * s.sin_tangent});
  }
  const double sigma = swept(s, p);
  if (sigma >= -1e-12 && sigma <= s.sweep + 1e-12) return std::abs(distance(p, s.center) - s.radius);
  return std::min(distance(p, s.start), distance(p, s.end));
}

TEST(RouteFigure, FilletsAreDrawnAsTheRouteFollowsThem) {
  const PathParams path = lawn_mower(40.0, 0.0);
  const WaypointRoute route(path.of<trackline::WaypointRoute>());
  const std::string script = script_of(path);
  const std::vector<Point> drawn = block(script, "path");
  // The first start, then each segment's end: 5 lines, and 4 arcs of 90 degrees in 45 chords
  // (44 points inside each).
  ASSERT_EQ(drawn.size(), 1u + 5u + 4u * 45u);
  EXPECT_EQ(drawn.front(), path.of<trackline::WaypointRoute>().points.front());
  EXPECT_EQ(drawn.back(), path.of<trackline::WaypointRoute>().points.back());
  EXPECT_NE(script.find("waypoint route with 4 fillet arcs, turn radius 40 m"), std::string::npos);
  // Every point lies on the path followed, and no corner point is drawn: each inner
  // waypoint is 40 (sqrt 2 - 1) m = 16.6 m off its fillet.
  for (const Point& p : drawn) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < route.segment_count(); ++i) nearest = std::min(nearest, distance_to(route.segment(i), p));
    EXPECT_LT(nearest, 1e-9) << "(" << p[0] << ", " << p[1] << ")";
  }
  for (std::size_t i = 1; i + 1 < path.of<trackline::WaypointRoute>().points.size(); ++i)
    EXPECT_EQ(std::count(drawn.begin(), drawn.end(), path.of<trackline::WaypointRoute>().points[i]), 0) << "waypoint " << i;
  // Neighbouring points on one arc are at most 2 degrees apart (seen from its centre).
  std::size_t chords = 0;
  for (std::size_t i = 0; i < route.segment_count(); ++i) {
    if (!route.is_arc(i)) continue;
    const RouteSegment& arc = route.segment(i);
    std::vector<double> sigmas;
    for (const Point& p : drawn)
      if (distance_to(arc, p) < 1e-9) sigmas.push_back(swept(arc, p));
    std::sort(sigmas.begin(), sigmas.end());
    ASSERT_GE(sigmas.size(), 2u);
    EXPECT_NEAR(sigmas.front(), 0.0, 1e-12);
    EXPECT_NEAR(sigmas.back(), arc.sweep, 1e-12);
    for (std::size_t k = 1; k < sigmas.size(); ++k) {
      EXPECT_LE(sigmas[k] - sigmas[k - 1], 2.0 * std::numbers::pi / 180.0 + 1e-12);
      ++chords;
    }
  }
  EXPECT_EQ(chords, 4u * 45u);
  // Waypoints stay markers.
  EXPECT_EQ(block(script, "waypoints"), path.of<trackline::WaypointRoute>().points);
}

TEST(RouteFigure, WithoutFilletsThePathIsThePolylineThroughTheWaypoints) {
  const PathParams path = lawn_mower(0.0, 30.0);
  const std::string script = script_of(path);
  EXPECT_EQ(block(script, "path"), path.of<trackline::WaypointRoute>().points);
  EXPECT_EQ(block(script, "waypoints"), path.of<trackline::WaypointRoute>().points);
  // A circle of 181 points about each of the 4 inner waypoints.
  EXPECT_EQ(block(script, "switch").size(), 4u * 181u);
  EXPECT_NE(script.find("switch circles, R_s = 30 m"), std::string::npos);
}

TEST(RouteFigure, SwitchCirclesOnlyWhereTheSwitchRadiusIsUsed) {
  // With fillets the switch radius is unused (the arcs end where the legs are left).
  const std::string script = script_of(lawn_mower(40.0, 30.0));
  EXPECT_EQ(script.find("$switch"), std::string::npos);
  EXPECT_EQ(script.find("switch circles"), std::string::npos);
  EXPECT_EQ(script_of(lawn_mower(0.0, 0.0)).find("$switch"), std::string::npos);
}

TEST(RouteFigure, TheLastLegGoesOnAsFarAsTheTracksWent) {
  // WaypointRoute follows the last leg on beyond the last waypoint, and so do the tracks.
  for (const double turn_radius : {0.0, 40.0}) {
    SCOPED_TRACE(turn_radius);
    const PathParams path = lawn_mower(turn_radius, turn_radius > 0.0 ? 0.0 : 30.0);
    const WaypointRoute route(path.of<trackline::WaypointRoute>());
    const std::string script = script_of(path, lawn_mower_tracks(route, 2050.0));
    const std::vector<Point> continued = block(script, "continued");
    // From the last waypoint along y = 300 m past the tracks' farthest point by the figure's
    // margin, as a line path is drawn: 5 % of the box's 2050 m along the leg.
    ASSERT_EQ(continued.size(), 2u);
    EXPECT_EQ(continued.front(), path.of<trackline::WaypointRoute>().points.back());
    EXPECT_DOUBLE_EQ(continued.back()[0], 2050.0 + 0.05 * 2050.0);
    EXPECT_EQ(continued.back()[1], 300.0);
    EXPECT_NE(script.find("$continued using 2:1 with lines ls 102 title 'last leg continued'"), std::string::npos);
    // The route itself still ends at the last waypoint.
    EXPECT_EQ(block(script, "path").back(), path.of<trackline::WaypointRoute>().points.back());
  }
}

TEST(RouteFigure, NoContinuationUnlessATrackPassedTheLastWaypoint) {
  const PathParams path = lawn_mower(0.0, 30.0);
  const WaypointRoute route(path.of<trackline::WaypointRoute>());
  TrackExtent short_of_it = lawn_mower_tracks(route, 590.0);
  // The box reaches past x = 600 m (the corners' overshoot), but no track on the last leg did.
  TrackExtent on_an_earlier_leg = lawn_mower_tracks(route, 2050.0);
  on_an_earlier_leg.last_segment -= 1;
  for (const TrackExtent& extent : {TrackExtent{}, short_of_it, on_an_earlier_leg}) {
    const std::string script = script_of(path, extent);
    EXPECT_EQ(script.find("$continued"), std::string::npos);
    EXPECT_EQ(script.find("last leg continued"), std::string::npos);
  }
}

TEST(RouteFigure, TrackExtentKeepsTheFarthestPointOnTheHighestSegment) {
  const auto sample = [](double x, double y, std::int64_t segment, double along_track) {
    Sample s{};
    s.vessel.x = x;
    s.vessel.y = y;
    s.segment = segment;
    s.frame.along_track = along_track;
    return s;
  };
  TrackExtent extent;
  extent.add(sample(0.0, 40.0, 0, 0.0));
  extent.add(sample(500.0, 150.0, 3, 100.0));
  extent.add(sample(10.0, 300.0, 4, 10.0));
  extent.add(sample(5.0, 301.0, 4, 5.0));
  extent.add(sample(6.0, 302.0, 4, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(extent.last_segment, 4);
  EXPECT_EQ(extent.last_along_track, 10.0);
  EXPECT_EQ(extent.plane.min_x, 0.0);
  EXPECT_EQ(extent.plane.max_x, 500.0);
  EXPECT_EQ(extent.plane.max_y, 302.0);
  // Another run's tracks: farther on the same segment wins, a lower segment does not.
  TrackExtent other;
  other.add(sample(900.0, 300.0, 4, 900.0));
  TrackExtent behind;
  behind.add(sample(600.0, -20.0, 2, 1e4));
  extent.add(other);
  extent.add(behind);
  EXPECT_EQ(extent.last_segment, 4);
  EXPECT_EQ(extent.last_along_track, 900.0);
  EXPECT_EQ(extent.plane.max_x, 900.0);
  EXPECT_EQ(extent.plane.min_y, -20.0);
  TrackExtent later;
  later.add(sample(1.0, 1.0, 5, -3.0));
  extent.add(later);
  EXPECT_EQ(extent.last_segment, 5);
  EXPECT_EQ(extent.last_along_track, -3.0);
}

/// The number after `key` in `script` (e.g. "set lmargin at screen ").
double number_after(const std::string& script, const std::string& key) {
  const std::size_t at = script.find(key);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(script.substr(at + key.size()));
}

/// The plot area [px] and the ranges [m] of a route script: {width, height, east span, north span}.
std::array<double, 4> plan_of(const std::string& script) {
  const double w = number_after(script, "pngcairo size "),
               h = number_after(script, "pngcairo size " + std::to_string(static_cast<int>(w)) + ",");
  const double left = number_after(script, "set lmargin at screen "),
               right = number_after(script, "set rmargin at screen ");
  const double bottom = number_after(script, "set bmargin at screen "),
               top = number_after(script, "set tmargin at screen ");
  const double e0 = number_after(script, "set xrange ["), n0 = number_after(script, "set yrange [");
  const std::size_t ex = script.find(':', script.find("set xrange [")),
                    ny = script.find(':', script.find("set yrange ["));
  return {(right - left) * w, (top - bottom) * h, std::stod(script.substr(ex + 1)) - e0,
          std::stod(script.substr(ny + 1)) - n0};
}

TEST(RouteFigure, EastToTheRightNorthUpAtEqualScaleFittedToTheRoute) {
  // Tall (the lawn-mower's 600 m north by 300 m east), very narrow and very wide routes.
  const auto route = [](std::vector<std::array<double, 2>> points) {
    PathParams path;
    path.type = trackline::path_type_of<trackline::WaypointRoute>;
    path.of<trackline::WaypointRoute>().points = std::move(points);
    return path;
  };
  for (const PathParams& path : {lawn_mower(0.0, 0.0), route({{0, 0}, {20000, 10}}), route({{0, 0}, {10, 20000}})}) {
    const std::string script = script_of(path);
    // The path's blocks are (north, east): drawn column 2 across; the tracks y_m (column 3)
    // across, x_m (column 2) up.
    EXPECT_NE(script.find("$path using 2:1 with lines"), std::string::npos);
    EXPECT_NE(script.find("$waypoints using 2:1 with points"), std::string::npos);
    EXPECT_NE(script.find("every stride using 3:2 with lines lt 1"), std::string::npos);
    EXPECT_NE(script.find("set xlabel 'y, east [m]'\nset ylabel 'x, north [m]'"), std::string::npos);
    const auto [pw, ph, east, north] = plan_of(script);
    // Equal scale to 1 %, and the canvas's aspect within 1:3 and 3:1.
    EXPECT_NEAR((east / pw) / (north / ph), 1.0, 0.01) << script.substr(0, 2000);
    EXPECT_GE(pw / ph, 1.0 / 3.0 - 0.01);
    EXPECT_LE(pw / ph, 3.0 + 0.01);
    // The route fills its long axis: 4 % padding a side of the longer span.
    const auto& points = path.of<trackline::WaypointRoute>().points;
    double longest = 0.0;
    for (const int axis : {0, 1}) {
      const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                                [&](const auto& a, const auto& b) { return a[axis] < b[axis]; });
      longest = std::max(longest, (*hi)[axis] - (*lo)[axis]);
    }
    EXPECT_NEAR(std::max(east, north), 1.08 * longest, 1e-6 * longest);
  }
}

TEST(RouteFigure, AxisTicksAreOneTwoFiveStepsWhoseLabelsDoNotOverlap) {
  for (const double pixels : {200.0, 333.0, 1000.0}) {
    for (const auto& [lo, hi] :
         {std::pair{-1000.0, 6000.0}, std::pair{-0.3, 0.7}, std::pair{-3333.0, 3343.0}, std::pair{0.0, 20000.0}}) {
      SCOPED_TRACE(std::to_string(pixels) + " px over [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      for (const bool horizontal : {true, false}) {
        const AxisTicks ticks = axis_ticks(lo, hi, pixels, horizontal);
        const double mantissa = ticks.step / std::pow(10.0, std::floor(std::log10(ticks.step) + 1e-12));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
            << ticks.step;
        ASSERT_EQ(ticks.at.size(), ticks.labels.size());
        const double em = tick_font_points * pixels_per_point;
        const double apart = ticks.step * pixels / (hi - lo);
        for (std::size_t i = 0; i < ticks.at.size(); ++i) {
          EXPECT_GE(ticks.at[i], lo);
          EXPECT_LE(ticks.at[i], hi);
          EXPECT_EQ(ticks.labels[i].rfind("-0", 0) == 0 && std::stod(ticks.labels[i]) == 0.0, false) << "a -0 label";
          const double needed =
              (horizontal ? text_width_bound(ticks.labels[i], tick_font_points) : text_height_em * em) +
              tick_gap_em * em;
          EXPECT_GE(apart, needed) << ticks.labels[i];
        }
        // At least 5 em apart: about ten tics on a figure's axis, not forty.
        EXPECT_GE(apart, 5.0 * em);
      }
    }
  }
  // The Mariner's east axis of 1 000 px from -1 000 to 11 000 m: every 1 000 m, "-1000" .. "11000".
  const AxisTicks mariner = axis_ticks(-1000.0, 11000.0, 1000.0, true);
  EXPECT_EQ(mariner.step, 1000.0);
  EXPECT_EQ(mariner.labels.front(), "-1000");
  EXPECT_EQ(mariner.labels.back(), "11000");
  EXPECT_THROW((void)axis_ticks(1.0, 1.0, 100.0, true), std::invalid_argument);
}

TEST(RouteFigure, TheLegendListsEveryEntryOutsideThePlot) {
  // Eight curves with long names: the key sits at the canvas's bottom, below the plot's
  // bottom margin, or right of the plot (a tall route).
  RouteFigure figure{"route", "test", {}, lawn_mower(0.0, 30.0), {}, 1};
  for (int i = 0; i < 8; ++i) figure.curves.push_back({"controller number " + std::to_string(i), "c.csv"});
  for (const PathParams& path : {lawn_mower(0.0, 30.0), zigzag_wide()}) {
    figure.path = path;
    const std::string script = gnuplot_route_script(figure, "out");
    const double kx = number_after(script, "set key at screen ");
    const std::size_t comma = script.find(',', script.find("set key at screen "));
    const double ky = std::stod(script.substr(comma + 1));
    const double right = number_after(script, "set rmargin at screen "),
                 bottom = number_after(script, "set bmargin at screen ");
    EXPECT_TRUE(kx >= right || ky <= bottom) << kx << ", " << ky;
    EXPECT_GT(kx, 0.0);
    EXPECT_LT(kx, 1.0);
    EXPECT_GT(ky, 0.0);
    EXPECT_LE(ky, 1.0);
  }
}

}  // namespace test_route_figure
}  // namespace trackline::io
