// Circles (guidance/circle_path.hpp; model.md M24-M27 (path frames)): the frame at
// hand-computed points, the sign convention, the Serret-Frenet relations by finite
// differences, and validation.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/guidance/circle_path.hpp"

namespace {

using trackline::CircleDirection;
using trackline::CirclePath;
using trackline::CirclePathParams;
using trackline::PathFrame;
using trackline::Pose;
using Point = std::array<double, 2>;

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

// Serret-Frenet (model.md M24-M27 (path frames)): along a straight-line motion at speed U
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
  expect_refused(with({{0.0, 0.0}, 10.0, static_cast<CircleDirection>(7)}), "path.direction");
  expect_refused([] { CirclePath c(CirclePathParams{{0.0, 0.0}, -5.0, CircleDirection::ccw}); }, "path.radius");
  EXPECT_NO_THROW(CirclePathParams{}.validate());
  EXPECT_EQ(trackline::parse_circle_direction("cw"), CircleDirection::cw);
  EXPECT_EQ(trackline::parse_circle_direction(to_string(CircleDirection::ccw)), CircleDirection::ccw);
  EXPECT_FALSE(trackline::parse_circle_direction("clockwise").has_value());
}

}  // namespace
