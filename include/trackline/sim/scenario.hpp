#pragma once
/// @file
/// Everything one simulation needs, as plain validated values. The io layer reads it from
/// YAML; the library never touches files.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <type_traits>

#include "trackline/control/controller.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/quantity.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/guidance/path_params.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/environment.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace trackline {

/// `simulation.stop`: what ends a run (M85).
enum class RunEnd : unsigned char {
  /// At simulation.duration (default): every run of a scenario takes the same time.
  duration,
  /// At the route's end (M39) plus simulation.stop_margin, rounded up to a whole step, or at
  /// simulation.duration if that comes first: the metrics leave out the overrun past the last
  /// waypoint (or after a circle's lap). A path that never ends (a line) is refused.
  route_end,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<RunEnd>) noexcept {
  return std::array{Spelling{RunEnd::duration, "duration"}, Spelling{RunEnd::route_end, "route_end"}};
}

/// Fixed-step simulation settings. Time at step n is n * step, never a running sum.
struct SimulationParams {
  /// T_f [s], finite, >= 0 and a whole number of steps (to 1e-9 relative), at most 1e12
  /// steps; 520 s is calibrated to Table 2 (docs/reproduction.md).
  double duration = 520.0;
  /// RK4 step h [s], finite, > 0 and <= stability_bound(vessel, controller).max_step
  /// (model.md section 5.1; 0.0854 s for the paper's FDO-TLC, 0.899 s for its TLC).
  double step = 0.01;
  /// Convergence band on max |y| over the last 10 % [m], finite, > 0.
  double converged_cross_track = 1.0;
  /// What ends the run (M85): `duration`, or the route's end plus stop_margin with
  /// `duration` as the longest a run may take.
  RunEnd stop = RunEnd::duration;
  /// t_m [s], finite and >= 0: with stop route_end, how long the run goes on after the
  /// route's end. Default 0: the run ends at the end itself, so that no index counts an
  /// overrun; a margin lets the final-state indices see the vessel settle after the last turn.
  double stop_margin = 0.0;

  /// Throws `ParameterError` (naming `where`.field) unless every field is in its range above,
  /// with the step bound of the vessel model `vessel` (VesselParams::step_bound) under
  /// `controller` (the controller of `controller.type`).
  void validate(const VesselParams& vessel, const ControllerParams& controller, const char* where = "simulation") const;
  /// The same with the step bounded by the vessel model's own modes alone (no controller:
  /// the open-loop manoeuvres).
  void validate(const VesselParams& vessel, const char* where) const;
  /// Number of steps, round(duration / step).
  [[nodiscard]] std::int64_t steps() const noexcept { return std::llround(duration / step); }

  /// The smallest of the modes' step bounds (model.md section 5.1): every mode of the closed
  /// loop linearised at rest (y = psi = r = 0) must satisfy |R(lambda h)| <= 1. The modes:
  /// the vessel model's own (VesselParams::step_bound: for a Nomoto vessel its open-loop yaw
  /// pole 1/T, which acts whenever the rudder saturates or the design model differs from the
  /// vessel), the TLC stabiliser's PD-eigenvalues, the SOLD's double pole 1/T_s, the path
  /// mode k U_n, and for `controller.type` = ndo-tlc the NDO pole c, for fdo-tlc the observer
  /// pole epsilon and the adaptive loop s^2 + eps s + beta (1 + P22) at the basis' worst case
  /// ||vartheta|| = 1. A sampled controller's own modes bound its sample time, not the step.
  /// A bound, not a guarantee: gains that grow with the state (the NDO's c (1 + r^2), the
  /// cubic term) can make a step just below it unstable in a large transient. `vessel` must
  /// be valid; the controller's parameters too.
  [[nodiscard]] static StepBound stability_bound(const VesselParams& vessel, const ControllerParams& controller) noexcept;
  /// stability_bound(vessel, controller).max_step [s].
  [[nodiscard]] static double max_step(const VesselParams& vessel, const ControllerParams& controller) noexcept {
    return stability_bound(vessel, controller).max_step;
  }
};

/// SimulationParams' fields (core/fields.hpp): the scenario's `simulation` section. The
/// extra rules (whole number of steps, the step bound) are validate()'s.
[[nodiscard]] constexpr auto fields(std::type_identity<SimulationParams>) noexcept {
  return std::tuple{
      number<&SimulationParams::duration>(
          {.unit = "s",
           .range = Range::nonnegative(),
           .doc = "simulated time T_f",
           .source = "calibrated to Table 2",
           .extra_rule = ", a whole number of steps (to 1e-9 relative), at most 1e12 steps"}),
      number<&SimulationParams::step>(
          {.unit = "s",
           .range = Range::positive(),
           .doc = "RK4 step h",
           .source = "library; 0.001 s changes no printed digit",
           .extra_rule = " and ≤ the RK4 bound M25 of the vessel and `controller.type` (model.md §5.1; 0.0854 s "
                         "for the paper's FDO-TLC)"}),
      number<&SimulationParams::converged_cross_track>(
          {.unit = "m",
           .range = Range::positive(),
           .doc = "convergence band on max |y| over the last 10 % of the run",
           .source = "library"}),
      choice<all_values<RunEnd>, &SimulationParams::stop>(
          {.doc = "what ends a run: `duration`, or `route_end` (the route's end plus `stop_margin`, at most "
                  "`duration`; M85)",
           .source = "library: duration, as the paper"}),
      number<&SimulationParams::stop_margin>(
          {.unit = "s",
           .range = Range::nonnegative(),
           .doc = "with stop route_end, the time a run goes on after the route's end",
           .source = "library: 0, no overrun in the metrics"}),
  };
}

/// Trajectory output settings (used by the io layer and the CLI).
struct OutputParams {
  /// Time between trajectory rows [s], finite, >= 0; 0 writes every step, otherwise a whole
  /// multiple of simulation.step (to 1e-9 relative).
  double interval = 0.1;
  /// The UTC time of t = 0, `YYYY-MM-DDTHH:MM:SSZ`: the GPX track's `<time>` stamps
  /// (output/geo_files.hpp). Checked when the scenario is read (geo/utc_time.hpp).
  std::string epoch = "2000-01-01T00:00:00Z";
};

/// OutputParams' fields (core/fields.hpp): the scenario's `output` section.
[[nodiscard]] constexpr auto fields(std::type_identity<OutputParams>) noexcept {
  return std::tuple{number<&OutputParams::interval>({.unit = "s",
                                                     .range = Range::nonnegative(),
                                                     .doc = "time between trajectory rows; 0 writes every step",
                                                     .source = "library",
                                                     .extra_rule = ", 0 or a whole multiple of `simulation.step`"}),
                    text<&OutputParams::epoch>(
                        {.doc = "the UTC time of t = 0, `YYYY-MM-DDTHH:MM:SSZ`: the GPX track's `<time>` stamps",
                         .source = "docs/scenario-format.md, Geographic routes"})};
}

/// What a scenario is validated for: a closed loop (run, compare, sweep: every part), or the
/// vessel alone (the manoeuvres and identification: the controller's design model may be
/// missing, and the step is bounded by the vessel's own modes).
enum class ScenarioUse : std::uint8_t { closed_loop, vessel_only };

/// One simulation case.
struct Scenario {
  std::string name = "scenario";  ///< free text, used in reports
  VesselParams vessel;            ///< the true vessel: its model and parameters
  VesselState initial{0.0, 300.0, 0.0, 0.0};  ///< paper Table 1; x, y, psi, r each finite
  DisturbanceParams disturbance;  ///< eta(t)
  EnvironmentParams environment;  ///< the sea: current and waves (model.md section 8)
  SensorParams sensors;           ///< the measurement's noise (model.md M49)
  PathParams path;                ///< the path to follow (paper: the x axis)
  RudderLimits rudder;            ///< off by default (paper)
  MetricsParams metrics;          ///< how the run is scored (the same for every controller)
  ControllerParams controller;    ///< controller.tlc.model is the design model
  /// True when the scenario gave no controller.model: the design model is then the Nomoto
  /// vessel, whatever `controller.tlc.model` holds (see resolved_controller()); another
  /// vessel type needs a controller.model.
  bool controller_model_from_vessel = true;
  /// Which design-model keys the scenario file left out, so that they were taken from the
  /// Nomoto vessel: bit i for the i-th number of NomotoParams' table (K, T, alpha, speed).
  /// The scenario writer comments them out (or omits them), so that its output read back
  /// takes them from the vessel again. Meaningful when !controller_model_from_vessel.
  std::uint8_t controller_model_inherited = 0;
  /// Which gains the design rule derived when the scenario was read (controller.gains:
  /// derived, sim/gain_design.hpp): bit i for gain_keys[i] of control/design.hpp. Not a key.
  std::uint16_t controller_gains_derived = 0;
  /// The numbers the scenario text gave with a unit ("35 deg", core/quantity.hpp), by key
  /// path: the scenario writer writes each back as given, while the value is still the one it
  /// converted to (a value changed since is written bare, in its SI unit). Not a key.
  std::map<std::string, Quantity> given_units;
  SimulationParams simulation;
  OutputParams output;

  /// Validates every part; error messages name the scenario key path (`vessel.T`,
  /// `controller.fdo.theta_bound`, `disturbance.sine[1].frequency`, ...). Every controller's
  /// parameters are validated, the step bound is that of `controller.type` with the resolved
  /// design model. The ranges: model.md section 5.2. For ScenarioUse::vessel_only, a ship
  /// without controller.model is valid and the step bound is the vessel's alone.
  void validate(ScenarioUse use = ScenarioUse::closed_loop) const;

  /// The controller parameters to run: `controller`, with the design model set to the Nomoto
  /// vessel's parameters when controller_model_from_vessel.
  [[nodiscard]] ControllerParams resolved_controller() const;

  /// Steps between trajectory rows: output.interval / step, or 1 when the interval is 0.
  [[nodiscard]] std::int64_t record_every() const noexcept;

  /// Throws ParameterError naming rudder.max_angle or rudder.max_rate when either is finite
  /// and the vessel's yaw input is no angle (the Otter's yaw moment [N m]): its limit is its
  /// allocation's (docs/scenario-format.md). Part of validate(); run_manoeuvre checks it too.
  void require_rudder_limits_fit_the_vessel() const;

 private:
  /// Refuses a periodic input or noise bandwidth omega with omega h >= pi (the sines, the
  /// waves' peak, the current's 1/tau): it would alias at the step.
  void validate_resolution() const;
};

/// The largest phase advance per simulation step [rad] of a periodic input: pi, the Nyquist
/// limit (Scenario::validate refuses omega h >= this).
inline constexpr double max_resolved_phase_per_step = std::numbers::pi;

/// A step's increment U h must be at least 2^this units in the last place of the scenario's
/// largest coordinate (|c| 2^-52), i.e. U h >= |c| 2^-32 (Scenario::validate): far from the
/// origin the position no longer resolves the motion (docs/reliability.md section 19).
inline constexpr int min_step_increment_ulps_log2 = 20;

/// Scenario's fields (core/fields.hpp): the top level of a scenario file, in file order.
/// `controller_model_from_vessel` is not a key: it records whether `controller.model` was given.
[[nodiscard]] constexpr auto fields(std::type_identity<Scenario>) noexcept {
  return std::tuple{
      text<&Scenario::name>({.doc = "free text, used in reports"}),
      section<&Scenario::vessel>({.doc = "the true vessel", .source = "model.md M3, paper eq. 3-4; docs/vessels.md"}),
      section<&Scenario::initial>({.doc = "initial state", .source = "paper Table 1"}),
      section<&Scenario::disturbance>({.doc = "the yaw-channel uncertainty η(t)", .source = "model.md M4"}),
      section<&Scenario::environment>({.doc = "the sea: current and waves", .source = "model.md section 8"}),
      section<&Scenario::sensors>({.doc = "the measurement's noise", .source = "model.md M49"}),
      section<&Scenario::path>(
          {.doc = "the path: a line, a waypoint route or a circle", .source = "model.md §1, §1.1"}),
      section<&Scenario::rudder>({.doc = "steering machine limits", .source = "model.md M20"}),
      section<&Scenario::controller>({.doc = "the path-following controller", .source = "model.md §3-5"}),
      section<&Scenario::simulation>({.doc = "fixed-step RK4 simulation", .source = "model.md M21"}),
      section<&Scenario::output>({.doc = "trajectory output"}),
      section<&Scenario::metrics>(
          {.doc = "how every run is scored, the same for every controller", .source = "model.md M22"}),
  };
}

}  // namespace trackline
