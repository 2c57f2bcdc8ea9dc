// Trajectory linearisation control (control/tlc.hpp, paper eq. 24-34): the linearisation
// TlcLaw uses, the stabiliser's frozen-time PD-eigenvalues, the nominal control and
// validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "support/line_plant.hpp"
#include "support/test_support.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_tlc {

using trackline::Measurement;
using trackline::TlcLaw;
using trackline::TlcParams;
using trackline::TlcTerms;
using trackline::test::near_relative;

// A design model with a strong cubic term (alpha = 0.5 s^2) so that a2's 3 alpha r̄^2 part is
// visible, beside the paper's.
std::vector<TlcParams> designs() {
  TlcParams paper;
  TlcParams cubic;
  cubic.model.alpha = 0.5;
  cubic.model.K = 1.3;
  cubic.model.T = 0.8;
  cubic.k = 0.02;
  return {paper, cubic};
}

struct NominalPoint {
  double s1, s2, y, heading;
};

std::vector<NominalPoint> nominal_points() {
  std::vector<NominalPoint> pts = {{std::atan(1.5), 0.0, 300.0, 0.0}, {0.3, -0.2, -80.0, 0.5}, {-1.0, 0.4, 20.0, -0.8},
                                   {0.0, 0.0, 0.0, 0.0}};
  auto rng = trackline::test::engine(7);
  std::uniform_real_distribution<double> s1(-1.2, 1.2), s2(-0.5, 0.5), y(-600.0, 600.0), psi(-1.0, 1.0);
  for (int i = 0; i < 5 * trackline::test::cases(); ++i) pts.push_back({s1(rng), s2(rng), y(rng), psi(rng)});
  return pts;
}

// The design model f(X) = [x2 + h(x1, y), -(x2 + alpha x2^3)/T] (model.md M7),
// written out independently of the library.
struct DesignModel {
  TlcParams p;
  [[nodiscard]] double f1(double x1, double x2, double y) const {
    const double ky = p.k * y;
    return x2 + p.k * p.model.speed * std::sin(x1 - std::atan(ky)) / (1.0 + ky * ky);
  }
  [[nodiscard]] double f2(double x2) const { return -(x2 + p.model.alpha * x2 * x2 * x2) / p.model.T; }
};

// The stabiliser TlcLaw applies, closed around the Jacobian of the design model at the
// nominal (central differences), must have characteristic polynomial s^2 + tau2 s + tau1
// (paper eq. 31-33) at every nominal point. Its trace checks a11 + a2 and its determinant
// a11 separately, so a wrong linearisation term in evaluate() fails here.
TEST(TlcLinearisation, StabiliserPlacesPdEigenvaluesOnTheFiniteDifferenceJacobian) {
  SCOPED_TRACE(trackline::test::seed_note());
  for (const TlcParams& p : designs()) {
    const TlcLaw law(p);
    const DesignModel model{p};
    const double b = p.model.K / p.model.T;
    for (const NominalPoint& pt : nominal_points()) {
      SCOPED_TRACE(::testing::Message() << "alpha = " << p.model.alpha << " s1 = " << pt.s1 << " s2 = " << pt.s2
                                        << " y = " << pt.y << " psi = " << pt.heading);
      const Measurement m{pt.y, pt.heading, 0.05};
      const TlcTerms t = law.evaluate(m, pt.s1, pt.s2);
      // Jacobian of f at the nominal X̄ = (w̄_e, r̄), y frozen (eq. 28).
      const double d = 1e-5;
      const double a11 = (model.f1(t.nominal_we + d, t.nominal_rate, pt.y) - model.f1(t.nominal_we - d, t.nominal_rate, pt.y)) / (2 * d);
      const double a12 = (model.f1(t.nominal_we, t.nominal_rate + d, pt.y) - model.f1(t.nominal_we, t.nominal_rate - d, pt.y)) / (2 * d);
      const double a2 = (model.f2(t.nominal_rate + d) - model.f2(t.nominal_rate - d)) / (2 * d);
      EXPECT_NEAR(a12, 1.0, 1e-9);
      // The analytic a2 of model.md M12, as a check of the finite difference itself.
      EXPECT_TRUE(near_relative(a2, -(1.0 + 3.0 * p.model.alpha * t.nominal_rate * t.nominal_rate) / p.model.T, 1e-8));
      // Feedback gains dŨ/de1, dŨ/de2. Ũ is affine in w_e (through the heading, at fixed y
      // and SOLD state) and in r, so these differences are exact up to round-off.
      const double q = 1e-4;
      auto u_tilde = [&](double dpsi, double dr) {
        return law.evaluate(Measurement{pt.y, pt.heading + dpsi, m.yaw_rate + dr}, pt.s1, pt.s2).stabilising_control;
      };
      const double k1 = (u_tilde(q, 0) - u_tilde(-q, 0)) / (2 * q);
      const double k2 = (u_tilde(0, q) - u_tilde(0, -q)) / (2 * q);
      // Closed error loop e' = [[a11, 1], [b k1, a2 + b k2]] e.
      const double trace = a11 + a2 + b * k2;
      const double det = a11 * (a2 + b * k2) - b * k1;
      EXPECT_TRUE(near_relative(trace, -law.tau2(), 1e-7, 1.0));
      EXPECT_TRUE(near_relative(det, law.tau1(), 1e-7, 1.0));
    }
  }
}

TEST(TlcLinearisation, PdEigenvaluesAreTheSpecifiedOnes) {
  const TlcLaw law{TlcParams{}};
  EXPECT_DOUBLE_EQ(law.tau1(), 9.0);        // omega_n^2
  EXPECT_DOUBLE_EQ(law.tau2(), 2 * 0.7 * 3);  // 2 zeta omega_n
  // Roots of s^2 + 4.2 s + 9: -2.1 +- 2.1424 j.
  const std::complex<double> root = (-law.tau2() + std::sqrt(std::complex<double>(law.tau2() * law.tau2() - 4 * law.tau1()))) / 2.0;
  EXPECT_NEAR(root.real(), -2.1, 1e-15);
  EXPECT_NEAR(root.imag(), 3.0 * std::sqrt(1 - 0.49), 1e-14);
}

// At e = 0 (w_e = w̄_e and r = r̄) the stabilising control vanishes: only Ū acts.
TEST(TlcLaw, ZeroErrorGivesZeroStabilisingControl) {
  for (const TlcParams& p : designs()) {
    const TlcLaw law(p);
    for (const NominalPoint& pt : nominal_points()) {
      const double psi = law.redefinition().heading(pt.s1, pt.y);
      const double r_bar = pt.s2 - law.redefinition().drift(pt.s1, pt.y).h;
      const TlcTerms t = law.evaluate(Measurement{pt.y, psi, r_bar}, pt.s1, pt.s2);
      EXPECT_NEAR(t.error_we, 0.0, 1e-15);
      EXPECT_NEAR(t.error_rate, 0.0, 1e-15);
      EXPECT_NEAR(t.stabilising_control, 0.0, 1e-12) << "s1 = " << pt.s1 << " y = " << pt.y;
      EXPECT_EQ(t.nominal_rate, law.evaluate(Measurement{pt.y, psi, r_bar + 1.0}, pt.s1, pt.s2).nominal_rate)
          << "r̄ must not depend on the measured r";
    }
  }
}

// The nominal control inverts the design model's yaw row along the nominal:
// f2(r̄) + b Ū = dr̄/dt, where dr̄/dt is the central difference of r̄(s1, s2, y) along the
// SOLD's rates and the measured y' = U sin psi (y exogenous, model.md M10-M11).
TEST(TlcLaw, NominalControlProducesTheNominalYawAcceleration) {
  SCOPED_TRACE(trackline::test::seed_note());
  for (const TlcParams& p : designs()) {
    const TlcLaw law(p);
    const DesignModel model{p};
    const double b = p.model.K / p.model.T;
    for (const NominalPoint& pt : nominal_points()) {
      const Measurement m{pt.y, pt.heading, -0.03};
      const TlcTerms t = law.evaluate(m, pt.s1, pt.s2);
      const double y_rate = p.model.speed * std::sin(pt.heading);
      const double d = 1e-5;
      auto r_bar = [&](double sign) {
        return law.evaluate(Measurement{pt.y + sign * d * y_rate, pt.heading, m.yaw_rate}, pt.s1 + sign * d * pt.s2,
                            pt.s2 + sign * d * t.sold_acceleration)
            .nominal_rate;
      };
      const double r_bar_rate = (r_bar(+1) - r_bar(-1)) / (2 * d);
      EXPECT_TRUE(near_relative(model.f2(t.nominal_rate) + b * t.nominal_control, r_bar_rate, 1e-7, 1e-3))
          << "s1 = " << pt.s1 << " s2 = " << pt.s2 << " y = " << pt.y;
      // The other terms: the SOLD rate and the drift at the measured state.
      EXPECT_DOUBLE_EQ(t.sold_acceleration, (p.command_we - pt.s1 - 2 * p.sold.time_constant * pt.s2) /
                                                (p.sold.time_constant * p.sold.time_constant));
      // h is O(kU); the library and this file round psi = w_e - atan(k y) differently, which
      // costs a few ulps of kU where h itself crosses zero.
      const double kU = p.k * p.model.speed;
      EXPECT_NEAR(t.drift_we, model.f1(law.redefinition().output(pt.y, pt.heading), 0.0, pt.y), 1e-14 * kU);
      EXPECT_NEAR(t.nominal_rate, pt.s2 - model.f1(pt.s1, 0.0, pt.y), 1e-15 + 1e-14 * kU);
    }
  }
}

// SOLD start (docs/reproduction.md, gap 1): on the measured output by default, or at the command.
TEST(TlcLaw, InitialSoldLatchesTheMeasuredOutputOrTheCommand) {
  const TlcLaw law{TlcParams{}};
  const auto s = law.initial_sold(Measurement{300.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(s[0], std::atan(1.5));
  EXPECT_EQ(s[1], 0.0);
  TlcParams p;
  p.sold_start = trackline::SoldStart::command;
  p.command_we = 0.1;
  const auto c = TlcLaw(p).initial_sold(Measurement{300.0, 0.0, 0.0});
  EXPECT_EQ(c[0], 0.1);
  EXPECT_EQ(c[1], 0.0);
}

// With a perfect design model, no disturbance and e(0) = 0 (SOLD latched on w_e(0)), the
// error manifold e = 0 is invariant: in paper case 1 the measured w_e follows w̄_e to
// round-off plus RK4 truncation (docs/reproduction.md, gap 1).
TEST(TlcClosedLoop, CaseOneTracksTheNominalExactly) {
  const trackline::Scenario sc = trackline::paper::case_scenario(1, trackline::ControllerType::tlc);
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  const trackline::Tlc tlc(sc.controller.tlc);
  double worst = 0.0;
  double peak_rudder = 0.0;
  const auto result = trackline::simulate(
      plant, tlc, sc.initial, sc.simulation,
      [&](const trackline::Sample& s) {
        worst = std::max(worst, std::abs(s.control.output_we - s.control.nominal_we));
        peak_rudder = std::max(peak_rudder, std::abs(s.rudder));
      },
      1);
  std::printf("case 1 TLC: max |w_e - w̄_e| = %.3g rad, |y(520)| = %.3g m, peak rudder %.2f deg\n", worst,
              result.metrics.final_abs_y, peak_rudder * 180 / std::numbers::pi);
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(result.status, trackline::RunStatus::converged);
  EXPECT_LT(result.metrics.final_abs_y, 0.01);  // 1.2 mm (docs/reproduction.md section 3)
  EXPECT_EQ(peak_rudder, result.metrics.max_abs_rudder);
}

struct TlcBadRow {
  const char* key;
  void (*spoil)(TlcParams&);
};

TEST(TlcParamsValidation, RejectsBadValuesNamingTheField) {
  const std::vector<TlcBadRow> rows = {
      {"controller.model.T", [](TlcParams& p) { p.model.T = 0.0; }},
      {"controller.model.K", [](TlcParams& p) { p.model.K = 0.0; }},
      {"controller.model.speed", [](TlcParams& p) { p.model.speed = -1.0; }},
      {"controller.model.alpha", [](TlcParams& p) { p.model.alpha = -0.1; }},
      {"controller.k", [](TlcParams& p) { p.k = 0.0; }},
      {"controller.zeta", [](TlcParams& p) { p.zeta = -0.7; }},
      {"controller.omega_n", [](TlcParams& p) { p.omega_n = std::numeric_limits<double>::quiet_NaN(); }},
      {"controller.sold_time_constant", [](TlcParams& p) { p.sold.time_constant = 0.0; }},
      {"controller.command_we", [](TlcParams& p) { p.command_we = std::numeric_limits<double>::infinity(); }},
  };
  for (const TlcBadRow& row : rows) {
    TlcParams p;
    row.spoil(p);
    SCOPED_TRACE(row.key);
    trackline::test::expect_rejected([&] { p.validate("controller"); }, row.key, true);
    EXPECT_THROW(TlcLaw{p}, trackline::ParameterError);
    EXPECT_THROW(trackline::Tlc{p}, trackline::ParameterError);
  }
}

}  // namespace test_tlc
