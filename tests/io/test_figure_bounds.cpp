// A route figure's size is bounded whatever the waypoint count (issue 21 item 3,
// docs/reliability.md section 17): at most max_drawn_switch_circles switch circles, above
// which none are drawn and the legend says so, and fillet arcs sharing max_drawn_arc_points
// points; route_figure_bytes, the cost estimate's share, bounds the script it describes.
#include <gtest/gtest.h>

#include <string>

#include "trackline/output/plot.hpp"

namespace trackline::io {
namespace test_figure_bounds {

/// A zig-zag of `n` waypoints 200 m apart.
PathParams zigzag(std::size_t n, double switch_radius, double turn_radius) {
  PathParams path;
  path.type = trackline::path_type_of<trackline::WaypointRoute>;
  for (std::size_t i = 0; i < n; ++i) path.of<trackline::WaypointRoute>().points.push_back({200.0 * i, 200.0 * (i % 2)});
  path.of<trackline::WaypointRoute>().switch_radius = switch_radius;
  path.of<trackline::WaypointRoute>().turn_radius = turn_radius;
  return path;
}

std::string script_of(const PathParams& path) {
  const RouteFigure figure{"route", "test", {{"TLC", "tlc.csv"}}, path, {}, 1};
  return gnuplot_route_script(figure, "out");
}

TEST(FigureBounds, SwitchCirclesUpToTheLimitAreDrawnAboveItNoneWithANote) {
  const std::string at_limit = script_of(zigzag(max_drawn_switch_circles + 2, 50.0, 0.0));
  EXPECT_NE(at_limit.find("$switch << EOD"), std::string::npos);
  EXPECT_EQ(at_limit.find("not drawn"), std::string::npos);
  const std::string above = script_of(zigzag(max_drawn_switch_circles + 3, 50.0, 0.0));
  EXPECT_EQ(above.find("$switch"), std::string::npos);
  EXPECT_NE(above.find("201 switch circles not drawn: more than 200"), std::string::npos);
}

TEST(FigureBounds, ThirtyThousandWaypointsMakeAScriptOfAFewMegabytes) {
  for (const PathParams& path : {zigzag(30000, 50.0, 0.0), zigzag(30000, 0.0, 40.0)}) {
    const std::string script = script_of(path);
    // It was 198 MB with the circles; the arcs alone at 2 degrees would be ~35 MB.
    EXPECT_LT(script.size(), 10'000'000u);
    EXPECT_LE(script.size(), route_figure_bytes(path));
  }
}

TEST(FigureBounds, TheEstimateBoundsEveryShapeOfPath) {
  for (const PathParams& path : {zigzag(2, 0.0, 0.0), zigzag(5, 30.0, 0.0), zigzag(5, 0.0, 40.0),
                                 zigzag(202, 30.0, 0.0), zigzag(203, 30.0, 0.0), PathParams{}}) {
    EXPECT_LE(script_of(path).size(), route_figure_bytes(path));
  }
  PathParams circle;
  circle.type = trackline::path_type_of<trackline::CirclePath>;
  circle.of<trackline::CirclePath>().radius = 100.0;
  EXPECT_LE(script_of(circle).size(), route_figure_bytes(circle));
}

}  // namespace test_figure_bounds
}  // namespace trackline::io
