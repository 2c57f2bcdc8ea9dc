// The spline path (guidance/spline_path.hpp, issue 23 requirement 6): makima slopes, the
// interpolant through the waypoints, its tangent and curvature, and the path frame from a
// local search on the active knot interval.
#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "trackline/core/angle.hpp"
#include "trackline/core/error.hpp"
#include "trackline/guidance/spline_path.hpp"

namespace test_spline_path {

using trackline::PathFrame;
using trackline::Pose;
using trackline::SplinePath;
using trackline::SplinePathParams;
using Point = std::array<double, 2>;

Pose at(double x, double y) {
  Pose pose;
  pose.x = x;
  pose.y = y;
  return pose;
}

SplinePath spline_of(std::vector<Point> points) { return SplinePath(SplinePathParams{std::move(points)}); }

// Points on the circle of radius R about the origin, every `step` rad from angle 0, turning
// with the tangent angle increasing (to starboard): (R cos a, R sin a).
std::vector<Point> circle_points(double radius, double step, int count) {
  std::vector<Point> points;
  for (int k = 0; k < count; ++k) points.push_back({radius * std::cos(k * step), radius * std::sin(k * step)});
  return points;
}

// y = [0 1 1 0]: delta = 1, 0, -1, extended 3, 2 | -2, -3; weights |d_{j+1} - d_j| +
// |d_{j+1} + d_j|/2 for j = -2..3: 3.5, 2.5, 1.5, 1.5, 2.5, 3.5. Node 0: (1.5*2 + 3.5*1)/5;
// node 1: (1.5*1 + 2.5*0)/4; by symmetry nodes 2 and 3 are their negatives.
TEST(SplinePath, MakimaSlopesOfAHandComputedCase) {
  std::vector<double> slopes;
  trackline::makima_slopes({0.0, 1.0, 1.0, 0.0}, slopes);
  ASSERT_EQ(slopes.size(), 4U);
  EXPECT_DOUBLE_EQ(slopes[0], 1.3);
  EXPECT_DOUBLE_EQ(slopes[1], 0.375);
  EXPECT_DOUBLE_EQ(slopes[2], -0.375);
  EXPECT_DOUBLE_EQ(slopes[3], -1.3);
  // A flat run keeps zero slopes where both neighbouring differences are 0 (Akima's point:
  // no undulation in flat regions), and two points make a line.
  trackline::makima_slopes({0.0, 0.0, 0.0, 1.0}, slopes);
  EXPECT_EQ(slopes[0], 0.0);
  EXPECT_EQ(slopes[1], 0.0);
  trackline::makima_slopes({2.0, 5.0}, slopes);
  EXPECT_EQ(slopes[0], 3.0);
  EXPECT_EQ(slopes[1], 3.0);
}

TEST(SplinePath, PassesThroughEveryWaypointWithAContinuousDerivative) {
  const std::vector<Point> points{{0, 0}, {40, 10}, {70, 60}, {60, 120}, {100, 150}, {180, 140}};
  const SplinePath path = spline_of(points);
  ASSERT_EQ(path.segment_count(), points.size() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point p = path.point(static_cast<double>(i));
    EXPECT_NEAR(p[0], points[i][0], 1e-12) << i;
    EXPECT_NEAR(p[1], points[i][1], 1e-12) << i;
  }
  for (std::size_t i = 0; i + 1 < path.segment_count(); ++i) {
    const Point end = path.interval(i).first(1.0);
    const Point start = path.interval(i + 1).first(0.0);
    EXPECT_NEAR(end[0], start[0], 1e-12) << i;
    EXPECT_NEAR(end[1], start[1], 1e-12) << i;
  }
}

// MSS's Otter demo route densified by midpoints (notes/otter-ref/README.md): on every interval
// one coordinate is constant and makima puts zero slopes at the corners, so the spline is the
// polyline, and its frame at a corner takes the tangents of the legs meeting there.
TEST(SplinePath, MssDemoWaypointsGiveThePolyline) {
  const std::array<double, 13> x{0, 0, 0, 75, 150, 150, 150, 25, -100, -100, -100, 50, 200};
  const std::array<double, 13> y{0, 100, 200, 200, 200, 75, -50, -50, -50, 100, 250, 250, 250};
  std::vector<Point> points;
  for (std::size_t i = 0; i < x.size(); ++i) points.push_back({x[i], y[i]});
  const SplinePath path = spline_of(points);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double chord_x = points[i + 1][0] - points[i][0];
    const double chord_y = points[i + 1][1] - points[i][1];
    for (int k = 0; k <= 100; ++k) {
      const Point p = path.point(static_cast<double>(i) + k / 100.0);
      // Distance from the chord's line.
      const double off = (-(p[0] - points[i][0]) * chord_y + (p[1] - points[i][1]) * chord_x) / std::hypot(chord_x, chord_y);
      EXPECT_NEAR(off, 0.0, 1e-13) << i << " " << k;
      EXPECT_EQ(path.curvature(static_cast<double>(i) + k / 100.0), 0.0);
    }
    EXPECT_NEAR(path.interval(i).length, std::hypot(chord_x, chord_y), 1e-9) << i;
    // The corner's tangents: the incoming leg's at s = 1, the outgoing leg's at s = 0.
    EXPECT_NEAR(path.tangent(static_cast<double>(i) + 0.5), std::atan2(chord_y, chord_x), 1e-15) << i;
  }
  // At the corner (0, 200), leg 1 (east) ends and leg 2 (east) goes on; at (150, 200) the
  // east leg 3 meets the south leg 4: a point past the corner switches from 3 to 4.
  SplinePath route = spline_of(points);
  route.advance();
  route.advance();
  route.advance();
  const PathFrame on_leg3 = route.frame(at(149.0, 199.0));
  EXPECT_NEAR(on_leg3.tangent, 0.0, 1e-15);
  EXPECT_NEAR(on_leg3.cross_track, -1.0, 1e-12);
  EXPECT_LT(route.switching_function(at(149.0, 199.0)), 0.0);
  EXPECT_GT(route.switching_function(at(151.0, 199.0)), 0.0);
  route.advance();
  const PathFrame on_leg4 = route.frame(at(151.0, 199.0));
  EXPECT_NEAR(on_leg4.tangent, -std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(on_leg4.cross_track, 1.0, 1e-12);
  EXPECT_NEAR(on_leg4.along_track, 1.0, 1e-12);
}

// Interpolation error, not round-off: makima reproduces lines but not circles. Its values
// converge at second order and its tangents at first, but its curvature does not converge
// pointwise: the slopes are first-order accurate, so the second derivative is off by O(1) and
// jumps at the knots (C1, not C2). Only on average (the tangent's turn over an interval, the
// integral of kappa ds) is it the circle's. Measured away from the ends (where the end
// extension differs from a circle), printed below.
struct CircleErrors {
  double radius = 0.0;        // max | |p| - R | [m]
  double tangent = 0.0;       // max |chi_p - (angle + pi/2)| [rad]
  double curvature = 0.0;     // max |kappa R - 1| [-]
  double mean_curvature = 0.0;  // the arc-length mean of kappa R over whole intervals [-]
};

CircleErrors circle_errors(double radius, double step) {
  const int count = static_cast<int>(std::lround(2.0 * std::numbers::pi / step)) + 1;
  const SplinePath path = spline_of(circle_points(radius, step, count));
  CircleErrors errors;
  double turned = 0.0;
  double length = 0.0;
  constexpr int samples = 64;
  for (int i = 3; i + 4 < count; ++i) {
    length += path.interval(static_cast<std::size_t>(i)).length;
    for (int k = 0; k < samples; ++k) {
      const double w = i + (k + 0.5) / samples;
      const Point p = path.point(w);
      const Point d = path.interval(static_cast<std::size_t>(i)).first(w - i);
      errors.radius = std::max(errors.radius, std::abs(std::hypot(p[0], p[1]) - radius));
      errors.tangent = std::max(
          errors.tangent, std::abs(trackline::ssa(path.tangent(w) - (std::atan2(p[1], p[0]) + std::numbers::pi / 2))));
      errors.curvature = std::max(errors.curvature, std::abs(path.curvature(w) * radius - 1.0));
      turned += path.curvature(w) * std::hypot(d[0], d[1]) / samples;  // midpoint rule for kappa ds
    }
  }
  errors.mean_curvature = turned * radius / length;
  return errors;
}

TEST(SplinePath, TangentAndCurvatureOfACircleLikeSpline) {
  constexpr double radius = 200.0;
  const CircleErrors coarse = circle_errors(radius, std::numbers::pi / 12);  // 15 degrees
  const CircleErrors fine = circle_errors(radius, std::numbers::pi / 36);    // 5 degrees
  std::printf("R = 200 m, 15 deg: %.3g m %.3g rad %.3g mean %.6f; 5 deg: %.3g m %.3g rad %.3g mean %.6f\n",
              coarse.radius, coarse.tangent, coarse.curvature, coarse.mean_curvature, fine.radius, fine.tangent,
              fine.curvature, fine.mean_curvature);
  EXPECT_LT(coarse.radius, 2.5e-3 * radius);
  EXPECT_LT(coarse.tangent, 0.07);
  EXPECT_LT(fine.radius, coarse.radius / 4);
  EXPECT_LT(fine.tangent, coarse.tangent / 2);
  EXPECT_LT(coarse.curvature, 1.5);
  EXPECT_LT(fine.curvature, 1.5);
  EXPECT_NEAR(coarse.mean_curvature, 1.0, 0.01);
  EXPECT_NEAR(fine.mean_curvature, 1.0, 0.01);
}

TEST(SplinePath, AStraightLineHasExactlyZeroCurvature) {
  // x = y at unequal spacing: both coordinates get the same cubic, so x'y'' - y'x'' is 0.
  const SplinePath path = spline_of({{0, 0}, {10, 10}, {25, 25}, {35, 35}, {50, 50}});
  for (double w = 0.0; w <= 4.0; w += 0.125) {
    EXPECT_EQ(path.curvature(w), 0.0) << w;
    EXPECT_EQ(path.tangent(w), std::atan2(1.0, 1.0)) << w;
  }
  // A northbound line: its frame is the straight line's (y_e = east offset).
  SplinePath north = spline_of({{0, 5}, {30, 5}, {100, 5}});
  const PathFrame frame = north.frame(at(20.0, 8.0));
  EXPECT_EQ(frame.cross_track, 3.0);
  EXPECT_NEAR(frame.along_track, 20.0, 1e-12);
  EXPECT_EQ(frame.tangent, 0.0);
  EXPECT_EQ(frame.curvature, 0.0);
}

TEST(SplinePath, CrossTrackOfPointsOffsetAlongTheNormal) {
  const SplinePath path = spline_of(circle_points(200.0, std::numbers::pi / 12, 13));
  for (double w = 0.2; w < 12.0; w += 0.4) {
    SplinePath active = path;
    while (active.active_segment() + 1 <= static_cast<std::size_t>(w) && active.active_segment() + 1 < active.segment_count())
      active.advance();
    const Point p = path.point(w);
    const double chi = path.tangent(w);
    for (const double offset : {-15.0, -1.0, 0.0, 2.5, 10.0}) {
      // The starboard normal (-sin chi, cos chi): positive y_e.
      const PathFrame frame = active.frame(at(p[0] - offset * std::sin(chi), p[1] + offset * std::cos(chi)));
      EXPECT_NEAR(frame.cross_track, offset, 1e-9) << w << " " << offset;
      EXPECT_NEAR(trackline::ssa(frame.tangent - chi), 0.0, 1e-12) << w;
      EXPECT_NEAR(frame.curvature, path.curvature(w), 1e-12) << w;
      const double s = w - std::floor(w);
      EXPECT_NEAR(frame.along_track, path.interval(active.active_segment()).arc_length(s), 1e-9) << w;
      EXPECT_NEAR(frame.cos_tangent, std::cos(frame.tangent), 1e-15);
      EXPECT_NEAR(frame.sin_tangent, std::sin(frame.tangent), 1e-15);
    }
  }
}

// A figure-eight (lemniscate of Gerono, x = A sin t, y = A sin t cos t) through 17 points
// t = k pi/8: it crosses itself at the origin (t = 0, pi, 2 pi).
std::vector<Point> figure_eight(double a) {
  std::vector<Point> points;
  for (int k = 0; k <= 16; ++k) {
    const double t = k * std::numbers::pi / 8;
    points.push_back({a * std::sin(t), a * std::sin(t) * std::cos(t)});
  }
  return points;
}

TEST(SplinePath, FigureEightKeepsTheActiveBranchAtTheCrossing) {
  SplinePath path = spline_of(figure_eight(100.0));
  for (int k = 0; k < 7; ++k) path.advance();
  ASSERT_EQ(path.active_segment(), 7U);
  // Near the crossing (knot 8 at the origin), on the branch heading west-north-west; the other
  // branch (knots 0 and 16) crosses it at right angles.
  const double branch = path.tangent(8.0);
  const double other = path.tangent(0.0);
  ASSERT_GT(std::abs(trackline::ssa(branch - other)), 1.0);
  const PathFrame frame = path.frame(at(-0.5, 0.3));
  EXPECT_NEAR(trackline::ssa(frame.tangent - branch), 0.0, 0.05);
  EXPECT_LT(std::abs(frame.cross_track), 1.0);
  EXPECT_GT(path.closest_parameter(7, at(-0.5, 0.3)), 0.9);
}

TEST(SplinePath, PosesAlongAFigureEightAdvanceIntervalByInterval) {
  const SplinePath reference = spline_of(figure_eight(100.0));
  SplinePath path = reference;
  constexpr double offset = 2.0;
  std::size_t switches = 0;
  for (double w = 0.01; w < 16.0; w += 0.02) {
    const Point p = reference.point(w);
    const double chi = reference.tangent(w);
    const Pose pose = at(p[0] - offset * std::sin(chi), p[1] + offset * std::cos(chi));
    while (path.switching_function(pose) >= 0.0) {
      path.advance();
      ++switches;
    }
    EXPECT_EQ(path.active_segment(), static_cast<std::size_t>(w)) << w;
    const PathFrame frame = path.frame(pose);
    EXPECT_NEAR(frame.cross_track, offset, 1e-6) << w;
    EXPECT_NEAR(trackline::ssa(frame.tangent - chi), 0.0, 1e-9) << w;
  }
  EXPECT_EQ(switches, 15U);
  EXPECT_EQ(path.switching_function(at(0.0, 0.0)), -1.0);
}

TEST(SplinePath, GoesOnStraightBeyondItsEndAndEnds) {
  SplinePath path = spline_of(circle_points(100.0, std::numbers::pi / 6, 4));
  path.advance();
  path.advance();
  ASSERT_EQ(path.active_segment(), 2U);
  const Point end = path.point(3.0);
  const double chi = path.tangent(3.0);
  const Pose beyond = at(end[0] + 10.0 * std::cos(chi) - 3.0 * std::sin(chi), end[1] + 10.0 * std::sin(chi) + 3.0 * std::cos(chi));
  const PathFrame frame = path.frame(beyond);
  EXPECT_NEAR(frame.cross_track, 3.0, 1e-9);
  EXPECT_NEAR(frame.along_track, path.interval(2).length + 10.0, 1e-9);
  EXPECT_EQ(frame.curvature, 0.0);
  EXPECT_NEAR(path.end_function(beyond), 10.0, 1e-9);
  SplinePath::EndClock clock;
  const Pose before = at(end[0] - 1.0 * std::cos(chi), end[1] - 1.0 * std::sin(chi));
  clock.observe(path, before, path.frame(before), 1.0);
  EXPECT_TRUE(std::isnan(clock.end_time()));
  clock.observe(path, beyond, frame, 2.0);
  EXPECT_NEAR(clock.end_time(), 1.0 + 1.0 / 11.0, 1e-9);
}

TEST(SplinePath, RefusesTooFewRepeatedOrNonFinitePoints) {
  EXPECT_THROW(spline_of({{0, 0}}), trackline::ParameterError);
  EXPECT_THROW(spline_of({{0, 0}, {1, 1}, {1, 1}}), trackline::ParameterError);
  EXPECT_THROW(spline_of({{0, 0}, {std::nan(""), 1}}), trackline::ParameterError);
  EXPECT_NO_THROW(spline_of({{0, 0}, {1, 1}}));
}

}  // namespace test_spline_path
