#pragma once
/// @file
/// A manoeuvring trial as `trackline manoeuvre TRIAL SCENARIO` and trackline.manoeuvre in
/// Python run it: the trial's parameters from the command's options (with its documented
/// defaults) and the summary of its indices, manoeuvre.json, in the units of the table
/// (metres, seconds, degrees, degrees per second). One code for both, so that they agree.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/output/json.hpp"
#include "trackline/sim/manoeuvre.hpp"

namespace trackline::io {

/// A bad option of the trial: where() is the option ("--rudder"), what() the problem. A
/// usage error on the command line (exit 64), a ParameterError in Python.
class OptionError : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

/// The trial's options as the command line gives them; NaN: not given (its default).
struct ManoeuvreOptions {
  ManoeuvreType type = ManoeuvreType::turning_circle;
  double rudder_deg = std::nan("");   ///< --rudder [deg]: 35 turning circle, 10 zig-zag
  double yaw_moment = std::nan("");   ///< --yaw-moment [N m]: a thrust-steered vessel's amplitude
  double heading_deg = std::nan("");  ///< --heading [deg]
  std::vector<std::string> steps;     ///< --step T:DEG, the heading steps' commanded headings
  double execute_time = 10.0;         ///< --execute-at [s]
  double duration = std::nan("");     ///< --duration [s]: 1200 turning circle, 600 otherwise
};

/// The trial's parameters from `options` with the documented defaults (docs/cli.md), for a
/// vessel of `vessel` steered by `input` starting at `initial_heading` [rad].
/// @throws OptionError naming the option that does not fit the trial or the vessel.
[[nodiscard]] ManoeuvreParams manoeuvre_params(const ManoeuvreOptions& options, const YawInput& input,
                                               VesselType vessel, double initial_heading);

/// The tightest bound on the rudder angle of a trial and the key that sets it.
struct RudderClamp {
  double limit = std::numeric_limits<double>::infinity();  ///< [rad]
  std::string key;
};
[[nodiscard]] RudderClamp rudder_clamp(const Scenario& scenario);

/// One index in the units of the table: metres, seconds, degrees and degrees per second.
struct ManoeuvreRow {
  const char* key;
  const char* label;
  const char* unit;
  double value;
};

/// The indices of a turning circle or zig-zag (none for heading steps: heading_step_rows).
[[nodiscard]] std::vector<ManoeuvreRow> manoeuvre_rows(const ManoeuvreResult& result);
/// The rows of one heading step.
[[nodiscard]] std::vector<ManoeuvreRow> heading_step_rows(const HeadingStepIndices& step, const YawInput& input);

/// manoeuvre.json: the scenario, the trial's parameters and its indices (NaN as null); with
/// `rudder_reached_deg` when the command is beyond rudder_clamp's limit.
[[nodiscard]] Json manoeuvre_summary(const Scenario& scenario, const ManoeuvreParams& params,
                                     const ManoeuvreResult& result);

}  // namespace trackline::io
