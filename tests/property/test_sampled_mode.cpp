// The sampled (real-time) mode of every controller, `update(m, dt)` with the plant
// integrated by the test under a zero-order-hold rudder, against the continuous-time closed
// loop that trackline::simulate integrates.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/line_plant.hpp"
#include "support/sampled_loop.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_sampled_mode {

using trackline::ControllerType;

template <class C>
trackline::test::SampledRun sampled(const trackline::Scenario& sc, double dt) {
  trackline::Sampled<C> c(trackline::make_controller_of<C>(sc.controller));
  return trackline::test::run_sampled(c, trackline::test::line_plant(sc), sc.initial, dt, std::llround(sc.simulation.duration / dt));
}

// Case 1 at dt = 0.01 s: the sampled loop converges (|y(520)| ~ 1 mm, w_e at round-off) and
// its ITAE is within 1e-5 relative of the continuous one (measured -2.7e-6 for TLC and
// NDO-TLC, -2.8e-6 for FDO-TLC). update() integrates the controller over the past interval
// against interpolated measurements, which is second order; what remains is the plant seeing a
// piecewise-constant rudder (the hold), first order in dt: halving dt must halve the
// difference (ratio 1.8..2.2; measured 1.94).
template <class C>
void expect_case1_matches(ControllerType type) {
  const trackline::Scenario sc = trackline::paper::case_scenario(1, type);
  const double continuous = trackline::simulate(sc).metrics.itae_we;
  const auto coarse = sampled<C>(sc, 0.01);
  const auto fine = sampled<C>(sc, 0.005);
  ASSERT_TRUE(coarse.finite);
  const double rel = (coarse.itae_we - continuous) / continuous;
  const double ratio = (coarse.itae_we - continuous) / (fine.itae_we - continuous);
  std::printf("%s case 1: sampled ITAE %.10f vs continuous %.10f (relative %.2e); dt halving ratio %.3f\n",
              std::string(trackline::display_name(type)).c_str(), coarse.itae_we, continuous, rel, ratio);
  EXPECT_LT(std::abs(coarse.final_state.y), 0.01);
  EXPECT_LT(coarse.final_abs_we, 1e-9);
  EXPECT_LT(std::abs(rel), 1e-5);
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.2);
}

TEST(SampledMode, TlcCaseOneMatchesContinuous) { expect_case1_matches<trackline::Tlc>(ControllerType::tlc); }
TEST(SampledMode, NdoTlcCaseOneMatchesContinuous) { expect_case1_matches<trackline::NdoTlc>(ControllerType::ndo_tlc); }
TEST(SampledMode, FdoTlcCaseOneMatchesContinuous) { expect_case1_matches<trackline::FdoTlc>(ControllerType::fdo_tlc); }

// Under the case-3 disturbance the hold delays the compensation of eta by about dt/2, which
// FDO-TLC's small residual error feels most: its sampled ITAE is a few per cent above the
// continuous one at dt = 0.01 s (measured +4.9 %, as docs/reproduction.md section 5 states),
// and the difference is first order in dt, so the sampled mode tends to the continuous design.
TEST(SampledMode, FdoTlcCaseThreeTendsToContinuousAtFirstOrder) {
  const trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  const double continuous = trackline::simulate(sc).metrics.itae_we;
  const auto coarse = sampled<trackline::FdoTlc>(sc, 0.01);
  const auto fine = sampled<trackline::FdoTlc>(sc, 0.005);
  const double rel = (coarse.itae_we - continuous) / continuous;
  const double ratio = (coarse.itae_we - continuous) / (fine.itae_we - continuous);
  std::printf("FDO-TLC case 3: sampled ITAE %.6f vs continuous %.6f (relative %+.3f %%); dt halving ratio %.3f\n",
              coarse.itae_we, continuous, 100.0 * rel, ratio);
  EXPECT_LT(std::abs(coarse.final_state.y), 1.0);
  EXPECT_LT(std::abs(rel), 0.1);
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.2);
}

// The observers work in sampled mode too: with a constant eta = 0.1 the NDO and FDO estimates
// settle on it (at the end of the run r is constant to 1e-7 rad/s, so interpolating the
// measurement costs nothing; the bound is the continuous tests' 1e-6 relative).
template <class C>
void expect_sampled_estimate_converges(ControllerType type) {
  trackline::Scenario sc = trackline::paper::case_scenario(1, type);
  sc.disturbance.constant = 0.1;
  trackline::Sampled<C> c(trackline::make_controller_of<C>(sc.controller));
  double last = 0.0;
  const auto run = trackline::test::run_sampled(c, trackline::test::line_plant(sc), sc.initial, 0.01, 52000,
                                                [&](std::int64_t, const trackline::Measurement&,
                                                    const trackline::ControlOutput& o, const auto&) { last = o.disturbance_estimate; });
  ASSERT_TRUE(run.finite);
  std::printf("%s sampled, eta = 0.1: eta_hat(520) - eta = %.3g\n", std::string(trackline::display_name(type)).c_str(), last - 0.1);
  EXPECT_NEAR(last, 0.1, 1e-7);
  EXPECT_LT(std::abs(run.final_state.y), 1.0);
}

TEST(SampledMode, NdoEstimateConverges) { expect_sampled_estimate_converges<trackline::NdoTlc>(ControllerType::ndo_tlc); }
TEST(SampledMode, FdoEstimateConverges) { expect_sampled_estimate_converges<trackline::FdoTlc>(ControllerType::fdo_tlc); }

// update() semantics (control/sampled.hpp): the first call after reset() latches the state
// on the measurement and returns the law evaluated there; every later call first advances the
// state by one RK4 step of dt and then evaluates. TLC's state is the SOLD alone, which does
// not depend on the measurements, so after n calls it must equal n RK4 steps of M9.
TEST(SampledMode, TlcAdvancesTheSoldOneStepPerUpdate) {
  const trackline::TlcParams p;
  trackline::Sampled<trackline::Tlc> tlc(p);
  const trackline::Sold sold(p.sold);
  const trackline::Measurement m0{300.0, 0.0, 0.0};
  const trackline::ControlOutput first = tlc.update(m0, 0.01);
  const auto expected_first = tlc.law().evaluate(m0, tlc.law().law().initial_sold(m0)).output;
  EXPECT_EQ(first.rudder, expected_first.rudder);
  EXPECT_EQ(first.nominal_we, first.output_we);
  std::array<double, 2> s = tlc.law().law().initial_sold(m0);
  for (int n = 1; n <= 500; ++n) {
    const double dt = n % 2 == 0 ? 0.01 : 0.02;  // uneven sampling is allowed
    (void)tlc.update(trackline::Measurement{300.0 - n, 0.001 * n, 0.0}, dt);
    s = trackline::rk4_step([&](double, const std::array<double, 2>& x) {
      return std::array<double, 2>{x[1], sold.acceleration(x[0], x[1], p.command_we)};
    }, s, dt);
  }
  EXPECT_NEAR(tlc.state()[0], s[0], 1e-15);
  EXPECT_NEAR(tlc.state()[1], s[1], 1e-15);
}

}  // namespace test_sampled_mode
