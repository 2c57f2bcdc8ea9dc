// The output redefinition w_e = psi + atan(k y) and its drift h (core/output_redefinition.hpp,
// paper eq. 18-24, Theorem 3.1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "support/test_support.hpp"
#include "trackline/core/output_redefinition.hpp"
#include "trackline/plant/nomoto.hpp"

namespace test_output_redefinition {

using trackline::OutputRedefinition;
using trackline::test::central_difference;
using trackline::test::near_relative;

// h(w_e, y) written out independently from docs/model.md M7 (paper eq. 23-24):
//   h = k U sin(w_e - atan(k y)) / (1 + (k y)^2).
double h_reference(const OutputRedefinition& o, double we, double y) {
  const double ky = o.gain * y;
  return o.gain * o.speed * std::sin(we - std::atan(ky)) / (1.0 + ky * ky);
}

TEST(OutputRedefinition, AtanFormEqualsPaperArcsinForm) {
  const OutputRedefinition o;  // k = 0.005, U = 5
  for (double y : {-5000.0, -300.0, -1.0, 0.0, 1e-3, 17.0, 300.0, 1e5}) {
    for (double psi : {-1.0, 0.0, 0.4}) {
      const double ky = o.gain * y;
      const double paper = psi + std::asin(ky / std::sqrt(1.0 + ky * ky));  // paper eq. 18
      // asin near +-1 amplifies the rounding of its argument by 1/sqrt(1 - x^2) = sqrt(1 + (ky)^2):
      // the paper's form, not the library's atan, sets the tolerance at large |ky|.
      const double tol = 4e-16 * (2.0 + std::sqrt(1.0 + ky * ky));
      EXPECT_NEAR(o.output(y, psi), paper, tol) << "y = " << y << ", psi = " << psi;
      EXPECT_NEAR(o.heading(o.output(y, psi), y), psi, 1e-15);
    }
  }
  // The paper's initial condition: y(0) = 300 m, psi(0) = 0 gives w_e(0) = atan(1.5).
  EXPECT_NEAR(o.output(300.0, 0.0), 0.982793723247329, 1e-14);
}

// The analytic partials against central differences of the independent h, at fixed points
// and at seeded random ones. Step 1e-5 in rad and in m: the truncation error
// step^2 h'''/6 is below 1e-10 relative, so 1e-7 is a real check of each formula.
TEST(OutputRedefinition, DriftPartialsMatchCentralDifferences) {
  const double step = 1e-5;
  const double rel = 1e-7;
  std::vector<OutputRedefinition> models = {OutputRedefinition{}, OutputRedefinition{0.02, 3.0}};
  struct Point {
    double we, y;
  };
  std::vector<Point> points = {{0.982793723, 300.0}, {0.0, 0.0}, {0.1, -50.0}, {-0.5, 1000.0}, {1.2, -2000.0},
                               {3.0, 10.0}};
  auto rng = trackline::test::engine(11);
  std::uniform_real_distribution<double> we_dist(-3.0, 3.0);
  std::uniform_real_distribution<double> y_dist(-1000.0, 1000.0);
  for (int i = 0; i < 20 * trackline::test::cases(); ++i) points.push_back({we_dist(rng), y_dist(rng)});
  SCOPED_TRACE(trackline::test::seed_note());
  for (const OutputRedefinition& o : models) {
    for (const Point& p : points) {
      SCOPED_TRACE(::testing::Message() << "k = " << o.gain << ", w_e = " << p.we << ", y = " << p.y);
      const OutputRedefinition::Drift d = o.drift(p.we, p.y);
      const double kU = o.gain * o.speed;
      EXPECT_NEAR(d.h, h_reference(o, p.we, p.y), 1e-14 * kU);
      const double fd_we = central_difference([&](double we) { return h_reference(o, we, p.y); }, p.we, step);
      const double fd_y = central_difference([&](double y) { return h_reference(o, p.we, y); }, p.y, step);
      // Relative 1e-7 plus the differences' own round-off: |h| <= kU is known to a few ulps,
      // so the quotient carries up to 8 eps kU / (2 step) absolute error where a partial
      // crosses zero.
      const double roundoff = 8.0 * 2.2e-16 * kU / (2.0 * step);
      EXPECT_NEAR(d.dh_dwe, fd_we, rel * std::abs(fd_we) + roundoff);
      EXPECT_NEAR(d.dh_dy, fd_y, rel * std::abs(fd_y) + roundoff);
      // drift() and drift_at_heading() agree (one shares the atan with the caller).
      const OutputRedefinition::Drift a = o.drift_at_heading(o.heading(p.we, p.y), p.y);
      EXPECT_EQ(a.h, d.h);
      EXPECT_EQ(a.dh_dwe, d.dh_dwe);
      EXPECT_EQ(a.dh_dy, d.dh_dy);
    }
  }
}

// Along the plant, w_e' = r + h(w_e, y) (model.md M7, first row): the chain rule
// applied numerically to output(y, psi) with y' = U sin psi, psi' = r.
TEST(OutputRedefinition, OutputRateIsYawRatePlusDrift) {
  const OutputRedefinition o;
  const trackline::Nomoto vessel{trackline::NomotoParams{}};
  for (const trackline::VesselState s : {trackline::VesselState{0, 300, 0, 0}, trackline::VesselState{0, -120, 0.7, 0.05},
                                         trackline::VesselState{0, 5, -1.2, -0.1}}) {
    const trackline::VesselState d = vessel.derivative(s, 0.0, 0.0);
    const double dt = 1e-6;
    const double we_rate =
        (o.output(s.y + dt * d.y, s.psi + dt * d.psi) - o.output(s.y - dt * d.y, s.psi - dt * d.psi)) / (2 * dt);
    EXPECT_TRUE(near_relative(we_rate, s.r + o.drift_at_heading(s.psi, s.y).h, 1e-8, 1e-6)) << "y = " << s.y;
  }
}

// On a curved path (model.md M30), h written out independently:
//   h = k U sin(psi_e) / (1 + (k y)^2) - kappa U cos(psi_e) / (1 - kappa y), psi_e = w_e - atan(k y).
double h_curved_reference(const OutputRedefinition& o, double we, double y, double kappa) {
  const double ky = o.gain * y;
  const double psi_e = we - std::atan(ky);
  return o.gain * o.speed * std::sin(psi_e) / (1.0 + ky * ky) - kappa * o.speed * std::cos(psi_e) / (1.0 - kappa * y);
}

TEST(OutputRedefinitionCurved, DriftAndPartialsMatchCentralDifferences) {
  const double step = 1e-5;
  const OutputRedefinition o;  // k = 0.005, U = 5
  for (double kappa : {1.0 / 100.0, -1.0 / 250.0, 1.0 / 40.0}) {
    for (const auto& [we, y] : std::vector<std::pair<double, double>>{{0.0, 0.0}, {0.3, 12.0}, {-0.8, -30.0}, {1.5, 25.0}}) {
      SCOPED_TRACE(::testing::Message() << "kappa = " << kappa << ", w_e = " << we << ", y = " << y);
      const OutputRedefinition::Drift d = o.drift(we, y, kappa);
      EXPECT_NEAR(d.h, h_curved_reference(o, we, y, kappa), 1e-15);
      EXPECT_NEAR(d.curvature_scale, kappa * o.speed / (1.0 - kappa * y), 1e-15);
      const double fd_we = central_difference([&](double w) { return h_curved_reference(o, w, y, kappa); }, we, step);
      const double fd_y = central_difference([&](double yy) { return h_curved_reference(o, we, yy, kappa); }, y, step);
      EXPECT_NEAR(d.dh_dwe, fd_we, 1e-7 * std::abs(fd_we) + 1e-10);
      EXPECT_NEAR(d.dh_dy, fd_y, 1e-7 * std::abs(fd_y) + 1e-10);
    }
  }
}

// kappa = 0 is the paper's h bit for bit (the curvature terms are skipped, not added as 0).
TEST(OutputRedefinitionCurved, ZeroCurvatureIsThePapersDriftExactly) {
  const OutputRedefinition o;
  for (double y : {-300.0, 0.0, 17.0}) {
    const OutputRedefinition::Drift a = o.drift(0.4, y);
    const OutputRedefinition::Drift b = o.drift(0.4, y, 0.0);
    EXPECT_EQ(a.h, b.h);
    EXPECT_EQ(a.dh_dwe, b.dh_dwe);
    EXPECT_EQ(a.dh_dy, b.dh_dy);
    EXPECT_EQ(b.curvature_scale, 0.0);
  }
}

// Theorem 3.1: with w_e held at 0 the heading is psi = -atan(k y) and the kinematics give
// y' = U sin psi = -k U y / sqrt(1 + (k y)^2): the vessel converges to the line.
TEST(OutputRedefinition, Theorem31ZeroOutputDrivesCrossTrackToZero) {
  const OutputRedefinition o;
  const trackline::Nomoto vessel{trackline::NomotoParams{}};
  for (double y : {-3000.0, -300.0, -1.0, 0.5, 42.0, 300.0, 1e4}) {
    const double psi = o.heading(0.0, y);
    const double y_rate = vessel.derivative({0.0, y, psi, 0.0}, 0.0, 0.0).y;
    const double ky = o.gain * y;
    EXPECT_TRUE(near_relative(y_rate, -o.gain * o.speed * y / std::sqrt(1.0 + ky * ky), 1e-14)) << "y = " << y;
    EXPECT_LT(y * y_rate, 0.0) << "y' must point towards the line";
    // And h at w_e = 0 is the corresponding k y' / (1 + (k y)^2), so w_e' = r + h is
    // consistent with w_e staying 0 only if r = -h.
    EXPECT_TRUE(near_relative(o.drift(0.0, y).h, o.gain * y_rate / (1.0 + ky * ky), 1e-14));
  }
  // The linearised rate near the line is -k U: the path-convergence pole of the closed loop.
  const double y = 1e-6;
  EXPECT_TRUE(near_relative(vessel.derivative({0.0, y, o.heading(0.0, y), 0.0}, 0.0, 0.0).y / y, -o.gain * o.speed, 1e-9));
}

}  // namespace test_output_redefinition
