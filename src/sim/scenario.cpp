#include "trackline/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "simulate_vessel.hpp"
#include "trackline/core/error.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/external_controller.hpp"

namespace trackline {

namespace {

/// Far from the origin a step's increment U h falls below the coordinates' resolution
/// |c| 2^-52: at 1e15 m the vessel never moved (and "converged" with ITAE 0), at 1e13 m the
/// route's end was off by 1.5 %. The increment must be at least 2^20 units in the last place
/// of the largest coordinate (U h >= |c| 2^-32), so that each step's rounding is below 1e-6
/// of the step. The coordinates are those of the scenario: the start and the path's points.
void validate_position_resolution(const Scenario& scenario) {
  FarthestCoordinate farthest;
  farthest.consider("initial.x", scenario.initial.x);
  farthest.consider("initial.y", scenario.initial.y);
  const PathParams& path = scenario.path;
  path.visit_type([&]<class P>(std::type_identity<P>) {
    const FarthestCoordinate of_path = P::farthest_coordinate(path.of<P>());
    farthest.consider("path." + of_path.key, of_path.magnitude);
  });
  const std::string& key = farthest.key.empty() ? std::string("initial.x") : farthest.key;
  const double largest = farthest.magnitude;
  const double increment = scenario.vessel.start_speed() * scenario.simulation.step;
  const double resolution = std::ldexp(largest, -52);
  if (!(increment >= std::ldexp(resolution, min_step_increment_ulps_log2)))
    throw_parameter_error(key, largest,
                          "is too far from the origin for the step: a step moves the vessel U h = " +
                              format_short(increment, 4) + " m, and a coordinate of this size resolves " +
                              format_short(resolution, 4) + " m (2^-52 of it); the step must be at least 2^20 times that, " +
                              "so |coordinate| <= " + format_bound_down(std::ldexp(increment, 52 - min_step_increment_ulps_log2), 4) +
                              " m here. Put the origin near the scenario (subtract a reference point from initial and "
                              "path)");
}

}  // namespace

// A sampled controller integrates its own modes over its period (Sampled<C>, M69): the
// controller's bound then holds for controller.sample_time, not for the simulation step.
StepBound SimulationParams::stability_bound(const VesselParams& vessel, const ControllerParams& controller) noexcept {
  StepBound bound = vessel.step_bound();
  if (!controller.connection.sampled()) bound.tighten(controller_step_bound(controller));
  // The speed PI runs inside the RK4 loop whatever the connection: its double pole (M78).
  if (controller.speed.type == SpeedControlType::pi)
    bound.tighten(second_order_bound(controller.speed.bandwidth, 1.0,
                                     "the speed loop's double pole omega_s (controller.speed.bandwidth)"));
  return bound;
}

namespace {

void validate_simulation(const SimulationParams& sim, const StepBound& bound, const std::string& prefix) {
  check_fields(sim, prefix);  // duration, step, converged_cross_track
  if (!(sim.step <= bound.max_step))
    throw_parameter_error(prefix + ".step", sim.step,
                          "must be <= " + format_bound_down(bound.max_step, 4) + " s (RK4 stability bound |lambda| h <= " +
                              format_short(bound.radius, 4) + " for " + bound.mode + " with |lambda| = " +
                              format_short(bound.pole_magnitude, 4) + " 1/s)");
  const double n = sim.duration / sim.step;
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    throw_parameter_error(prefix + ".duration", sim.duration,
                          "must be a whole number of simulation.step = " + format_number(sim.step) + " s");
  if (n > 1e12) throw_parameter_error(prefix + ".duration", sim.duration, "gives more than 1e12 steps");
}

}  // namespace

void SimulationParams::validate(const VesselParams& vessel, const ControllerParams& controller,
                                const char* where) const {
  validate_simulation(*this, stability_bound(vessel, controller), where);
}

void SimulationParams::validate(const VesselParams& vessel, const char* where) const {
  validate_simulation(*this, vessel.step_bound(), where);
}

void Scenario::validate(ScenarioUse use) const {
  validate_params(vessel, "vessel");
  validate_params(initial, "initial");
  if (use == ScenarioUse::closed_loop && !vessel.design_model() && controller_model_from_vessel)
    throw ParameterError("controller.model",
                         "is required when vessel.type is " + std::string(to_string(vessel.type)) +
                             ": the controllers' design model is a Nomoto model (K, T, alpha, speed), which this vessel "
                             "does not have; fit one with `trackline identify SCENARIO` (docs/vessels.md)");
  validate_params(disturbance, "disturbance");
  validate_params(environment, "environment");
  validate_params(sensors, "sensors");
  const Validated<PathParams> checked_path(path, "path");
  path.visit_type([&]<class P>(std::type_identity<P>) {
    // The path's rule on the start, on its parameters checked just above.
    if constexpr (requires { P::validate_start(part_of(checked_path, path.of<P>()), initial.x, initial.y, "initial.x"); })
      P::validate_start(part_of(checked_path, path.of<P>()), initial.x, initial.y, "initial.x");
  });
  // The vessel's rule first: a rudder bound on a vessel without a rudder is a unit mistake,
  // which "cannot be radians, write `20 deg`" would compound.
  require_rudder_limits_fit_the_vessel();
  validate_params(rudder, "rudder");
  // Each controller rule once. Every section's own keys as given, the design model among
  // them even when the vessel's replaces it (a scenario stays valid when it later gives one);
  // then the model that runs, where it differs from the keys' (the vessel's own rules need
  // not be a design model's), and the rules across sections with it.
  controller.validate_sections("controller");
  if (controller.speed.type == SpeedControlType::pi &&
      !vessel.visit_type([]<class V>(std::type_identity<V>) { return VesselTakesSurge<V>; }))
    throw ParameterError("controller.speed.type",
                         "is pi, but vessel.type " + std::string(to_string(vessel.type)) +
                             " has no surge input a speed controller can command (only the otter has one; the ships "
                             "keep their own propulsion, the Nomoto model a constant speed): use type none");
  const ControllerParams resolved = resolved_controller();
  if (!(resolved.tlc.model == controller.tlc.model)) resolved.tlc.model.validate("controller.model");
  resolved.validate_across_sections("controller");
  validate_params(metrics, "metrics");
  // The bound needs valid parameters (it divides by T, T_s, ...), hence last.
  if (use == ScenarioUse::closed_loop)
    simulation.validate(vessel, resolved, "simulation");
  else
    simulation.validate(vessel, "simulation");
  // A run told to end at the route's end needs a route that ends (M39, M85).
  if (use == ScenarioUse::closed_loop && simulation.stop == RunEnd::route_end) {
    path.visit_type([]<class P>(std::type_identity<P>) {
      if constexpr (std::is_same_v<EndClockOf<P>, NeverEnds<P>>)
        throw ParameterError("simulation.stop", "is route_end, and path.type " + std::string(P::name) +
                                                    " never ends: use stop duration, or a route (waypoints, spline) "
                                                    "or a circle, which ends after one lap");
    });
  }
  if (use == ScenarioUse::closed_loop && resolved.connection.sampled()) {
    const double sample_time = resolved.connection.sample_time;
    const StepBound bound = controller_step_bound(resolved);
    if (!(sample_time <= bound.max_step))
      throw_parameter_error("controller.sample_time", sample_time,
                            "must be <= " + format_bound_down(bound.max_step, 4) +
                                " s: the sampled controller integrates its own modes by one RK4 step per sample "
                                "(stability bound |lambda| T_s <= " + format_short(bound.radius, 4) + " for " + bound.mode +
                                " with |lambda| = " + format_short(bound.pole_magnitude, 4) + " 1/s)");
    const double m = sample_time / simulation.step;
    if (!(std::abs(m - std::round(m)) <= 1e-9 * std::max(1.0, m)) || std::round(m) < 1.0)
      throw_parameter_error("controller.sample_time", sample_time,
                            "must be a whole number (>= 1) of simulation.step = " + format_number(simulation.step) + " s");
  }
  validate_params(output, "output");
  if (output.interval > 0.0) {
    const double n = output.interval / simulation.step;
    // round(n) >= 1: an interval far below the step passed the relative test and gave a
    // stride of 0 (only the first and last rows written).
    if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n) || std::round(n) < 1.0)
      throw_parameter_error("output.interval", output.interval,
                            "must be 0 or a whole multiple (>= 1) of simulation.step = " + format_number(simulation.step) +
                                " s");
  }
  validate_resolution();
  validate_position_resolution(*this);
}

void Scenario::require_rudder_limits_fit_the_vessel() const {
  // The rudder section bounds an angle and its rate [rad, rad/s]. A vessel whose yaw input is
  // no angle (the Otter's yaw moment tau_N [N m]) has its limit in its allocation: the shaft
  // speeds' bounds clip the moment it delivers, which the controllers are told (docs/vessels.md
  // M53i). A bound in rad on a moment in N m is a unit mistake, refused rather than read.
  const YawInput& input = vessel.yaw_input();
  if (input.is_angle) return;
  const auto refuse = [&](const char* key, double value, const char* bound) {
    if (value < std::numeric_limits<double>::infinity())
      throw_parameter_error(key, value,
                            std::string("is a bound on ") + bound + ", and vessel.type " +
                                std::string(to_string(vessel.type)) + " has no rudder: it is steered by its " +
                                std::string(input.name) + " " + std::string(input.plain_symbol) + " [" +
                                std::string(input.unit) +
                                "], bounded by its propeller allocation (the shaft-speed limits, docs/vessels.md "
                                "M53i); leave the rudder section out");
  };
  refuse("rudder.max_angle", rudder.max_angle, "a rudder angle [rad]");
  refuse("rudder.max_rate", rudder.max_rate, "a rudder rate [rad/s]");
}

void Scenario::validate_resolution() const {
  // Every periodic input and every noise bandwidth must be resolved by the step: omega h < pi
  // (the Nyquist limit), else it aliases (628 rad/s at h = 0.01 s read as no disturbance at
  // all, 1e300 rad/s as "converged"). One rule, max_resolved_phase_per_step, for every input.
  const double h = simulation.step;
  const auto require_resolved = [h](const std::string& key, double omega, double value, const char* what) {
    if (!(omega * h < max_resolved_phase_per_step))
      throw_parameter_error(key, value,
                            std::string("is not resolved by simulation.step = ") + format_number(h) + " s: " + what +
                                " omega h = " + format_short(omega * h, 4) + " must be < pi (Nyquist), else it aliases");
  };
  for (std::size_t i = 0; i < disturbance.sine.size(); ++i) {
    const double w = disturbance.sine[i].frequency;
    require_resolved("disturbance.sine[" + std::to_string(i) + "].frequency", w, w, "the sine's");
  }
  const WaveParams& waves = environment.waves;
  if (waves.active()) {
    const double w0 = waves.resolved_peak_frequency();
    if (waves.peak_frequency > 0.0)
      require_resolved("environment.waves.peak_frequency", w0, w0, "the wave spectrum's peak");
    else
      require_resolved("environment.waves.significant_height", w0, waves.significant_height,
                       "the Pierson-Moskowitz peak frequency of this height,");
  }
  const CurrentParams& current = environment.current;
  if (current.speed_sigma > 0.0 || current.direction_sigma > 0.0)
    require_resolved("environment.current.time_constant", 1.0 / current.time_constant, current.time_constant,
                     "the current variation's bandwidth 1/tau,");
}

ControllerParams Scenario::resolved_controller() const {
  ControllerParams params = controller;
  if (controller_model_from_vessel)
    if (const std::optional<NomotoParams> own = vessel.design_model()) params.tlc.model = *own;
  return params;
}

std::int64_t Scenario::record_every() const noexcept {
  if (!(output.interval > 0.0)) return 1;
  // An interval longer than the run records its first and last rows; capped so that llround
  // never sees a value beyond int64 (interval = 1e300 is valid).
  const double n = std::min(output.interval / simulation.step, static_cast<double>(std::max<std::int64_t>(simulation.steps(), 1)));
  return std::max<std::int64_t>(std::llround(n), 1);
}

void require_environment_step(const Environment& environment, double step) {
  // Equal bits: both come from one value (make_environment and the run's simulation.step).
  if (environment.step() != step)
    throw ParameterError("simulation.step", "is " + format_number(step) + " s, and the plant's environment is prepared for " +
                                                format_number(environment.step()) +
                                                " s: build the environment with the run's step (make_plant does)");
}

RunResult simulate(const Scenario& scenario, SampleSink record, std::int64_t record_every) {
  return simulate(Validated<Scenario>(scenario), record, record_every);
}

RunResult simulate(const Validated<Scenario>& scenario, SampleSink record, std::int64_t record_every) {
  const RunResult result =
      run_until_stop(scenario, static_cast<bool>(record), [&](const Validated<Scenario>& checked, bool recorded) {
        // One compilation unit per registered vessel (src/sim/simulate_vessel.hpp).
        return checked->vessel.visit_type([&]<class V>(std::type_identity<V>) {
          return detail::simulate_vessel<Vessels::index_of<V>()>(checked, recorded ? record : SampleSink{},
                                                                 recorded ? record_every : 0);
        });
      });
  if (result.stopped) throw RunStopped();
  return result;
}

RunResult simulate(const Scenario& scenario, ExternalController& controller, SampleSink record,
                   std::int64_t record_every) {
  return simulate(Validated<Scenario>(scenario), controller, record, record_every);
}

RunResult simulate(const Validated<Scenario>& scenario, ExternalController& controller, SampleSink record,
                   std::int64_t record_every) {
  // Refused before the vessel is built: the message names the key to set.
  require_sampled_for_external(scenario->controller.connection);
  const RunResult result =
      run_until_stop(scenario, static_cast<bool>(record), [&](const Validated<Scenario>& checked, bool recorded) {
        return checked->vessel.visit_type([&]<class V>(std::type_identity<V>) {
          return detail::simulate_vessel_external<Vessels::index_of<V>()>(
              checked, controller, recorded ? record : SampleSink{}, recorded ? record_every : 0);
        });
      });
  if (result.stopped) throw RunStopped();
  return result;
}

}  // namespace trackline
