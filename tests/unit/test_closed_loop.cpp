// The linearised closed loop (sim/closed_loop.hpp) about the path: eigenvalues of the
// central-difference Jacobian of ClosedLoop<C>::evaluate, for each controller, against the
// poles the design places (docs/model.md after M15, docs/reproduction.md section 3).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <cstdio>
#include <limits>
#include <vector>

#include "support/line_plant.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/closed_loop.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/runner.hpp"

namespace test_closed_loop {

using trackline::ClosedLoop;
using trackline::ControllerType;
using Complex = std::complex<double>;

constexpr double kTs = 2.3885;  // SOLD time constant [s]
constexpr double kSpeed = 5.0;  // U_n [m/s]
constexpr double kGain = 0.005;  // k [1/m]

// Jacobian of the stacked derivative (plant + controller; the 3 metric integrals excluded:
// they are outputs, not feedback) by central differences of step 1e-6 about x = y = psi =
// r = 0, the controller latched there (SOLD at 0), eta = 0, t = 0.
template <class C>
Eigen::MatrixXd closed_loop_jacobian(const C& controller, const trackline::test::LinePlant& plant) {
  using Loop = ClosedLoop<trackline::Nomoto, trackline::StraightLine, C>;
  const Loop loop = trackline::detail::closed_loop_of(plant, plant.path, controller);  // as the runner builds it
  const typename Loop::State x0 = loop.initial(trackline::VesselState{}, trackline::EnvironmentSample{});
  constexpr std::size_t n = Loop::metric_offset;
  const double step = 1e-6;
  Eigen::MatrixXd J(n, n);
  constexpr double unlimited = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    typename Loop::State plus = x0, minus = x0, d_plus{}, d_minus{};
    plus[j] += step;
    minus[j] -= step;
    d_plus = loop.derivative(0.0, plus, plant.environment(0.0), 0.0, unlimited);
    d_minus = loop.derivative(0.0, minus, plant.environment(0.0), 0.0, unlimited);
    for (std::size_t i = 0; i < n; ++i)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (d_plus[i] - d_minus[i]) / (2.0 * step);
  }
  return J;
}

std::vector<Complex> eigenvalues(const Eigen::MatrixXd& J) {
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
  return {ev.data(), ev.data() + ev.size()};
}

// Removes from `computed` the eigenvalue nearest to `expected` and returns the distance.
double take_nearest(std::vector<Complex>& computed, Complex expected) {
  auto best = std::min_element(computed.begin(), computed.end(),
                               [&](Complex a, Complex b) { return std::abs(a - expected) < std::abs(b - expected); });
  const double distance = std::abs(*best - expected);
  computed.erase(best);
  return distance;
}

// The SOLD's double pole at -1/T_s is defective (one eigenvector), so a Jacobian error eps
// splits it by O(sqrt(eps)): up to ~1e-5 for the ~1e-10 of these differences (measured here
// ~5e-9, the SOLD rows being linear). The pair's sum and product (the SOLD's characteristic
// polynomial s^2 + 2 s/T_s + 1/T_s^2) are well conditioned: check those tightly and each
// root loosely.
void expect_sold_double_pole(std::vector<Complex>& computed) {
  const Complex pole(-1.0 / kTs, 0.0);
  std::sort(computed.begin(), computed.end(), [&](Complex a, Complex b) { return std::abs(a - pole) < std::abs(b - pole); });
  ASSERT_GE(computed.size(), 2u);
  const Complex a = computed[0], b = computed[1];
  std::printf("  SOLD pair: %.10f%+.3gj, %.10f%+.3gj\n", a.real(), a.imag(), b.real(), b.imag());
  EXPECT_LT(std::abs(a - pole), 1e-3);
  EXPECT_LT(std::abs(b - pole), 1e-3);
  EXPECT_LT(std::abs(a + b - 2.0 * pole), 1e-8) << "sum of the pair";
  EXPECT_LT(std::abs(a * b - pole * pole), 1e-8) << "product of the pair";
  computed.erase(computed.begin(), computed.begin() + 2);
}

void print_spectrum(const char* name, const std::vector<Complex>& ev) {
  std::printf("%s eigenvalues:", name);
  for (Complex e : ev)
    if (std::abs(e) > 1e-9) std::printf(" %.6f%+.6fj", e.real(), e.imag());
  std::printf(" (+ %td at 0)\n", std::count_if(ev.begin(), ev.end(), [](Complex e) { return std::abs(e) <= 1e-9; }));
}

// The designed error poles: s^2 + 2 zeta omega_n s + omega_n^2 with zeta = 0.7, omega_n = 3.
const Complex kErrorPole(-0.7 * 3.0, 3.0 * std::sqrt(1.0 - 0.49));

TEST(ClosedLoopEigenvalues, Tlc) {
  const trackline::Scenario sc = trackline::paper::case_scenario(1, ControllerType::tlc);
  const trackline::Tlc c(sc.controller.tlc);
  std::vector<Complex> ev = eigenvalues(closed_loop_jacobian(c, trackline::test::line_plant(sc)));
  print_spectrum("TLC", ev);
  ASSERT_EQ(ev.size(), 6u);
  EXPECT_LT(take_nearest(ev, kErrorPole), 1e-7);
  EXPECT_LT(take_nearest(ev, std::conj(kErrorPole)), 1e-7);
  EXPECT_LT(take_nearest(ev, -kGain * kSpeed), 1e-7);  // path convergence, Theorem 3.1
  EXPECT_LT(take_nearest(ev, 0.0), 1e-7);              // x: not fed back
  expect_sold_double_pole(ev);
  EXPECT_TRUE(ev.empty());
}

TEST(ClosedLoopEigenvalues, NdoTlcAddsTheObserverPole) {
  const trackline::Scenario sc = trackline::paper::case_scenario(1, ControllerType::ndo_tlc);
  const trackline::NdoTlc c(trackline::NdoTlcParams{sc.controller.tlc, sc.controller.ndo});
  std::vector<Complex> ev = eigenvalues(closed_loop_jacobian(c, trackline::test::line_plant(sc)));
  print_spectrum("NDO-TLC", ev);
  ASSERT_EQ(ev.size(), 7u);
  EXPECT_LT(take_nearest(ev, kErrorPole), 1e-7);
  EXPECT_LT(take_nearest(ev, std::conj(kErrorPole)), 1e-7);
  EXPECT_LT(take_nearest(ev, -kGain * kSpeed), 1e-7);
  EXPECT_LT(take_nearest(ev, 0.0), 1e-7);
  EXPECT_LT(take_nearest(ev, -1.0), 1e-7);  // -l(0) = -c (1 + 0^2)
  expect_sold_double_pole(ev);
  EXPECT_TRUE(ev.empty());
}

// FDO-TLC about theta = 0. theta' = beta (chi2 + Xi) vartheta is rank one at the equilibrium,
// so 48 directions of theta are pure integrators (eigenvalue 0); chi1 = w_e - xi1 decays at
// -epsilon and feeds nothing. What remains couples e = (e1, e2), chi2 = r - xi2 and
// eta_hat = theta^T vartheta0, and is written out here from docs/model.md M12-M19,
// independently of the library:
//   e1'      = a11 e1 + e2                                  a11 = k U, a2 = -1/T, b = K/T
//   e2'      = a2 e2 + b Ũ(e) - eta_hat - Xi/beta            Ũ the TLC stabiliser
//   chi2'    = -epsilon chi2 - eta_hat                       (eta = 0)
//   eta_hat' = beta |vartheta0|^2 (chi2 + Xi),               Xi = p21 e1 + p22 e2
TEST(ClosedLoopEigenvalues, FdoTlcMatchesTheReducedLinearModel) {
  const trackline::Scenario sc = trackline::paper::case_scenario(1, ControllerType::fdo_tlc);
  const trackline::FdoTlc c(trackline::FdoTlcParams{sc.controller.tlc, sc.controller.fdo});
  std::vector<Complex> ev = eigenvalues(closed_loop_jacobian(c, trackline::test::line_plant(sc)));
  print_spectrum("FDO-TLC", ev);
  ASSERT_EQ(ev.size(), 57u);

  const trackline::NomotoParams& v = sc.controller.tlc.model;
  const double a11 = kGain * kSpeed, a2 = -1.0 / v.T, b = v.K / v.T;
  const double tau1 = 9.0, tau2 = 4.2;
  const double k1 = (-(tau1 - a11 * a2) - (tau2 + a11 + a2) * a11) / b;  // dŨ/de1
  const double k2 = -(tau2 + a11 + a2) / b;                               // dŨ/de2
  const double p21 = 1.0 / 18.0, p22 = (1.0 + 2.0 / 18.0) / 8.4;          // P for Q = I (test_lyapunov)
  const double beta = sc.controller.fdo.beta, eps = sc.controller.fdo.epsilon;
  double basis2 = 0.0;
  for (double e : trackline::FuzzyBasis(sc.controller.fdo.fuzzy)(0.0, 0.0)) basis2 += e * e;
  Eigen::Matrix4d A;
  A << a11, 1.0, 0.0, 0.0,
      b * k1 - p21 / beta, a2 + b * k2 - p22 / beta, 0.0, -1.0,
      0.0, 0.0, -eps, -1.0,
      beta * basis2 * p21, beta * basis2 * p22, beta * basis2, 0.0;
  const Eigen::Vector4cd block = A.eigenvalues();
  for (Eigen::Index i = 0; i < 4; ++i) {
    std::printf("  reduced block: %.6f%+.6fj\n", block(i).real(), block(i).imag());
    EXPECT_LT(take_nearest(ev, block(i)), 1e-6) << block(i);
    EXPECT_LT(block(i).real(), 0.0);
  }
  EXPECT_LT(take_nearest(ev, -eps), 1e-7);
  EXPECT_LT(take_nearest(ev, -kGain * kSpeed), 1e-7);
  expect_sold_double_pole(ev);
  ASSERT_EQ(ev.size(), 49u);  // x and 48 directions of theta
  for (Complex e : ev) EXPECT_LT(std::abs(e), 1e-8);
}

}  // namespace test_closed_loop
