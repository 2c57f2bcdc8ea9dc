// Straight track line errors (guidance/straight_line.hpp, paper Figure 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/plant/nomoto.hpp"

namespace test_straight_line {

using trackline::StraightLinePath;

TEST(StraightLinePath, DefaultLineIsTheXAxis) {
  const StraightLinePath path;
  const trackline::StraightLine line(path);
  for (double x : {-100.0, 0.0, 250.0}) {
    for (double y : {-300.0, 0.0, 12.5}) {
      const trackline::Measurement m = line.errors(x, y, 0.3, -0.02);
      EXPECT_EQ(m.cross_track, y);
      EXPECT_EQ(m.heading, 0.3);
      EXPECT_EQ(m.yaw_rate, -0.02);
    }
  }
}

TEST(StraightLinePath, RotatedOffsetLine) {
  const StraightLinePath path{10.0, -5.0, std::numbers::pi / 3};
  const trackline::StraightLine line(path);
  const double c = std::cos(path.course);
  const double s = std::sin(path.course);
  // Points on the line have zero cross-track error, ahead of and behind the reference point.
  for (double d : {-500.0, -1.0, 0.0, 3.0, 1e4}) {
    EXPECT_NEAR(line.errors(path.x0 + d * c, path.y0 + d * s, 0.0, 0.0).cross_track, 0.0, 1e-12 * std::max(1.0, std::abs(d)));
  }
  // Offset by n along the normal (-sin chi, cos chi), i.e. to the left of the direction of
  // travel when x is drawn to the right and y up: cross-track = +n; the other side is -n.
  for (double n : {-40.0, 2.0, 300.0}) {
    const double x = path.x0 + 77.0 * c - n * s;
    const double y = path.y0 + 77.0 * s + n * c;
    EXPECT_NEAR(line.errors(x, y, 0.0, 0.0).cross_track, n, 1e-12 * 300.0);
  }
  // Heading is relative to the course, wrapped to [-pi, pi) (model.md M29): a vessel that has
  // turned a full circle more has the same heading error.
  EXPECT_DOUBLE_EQ(line.errors(0, 0, path.course + 0.25, 0).heading, 0.25);
  EXPECT_NEAR(line.errors(0, 0, path.course + 2 * std::numbers::pi + 0.1, 0).heading, 0.1, 1e-14);
  EXPECT_NEAR(line.errors(0, 0, path.course - 3.0, 0).heading, -3.0, 1e-14);
  EXPECT_NEAR(line.errors(0, 0, path.course + 3.5, 0).heading, 3.5 - 2 * std::numbers::pi, 1e-14);
}

// The sign convention that matters for control: the cross-track error grows at U sin(heading
// relative to the path), the same relation as y' = U sin psi on the paper's x-axis line, so a
// controller designed for the x axis works unchanged on any line.
TEST(StraightLinePath, CrossTrackRateIsSpeedTimesSineOfRelativeHeading) {
  const StraightLinePath path{-20.0, 35.0, -2.0};
  const trackline::StraightLine line(path);
  const trackline::Nomoto vessel{trackline::NomotoParams{}};
  for (double rel : {-1.0, -0.1, 0.0, 0.6}) {
    const trackline::VesselState v{5.0, 7.0, path.course + rel, 0.0};
    const trackline::VesselState d = vessel.derivative(v, 0.0, 0.0);
    const double dt = 1e-3;
    const double rate =
        (line.errors(v.x + dt * d.x, v.y + dt * d.y, v.psi, 0).cross_track -
         line.errors(v.x - dt * d.x, v.y - dt * d.y, v.psi, 0).cross_track) /
        (2 * dt);  // exact up to round-off: the error is affine in position
    EXPECT_NEAR(rate, vessel.params().speed * std::sin(rel), 1e-9) << "relative heading " << rel;
  }
}

// The path frame (model.md M0): along-track distance from (x0, y0) in the direction of travel,
// the tangent and its direction cosines, zero curvature; the frame's (x_e, y_e) is the vessel's
// position in the line's own axes, so it maps back to (x, y).
TEST(StraightLinePath, FrameIsThePositionInTheLinesAxes) {
  const StraightLinePath path{10.0, -5.0, 2.5};
  const trackline::StraightLine line(path);
  for (double along : {-300.0, 0.0, 42.0})
    for (double cross : {-7.0, 0.0, 120.0}) {
      trackline::Pose pose;
      pose.x = path.x0 + along * std::cos(path.course) - cross * std::sin(path.course);
      pose.y = path.y0 + along * std::sin(path.course) + cross * std::cos(path.course);
      const trackline::PathFrame f = line.frame(pose);
      EXPECT_NEAR(f.along_track, along, 1e-12 * 300.0);
      EXPECT_NEAR(f.cross_track, cross, 1e-12 * 300.0);
      EXPECT_EQ(f.tangent, path.course);
      EXPECT_EQ(f.curvature, 0.0);
      const trackline::math::SineCosine tangent = trackline::math::sincos(path.course);  // M0a
      EXPECT_EQ(f.cos_tangent, tangent.cos);
      EXPECT_EQ(f.sin_tangent, tangent.sin);
    }
}

TEST(StraightLinePath, ValidationNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Row {
    StraightLinePath p;
    const char* key;
  };
  for (const Row& row : {Row{{nan, 0, 0}, "path.x0"}, Row{{0, inf, 0}, "path.y0"}, Row{{0, 0, nan}, "path.course"}}) {
    try {
      row.p.validate("path");
      ADD_FAILURE() << row.key << " accepted";
    } catch (const trackline::ParameterError& e) {
      EXPECT_EQ(e.where(), row.key);
    }
  }
  EXPECT_NO_THROW(StraightLinePath{}.validate());
}

}  // namespace test_straight_line
