// FDO-TLC (control/fdo_tlc.hpp, paper eq. 35-54): the projection of the adaptive law onto
// ||theta|| <= M_theta, the observer's rates, and validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "support/line_plant.hpp"
#include "support/sampled_loop.hpp"
#include "support/test_support.hpp"
#include "trackline/control/fdo_tlc.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_fdo_tlc {

using trackline::FdoTlc;
using trackline::FdoTlcParams;
using trackline::Measurement;

constexpr std::size_t kTheta = FdoTlc::theta_offset;

// ||theta||^2 summed in the same order as FdoTlc does, so boundary comparisons match its own.
double theta_norm2(const FdoTlc::State& s) {
  double n2 = 0.0;
  for (std::size_t i = 0; i < FdoTlc::rules; ++i) n2 += s[kTheta + i] * s[kTheta + i];
  return n2;
}
double theta_norm(const FdoTlc::State& s) { return std::sqrt(theta_norm2(s)); }

trackline::Scenario small_bound_case3(double bound) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::fdo_tlc);
  sc.controller.fdo.theta_bound = bound;
  return sc;
}

// Paper case 3 with M_theta = 0.05, far below the ~0.5 rad/s^2 the disturbance needs, so the
// bound is active most of the run. Sampled mode exposes the state after every update.
TEST(FdoProjection, ThetaNeverLeavesTheBallInSampledMode) {
  const double bound = 0.05;
  const trackline::Scenario sc = small_bound_case3(bound);
  trackline::Sampled<FdoTlc> fdo(FdoTlcParams{sc.controller.tlc, sc.controller.fdo});
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  double worst = 0.0;
  std::int64_t at_bound = 0;
  const auto run = trackline::test::run_sampled(fdo, plant, sc.initial, 0.01, 52000, [&](std::int64_t, const Measurement&,
                                                                                          const trackline::ControlOutput&,
                                                                                          const auto& c) {
    const double norm = theta_norm(c.state());
    worst = std::max(worst, norm);
    if (norm > bound * (1.0 - 1e-9)) ++at_bound;
  });
  std::printf("M_theta = %.3f: max ||theta|| = %.17g, steps on the bound %lld of 52000\n", bound, worst,
              static_cast<long long>(at_bound));
  ASSERT_TRUE(run.finite);
  EXPECT_LE(worst, bound * (1.0 + 1e-12));
  EXPECT_GT(at_bound, 1000) << "the bound must be active, or this test checks nothing";
}

// The same through trackline::simulate (continuous mode, constrain() after each RK4 step):
// the recorder sees eta_hat = theta^T vartheta, and Cauchy-Schwarz bounds it by
// M_theta ||vartheta(w_e, r)||.
TEST(FdoProjection, EstimateBoundedInContinuousMode) {
  const double bound = 0.05;
  const trackline::Scenario sc = small_bound_case3(bound);
  const FdoTlc fdo(FdoTlcParams{sc.controller.tlc, sc.controller.fdo});
  const trackline::FuzzyBasis basis(sc.controller.fdo.fuzzy);
  double worst_ratio = 0.0;
  const auto result = trackline::simulate(
      trackline::test::line_plant(sc), fdo, sc.initial, sc.simulation,
      [&](const trackline::Sample& s) {
        double n2 = 0.0;
        for (double e : basis(s.control.output_we, s.measurement.yaw_rate)) n2 += e * e;
        worst_ratio = std::max(worst_ratio, std::abs(s.control.disturbance_estimate) / (bound * std::sqrt(n2)));
      },
      1);
  std::printf("continuous mode: max |eta_hat| / (M_theta ||vartheta||) = %.15f\n", worst_ratio);
  EXPECT_NE(result.status, trackline::RunStatus::non_finite);
  EXPECT_LE(worst_ratio, 1.0 + 1e-12);
  EXPECT_GT(worst_ratio, 0.5) << "the bound should be nearly reached";
}

// Random states for the projection tests: a random measurement, a perturbed observer and
// SOLD (so chi2 and Xi, hence the sign of the adaptive rate, vary) and theta drawn outside
// the ball, then put on it the way a run does, by constrain().
struct BoundaryCase {
  Measurement m;
  FdoTlc::State s;
};

std::vector<BoundaryCase> boundary_cases(const FdoTlc& fdo, double bound, std::uint64_t salt) {
  auto rng = trackline::test::engine(salt);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> y(-400.0, 400.0), psi(-1.0, 1.0), r(-0.3, 0.3), ds(-0.5, 0.5);
  std::vector<BoundaryCase> out;
  for (int n = 0; n < 100 * trackline::test::cases(); ++n) {
    BoundaryCase c{{y(rng), psi(rng), r(rng)}, {}};
    c.s = fdo.initial_state(c.m);
    for (std::size_t i = 0; i < kTheta; ++i) c.s[i] += ds(rng);
    for (std::size_t i = 0; i < FdoTlc::rules; ++i) c.s[kTheta + i] = 3.0 * bound * normal(rng);
    fdo.constrain(c.s);
    out.push_back(c);
  }
  return out;
}

// theta' = beta (chi2 + Xi) vartheta before projection (paper eq. 54).
FdoTlc::State raw_rate(const FdoTlc& fdo, double beta, const BoundaryCase& c) {
  const auto e = fdo.evaluate(c.m, c.s);
  FdoTlc::State raw{};
  const double gain = beta * ((c.m.yaw_rate - c.s[3]) + e.lyapunov_error);
  // (beta (chi2 + Xi) first_i) second_j: the association FdoTlc uses for the outer product.
  constexpr std::size_t sets = trackline::FuzzyBasis::sets_per_input;
  for (std::size_t i = 0; i < FdoTlc::rules; ++i)
    raw[kTheta + i] = (gain * e.basis.first[i / sets]) * e.basis.second[i % sets];
  return raw;
}

double radial(const FdoTlc::State& s, const FdoTlc::State& d) {
  double sum = 0.0;
  for (std::size_t i = 0; i < FdoTlc::rules; ++i) sum += s[kTheta + i] * d[kTheta + i];
  return sum;
}

// derivative() at states that constrain() has just put on the sphere ||theta|| = M_theta:
// an outward adaptive rate must have its radial component removed (theta . theta' <= 0,
// docs/model.md M18).
TEST(FdoProjection, DerivativeHasNoOutwardComponentOnTheBoundary) {
  SCOPED_TRACE(trackline::test::seed_note());
  const double bound = 0.05;
  FdoTlcParams p;
  p.fdo.theta_bound = bound;
  const FdoTlc fdo(p);
  int outward = 0;
  int leaked = 0;
  double example_gap = 0.0;
  for (const BoundaryCase& c : boundary_cases(fdo, bound, 17)) {
    const FdoTlc::State raw = raw_rate(fdo, p.fdo.beta, c);
    const double raw_radial = radial(c.s, raw);
    if (raw_radial <= 0.0) continue;
    ++outward;
    const auto e = fdo.evaluate(c.m, c.s);
    const FdoTlc::State d = fdo.derivative(c.m, c.s, e, e.output.rudder);
    // Round-off of the projected radial sum is about eps |theta| |theta'| per term.
    if (radial(c.s, d) > 1e-14 * raw_radial + 1e-15 * bound * std::sqrt(radial(raw, raw))) {
      ++leaked;
      example_gap = theta_norm2(c.s) - bound * bound;
    }
  }
  EXPECT_GT(outward, 10) << "too few outward cases to test the projection";
  EXPECT_EQ(leaked, 0) << leaked << " of " << outward
                       << " boundary states kept an outward rate; e.g. ||theta||^2 - M^2 = " << example_gap
                       << " (constrain() can leave ||theta||^2 an ulp below M^2, and derivative() projects only "
                          "when ||theta||^2 >= M^2)";
}

// The projection formula itself, where the boundary test in derivative() certainly fires
// (theta a relative 1e-12 outside): the radial part is removed, the tangential part kept,
// theta' - (theta . theta'/||theta||^2) theta. An inward rate is left alone, and strictly
// inside the ball the law is unprojected.
TEST(FdoProjection, ProjectionRemovesExactlyTheRadialPart) {
  SCOPED_TRACE(trackline::test::seed_note());
  const double bound = 0.05;
  FdoTlcParams p;
  p.fdo.theta_bound = bound;
  const FdoTlc fdo(p);
  int outward = 0;
  for (BoundaryCase c : boundary_cases(fdo, bound, 19)) {
    for (std::size_t i = 0; i < FdoTlc::rules; ++i) c.s[kTheta + i] *= 1.0 + 1e-12;
    const FdoTlc::State raw = raw_rate(fdo, p.fdo.beta, c);
    const auto e = fdo.evaluate(c.m, c.s);
    const FdoTlc::State d = fdo.derivative(c.m, c.s, e, e.output.rudder);
    const double raw_radial = radial(c.s, raw);
    const double n2 = theta_norm2(c.s);
    const double scale = std::sqrt(radial(raw, raw));
    double worst = 0.0;
    for (std::size_t i = 0; i < FdoTlc::rules; ++i) {
      const double expected = raw_radial > 0.0 ? raw[kTheta + i] - raw_radial / n2 * c.s[kTheta + i] : raw[kTheta + i];
      worst = std::max(worst, std::abs(d[kTheta + i] - expected));
    }
    EXPECT_LE(worst, 1e-13 * scale);
    if (raw_radial > 0.0) {
      ++outward;
      EXPECT_LE(radial(c.s, d), 1e-14 * bound * scale);
    }
    // Strictly inside the ball: no projection whatever the direction.
    BoundaryCase inside = c;
    for (std::size_t i = 0; i < FdoTlc::rules; ++i) inside.s[kTheta + i] *= 0.5;
    const FdoTlc::State raw_inside = raw_rate(fdo, p.fdo.beta, inside);
    const auto ei = fdo.evaluate(inside.m, inside.s);
    const FdoTlc::State di = fdo.derivative(inside.m, inside.s, ei, ei.output.rudder);
    for (std::size_t i = 0; i < FdoTlc::rules; ++i) EXPECT_EQ(di[kTheta + i], raw_inside[kTheta + i]);
  }
  EXPECT_GT(outward, 10);
}

TEST(FdoProjection, ConstrainRescalesOntoTheBall) {
  FdoTlcParams p;
  p.fdo.theta_bound = 0.2;
  const FdoTlc fdo(p);
  FdoTlc::State s{};
  for (std::size_t i = 0; i < FdoTlc::rules; ++i) s[kTheta + i] = 0.1 * static_cast<double>(i % 5) - 0.2;
  const FdoTlc::State before = s;
  fdo.constrain(s);
  EXPECT_NEAR(theta_norm(s), 0.2, 1e-15);
  for (std::size_t i = 0; i < kTheta; ++i) EXPECT_EQ(s[i], before[i]) << "only theta is constrained";
  const FdoTlc::State inside = s;
  fdo.constrain(s);  // idempotent on the ball
  for (std::size_t i = 0; i < FdoTlc::state_size; ++i) EXPECT_NEAR(s[i], inside[i], 1e-17);
}

// The observer (paper eq. 38/40) with theta = 0 and xi = X: chi = 0, so xi' = f(X) + g1 delta
// and theta' = beta Xi vartheta.
TEST(FdoTlc, ObserverRatesAtZeroObservationError) {
  const FdoTlc fdo{FdoTlcParams{}};
  const Measurement m{120.0, -0.2, 0.04};
  FdoTlc::State s = fdo.initial_state(m);
  EXPECT_NEAR(s[2], fdo.law().redefinition().output(m.cross_track, m.heading), 1e-15);
  EXPECT_EQ(s[3], m.yaw_rate);
  for (std::size_t i = 0; i < FdoTlc::rules; ++i) EXPECT_EQ(s[kTheta + i], 0.0);
  s[1] = 0.01;  // move the SOLD so that e != 0 and Xi != 0
  const auto e = fdo.evaluate(m, s);
  EXPECT_EQ(e.output.disturbance_estimate, 0.0);
  const double delta = 0.03;
  const auto d = fdo.derivative(m, s, e, delta);
  EXPECT_NEAR(d[2], m.yaw_rate + fdo.law().redefinition().drift_at_heading(m.heading, m.cross_track).h, 1e-15);
  EXPECT_NEAR(d[3], fdo.law().yaw_drift(m.yaw_rate) + fdo.law().rudder_effectiveness() * delta, 1e-15);
  const auto& P = fdo.lyapunov_matrix();
  EXPECT_NEAR(e.lyapunov_error, P[1][0] * e.terms.error_we + P[1][1] * e.terms.error_rate, 1e-16);
  // U = Ū + Ũ - g0 (eta_hat + nu), nu = Xi / beta.
  EXPECT_NEAR(e.output.rudder,
              e.terms.nominal_control + e.terms.stabilising_control - e.lyapunov_error / 1000.0 / fdo.law().rudder_effectiveness(),
              1e-15);
  for (std::size_t i = 0; i < FdoTlc::rules; ++i) EXPECT_NEAR(d[kTheta + i], 1000.0 * e.lyapunov_error * e.basis(i), 1e-15);
}

struct FdoBadRow {
  const char* key;
  void (*spoil)(FdoTlcParams&);
};

TEST(FdoParamsValidation, RejectsBadValuesNamingTheField) {
  const std::vector<FdoBadRow> rows = {
      {"controller.fdo.epsilon", [](FdoTlcParams& p) { p.fdo.epsilon = 0.0; }},
      {"controller.fdo.beta", [](FdoTlcParams& p) { p.fdo.beta = -1.0; }},
      {"controller.fdo.theta_bound", [](FdoTlcParams& p) { p.fdo.theta_bound = 0.0; }},
      {"controller.fdo.theta_bound", [](FdoTlcParams& p) { p.fdo.theta_bound = std::numeric_limits<double>::infinity(); }},
      {"controller.fdo.lyapunov_weight", [](FdoTlcParams& p) { p.fdo.lyapunov_weight = std::nan(""); }},
      {"controller.fdo.membership_width", [](FdoTlcParams& p) { p.fdo.fuzzy.membership_width = 0.0; }},
      {"controller.omega_n", [](FdoTlcParams& p) { p.tlc.omega_n = 0.0; }},
  };
  for (const FdoBadRow& row : rows) {
    FdoTlcParams p;
    row.spoil(p);
    SCOPED_TRACE(row.key);
    trackline::test::expect_rejected([&] { p.validate("controller"); }, row.key, false);
    EXPECT_THROW(FdoTlc{p}, trackline::ParameterError);
  }
}

}  // namespace test_fdo_tlc
