#include "trackline/sim/scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline {

namespace {

/// |R(rho e^{i angle})| of RK4's stability function (model.md section 5.1), in Horner form.
double rk4_amplification(double rho, double angle) noexcept {
  const std::complex<double> z = std::polar(rho, angle);
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

/// The step bound of a mode of magnitude |lambda| [1/s] along direction `angle` [rad].
StepBound mode_bound(double magnitude, double angle, const char* mode) noexcept {
  const double radius = rk4_stability_radius(angle);
  return StepBound{radius / magnitude, magnitude, radius, mode};
}

/// The faster root of s^2 + 2 zeta omega s + omega^2 (omega [1/s], zeta [-], both > 0): real
/// omega (zeta + sqrt(zeta^2 - 1)) when zeta >= 1, else the pair of magnitude omega at
/// angle pi - acos(zeta).
StepBound second_order_bound(double omega, double zeta, const char* mode) noexcept {
  if (zeta >= 1.0) return mode_bound(omega * (zeta + std::sqrt(zeta * zeta - 1.0)), std::numbers::pi, mode);
  return mode_bound(omega, std::numbers::pi - std::acos(zeta), mode);
}

/// `value` rounded down to 4 significant digits, so that the printed bound is itself accepted.
std::string format_bound(double value) {
  if (!(std::isfinite(value) && value > 0.0)) return format_number(value);
  const double scale = std::pow(10.0, std::floor(std::log10(value)) - 3.0);
  const double rounded = std::floor(value / scale) * scale;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, rounded, std::chars_format::general, 4);
  return std::string(buffer, result.ptr);
}

std::string format_short(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 4);
  return std::string(buffer, result.ptr);
}

}  // namespace

double rk4_stability_radius(double angle) noexcept {
  // Only the left half-plane's directions are meaningful here; NaN lands on the real axis.
  const double direction = std::isnan(angle) ? std::numbers::pi : std::clamp(angle, std::numbers::pi / 2.0, std::numbers::pi);
  // March out to the first exit from |R| <= 1, then bisect it to round-off. The region is
  // bounded by |z| < 3 along every direction of the left half-plane.
  constexpr double stride = 1.0 / 64.0;
  double inside = 0.0;
  while (inside < 4.0 && rk4_amplification(inside + stride, direction) <= 1.0) inside += stride;
  double outside = inside + stride;
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (inside + outside);
    (rk4_amplification(middle, direction) <= 1.0 ? inside : outside) = middle;
  }
  return inside;
}

StepBound SimulationParams::stability_bound(const NomotoParams& vessel) noexcept {
  return mode_bound(1.0 / std::abs(vessel.T), std::numbers::pi, "the vessel's open-loop yaw pole 1/T (vessel.T)");
}

StepBound SimulationParams::stability_bound(const NomotoParams& vessel, const ControllerParams& controller) noexcept {
  const TlcParams& tlc = controller.tlc;
  StepBound bound = stability_bound(vessel);
  const auto tighten = [&bound](const StepBound& candidate) {
    if (candidate.max_step < bound.max_step) bound = candidate;
  };
  tighten(second_order_bound(tlc.natural_frequency, tlc.damping,
                             "the TLC stabiliser's PD-eigenvalues (controller.omega_n and controller.zeta)"));
  tighten(mode_bound(1.0 / tlc.sold.time_constant, std::numbers::pi,
                     "the SOLD's double pole 1/T_s (controller.sold_time_constant)"));
  tighten(mode_bound(tlc.guidance_gain * tlc.model.speed, std::numbers::pi, "the path mode k U_n (controller.k)"));
  if (controller.type == ControllerType::ndo_tlc)
    tighten(mode_bound(controller.ndo.gain, std::numbers::pi, "the NDO pole c (controller.ndo.gain)"));
  if (controller.type == ControllerType::fdo_tlc) {
    const FdoParams& fdo = controller.fdo;
    tighten(mode_bound(fdo.epsilon, std::numbers::pi, "the FDO observer pole epsilon (controller.fdo.epsilon)"));
    // The adaptive loop: eta_hat' = beta |vartheta|^2 (chi2 + Xi) against chi2' = -eps chi2 -
    // eta_hat and e2' = -eta_hat, with Xi ~ P22 e2, gives s^2 + eps s + beta |vartheta|^2
    // (1 + P22); |vartheta|^2 <= 1 (model.md section 5.1).
    const double tau1 = tlc.natural_frequency * tlc.natural_frequency;
    const double tau2 = 2.0 * tlc.damping * tlc.natural_frequency;
    const double p22 = fdo.lyapunov_weight * (1.0 + tau1) / (2.0 * tau1 * tau2);  // M19
    const double omega = std::sqrt(fdo.beta * (1.0 + p22));
    tighten(second_order_bound(omega, fdo.epsilon / (2.0 * omega),
                               "the FDO adaptive loop sqrt(beta (1 + P22)) at |vartheta| = 1 "
                               "(controller.fdo.beta and controller.fdo.epsilon)"));
  }
  return bound;
}

namespace {

void validate_simulation(const SimulationParams& sim, const StepBound& bound, const std::string& prefix) {
  require_nonnegative(sim.duration, prefix + ".duration");
  require_positive(sim.step, prefix + ".step");
  if (!(sim.step <= bound.max_step))
    throw_parameter_error(prefix + ".step", sim.step,
                          "must be <= " + format_bound(bound.max_step) + " s (RK4 stability bound |lambda| h <= " +
                              format_short(bound.radius) + " for " + bound.mode + " with |lambda| = " +
                              format_short(bound.pole_magnitude) + " 1/s)");
  const double n = sim.duration / sim.step;
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    throw_parameter_error(prefix + ".duration", sim.duration,
                          "must be a whole number of simulation.step = " + format_number(sim.step) + " s");
  if (n > 1e12) throw_parameter_error(prefix + ".duration", sim.duration, "gives more than 1e12 steps");
  require_positive(sim.converged_cross_track, prefix + ".converged_cross_track");
}

}  // namespace

void SimulationParams::validate(const NomotoParams& vessel, const ControllerParams& controller,
                                const char* where) const {
  validate_simulation(*this, stability_bound(vessel, controller), where);
}

void SimulationParams::validate(const NomotoParams& vessel, const char* where) const {
  validate_simulation(*this, stability_bound(vessel), where);
}

void Scenario::validate() const {
  vessel.validate("vessel");
  require_finite(initial.x, "initial.x");
  require_finite(initial.y, "initial.y");
  require_finite(initial.psi, "initial.psi");
  require_finite(initial.r, "initial.r");
  disturbance.validate("disturbance");
  path.validate("path");
  rudder.validate("rudder");
  controller.validate("controller");
  const ControllerParams resolved = resolved_controller();
  if (controller_model_from_vessel) resolved.validate("controller");
  // The bound needs valid parameters (it divides by T, T_s, ...), hence last.
  simulation.validate(vessel, resolved, "simulation");
  require_nonnegative(output.interval, "output.interval");
  if (output.interval > 0.0) {
    const double n = output.interval / simulation.step;
    if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
      throw_parameter_error("output.interval", output.interval,
                            "must be 0 or a whole multiple of simulation.step = " + format_number(simulation.step) + " s");
  }
}

ControllerParams Scenario::resolved_controller() const {
  ControllerParams params = controller;
  if (controller_model_from_vessel) params.tlc.model = vessel;
  return params;
}

std::int64_t Scenario::record_every() const noexcept {
  return output.interval > 0.0 ? std::llround(output.interval / simulation.step) : 1;
}

Plant make_plant(const Scenario& scenario) {
  return Plant{Nomoto(scenario.vessel), Disturbance(scenario.disturbance, scenario.simulation.step),
               StraightLine(scenario.path), scenario.rudder};
}

}  // namespace trackline
