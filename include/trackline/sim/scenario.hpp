#pragma once
/// @file
/// Everything one simulation needs, as plain validated values. The io layer reads it from
/// YAML; the library never touches files.

#include <cmath>
#include <cstdint>
#include <string>

#include "trackline/control/controller.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

/// Fixed-step simulation settings. Time at step n is n * step, never a running sum.
struct SimulationParams {
  double duration = 520.0;  ///< T_f [s]; 520 s is calibrated to Table 2 (docs/reproduction.md)
  double step = 0.01;       ///< RK4 step h [s]
  double converged_cross_track = 1.0;  ///< convergence band on max |y| over the last 10 % [m]

  /// Throws `ParameterError` unless duration >= 0, step > 0, duration is a whole number of
  /// steps (to 1e-9 relative), and step is below `max_step` of the vessel.
  void validate(const NomotoParams& vessel, const char* where = "simulation") const;
  /// Number of steps, round(duration / step).
  [[nodiscard]] std::int64_t steps() const noexcept { return std::llround(duration / step); }
  /// RK4's real-axis stability bound is h |lambda| < 2.785; with the fastest open-loop yaw
  /// mode 1/T and the closed-loop poles near omega_n, we require h below this [s].
  [[nodiscard]] static double max_step(const NomotoParams& vessel) noexcept { return 2.785 * vessel.T / 4.0; }
};

/// Trajectory output settings (used by the io layer and the CLI).
struct OutputParams {
  double interval = 0.1;  ///< time between trajectory rows [s]; 0 writes every step; a whole number of steps
};

/// One simulation case.
struct Scenario {
  std::string name = "scenario";  ///< free text, used in reports
  NomotoParams vessel;            ///< the true vessel
  VesselState initial{0.0, 300.0, 0.0, 0.0};  ///< paper Table 1
  DisturbanceParams disturbance;  ///< eta(t)
  StraightLinePath path;          ///< the track line (paper: the x axis)
  RudderLimits rudder;            ///< off by default (paper)
  ControllerParams controller;    ///< controller.tlc.model is the design model
  /// True when the scenario gave no controller.model: the design model is then the vessel,
  /// whatever `controller.tlc.model` holds (see resolved_controller()).
  bool controller_model_from_vessel = true;
  SimulationParams simulation;
  OutputParams output;

  /// Validates every part; error messages name the scenario key path. output.interval must
  /// be 0 or a whole number of steps.
  void validate() const;

  /// The controller parameters to run: `controller`, with the design model set to the vessel
  /// when controller_model_from_vessel.
  [[nodiscard]] ControllerParams resolved_controller() const;

  /// Steps between trajectory rows: output.interval / step, or 1 when the interval is 0.
  [[nodiscard]] std::int64_t record_every() const noexcept;
};

}  // namespace trackline
