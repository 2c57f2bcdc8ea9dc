// LOS-PID and ILOS-PID (control/los.hpp, control/los_pid.hpp, model.md M32-M37): the LOS
// angle against hand values, the PID gains and the closed-loop poles on the linear Nomoto
// model, the reference model's step response, the anti-windup rule, the switch rule, and a
// closed loop against a constant disturbance on the paper's line.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "support/line_plant.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/control/los_pid.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

namespace test_los_pid {

using namespace trackline;
constexpr double pi = std::numbers::pi;

TEST(LosGuidance, HandValues) {
  EXPECT_EQ(los_heading(0.0, 200.0), 0.0);
  EXPECT_NEAR(los_heading(200.0, 200.0), -pi / 4.0, 1e-15);       // 45 deg back to port
  EXPECT_NEAR(los_heading(-200.0 * std::sqrt(3.0), 200.0), pi / 3.0, 1e-15);  // port side: to starboard
  EXPECT_NEAR(los_heading(100.0, 200.0), -0.46364760900080612, 1e-15);       // atan(1/2)
  // The paper's w_e = 0 geometry: with Delta = 1/k, psi_ref + atan(k y) = 0.
  EXPECT_NEAR(los_heading(300.0, 1.0 / 0.005) + std::atan(0.005 * 300.0), 0.0, 1e-15);
}

TEST(LosGuidance, IlosHandValues) {
  const LosParams p{200.0, 1.25};
  EXPECT_NEAR(ilos_heading(100.0, 40.0, p), -std::atan(150.0 / 200.0), 1e-15);  // -0.6435
  EXPECT_NEAR(ilos_heading(100.0, 40.0, p), -0.64350110879328437, 1e-15);
  EXPECT_NEAR(ilos_integral_rate(100.0, 40.0, p), 200.0 * 100.0 / (200.0 * 200.0 + 150.0 * 150.0), 1e-15);  // 0.32
  EXPECT_EQ(ilos_integral_rate(0.0, 40.0, p), 0.0);
  EXPECT_EQ(ilos_heading(0.0, 0.0, p), 0.0);
}

/// The paper's design model and TLC gains: K = 0.707 1/s, T = 0.332 s, omega_n = 3, zeta = 0.7.
LosPidParams paper_params() {
  LosPidParams p;
  p.tlc.model = NomotoParams{};
  return p;
}

TEST(HeadingPid, GainsAreThePolePlacementFormulas) {
  const LosPidParams p = paper_params();
  const double K = p.tlc.model.K, T = p.tlc.model.T, w = p.tlc.omega_n, z = p.tlc.zeta;
  const PidGains g = p.gains();
  EXPECT_DOUBLE_EQ(g.proportional, T / K * w * w);
  EXPECT_DOUBLE_EQ(g.derivative_time, T / (K * g.proportional) * (2.0 * z * w - 1.0 / T));
  EXPECT_DOUBLE_EQ(g.integral_time, 10.0 / w);  // 0 in the file: the rule T_i = 10/omega_n
  EXPECT_NEAR(g.proportional, 4.226308345120227, 1e-12);
  EXPECT_NEAR(g.derivative_time, 0.13199464524765725, 1e-12);
  LosPidParams q = p;
  q.pid.integral_time = 7.0;
  EXPECT_EQ(q.gains().integral_time, 7.0);
}

/// The closed loop of the linear Nomoto model T r' + r = K delta with the controller's own
/// PID command (psi_d = r_d = a_d = 0), state (psi, r, z): its matrix, from the command's
/// response to unit states.
Eigen::Matrix3d linear_loop(const HeadingPid& pid, double K, double T) {
  const auto delta = [&](double psi, double r, double z) { return pid.command(psi, r, 0.0, 0.0, z); };
  const double d_psi = delta(1.0, 0.0, 0.0), d_r = delta(0.0, 1.0, 0.0), d_z = delta(0.0, 0.0, 1.0);
  Eigen::Matrix3d A;
  A << 0.0, 1.0, 0.0,                                       // psi' = r
      K / T * d_psi, (-1.0 + K * d_r) / T, K / T * d_z,     // r' = (-r + K delta)/T
      1.0, 0.0, 0.0;                                        // z' = psi
  return A;
}

TEST(HeadingPid, ClosedLoopPolesOnTheLinearNomotoModel) {
  for (const double K : {0.707, -0.4}) {  // a rudder acting the other way too
    LosPidParams p = paper_params();
    p.tlc.model.K = K;
    const double T = p.tlc.model.T, w = p.tlc.omega_n, z = p.tlc.zeta;
    const PidGains g = p.gains();
    const Eigen::Matrix3d A = linear_loop(HeadingPid(g), K, T);
    // The characteristic polynomial s^3 + c2 s^2 + c1 s + c0 of A ...
    const double c2 = -A.trace();
    const double c1 = 0.5 * (A.trace() * A.trace() - (A * A).trace());
    const double c0 = -A.determinant();
    // ... is s^3 + 2 zeta omega_n s^2 + omega_n^2 s + omega_n^2/T_i (M35).
    EXPECT_NEAR(c2, 2.0 * z * w, 1e-12);
    EXPECT_NEAR(c1, w * w, 1e-12);
    EXPECT_NEAR(c0, w * w / g.integral_time, 1e-12);
    // Without the integral (T_i -> inf) the poles are exactly the PD pair at omega_n, zeta.
    LosPidParams pd = p;
    pd.pid.integral_time = 1e300;
    const Eigen::Vector3cd poles = linear_loop(HeadingPid(pd.gains()), K, T).eigenvalues();
    std::vector<std::complex<double>> pair;
    for (const auto& l : poles)
      if (std::abs(l) > 1e-6) pair.push_back(l);
    ASSERT_EQ(pair.size(), 2u);
    for (const auto& l : pair) {
      EXPECT_NEAR(std::abs(l), w, 1e-12);
      EXPECT_NEAR(-l.real() / std::abs(l), z, 1e-12);
    }
    // With the integral: all three in the left half-plane, and the step bound's PID modes.
    for (const auto& l : A.eigenvalues()) EXPECT_LT(l.real(), 0.0);
  }
}

TEST(ReferenceModel, StepSettlesOnTheReferenceWithoutOvershoot) {
  for (const double zeta : {1.0, 1.5, 3.0}) {
    ReferenceParams rp;
    rp.zeta = zeta;
    const ReferenceModel model(rp);
    std::array<double, 3> x{0.0, 0.0, 0.0};  // psi_d(0) = 0, r_d = a_d = 0
    const double target = 0.5, h = 0.01;
    double peak = 0.0, previous = 0.0;
    bool monotone = true;
    // 30 time constants of the slowest pole omega_d (zeta_d - sqrt(zeta_d^2 - 1)).
    const double slowest = rp.omega * (zeta - std::sqrt(zeta * zeta - 1.0));
    const int steps = static_cast<int>(30.0 / slowest / h);
    for (int n = 0; n < steps; ++n) {
      x = rk4_step(
          [&](double, const std::array<double, 3>& s) {
            return std::array<double, 3>{s[1], s[2], model.jerk(target, s[0], s[1], s[2])};
          },
          x, h);
      peak = std::max(peak, x[0]);
      monotone = monotone && x[0] >= previous - 1e-15;
      previous = x[0];
    }
    EXPECT_LE(peak, target * (1.0 + 1e-12)) << "zeta_d = " << zeta;
    EXPECT_TRUE(monotone) << "zeta_d = " << zeta;
    EXPECT_NEAR(x[0], target, 1e-6) << "zeta_d = " << zeta;
    EXPECT_NEAR(x[1], 0.0, 1e-6);
  }
  // Below zeta_d = 1 it does overshoot (the assertion above is not vacuous).
  ReferenceParams under;
  under.zeta = 0.3;
  const ReferenceModel model(under);
  std::array<double, 3> x{0.0, 0.0, 0.0};
  double peak = 0.0;
  for (int n = 0; n < 12000; ++n) {
    x = rk4_step(
        [&](double, const std::array<double, 3>& s) {
          return std::array<double, 3>{s[1], s[2], model.jerk(0.5, s[0], s[1], s[2])};
        },
        x, 0.01);
    peak = std::max(peak, x[0]);
  }
  EXPECT_GT(peak, 0.5 * 1.01);
}

TEST(ReferenceModel, RateBoundClipsAtStepBoundaries) {
  ReferenceParams rp;
  rp.max_rate = 0.1;
  const ReferenceModel model(rp);
  double psi = 0.2, r = 0.3, a = 0.05;
  model.constrain(psi, r, a);
  EXPECT_EQ(r, 0.1);
  EXPECT_EQ(a, 0.0);  // it pointed further out
  r = -0.3, a = 0.05;
  model.constrain(psi, r, a);
  EXPECT_EQ(r, -0.1);
  EXPECT_EQ(a, 0.05);  // back towards the bound: kept
  psi = 3.5;
  model.constrain(psi, r, a);
  EXPECT_NEAR(psi, 3.5 - 2.0 * pi, 1e-15);
  const ReferenceModel unbounded(ReferenceParams{});
  r = 30.0, a = 1.0;
  unbounded.constrain(psi, r, a);
  EXPECT_EQ(r, 30.0);
  EXPECT_EQ(a, 1.0);
}

TEST(HeadingPid, IntegralFrozenWhileSaturatedAndPushingOutward) {
  const HeadingPid pid(paper_params().gains());  // K_p > 0: delta grows as -e integrates
  // Commanded 1.0 rad, applied 0.6 (clipped at the limit).
  EXPECT_EQ(pid.integral_rate(-0.2, 1.0, 0.6), 0.0);   // e < 0 drives delta further up: frozen
  EXPECT_EQ(pid.integral_rate(0.2, 1.0, 0.6), 0.2);    // back towards the limit: integrates
  EXPECT_EQ(pid.integral_rate(0.2, -1.0, -0.6), 0.0);  // the same at the negative limit
  EXPECT_EQ(pid.integral_rate(-0.2, -1.0, -0.6), -0.2);
  EXPECT_EQ(pid.integral_rate(-0.2, 0.5, 0.5), -0.2);  // not clipped: integrates
  // A reversed rudder (K < 0, K_p < 0) reverses which sign pushes outward.
  LosPidParams reversed = paper_params();
  reversed.tlc.model.K = -0.707;
  const HeadingPid neg(reversed.gains());
  EXPECT_EQ(neg.integral_rate(0.2, 1.0, 0.6), 0.0);
  EXPECT_EQ(neg.integral_rate(-0.2, 1.0, 0.6), -0.2);

  // Through the controller: the derivative's z' with the rudder applied.
  ControllerParams cp;
  const LosPid c = make_controller_of<LosPid>(cp);
  const Measurement m{50.0, 0.0, 0.0, 0.0};
  LosPid::State s = c.initial_state(m);
  s[LosPid::psi_d] = 0.3;  // e = psi_e - psi_d = -0.3: the command is large and positive
  const auto e = c.evaluate(m, s);
  ASSERT_GT(e.output.rudder, 0.5);
  EXPECT_EQ(c.derivative(m, s, e, e.output.rudder)[LosPid::pid_integral], -0.3);
  EXPECT_EQ(c.derivative(m, s, e, 0.5)[LosPid::pid_integral], 0.0);
}

TEST(LosPidSwitch, PsiDKeepsItsAbsoluteHeading) {
  ControllerParams cp;
  const IlosPid c = make_controller_of<IlosPid>(cp);
  IlosPid::State s{0.3, 0.01, -0.002, 0.4, 12.0};
  // The vessel heads psi = pi_h + psi_e; the new leg turns by +0.5 rad, so psi_e drops by 0.5.
  const Measurement before{10.0, 0.2, 0.05, 0.0}, after{-30.0, 0.2 - 0.5, 0.05, 0.0};
  const double absolute_before = s[0] - before.heading;  // psi_d - psi_e: a difference of absolute headings
  c.on_path_switch(s, before, after);
  EXPECT_NEAR(s[0] - after.heading, absolute_before, 1e-15);
  EXPECT_NEAR(s[0], -0.2, 1e-15);
  EXPECT_EQ(s[1], 0.01);
  EXPECT_EQ(s[2], -0.002);
  EXPECT_EQ(s[3], 0.4);
  EXPECT_EQ(s[4], 12.0);
  // Across the +-pi seam: psi_e from 3.0 to -3.0 is a jump of 2 pi - 6 = 0.283 rad.
  IlosPid::State w{3.1, 0.0, 0.0, 0.0, 0.0};
  c.on_path_switch(w, Measurement{0.0, 3.0, 0.0, 0.0}, Measurement{0.0, -3.0, 0.0, 0.0});
  EXPECT_NEAR(w[0], ssa(3.1 + 2.0 * pi - 6.0), 1e-15);
  EXPECT_NEAR(ssa(w[0] - (-3.0)), ssa(3.1 - 3.0), 1e-14);  // the heading error e is unchanged
}

TEST(LosPidValidation, RouthRuleOnTheIntegralTime) {
  ControllerParams cp;
  cp.pid.integral_time = 0.2;  // 1/(2 zeta omega_n) = 0.238 s
  EXPECT_THROW(cp.validate(), ParameterError);
  cp.pid.integral_time = 0.3;
  EXPECT_NO_THROW(cp.validate());
  cp.pid.integral_time = 0.0;
  cp.tlc.zeta = 0.04;  // 10/omega_n = 3.33 s < 1/(2 zeta omega_n) = 4.17 s
  EXPECT_THROW(cp.validate(), ParameterError);
}

TEST(LosPidStepBound, PaperDefaults) {
  const ControllerParams cp;
  for (const StepBound& b : {LosPid::step_bound(params_for<LosPid>(cp)), IlosPid::step_bound(params_for<IlosPid>(cp))}) {
    // The PID pair near omega_n = 3 rad/s is the fastest mode: about 2.7/3 s.
    EXPECT_GT(b.max_step, 0.5);
    EXPECT_LT(b.max_step, 1.0);
    EXPECT_NE(std::string_view(b.mode).find("PID heading loop"), std::string_view::npos) << b.mode;
  }
}

/// |y(600 s)| of `type` on the paper's line, starting on it (y = psi = r = 0), against a
/// constant disturbance eta = c [rad/s^2].
template <class C>
RunResult constant_disturbance_run(double c) {
  Scenario s = paper::case_scenario(1, ControllerType::los_pid);
  s.initial = VesselState{0.0, 0.0, 0.0, 0.0};
  s.disturbance.constant = c;
  s.simulation.duration = 600.0;
  s.validate();
  return simulate(trackline::test::line_plant(s), make_controller_of<C>(s.resolved_controller()), s.initial, s.simulation);
}

TEST(LosPidClosedLoop, ConstantDisturbanceOnTheLine) {
  for (const double c : {0.2, -0.3}) {
    const RunResult ilos = constant_disturbance_run<IlosPid>(c);
    const RunResult los = constant_disturbance_run<LosPid>(c);
    std::printf("eta = %g: ILOS-PID |y(600)| = %.3g m (max |y| %.3g), LOS-PID |y(600)| = %.3g m\n", c,
                ilos.metrics.final_abs_y, ilos.metrics.tail_max_abs_y, los.metrics.final_abs_y);
    EXPECT_LT(ilos.metrics.final_abs_y, 0.1);
    EXPECT_EQ(ilos.status, RunStatus::converged);
    // A yaw-moment disturbance is removed by the PID's own integral: the heading error goes
    // to zero, psi_e = psi_ref, and the LOS law alone then brings y to zero (no sideslip in
    // the Nomoto kinematics, M2). LOS-PID therefore ends on the line too.
    EXPECT_LT(los.metrics.final_abs_y, 0.1);
    EXPECT_EQ(los.status, RunStatus::converged);
  }
}

}  // namespace test_los_pid
