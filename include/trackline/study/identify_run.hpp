#pragma once
/// @file
/// `trackline identify SCENARIO` and trackline.identify in Python: the zig-zag on the
/// scenario's vessel, the nonlinear Nomoto model fitted to it (model.md §9, fit_nomoto) and
/// the design model as a `controller.model` YAML fragment (nomoto_model_yaml). One code for
/// both, so that they agree.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "trackline/output/cost.hpp"
#include "trackline/output/json.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/study/identification.hpp"

namespace trackline::io {

/// The identification's zig-zag and how its record is sampled.
struct IdentifyTrial {
  std::string manoeuvre;     ///< zigzag-10 or zigzag-20
  ManoeuvreParams params;    ///< the zig-zag (execute at 10 s)
  double sample_time = 0.0;  ///< between the samples the fit sees [s]
  std::int64_t every = 1;    ///< sample_time in steps
};

/// The trial of `identify --manoeuvre MANOEUVRE --sample-time S --duration S`: zigzag-10 and
/// zigzag-20 are IMO's 10/10 and 20/20 for a rudder; a vessel steered by a yaw moment (the
/// Otter) runs the same heading changes at its zig-zag amplitude (20 N m), so its K comes
/// out in (rad/s)/(N m). `sample_time` [s] none: every step.
/// @throws OptionError naming --manoeuvre or --sample-time (a whole multiple >= 1 of
/// simulation.step; NaN, 0 and negative values are refused, not taken for "every step").
[[nodiscard]] IdentifyTrial identify_trial(const Scenario& scenario, std::string_view manoeuvre,
                                           std::optional<double> sample_time, double duration);

/// The cost of the trial and its fit (output/cost.hpp).
[[nodiscard]] RunCost identify_cost(const Scenario& scenario, const IdentifyTrial& trial);

/// What the identification found.
struct Identification {
  std::size_t steps_after_execute = 0;  ///< the trial's samples from the execute on
  NomotoFit fit;
  double speed = 0.0;  ///< the design model's speed: the vessel's at the execute [m/s]
  /// The controller.model fragment; empty when the fit is no valid design model, then
  /// `invalid_model` says why (a result, not bad input: e.g. T < 0 for a zig-zag driven by a
  /// strong disturbance).
  std::string yaml;
  std::string invalid_model;
};

/// Runs the trial and fits the model. The YAML fragment is headed by the command that made
/// it, `trackline identify SCENARIO_FILE --manoeuvre ...`, and the fit's formulation.
/// @throws ParameterError as run_manoeuvre; RunStopped if stop_requested() ended it.
[[nodiscard]] Identification identify_nomoto(const Scenario& scenario, const IdentifyTrial& trial,
                                             std::string_view scenario_file);

/// The fit as JSON: K, T, alpha and rudder_offset (each value, standard_error, ci95_low,
/// ci95_high, fitted; K per unit of the yaw input, T [s], alpha [s²]), speed_m_s,
/// residual_rms_rad_s, r_squared, converged, iterations, formulation, warning, sample_time_s,
/// duration_s, steps_after_execute, invalid_model (null, or why the fit is no valid design model).
[[nodiscard]] Json identification_json(const Identification& identification, const IdentifyTrial& trial);

}  // namespace trackline::io
