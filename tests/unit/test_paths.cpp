// Waypoint routes and circles (guidance/waypoint_route.hpp, guidance/circle_path.hpp; model.md
// M26-M28, path frames): the frames of lines and arcs at hand-computed points, the sign
// convention, switching along a route, the fillet geometry, the Serret-Frenet relations by
// finite differences, and validation.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "trackline/core/error.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

namespace test_paths {

using trackline::CircleDirection;
using trackline::CirclePath;
using trackline::CirclePathParams;
using trackline::PathFrame;
using trackline::Pose;
using trackline::WaypointRoute;
using trackline::WaypointRoutePath;
using Point = std::array<double, 2>;

static_assert(trackline::SwitchingPath<WaypointRoute>);
static_assert(trackline::Path<CirclePath> && !trackline::SwitchingPath<CirclePath>);

constexpr double pi = std::numbers::pi;
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

Pose pose_at(double x, double y, double heading = 0.0) {
  Pose p;
  p.x = x;
  p.y = y;
  p.heading = heading;
  p.course = heading;
  p.cos_heading = std::cos(heading);
  p.sin_heading = std::sin(heading);
  return p;
}

/// a - b wrapped into [-pi, pi] [rad].
double angle_difference(double a, double b) { return std::remainder(a - b, 2 * pi); }

void expect_frame_near(const PathFrame& f, double cross, double along, double tangent, double curvature,
                       double tol = 1e-12) {
  EXPECT_NEAR(f.cross_track, cross, tol);
  EXPECT_NEAR(f.along_track, along, tol);
  EXPECT_NEAR(angle_difference(f.tangent, tangent), 0.0, tol);
  EXPECT_NEAR(f.curvature, curvature, 1e-15);
  EXPECT_NEAR(f.cos_tangent, std::cos(tangent), tol);
  EXPECT_NEAR(f.sin_tangent, std::sin(tangent), tol);
}

template <class F>
void expect_refused(const F& make, const std::string& where, const std::string& also_in_message = {}) {
  try {
    make();
    ADD_FAILURE() << where << ": accepted";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), where) << e.what();
    if (!also_in_message.empty()) {
      EXPECT_NE(std::string(e.what()).find(also_in_message), std::string::npos) << e.what();
    }
  }
}

// ---- CirclePath ---------------------------------------------------------------------------

TEST(CirclePath, FrameAtHandComputedPoints) {
  const CirclePath ccw(CirclePathParams{{10.0, -20.0}, 50.0, CircleDirection::ccw});
  // North of the centre (phi = 0): a ccw circle heads east there, turning to starboard.
  expect_frame_near(ccw.frame(pose_at(60.0, -20.0)), 0.0, 0.0, pi / 2, 1.0 / 50);
  expect_frame_near(ccw.frame(pose_at(40.0, -20.0)), 20.0, 0.0, pi / 2, 1.0 / 50);   // inside: starboard
  expect_frame_near(ccw.frame(pose_at(90.0, -20.0)), -30.0, 0.0, pi / 2, 1.0 / 50);  // outside: port
  // East of the centre (phi = pi/2): heading south, 1/4 of the way round.
  expect_frame_near(ccw.frame(pose_at(10.0, 30.0)), 0.0, 50.0 * pi / 2, pi, 1.0 / 50, 1e-11);
  // West (phi = -pi/2): heading north; to starboard (east) is towards the centre.
  expect_frame_near(ccw.frame(pose_at(10.0, -60.0)), 10.0, -50.0 * pi / 2, 0.0, 1.0 / 50, 1e-11);

  const CirclePath cw(CirclePathParams{{10.0, -20.0}, 50.0, CircleDirection::cw});
  expect_frame_near(cw.frame(pose_at(60.0, -20.0)), 0.0, 0.0, -pi / 2, -1.0 / 50);
  expect_frame_near(cw.frame(pose_at(40.0, -20.0)), -20.0, 0.0, -pi / 2, -1.0 / 50);  // inside: port
  expect_frame_near(cw.frame(pose_at(90.0, -20.0)), 30.0, 0.0, -pi / 2, -1.0 / 50);   // outside: starboard
  // West of the centre: a cw circle heads south there; along-track grows with travel.
  expect_frame_near(cw.frame(pose_at(10.0, -70.0)), 0.0, 50.0 * pi / 2, pi, -1.0 / 50, 1e-11);
  EXPECT_EQ(cw.direction_sign(), -1.0);
  EXPECT_EQ(ccw.direction_sign(), 1.0);
}

TEST(CirclePath, CentreHasAFiniteFrameAndIsTooClose) {
  for (CircleDirection dir : {CircleDirection::ccw, CircleDirection::cw}) {
    const CirclePath c(CirclePathParams{{3.0, 4.0}, 200.0, dir});
    const double d = c.direction_sign();
    const PathFrame f = c.frame(pose_at(3.0, 4.0));
    EXPECT_EQ(f.cross_track, d * 200.0);
    EXPECT_EQ(f.along_track, 0.0);
    EXPECT_EQ(f.tangent, d * pi / 2);
    EXPECT_EQ(f.cos_tangent, 0.0);
    EXPECT_EQ(f.sin_tangent, d);
    EXPECT_TRUE(c.too_close_to_centre(3.0, 4.0));
    EXPECT_TRUE(c.too_close_to_centre(3.0 + 1.99 * 0.6, 4.0 + 1.99 * 0.8));   // 1.99 m < 2 m
    EXPECT_FALSE(c.too_close_to_centre(3.0 + 2.01 * 0.6, 4.0 - 2.01 * 0.8));  // 2.01 m
    EXPECT_FALSE(c.too_close_to_centre(203.0, 4.0));
  }
}

// Serret-Frenet (model.md M26-M28, path frames): along a straight-line motion at speed U
// and heading psi, dy_e/dt = U sin(psi - chi_p) and dchi_p/dt = kappa U cos(psi - chi_p) /
// (1 - kappa y_e), by central differences of the frame.
template <class FrameAt>
void expect_serret_frenet(const FrameAt& frame_at, double x, double y, double psi, const char* what) {
  const double speed = 5.0;
  const double h = 1e-4;
  const auto at = [&](double t) { return frame_at(pose_at(x + speed * t * std::cos(psi), y + speed * t * std::sin(psi), psi)); };
  const PathFrame f = at(0.0);
  const PathFrame ahead = at(h);
  const PathFrame behind = at(-h);
  const double rel = psi - f.tangent;
  const double cross_rate = (ahead.cross_track - behind.cross_track) / (2 * h);
  const double tangent_rate = angle_difference(ahead.tangent, behind.tangent) / (2 * h);
  const double expected_cross_rate = speed * std::sin(rel);
  const double expected_tangent_rate = f.curvature * speed * std::cos(rel) / (1.0 - f.curvature * f.cross_track);
  EXPECT_NEAR(cross_rate, expected_cross_rate, 1e-6 * std::abs(expected_cross_rate)) << what << " at " << x << ", " << y;
  EXPECT_NEAR(tangent_rate, expected_tangent_rate, 1e-6 * std::abs(expected_tangent_rate))
      << what << " at " << x << ", " << y;
  // The frame's direction cosines are those of its tangent.
  EXPECT_NEAR(f.cos_tangent, std::cos(f.tangent), 1e-14);
  EXPECT_NEAR(f.sin_tangent, std::sin(f.tangent), 1e-14);
}

TEST(CirclePath, SerretFrenetByFiniteDifferences) {
  for (CircleDirection dir : {CircleDirection::ccw, CircleDirection::cw}) {
    const CirclePath c(CirclePathParams{{-30.0, 12.0}, 80.0, dir});
    for (double phi : {-2.5, -1.0, 0.3, 2.0})
      for (double rho : {40.0, 80.0, 130.0})
        for (double rel : {-0.7, 0.5, 2.6}) {  // heading relative to the tangent, away from 0 and pi/2
          const double tangent = phi + c.direction_sign() * pi / 2;
          expect_serret_frenet([&](const Pose& p) { return c.frame(p); }, -30.0 + rho * std::cos(phi),
                               12.0 + rho * std::sin(phi), tangent + rel, "circle");
        }
  }
}

TEST(CirclePath, ValidationNamesTheField) {
  const auto with = [](CirclePathParams p) { return [p] { p.validate("path"); }; };
  expect_refused(with({{nan, 0.0}, 100.0, CircleDirection::ccw}), "path.center");
  expect_refused(with({{0.0, inf}, 100.0, CircleDirection::ccw}), "path.center");
  for (double r : {0.0, -1.0, inf, nan}) expect_refused(with({{0.0, 0.0}, r, CircleDirection::cw}), "path.radius");
  // Subnormal: > 0, but the curvature 1/R is infinite (issue 21).
  expect_refused(with({{0.0, 0.0}, 1e-310, CircleDirection::cw}), "path.radius", "1/R is finite");
  expect_refused(with({{0.0, 0.0}, 10.0, static_cast<CircleDirection>(7)}), "path.direction");
  expect_refused([] { CirclePath c(CirclePathParams{{0.0, 0.0}, -5.0, CircleDirection::ccw}); }, "path.radius");
  EXPECT_NO_THROW(CirclePathParams{}.validate());
  EXPECT_EQ(trackline::parse_spelling<CircleDirection>("cw"), CircleDirection::cw);
  EXPECT_EQ(trackline::parse_spelling<CircleDirection>(to_string(CircleDirection::ccw)), CircleDirection::ccw);
  EXPECT_FALSE(trackline::parse_spelling<CircleDirection>("clockwise").has_value());
}

// ---- WaypointRoute: lines -----------------------------------------------------------------

TEST(WaypointRoute, LineFramesAtHandComputedPoints) {
  WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}}, 10.0});
  ASSERT_EQ(r.segment_count(), 2u);
  EXPECT_FALSE(r.is_arc(0));
  EXPECT_FALSE(r.is_arc(1));
  // Leg 0 heads north: east of it is starboard (y_e > 0).
  expect_frame_near(r.frame(pose_at(50.0, 5.0)), 5.0, 50.0, 0.0, 0.0);
  expect_frame_near(r.frame(pose_at(50.0, -5.0)), -5.0, 50.0, 0.0, 0.0);
  expect_frame_near(r.frame(pose_at(-20.0, 3.0)), 3.0, -20.0, 0.0, 0.0);   // behind the start
  expect_frame_near(r.frame(pose_at(150.0, -1.0)), -1.0, 150.0, 0.0, 0.0);  // beyond the corner
  expect_frame_near(r.frame(pose_at(100.0, 0.0)), 0.0, 100.0, 0.0, 0.0);    // at the corner
  r.advance();
  EXPECT_EQ(r.active_segment(), 1u);
  // Leg 1 heads east from (100, 0): starboard is south; along-track from the corner.
  expect_frame_near(r.frame(pose_at(100.0, 0.0)), 0.0, 0.0, pi / 2, 0.0);
  expect_frame_near(r.frame(pose_at(90.0, 50.0)), 10.0, 50.0, pi / 2, 0.0);
  expect_frame_near(r.frame(pose_at(110.0, 50.0)), -10.0, 50.0, pi / 2, 0.0);
  expect_frame_near(r.frame(pose_at(100.0, 250.0)), 0.0, 250.0, pi / 2, 0.0);  // beyond the last point
  r.advance();  // the last segment stays active
  EXPECT_EQ(r.active_segment(), 1u);
  r.reset();
  EXPECT_EQ(r.active_segment(), 0u);
  EXPECT_EQ(r.frame(pose_at(50.0, 5.0)).along_track, 50.0);
}

TEST(WaypointRoute, CrossTrackIsPositiveToStarboardOnEveryHeading) {
  for (double course : {0.0, 0.7, pi / 2, 2.0, pi, -2.5, -pi / 2}) {
    const Point a{5.0, -8.0};
    const Point b{a[0] + 60.0 * std::cos(course), a[1] + 60.0 * std::sin(course)};
    const WaypointRoute r(WaypointRoutePath{{a, b}, 0.0});
    // Starboard of heading chi is the direction chi + pi/2.
    const Pose starboard = pose_at(a[0] + 30.0 * std::cos(course) + 4.0 * std::cos(course + pi / 2),
                                   a[1] + 30.0 * std::sin(course) + 4.0 * std::sin(course + pi / 2));
    EXPECT_NEAR(r.frame(starboard).cross_track, 4.0, 1e-12 * 60) << "course " << course;
  }
}

TEST(WaypointRoute, TwoPointRouteIsTheStraightLineBitForBit) {
  const Point a{12.5, -3.25};
  const Point b{-40.0, 77.0};
  const WaypointRoute route(WaypointRoutePath{{a, b}, 3.0});
  const trackline::StraightLine line(trackline::StraightLinePath{a[0], a[1], std::atan2(b[1] - a[1], b[0] - a[0])});
  ASSERT_EQ(route.segment_count(), 1u);
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (double x = -200.0; x <= 200.0; x += 13.7)
    for (double y = -150.0; y <= 250.0; y += 9.1) {
      const Pose p = pose_at(x, y, 0.3);
      const PathFrame f = route.frame(p);
      const PathFrame g = line.frame(p);
      EXPECT_EQ(bits(f.cross_track), bits(g.cross_track)) << x << ", " << y;
      EXPECT_EQ(bits(f.along_track), bits(g.along_track)) << x << ", " << y;
      EXPECT_EQ(bits(f.tangent), bits(g.tangent));
      EXPECT_EQ(bits(f.curvature), bits(g.curvature));
      EXPECT_EQ(bits(f.cos_tangent), bits(g.cos_tangent));
      EXPECT_EQ(bits(f.sin_tangent), bits(g.sin_tangent));
      EXPECT_LT(route.switching_function(p), 0.0);  // a single leg never switches
    }
}

// With switch radius 0 leg k is left on the normal through p_{k+1}: the switching function is
// exactly 0 at the waypoint, zero to round-off along the normal, and changes sign across it.
TEST(WaypointRoute, SwitchRadiusZeroSwitchesOnTheWaypointsNormal) {
  const std::vector<Point> points{{3.0, -7.0}, {120.0, 45.0}, {60.0, 200.0}, {-10.0, 210.0}};
  WaypointRoute r(WaypointRoutePath{points, 0.0});
  for (std::size_t k = 0; k + 2 < points.size(); ++k) {
    const Point& q = points[k + 1];
    const double chi = r.segment(k).tangent;
    const double c = std::cos(chi);
    const double s = std::sin(chi);
    EXPECT_EQ(r.switching_function(pose_at(q[0], q[1])), 0.0) << "leg " << k;
    for (double n : {-80.0, -3.0, 0.5, 40.0}) {
      const double x = q[0] - n * s;
      const double y = q[1] + n * c;
      EXPECT_NEAR(r.switching_function(pose_at(x, y)), 0.0, 1e-12 * 300) << "leg " << k << ", n = " << n;
      EXPECT_LT(r.switching_function(pose_at(x - 1e-6 * c, y - 1e-6 * s)), 0.0);
      EXPECT_GT(r.switching_function(pose_at(x + 1e-6 * c, y + 1e-6 * s)), 0.0);
    }
    r.advance();
  }
  EXPECT_EQ(r.switching_function(pose_at(1e4, 1e4)), -1.0);  // the last leg
}

TEST(WaypointRoute, SwitchRadiusSwitchesThatFarBeforeTheNormal) {
  const WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {0.0, 100.0}, {50.0, 100.0}}, 15.0});  // east, then north
  EXPECT_NEAR(r.switching_function(pose_at(7.0, 85.0)), 0.0, 1e-12);
  EXPECT_NEAR(r.switching_function(pose_at(-3.0, 80.0)), -5.0, 1e-12);
  EXPECT_NEAR(r.switching_function(pose_at(0.0, 100.0)), 15.0, 1e-12);
}

TEST(WaypointRoute, EndFunctionIsZeroOnTheLastWaypointsNormal) {
  const std::vector<Point> points{{0.0, 0.0}, {100.0, 0.0}, {130.0, 40.0}};
  for (double turn_radius : {0.0, 20.0}) {
    WaypointRoute r(WaypointRoutePath{points, 5.0, turn_radius});
    const Point& last = points.back();
    const double u[2] = {0.6, 0.8};  // the last leg's direction
    EXPECT_EQ(r.end_function(pose_at(last[0], last[1])), 0.0);
    EXPECT_NEAR(r.end_function(pose_at(last[0] + 10 * u[0] - 7 * u[1], last[1] + 10 * u[1] + 7 * u[0])), 10.0, 1e-12);
    EXPECT_NEAR(r.end_function(pose_at(last[0] - 2 * u[0], last[1] - 2 * u[1])), -2.0, 1e-12);
    // Whichever segment is active.
    const double before = r.end_function(pose_at(50.0, 3.0));
    while (r.active_segment() + 1 < r.segment_count()) r.advance();
    EXPECT_EQ(r.end_function(pose_at(50.0, 3.0)), before);
  }
}

// ---- WaypointRoute: fillets ---------------------------------------------------------------

TEST(WaypointRoute, ArcFramesAtHandComputedPoints) {
  // North 100 m, then a 90-degree turn to starboard (east) with rho = 20: t = 20 tan(pi/4)
  // = 20, the arc from (80, 0) to (100, 20) about the centre (80, 20).
  WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}}, 0.0, 20.0});
  ASSERT_EQ(r.segment_count(), 3u);
  ASSERT_TRUE(r.is_arc(1));
  const trackline::RouteSegment& arc = r.segment(1);
  EXPECT_NEAR(arc.center[0], 80.0, 1e-12);
  EXPECT_NEAR(arc.center[1], 20.0, 1e-12);
  EXPECT_EQ(arc.direction, 1.0);
  EXPECT_NEAR(arc.sweep, pi / 2, 1e-15);
  EXPECT_NEAR(r.segment(0).length, 80.0, 1e-12);
  EXPECT_NEAR(r.segment(2).start[0], 100.0, 1e-12);
  EXPECT_NEAR(r.segment(2).start[1], 20.0, 1e-12);
  EXPECT_NEAR(r.segment(2).length, 80.0, 1e-12);

  const auto on_circle = [](double rho, double phi) { return pose_at(80.0 + rho * std::cos(phi), 20.0 + rho * std::sin(phi)); };
  // Middle of the arc (phi = -pi/4): tangent pi/4, a quarter of the way round is 20 pi/4 m.
  expect_frame_near(r.frame_of(1, on_circle(20.0, -pi / 4)), 0.0, 20.0 * pi / 4, pi / 4, 1.0 / 20);
  expect_frame_near(r.frame_of(1, on_circle(10.0, -pi / 4)), 10.0, 20.0 * pi / 4, pi / 4, 1.0 / 20);   // inside
  expect_frame_near(r.frame_of(1, on_circle(30.0, -pi / 4)), -10.0, 20.0 * pi / 4, pi / 4, 1.0 / 20);  // outside
  // Before the start and beyond the end, the swept angle goes on continuously.
  expect_frame_near(r.frame_of(1, on_circle(20.0, -pi / 2 - 0.1)), 0.0, -2.0, -0.1, 1.0 / 20);
  expect_frame_near(r.frame_of(1, on_circle(25.0, 0.2)), -5.0, 20.0 * (pi / 2 + 0.2), pi / 2 + 0.2, 1.0 / 20);
  r.advance();
  EXPECT_NEAR(r.switching_function(on_circle(25.0, 0.2)), 0.2, 1e-14);
  EXPECT_NEAR(r.switching_function(on_circle(5.0, -0.3)), -0.3, 1e-14);
  EXPECT_NEAR(r.switching_function(on_circle(20.0, -pi / 2)), -pi / 2, 1e-14);

  // The mirror image: a turn to port about (80, -20).
  const WaypointRoute port(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, -100.0}}, 0.0, 20.0});
  ASSERT_TRUE(port.is_arc(1));
  EXPECT_EQ(port.segment(1).direction, -1.0);
  const auto on_port = [](double rho, double phi) { return pose_at(80.0 + rho * std::cos(phi), -20.0 + rho * std::sin(phi)); };
  expect_frame_near(port.frame_of(1, on_port(20.0, pi / 4)), 0.0, 20.0 * pi / 4, -pi / 4, -1.0 / 20);
  expect_frame_near(port.frame_of(1, on_port(10.0, pi / 4)), -10.0, 20.0 * pi / 4, -pi / 4, -1.0 / 20);  // inside: port
  expect_frame_near(port.frame_of(1, on_port(30.0, pi / 4)), 10.0, 20.0 * pi / 4, -pi / 4, -1.0 / 20);
  // At the exact centre the arc frame is finite.
  const PathFrame centre = port.frame_of(1, pose_at(80.0, -20.0));
  EXPECT_EQ(centre.cross_track, -20.0);
  EXPECT_TRUE(std::isfinite(centre.along_track));
  EXPECT_TRUE(std::isfinite(centre.tangent));
}

// Each arc is tangent to both legs: at its start and end the arc's frame and the line's agree
// on the tangent (modulo 2 pi) and both put the joint on the path; its ends lie t_i from the
// corner on either leg.
TEST(WaypointRoute, FilletArcsAreTangentToBothLegs) {
  const std::vector<Point> points{{0.0, 0.0}, {100.0, 0.0}, {150.0, 80.0}, {60.0, 120.0}, {0.0, 300.0}, {-60.0, 320.0}};
  const double rho = 20.0;
  const WaypointRoute r(WaypointRoutePath{points, 0.0, rho});
  ASSERT_EQ(r.segment_count(), 2 * points.size() - 3);
  std::size_t corner = 1;
  int starboard = 0;
  int port = 0;
  for (std::size_t i = 0; i < r.segment_count(); ++i) {
    if (!r.is_arc(i)) continue;
    const trackline::RouteSegment& arc = r.segment(i);
    ASSERT_FALSE(r.is_arc(i - 1));
    ASSERT_FALSE(r.is_arc(i + 1));
    (arc.direction > 0 ? starboard : port) += 1;
    const double t = rho * std::tan(arc.sweep / 2);
    const Point& q = points[corner];
    EXPECT_NEAR(std::hypot(arc.start[0] - q[0], arc.start[1] - q[1]), t, 1e-12 * 300);
    EXPECT_NEAR(std::hypot(arc.end[0] - q[0], arc.end[1] - q[1]), t, 1e-12 * 300);
    for (const auto& [joint, line] : {std::pair{arc.start, i - 1}, std::pair{arc.end, i + 1}}) {
      const Pose p = pose_at(joint[0], joint[1]);
      const PathFrame on_arc = r.frame_of(i, p);
      const PathFrame on_line = r.frame_of(line, p);
      EXPECT_NEAR(angle_difference(on_arc.tangent, on_line.tangent), 0.0, 1e-12) << "segment " << i;
      EXPECT_NEAR(on_arc.cos_tangent, on_line.cos_tangent, 1e-12);
      EXPECT_NEAR(on_arc.sin_tangent, on_line.sin_tangent, 1e-12);
      EXPECT_NEAR(on_arc.cross_track, 0.0, 1e-12 * 300);
      EXPECT_NEAR(on_line.cross_track, 0.0, 1e-12 * 300);
    }
    // Along-track from 0 at the start to the arc length at the end; the line after starts there.
    EXPECT_NEAR(r.frame_of(i, pose_at(arc.start[0], arc.start[1])).along_track, 0.0, 1e-12 * 300);
    EXPECT_NEAR(r.frame_of(i, pose_at(arc.end[0], arc.end[1])).along_track, arc.length, 1e-12 * 300);
    EXPECT_NEAR(r.frame_of(i + 1, pose_at(arc.end[0], arc.end[1])).along_track, 0.0, 1e-12 * 300);
    ++corner;
  }
  EXPECT_EQ(corner, points.size() - 1);
  EXPECT_GT(starboard, 0);
  EXPECT_GT(port, 0);
}

TEST(WaypointRoute, CollinearCornerGetsNoArc) {
  const WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {50.0, 0.0}, {100.0, 0.0}, {100.0, 50.0}}, 0.0, 10.0});
  ASSERT_EQ(r.segment_count(), 4u);
  EXPECT_FALSE(r.is_arc(0));
  EXPECT_FALSE(r.is_arc(1));
  EXPECT_TRUE(r.is_arc(2));
  EXPECT_FALSE(r.is_arc(3));
  EXPECT_EQ(r.segment(0).length, 50.0);
  EXPECT_EQ(r.switching_function(pose_at(50.0, 7.0)), 0.0);  // line to line: on the normal
}

TEST(WaypointRoute, SerretFrenetOnAnArcByFiniteDifferences) {
  for (double end_y : {100.0, -100.0}) {  // a turn to starboard and one to port
    const WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, end_y}}, 0.0, 30.0});
    ASSERT_TRUE(r.is_arc(1));
    const trackline::RouteSegment& arc = r.segment(1);
    for (double frac : {0.1, 0.5, 0.9})
      for (double rho : {15.0, 30.0, 55.0})
        for (double rel : {-0.6, 0.9, -2.4}) {
          const double phi = arc.start_angle + arc.direction * frac * arc.sweep;
          const double tangent = phi + arc.direction * pi / 2;
          expect_serret_frenet([&](const Pose& p) { return r.frame_of(1, p); }, arc.center[0] + rho * std::cos(phi),
                               arc.center[1] + rho * std::sin(phi), tangent + rel, "arc");
        }
  }
}

// ---- switching along a route ---------------------------------------------------------------

/// Points along the route's segments every `step` m, `offset` m to starboard, then 50 m on
/// beyond the last waypoint.
std::vector<Point> trace(const WaypointRoute& r, double step, double offset) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < r.segment_count(); ++i) {
    const trackline::RouteSegment& s = r.segment(i);
    const double length = s.length + (i + 1 == r.segment_count() ? 50.0 : 0.0);
    for (double a = 0.0; a < length; a += step) {
      if (s.kind == trackline::RouteSegment::Kind::line) {
        out.push_back({s.start[0] + a * s.cos_tangent - offset * s.sin_tangent,
                       s.start[1] + a * s.sin_tangent + offset * s.cos_tangent});
      } else {
        const double phi = s.start_angle + s.direction * a / s.radius;
        const double rho = s.radius - s.direction * offset;
        out.push_back({s.center[0] + rho * std::cos(phi), s.center[1] + rho * std::sin(phi)});
      }
    }
  }
  return out;
}

/// Moves a pose through `points` and advances `r` as the runner does where the switching
/// function reaches 0; returns the active segment after each advance, and where it happened.
std::vector<std::size_t> drive(WaypointRoute& r, const std::vector<Point>& points, std::vector<Point>* where = nullptr) {
  std::vector<std::size_t> order;
  for (const Point& p : points) {
    for (int i = 0; i < 4 && r.switching_function(pose_at(p[0], p[1])) >= 0.0; ++i) {
      r.advance();
      order.push_back(r.active_segment());
      if (where) where->push_back(p);
    }
  }
  return order;
}

TEST(RouteSwitching, EverySegmentIsAdvancedToOnceInOrder) {
  const std::vector<Point> points{{0.0, 0.0}, {200.0, 0.0}, {200.0, 150.0}, {50.0, 300.0}, {60.0, 420.0}};
  for (double turn_radius : {0.0, 25.0})
    for (double offset : {0.0, 4.0, -6.0}) {
      WaypointRoute r(WaypointRoutePath{points, 12.0, turn_radius});
      std::vector<Point> where;
      const std::vector<std::size_t> order =
          drive(r, turn_radius > 0 ? trace(r, 0.25, offset) : trace(r, 0.25, 0.0), &where);
      ASSERT_EQ(order.size(), r.segment_count() - 1) << "turn radius " << turn_radius << ", offset " << offset;
      for (std::size_t i = 0; i < order.size(); ++i) {
        EXPECT_EQ(order[i], i + 1);
        // Each switch happens where the segment left ends (the switch radius before the
        // waypoint's normal without fillets).
        const trackline::RouteSegment& left = r.segment(i);
        const double early = turn_radius > 0 ? 0.0 : 12.0;
        const Point end{left.end[0] - early * left.cos_tangent, left.end[1] - early * left.sin_tangent};
        EXPECT_LT(std::hypot(where[i][0] - end[0], where[i][1] - end[1]), std::abs(offset) + 0.3) << "segment " << i;
      }
      EXPECT_EQ(r.active_segment(), r.segment_count() - 1);
      r.reset();
      EXPECT_EQ(r.active_segment(), 0u);
    }
}

TEST(RouteSwitching, FrameSwitchingAndAdvanceDoNotAllocate) {
  WaypointRoute r(WaypointRoutePath{{{0.0, 0.0}, {200.0, 0.0}, {200.0, 150.0}, {50.0, 300.0}}, 0.0, 25.0});
  const CirclePath c(CirclePathParams{});
  const long before = trackline::test::allocations();
  double sum = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Pose p = pose_at(10.0 * k, 7.0 * k);
    sum += r.frame(p).cross_track + r.switching_function(p) + r.end_function(p) + c.frame(p).cross_track;
    r.advance();
  }
  r.reset();
  EXPECT_EQ(trackline::test::allocations(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---- validation ---------------------------------------------------------------------------

TEST(WaypointRoute, ValidationNamesTheField) {
  const auto with = [](WaypointRoutePath p) { return [p] { p.validate("path"); }; };
  const auto route = [](WaypointRoutePath p) { return [p] { WaypointRoute r(p); }; };
  expect_refused(with({{}, 0.0}), "path.points");
  expect_refused(with({{{1.0, 2.0}}, 0.0}), "path.points");
  expect_refused(with({{{0.0, 0.0}, {nan, 1.0}}, 0.0}), "path.points[1]");
  expect_refused(with({{{inf, 0.0}, {1.0, 1.0}}, 0.0}), "path.points[0]");
  expect_refused(with({{{0.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}}, 0.0}), "path.points[2]");
  expect_refused(route({{{0.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}}, 0.0}), "path.points[2]");
  // The switch radius: finite, >= 0, shorter than every leg (the last too, with 3 points or more).
  const std::vector<Point> legs{{0.0, 0.0}, {100.0, 0.0}, {100.0, 40.0}, {130.0, 40.0}};  // 100, 40, 30 m
  for (double rs : {nan, -1.0, inf}) expect_refused(with({legs, rs}), "path.switch_radius");
  expect_refused(with({legs, 40.0}), "path.switch_radius", "path.points[1] to path.points[2]");
  expect_refused(route({legs, 45.0}), "path.switch_radius", "leg 1");
  expect_refused(with({legs, 39.9}), "path.switch_radius", "leg 2");  // fits leg 1, not the last (30 m)
  // Longer than the last leg: refused too (issue 21), the vessel would reach that leg
  // already past the normal through its end and the route would "end" short of it.
  expect_refused(with({legs, 35.0}), "path.switch_radius", "leg 2 (path.points[2] to path.points[3]), the last");
  EXPECT_NO_THROW(with({legs, 29.9})());
  EXPECT_NO_THROW(with({{{0.0, 0.0}, {10.0, 0.0}}, 50.0})());  // two points: no switch, unused
  // A radius whose curvature 1/rho is infinite (1e-310 failed at run time).
  expect_refused(with({legs, 0.0, 1e-310}), "path.turn_radius", "1/rho is finite");
  EXPECT_NO_THROW(with({legs, 0.0})());
  EXPECT_NO_THROW(with({legs, 500.0, 1.0})());  // unused with fillets
  // The turn radius: finite, >= 0; the fillets of a leg must fit on it.
  for (double rho : {nan, -2.0, inf}) expect_refused(with({legs, 0.0, rho}), "path.turn_radius");
  // 90-degree corners: t = rho. Leg 1 (40 m) carries t_1 + t_2 = 2 rho.
  EXPECT_NO_THROW(with({legs, 0.0, 19.0})());
  expect_refused(with({legs, 0.0, 21.0}), "path.turn_radius", "path.points[2]");
  expect_refused(route({legs, 0.0, 21.0}), "path.turn_radius", "path.points[1]");
  // The first leg's start and the last leg's end count 0: only t_1 on a 30 m first leg.
  const std::vector<Point> short_ends{{0.0, 0.0}, {30.0, 0.0}, {30.0, 30.0}};
  EXPECT_NO_THROW(with({short_ends, 0.0, 29.0})());
  expect_refused(with({short_ends, 0.0, 31.0}), "path.turn_radius", "path.points[1]");
  // A reversal has no fillet (and is fine without one).
  const std::vector<Point> reversal{{0.0, 0.0}, {100.0, 0.0}, {50.0, 0.0}};
  expect_refused(with({reversal, 0.0, 1.0}), "path.points[1]", "180 degrees");
  EXPECT_NO_THROW(with({reversal, 10.0})());
  EXPECT_NO_THROW(WaypointRoutePath({{{0.0, 0.0}, {1.0, 0.0}}, 0.0}).validate());
}

}  // namespace test_paths

// ---- with the runner ----------------------------------------------------------------------

namespace test_paths {

// The paper's vessel and TLC on a route north, then a 30-degree turn to starboard: the runner
// advances the route at the crossings (one per segment boundary) and the loop stays finite.
TEST(RouteSwitching, TheRunnerAdvancesARouteAtItsCrossings) {
  for (double turn_radius : {0.0, 60.0}) {
    trackline::Scenario sc = trackline::paper::case_scenario(1, trackline::ControllerType::tlc);
    sc.simulation.duration = 150.0;
    sc.initial = {0.0, 0.0, 0.0, 0.0};
    const WaypointRoute route(WaypointRoutePath{
        {{0.0, 0.0}, {250.0, 0.0}, {250.0 + 400.0 * std::cos(0.5), 400.0 * std::sin(0.5)}}, 20.0, turn_radius});
    const trackline::Plant<trackline::Nomoto, WaypointRoute> plant{
        trackline::Nomoto(sc.vessel.of<trackline::Nomoto>()), trackline::Disturbance(sc.disturbance, sc.simulation.step), route, sc.rudder,
        sc.metrics};
    const trackline::Tlc controller(sc.resolved_controller().tlc);
    std::vector<trackline::Sample> samples;
    const trackline::RunResult result = trackline::simulate(plant, controller, sc.initial, sc.simulation,
                                                            [&](const trackline::Sample& s) { samples.push_back(s); }, 1);
    EXPECT_EQ(result.path_switches, static_cast<std::int64_t>(route.segment_count()) - 1) << "turn radius " << turn_radius;
    ASSERT_FALSE(samples.empty());
    EXPECT_TRUE(std::isfinite(samples.back().vessel.x));
    EXPECT_LT(std::abs(samples.back().measurement.cross_track), 20.0) << "turn radius " << turn_radius;
  }
}

}  // namespace test_paths
