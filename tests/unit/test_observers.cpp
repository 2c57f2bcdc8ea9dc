// The disturbance observers of NDO-TLC (control/ndo_tlc.hpp) and FDO-TLC
// (control/fdo_tlc.hpp) in the closed loop: the estimate converges to a constant disturbance
// and stays near zero without one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_observers {

using trackline::ControllerType;

struct EstimateTrace {
  std::vector<double> time, estimate;
  trackline::RunResult result;
};

EstimateTrace run(const trackline::Scenario& sc) {
  EstimateTrace tr;
  tr.result = trackline::simulate(
      sc,
      [&](const trackline::Sample& s) {
        tr.time.push_back(s.time);
        tr.estimate.push_back(s.control.disturbance_estimate);
      },
      1);
  return tr;
}

double max_abs_error_after(const EstimateTrace& tr, double t0, double target) {
  double worst = 0.0;
  for (std::size_t i = 0; i < tr.time.size(); ++i)
    if (tr.time[i] >= t0) worst = std::max(worst, std::abs(tr.estimate[i] - target));
  return worst;
}

trackline::Scenario constant_disturbance(ControllerType c, double eta) {
  trackline::Scenario sc = trackline::paper::case_scenario(1, c);
  sc.disturbance.constant = eta;
  return sc;
}

// NDO: with the design model equal to the vessel and the applied rudder fed back, the
// estimation error obeys eta_tilde' = -l(r) eta_tilde exactly (l = 1 + r^2 >= 1), so
// |eta_tilde(t)| <= 0.1 e^-t: at 100 s far below round-off. 1e-9 leaves room for RK4 and
// rounding only.
TEST(NdoObserver, ConvergesToAConstantDisturbance) {
  const EstimateTrace tr = run(constant_disturbance(ControllerType::ndo_tlc, 0.1));
  const double err = max_abs_error_after(tr, 100.0, 0.1);
  std::printf("NDO, eta = 0.1: max |eta_hat - eta| after 100 s = %.3g\n", err);
  EXPECT_LT(err, 1e-9);
  EXPECT_EQ(tr.result.status, trackline::RunStatus::converged);
  // And the error bound e^-t holds along the way (at 5 s: 0.1 e^-5 = 6.7e-4).
  EXPECT_LT(max_abs_error_after(tr, 5.0, 0.1), 0.1 * std::exp(-5.0) * (1.0 + 1e-6));
}

// FDO: the estimate theta^T vartheta must settle on the disturbance. Its own loop is fast
// (slowest reduced mode Re = -0.98 1/s, test_closed_loop.cpp), but the basis vartheta(w_e, r)
// keeps moving while the vessel turns onto the line, and the fitted theta is not flat, so
// after the first ~40 s the residual error follows the yaw rate and decays with the path
// pole -k U = -0.025 1/s (measured: 1.4e-9 at 80 s, 3.6e-10 at 160 s for eta = 0.1).
// Tolerance: 1e-6 |eta| after 100 s (measured max 1.3e-9 for 0.1, 2.1e-8 for -0.25), and
// convergence rather than a bias: from 100 s to 400 s the error must shrink at least as
// e^{-k U 300 s} = 5.5e-4 would, with a factor 4 of slack.
void expect_fdo_converges(double eta) {
  const EstimateTrace tr = run(constant_disturbance(ControllerType::fdo_tlc, eta));
  const double err100 = max_abs_error_after(tr, 100.0, eta);
  const double err400 = max_abs_error_after(tr, 400.0, eta);
  std::printf("FDO, eta = %g: max |eta_hat - eta| after 100 s = %.3g, after 400 s = %.3g\n", eta, err100, err400);
  EXPECT_LT(err100, 1e-6 * std::abs(eta));
  EXPECT_LT(err400, 4.0 * std::exp(-0.025 * 300.0) * err100);
  EXPECT_EQ(tr.result.status, trackline::RunStatus::converged);
}

TEST(FdoObserver, ConvergesToAConstantDisturbance) { expect_fdo_converges(0.1); }
TEST(FdoObserver, ConvergesToANegativeConstantDisturbance) { expect_fdo_converges(-0.25); }

// Without a disturbance (paper case 1) and with e(0) = 0, chi(0) = 0, eta_hat(0) = 0 the
// observers have nothing to learn: the estimate stays at round-off.
TEST(Observers, StayAtZeroWithoutDisturbance) {
  for (ControllerType c : {ControllerType::ndo_tlc, ControllerType::fdo_tlc}) {
    const EstimateTrace tr = run(trackline::paper::case_scenario(1, c));
    const double worst = max_abs_error_after(tr, 0.0, 0.0);
    std::printf("%s case 1: max |eta_hat| = %.3g\n", std::string(trackline::display_name(c)).c_str(), worst);
    EXPECT_LT(worst, 1e-9) << trackline::display_name(c);
  }
}

// From a yaw rate that the nominal did not expect (e2(0) != 0), FDO's adaptive law moves
// theta during the transient; without a disturbance the estimate must come back to zero.
TEST(Observers, ReturnToZeroAfterATransientWithoutDisturbance) {
  for (ControllerType c : {ControllerType::ndo_tlc, ControllerType::fdo_tlc}) {
    trackline::Scenario sc = trackline::paper::case_scenario(1, c);
    sc.initial.r = 0.1;
    sc.initial.psi = -0.5;
    const EstimateTrace tr = run(sc);
    std::printf("%s, r0 = 0.1: max |eta_hat| = %.3g, after 100 s %.3g\n", std::string(trackline::display_name(c)).c_str(),
                max_abs_error_after(tr, 0.0, 0.0), max_abs_error_after(tr, 100.0, 0.0));
    // Same residual mechanism as above (measured 3.1e-9 for FDO after 100 s).
    EXPECT_LT(max_abs_error_after(tr, 100.0, 0.0), 1e-7) << trackline::display_name(c);
    EXPECT_EQ(tr.result.status, trackline::RunStatus::converged);
  }
}

}  // namespace test_observers
