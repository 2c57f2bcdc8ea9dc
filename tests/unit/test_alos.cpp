// ALOS-PID (control/los.hpp, control/los_pid.hpp, model.md M71-M74) and MSS's LOS observer
// as the LOS family's second reference filter: the ALOS law and its crab-angle rate against
// hand values, the projection, the observer's step response against its transfer function
// and against MSS's discrete update (LOSobserver.m), the registry, and closed loops on the
// paper's line in a constant cross-current (ALOS removes the offset LOS-PID leaves).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/line_plant.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/control/los_pid.hpp"
#include "trackline/core/angle.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_alos {

using namespace trackline;
constexpr double pi = std::numbers::pi;

/// MSS's SIMotter values: Delta_h = 10 m, gamma_h = 0.001 (SIMotter.m:76-77).
LosParams mss_los() {
  LosParams p;
  p.lookahead = 10.0;
  p.adaptive_gain = 0.001;
  return p;
}

TEST(AlosGuidance, HandValues) {
  // psi_ref = -beta_hat - atan(y/Delta) (M71): y = 5 m, beta_hat = 0.1 rad, Delta = 10 m.
  EXPECT_NEAR(alos_heading(5.0, 0.1, 10.0), -0.1 - 0.46364760900080612, 1e-15);  // atan(1/2)
  EXPECT_EQ(alos_heading(0.0, 0.0, 10.0), 0.0);
  EXPECT_NEAR(alos_heading(0.0, 0.2, 10.0), -0.2, 1e-16);  // on the line: the crab angle alone
  EXPECT_NEAR(alos_heading(-10.0, -0.05, 10.0), 0.05 + pi / 4.0, 1e-15);
  // Without an estimate it is LOS (M32).
  EXPECT_EQ(alos_heading(37.0, 0.0, 200.0), los_heading(37.0, 200.0));
  // beta_hat' = gamma_h Delta y / sqrt(Delta^2 + y^2): 0.001 * 10 * 5 / sqrt(125).
  const LosParams p = mss_los();
  EXPECT_NEAR(alos_crab_rate(5.0, 0.1, p), 0.05 / 11.180339887498949, 1e-17);  // 0.0044721
  EXPECT_NEAR(alos_crab_rate(5.0, 0.1, p), 0.0044721359549995794, 1e-17);
  // Its sign is y's: starboard of the path (y > 0) the estimate grows, so psi_ref turns to port.
  EXPECT_GT(alos_crab_rate(3.0, 0.0, p), 0.0);
  EXPECT_LT(alos_crab_rate(-3.0, 0.0, p), 0.0);
  EXPECT_EQ(alos_crab_rate(0.0, 0.3, p), 0.0);
  // Far from the path the rate tends to gamma_h Delta.
  EXPECT_NEAR(alos_crab_rate(1e6, 0.0, p), 0.01, 1e-9);
}

TEST(AlosGuidance, ProjectionCutsTheOutwardRateAtTheBound) {
  LosParams p = mss_los();
  p.crab_angle_bound = 0.2;
  EXPECT_EQ(alos_crab_rate(5.0, 0.2, p), 0.0);                     // at the bound, outward: cut
  EXPECT_LT(alos_crab_rate(-5.0, 0.2, p), 0.0);                    // inward: kept
  EXPECT_EQ(alos_crab_rate(-5.0, -0.2, p), 0.0);                   // the negative bound
  EXPECT_GT(alos_crab_rate(5.0, -0.2, p), 0.0);
  EXPECT_EQ(alos_crab_rate(5.0, 0.25, p), 0.0);                    // past it (inside a step)
  EXPECT_EQ(alos_crab_rate(5.0, 0.199, p), alos_crab_rate(5.0, 0.0, p));  // inside: the law
  EXPECT_EQ(alos_project(0.25, p), 0.2);
  EXPECT_EQ(alos_project(-0.3, p), -0.2);
  EXPECT_EQ(alos_project(0.15, p), 0.15);

  // Through the controller: a vessel held 50 m to starboard drives beta_hat to the bound,
  // where it stays (RK4 on the controller's state, constrain at each step boundary).
  ControllerParams cp;
  cp.los = p;
  const AlosPid c = make_controller_of<AlosPid>(cp);
  const Measurement m{50.0, 0.0, 0.0, 0.0};
  AlosPid::State s = c.initial_state(m);
  const double h = 0.1;
  double largest = 0.0;
  for (int n = 0; n < 1000; ++n) {  // 100 s at up to gamma_h Delta = 0.01 rad/s: reaches 0.2 at ~22 s
    s = rk4_step([&](double, const AlosPid::State& x) { return c.derivative(m, x, c.evaluate(m, x), c.evaluate(m, x).output.rudder); },
                 s, h);
    c.constrain(s);
    largest = std::max(largest, std::abs(s[AlosPid::crab_estimate]));
  }
  EXPECT_LE(largest, 0.2);
  EXPECT_EQ(s[AlosPid::crab_estimate], 0.2);
  EXPECT_EQ(c.derivative(m, s, c.evaluate(m, s), 0.0)[AlosPid::crab_estimate], 0.0);
  // psi_ref = -beta_max - atan(y/Delta).
  EXPECT_NEAR(c.evaluate(m, s).reference, -0.2 - std::atan(5.0), 1e-15);
}

TEST(AlosPid, Registered) {
  EXPECT_EQ(AlosPid::name, "alos-pid");
  EXPECT_EQ(AlosPid::display_name, "ALOS-PID");
  const auto type = parse_controller_type("alos-pid");
  ASSERT_TRUE(type.has_value());
  EXPECT_EQ(*type, controller_type_of<AlosPid>);
  EXPECT_EQ(to_string(*type), "alos-pid");
  ControllerParams cp;
  cp.type = *type;
  EXPECT_TRUE(std::holds_alternative<AlosPid>(make_controller(cp)));
  // Its step bound: at the defaults the PID pair at omega_n = 3 rad/s, as for LOS-PID.
  EXPECT_EQ(controller_step_bound(cp).max_step, LosPid::step_bound(params_for<LosPid>(cp)).max_step);
  // The ALOS pair when the adaptive loop is made fast: s^2 + (U/Delta) s + U gamma_h.
  cp.los.adaptive_gain = 1e4;  // omega = sqrt(5e4) = 224 rad/s
  const StepBound fast = controller_step_bound(cp);
  EXPECT_NE(std::string_view(fast.mode).find("ALOS path modes"), std::string_view::npos) << fast.mode;
}

TEST(AlosPid, StateCarriesOverAPathSwitch) {
  // MSS's ALOSpsi.m keeps beta_hat when it switches waypoints (a persistent variable, M74).
  const AlosPid c = make_controller_of<AlosPid>(ControllerParams{});
  AlosPid::State s{0.3, 0.01, -0.002, 0.4, 0.12};
  c.on_path_switch(s, Measurement{10.0, 0.2, 0.05, 0.0}, Measurement{-30.0, 0.2 - 0.5, 0.05, 0.0});
  EXPECT_NEAR(s[AlosPid::psi_d], -0.2, 1e-15);  // psi_d keeps its absolute heading (M37)
  EXPECT_EQ(s[AlosPid::crab_estimate], 0.12);
  EXPECT_EQ(s[AlosPid::pid_integral], 0.4);
}

TEST(AlosPidValidation, Ranges) {
  ControllerParams cp;
  EXPECT_NO_THROW(cp.validate());
  cp.los.crab_angle_bound = pi / 2.0;
  EXPECT_THROW(cp.validate(), ParameterError);
  cp.los.crab_angle_bound = 0.0;
  EXPECT_THROW(cp.validate(), ParameterError);
  cp.los.crab_angle_bound = 0.5;
  cp.los.adaptive_gain = -1e-3;
  EXPECT_THROW(cp.validate(), ParameterError);
  cp.los.adaptive_gain = 1e300;
  cp.los.lookahead = 1e10;  // gamma_h Delta not finite
  EXPECT_THROW(cp.validate(), ParameterError);
}

// ---- the LOS observer (M73) -----------------------------------------------------------------

ReferenceParams observer(double gain = 0.3) {
  ReferenceParams p;
  p.type = ReferenceFilter::los_observer;
  p.observer_gain = gain;
  return p;
}

/// psi_d(t) of the observer for a unit step of psi_ref at t = 0 from rest: the inverse
/// transform of w_n^2 (T_f s + 1) / (s (s + w_n)^2), w_n = K_f + sqrt(K_f).
double observer_step(double t, double gain) {
  const double w = gain + std::sqrt(gain), tf = los_observer_time_constant(gain);
  return 1.0 - std::exp(-w * t) * (1.0 + w * t - w * w * tf * t);
}

/// One step of MSS's LOSobserver.m (revision 736a3d1): the Euler update of psi_d and the exact
/// discretisation of the differentiator state xi = psi_d - r_d.
std::array<double, 2> mss_observer_update(std::array<double, 2> x, double command, double h, double gain) {
  const double tf = 1.0 / (gain + 2.0 * std::sqrt(gain) + 1.0);
  const double angle = x[0], xi = x[0] - x[1];
  const double next_angle = angle + h * (x[1] + gain * ssa(command - angle));
  const double phi = std::exp(-h / tf);
  const double next_xi = phi * xi + (1.0 - phi) * angle;
  return {next_angle, next_angle - next_xi};
}

TEST(LosObserver, TimeConstantAndPoles) {
  // MSS's SIMotter K_f = 0.3: T_f = 0.41745894895850560 s, w_n = 0.84772 rad/s (otter-ref README).
  EXPECT_NEAR(los_observer_time_constant(0.3), 0.41745894895850560, 1e-16);
  // The double pole: s^2 + ((1 - T_f + K_f T_f)/T_f) s + K_f/T_f = (s + w_n)^2.
  for (const double k : {0.1, 0.3, 0.5, 2.0}) {
    const double tf = los_observer_time_constant(k), w = k + std::sqrt(k);
    EXPECT_NEAR((1.0 - tf + k * tf) / tf, 2.0 * w, 1e-12);
    EXPECT_NEAR(k / tf, w * w, 1e-12);
  }
}

TEST(LosObserver, StepResponseIsItsTransferFunction) {
  const double gain = 0.3, h = 0.01;
  const ReferenceModel filter(observer(gain));
  std::array<double, 3> x{0.0, 0.0, 0.0};
  const double target = 0.4;  // rad, small enough for ssa to be the identity
  double worst = 0.0;
  const auto rates = [&](double, const std::array<double, 3>& s) { return filter.rates(target, s[0], s[1], s[2]); };
  for (int n = 1; n <= 3000; ++n) {  // 30 s = 25 time constants 1/w_n
    x = rk4_step(rates, x, h);
    worst = std::max(worst, std::abs(x[0] - target * observer_step(n * h, gain)));
    EXPECT_EQ(x[2], 0.0);  // a_d stays 0: the observer gives (psi_d, r_d) only, as SIMotter uses it
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(x[0], target, 1e-8);
  EXPECT_NEAR(x[1], 0.0, 1e-8);
  // The time constant: at t = 1/w_n the error is e^{-1} (2 - w_n T_f) of the step (the zero at
  // -1/T_f makes it faster than a plain double pole's 2 e^{-1}).
  const double w = gain + std::sqrt(gain), tf = los_observer_time_constant(gain);
  EXPECT_NEAR(1.0 - observer_step(1.0 / w, gain), std::exp(-1.0) * (2.0 - w * tf), 1e-15);
}

TEST(LosObserver, ContinuousFilterAgainstMssDiscreteUpdate) {
  // A step of 0.4 rad, then a ramp, then a step back: the continuous filter (RK4 at a fine
  // step) against MSS's discrete update at h; the difference is first order in h.
  const double gain = 0.3;
  const auto command = [](double t) { return t < 10.0 ? 0.4 : t < 20.0 ? 0.4 + 0.02 * (t - 10.0) : -0.1; };
  const ReferenceModel filter(observer(gain));
  const double fine = 1e-3;
  double worst_by_h[2] = {0.0, 0.0};
  const double steps[2] = {0.05, 0.005};
  for (int i = 0; i < 2; ++i) {
    const double h = steps[i];
    const int ratio = static_cast<int>(std::lround(h / fine));
    std::array<double, 3> continuous{0.0, 0.0, 0.0};
    std::array<double, 2> discrete{0.0, 0.0};
    for (int k = 0; k < static_cast<int>(std::lround(30.0 / h)); ++k) {
      const double t = k * h;
      const double c = command(t);  // held over the sample, as MSS's loop holds psi_ref
      discrete = mss_observer_update(discrete, c, h, gain);
      for (int j = 0; j < ratio; ++j)
        continuous = rk4_step([&](double, const std::array<double, 3>& s) { return filter.rates(c, s[0], s[1], s[2]); },
                              continuous, fine);
      worst_by_h[i] = std::max({worst_by_h[i], std::abs(continuous[0] - discrete[0]), std::abs(continuous[1] - discrete[1])});
    }
  }
  std::printf("LOS observer, continuous vs MSS discrete: max |diff| %.3g rad at h = 0.05 s, %.3g rad at h = 0.005 s\n",
              worst_by_h[0], worst_by_h[1]);
  // Measured 0.0141 rad at SIMotter's h = 0.05 s (3.5 % of the 0.4 rad step, right after the
  // steps, where Euler's psi_d lags most) and 0.00135 rad at 0.005 s.
  EXPECT_LT(worst_by_h[0], 0.02);
  EXPECT_LT(worst_by_h[1], 0.002);
  EXPECT_NEAR(worst_by_h[0] / worst_by_h[1], 10.0, 1.5);  // first order in h
}

TEST(LosObserver, ValidationAndDefaults) {
  ControllerParams cp;
  EXPECT_EQ(cp.reference.type, ReferenceFilter::third_order);  // every earlier result unchanged
  cp.reference = observer();
  EXPECT_NO_THROW(cp.validate());
  cp.reference.max_rate = 0.1;  // the observer has no rate bound
  EXPECT_THROW(cp.validate(), ParameterError);
  cp.reference.max_rate = 0.0;
  cp.reference.observer_gain = 0.0;
  EXPECT_THROW(cp.validate(), ParameterError);
  // Its step bound: the double pole at w_n = 0.848 rad/s is slower than the PID's pair.
  cp.reference = observer(1e6);  // w_n = 1e6 + 1e3: the observer sets it
  const StepBound b = controller_step_bound([&] {
    ControllerParams q = cp;
    q.type = ControllerType::los_pid;
    return q;
  }());
  EXPECT_NE(std::string_view(b.mode).find("LOS observer"), std::string_view::npos) << b.mode;
}

// ---- closed loops in a constant cross-current --------------------------------------------

/// The paper's case 1 vessel and line (course 0, north), starting on it, in a current of
/// `speed` m/s towards east (across the line), run by `type` with `filter`.
RunResult cross_current_run(ControllerType type, double speed, ReferenceFilter filter, double duration) {
  Scenario s = paper::case_scenario(1, type);
  s.initial = VesselState{0.0, 0.0, 0.0, 0.0};
  s.environment.current.speed = speed;
  s.environment.current.direction = pi / 2.0;
  s.controller.reference.type = filter;
  s.simulation.duration = duration;
  return simulate(s);
}

TEST(AlosPidClosedLoop, CrossCurrentLeavesNoOffset) {
  // U = 5 m/s, V_c = 1 m/s across: the vessel must crab by beta = asin(V_c/U) = 0.2014 rad.
  // LOS-PID settles where -atan(y/Delta) is that crab angle: y = Delta tan(asin(0.2)) = 40.8 m;
  // ALOS-PID's beta_hat takes the crab angle and y goes to 0.
  const double current = 1.0, speed = 5.0, delta = 200.0;
  const double crab = std::asin(current / speed), offset = delta * std::tan(crab);
  for (const ReferenceFilter filter : {ReferenceFilter::third_order, ReferenceFilter::los_observer}) {
    const RunResult los = cross_current_run(ControllerType::los_pid, current, filter, 1500.0);
    const RunResult alos = cross_current_run(controller_type_of<AlosPid>, current, filter, 1500.0);
    std::printf("cross-current %.1f m/s, %s: LOS-PID |y(1500)| = %.4g m (Delta tan(asin(V/U)) = %.4g), "
                "ALOS-PID |y(1500)| = %.3g m, max |y| last 10 %% %.3g m\n",
                current, std::string(to_string(filter)).c_str(), los.metrics.final_abs_y, offset,
                alos.metrics.final_abs_y, alos.metrics.tail_max_abs_y);
    EXPECT_NEAR(los.metrics.final_abs_y, offset, 1e-3 * offset);
    EXPECT_LT(alos.metrics.final_abs_y, 0.05);
    EXPECT_EQ(alos.status, RunStatus::converged);
  }
}

TEST(AlosPidClosedLoop, CrabEstimateIsTheCrabAngle) {
  // On the line at the end, psi_e = psi_ref = -beta_hat: the heading tells the estimate.
  Scenario s = paper::case_scenario(1, controller_type_of<AlosPid>);
  s.initial = VesselState{0.0, 0.0, 0.0, 0.0};
  s.environment.current.speed = 1.0;
  s.environment.current.direction = pi / 2.0;
  s.simulation.duration = 1500.0;
  Sample last{};
  simulate(s, [&](const Sample& sample) { last = sample; }, 1);
  EXPECT_NEAR(last.measurement.heading, -std::asin(1.0 / 5.0), 1e-4);
  EXPECT_NEAR(last.measurement.cross_track, 0.0, 0.05);
}

}  // namespace test_alos
