// Constant disturbance on the paper's line, starting on it (issue 9, requirement 8): the
// controllers with integral action or an estimate remove the offset; plain TLC settles at the
// cross-track offset its own steady-state equations give, derived here independently.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

using trackline::ControllerType;

trackline::Scenario constant_disturbance(ControllerType type, double eta) {
  trackline::Scenario s = trackline::paper::case_scenario(1, type);
  s.disturbance.constant = eta;
  s.disturbance.sine.clear();
  s.initial = {0.0, 0.0, 0.0, 0.0};
  s.simulation.duration = 600.0;
  s.simulation.step = 0.01;
  return s;
}

// TLC at rest off the line by y: the SOLD is at its command (s1 = s2 = 0), the vessel runs
// straight (psi = r = 0), so r' = 0 asks for delta = -eta / b. With a = atan(k y) and
// c = 1 / (1 + (k y)^2), model.md M7-M14 give: nominal heading -a, h = -k U c sin a,
// r̄ = -h, a11 = k U c cos a, Ū = (r̄ + alpha r̄^3) / K (r̄' = 0 at rest), a2 = -(1 + 3 alpha r̄^2) / T,
// e1 = a, e2 = -r̄, z2 = a11 e1 + e2, Ũ = (-(tau1 - a11 a2) e1 - (tau2 + a11 + a2) z2) / b.
// The offset is the y at which Ū + Ũ + eta / b = 0.
double tlc_balance(const trackline::Scenario& s, double y) {
  const auto& p = s.resolved_controller().tlc;
  const double K = p.model.K, T = p.model.T, alpha = p.model.alpha, U = p.model.speed, k = p.k;
  const double b = K / T;
  const double tau1 = p.omega_n * p.omega_n, tau2 = 2.0 * p.zeta * p.omega_n;
  const double a = std::atan(k * y), c = 1.0 / (1.0 + k * y * k * y);
  const double r_bar = k * U * c * std::sin(a);
  const double a11 = k * U * c * std::cos(a);
  const double a2 = -(1.0 + 3.0 * alpha * r_bar * r_bar) / T;
  const double nominal = (r_bar + alpha * r_bar * r_bar * r_bar) / K;
  const double z2 = a11 * a - r_bar;
  const double stabilising = (-(tau1 - a11 * a2) * a - (tau2 + a11 + a2) * z2) / b;
  return nominal + stabilising + s.disturbance.constant / b;
}

double tlc_offset(const trackline::Scenario& s) {
  // The balance is monotone in y near the line; bracket and bisect.
  double lo = -500.0, hi = 500.0;
  EXPECT_LT(tlc_balance(s, lo) * tlc_balance(s, hi), 0.0) << "no offset within 500 m";
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tlc_balance(s, lo) * tlc_balance(s, mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(ConstantDisturbance, TlcSettlesAtItsSteadyStateOffset) {
  for (double eta : {0.2, -0.3}) {
    const trackline::Scenario s = constant_disturbance(ControllerType::tlc, eta);
    std::vector<trackline::Sample> samples;
    (void)trackline::simulate(
        s, [&](const trackline::Sample& x) { samples.push_back(x); }, 0);
    const double predicted = tlc_offset(s);
    const double simulated = samples.back().measurement.cross_track;
    std::printf("eta = %g: TLC offset simulated %.9f m, predicted %.9f m\n", eta, simulated, predicted);
    EXPECT_GT(std::abs(predicted), 0.1) << "a real offset";
    EXPECT_NEAR(simulated, predicted, 1e-6 * std::abs(predicted) + 1e-9);
  }
}

TEST(ConstantDisturbance, EstimatesAndIntegralActionRemoveTheOffset) {
  for (ControllerType type : trackline::all_controller_types) {
    if (type == ControllerType::tlc) continue;
    for (double eta : {0.2, -0.3}) {
      const trackline::RunResult r = trackline::simulate(constant_disturbance(type, eta));
      SCOPED_TRACE(::testing::Message() << trackline::to_string(type) << ", eta = " << eta);
      EXPECT_LT(r.metrics.final_abs_y, 0.1);
    }
  }
}
