#pragma once
/// @file
/// The standard manoeuvring trials on any vessel model (IMO MSC.137(76); docs/vessels.md,
/// "Manoeuvres"): the turning circle and the zig-zag, run open loop with fixed-step RK4 in the
/// scenario's environment, and their indices computed from the recorded trajectory with the
/// crossing instants interpolated; and the heading autopilot's step response (heading steps,
/// MSS SIMotter.m's mode 1), closed on the heading alone. Setup and recording allocate; this
/// is not real-time code.

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "trackline/core/fields.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline {

/// The two standard trials and the autopilot's heading steps.
enum class ManoeuvreType : std::uint8_t {
  turning_circle,  ///< rudder to `rudder` at the execute time and held
  zigzag,          ///< rudder to ±`rudder`, reversed each time the heading change reaches ±`heading_change`
  heading_steps,   ///< the PID heading autopilot (M34-M36) told the headings of `steps` in turn
};

/// The command-line spellings (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<ManoeuvreType>) noexcept {
  return std::array{Spelling{ManoeuvreType::turning_circle, "turning-circle"},
                    Spelling{ManoeuvreType::zigzag, "zigzag"}, Spelling{ManoeuvreType::heading_steps, "heading-steps"}};
}

/// One change of the autopilot's commanded heading in a heading-steps trial.
struct HeadingStep {
  double time;     ///< from this instant on [s], >= 0, a whole number of steps
  double heading;  ///< the commanded heading ψ_ref [rad], finite, not wrapped
};

/// How a trial is run. The vessel, its environment and the step come from a scenario.
struct ManoeuvreParams {
  ManoeuvreType type = ManoeuvreType::turning_circle;
  /// Amplitude of the trial in the vessel's yaw input (core/yaw_input.hpp), nonzero and
  /// finite: to starboard first (trackline's sign, ψ increasing). A rudder angle [rad], at most
  /// π/2 in magnitude: IMO's 35° for the turning circle (or the maximum), 10° and 20° for the
  /// zig-zags; a ship's servo limits it to its own maximum (the container: 10°). A yaw moment
  /// tau_N [N m] for a thrust-steered vessel (the Otter: 20 N m by default, which its
  /// allocation delivers by differential thrust, docs/vessels.md M53).
  double rudder = 0.6108652381980153;  // 35 degrees
  /// Heading change that reverses the zig-zag's rudder [rad], > 0 (10/10: 10°); unused by the
  /// turning circle.
  double heading_change = 0.17453292519943295;  // 10 degrees
  /// Time of the rudder execute [s], >= 0, a whole number of steps: the straight approach
  /// before it (10 s, as MSS's demos; the vessel starts at its nominal speed).
  double execute_time = 10.0;
  /// Simulated time [s], > execute_time, a whole number of steps.
  double duration = 1200.0;
  /// The heading-steps trial's commanded headings, in time order (strictly increasing times,
  /// each before `duration`; at least one): before the first, the initial heading. The first
  /// step's time is the trial's execute time. Unused by the other trials.
  std::vector<HeadingStep> steps;

  /// Throws ParameterError naming `where`.field unless every field is in its range and the
  /// times are whole numbers of `step` [s]; `rudder` in the units of `input` (the bound π/2
  /// for an angle only); for heading steps `steps` instead of `rudder` and `heading_change`.
  void validate(double step, const char* where = "manoeuvre", const YawInput& input = rudder_angle_input) const;
};

/// One recorded instant of a trial, every step.
struct ManoeuvreSample {
  double time;           ///< n h [s]
  double x, y;           ///< north, east position [m]
  double heading;        ///< ψ [rad], unwrapped
  double yaw_rate;       ///< r [rad/s]
  double speed;          ///< speed over ground [m/s]
  double course;         ///< course over ground [rad]
  double rudder_command; ///< the trial's command in the vessel's yaw input [rad, or N m for the Otter]
  double rudder_angle;   ///< the vessel's actual yaw input: its servo's rudder [rad], the applied one, or the propellers' moment [N m]
  /// The heading-steps trial's commanded heading ψ_ref and the reference model's ψ_d [rad],
  /// unwrapped; NaN in the open-loop trials.
  double heading_reference = std::numeric_limits<double>::quiet_NaN();
  double desired_heading = std::numeric_limits<double>::quiet_NaN();
};

/// Where a trial's distances and heading changes are measured from (IMO MSC.137(76)): the
/// position at the rudder execute, the original heading (the heading at t = 0, the approach
/// course) and the side the rudder goes to first. The figures draw the indices from it.
struct TrialOrigin {
  double time = 0.0;              ///< of the execute sample: the first at or after the execute time [s]
  double x = 0.0, y = 0.0;        ///< north, east position at the execute [m]
  double original_heading = 0.0;  ///< ψ at t = 0 [rad]
  double side = 1.0;              ///< +1 when the rudder goes to starboard first (ψ increasing), -1 to port
};

/// The origin of a trial from its samples and execute time [s]: the first sample at or after
/// `execute_time` (the last one if none is), the first sample's heading, and the side of that
/// sample's rudder command (+1 for a command >= 0). All 0 (side +1) without samples.
[[nodiscard]] TrialOrigin trial_origin(const std::vector<ManoeuvreSample>& samples, double execute_time) noexcept;

/// The turning circle's indices (IMO MSC.137(76) definitions: distances from the position at
/// the rudder execute, along and across the original heading, the heading at t = 0 — the
/// approach course; heading changes from it too, as MSS's turncircle.m and zigzag.m measure
/// them. A vessel that is not in equilibrium with the rudder amidships, as the Mariner with its
/// constant Y0, N0 terms, has turned a little by the execute. The crossing of each heading
/// change is interpolated linearly between steps). NaN where the trial never reached it.
struct TurningCircleIndices {
  double advance = 0.0;            ///< along the original heading, at 90° heading change [m]
  double transfer = 0.0;           ///< across it (to the turning side), at 90° [m]
  double tactical_diameter = 0.0;  ///< across it at 180° [m]
  /// Along the original heading at 180° [m]: where the tactical diameter is measured (not an
  /// IMO index; the track figure draws the tactical diameter there).
  double advance_at_180 = 0.0;
  double time_to_90 = 0.0;         ///< from the execute [s]
  double time_to_180 = 0.0;        ///< from the execute [s]
  double steady_yaw_rate = 0.0;    ///< |r| at the end [rad/s]
  double steady_speed = 0.0;       ///< speed over ground at the end [m/s]
  double steady_turning_radius = 0.0;  ///< U/|r| at the end [m] (MSS turncircle.m's definition)
  double max_advance = 0.0;        ///< the largest along-heading distance from the execute [m]
  double max_transfer = 0.0;       ///< the largest across distance [m]
};

/// The zig-zag's indices (IMO MSC.137(76)): overshoot angles are how far the heading change
/// goes past ±heading_change after each reversal, the peaks located by a parabola through the
/// extreme sample and its neighbours. NaN where the trial ended first.
struct ZigzagIndices {
  double first_overshoot = 0.0;          ///< [rad]
  double second_overshoot = 0.0;         ///< [rad]
  double initial_turning_time = 0.0;     ///< execute to the first reversal [s]
  double first_overshoot_time = 0.0;     ///< execute to the first peak [s]
  double second_overshoot_time = 0.0;    ///< execute to the second peak [s]
  double first_reversal_time = 0.0;      ///< = initial_turning_time [s]
  double second_reversal_time = 0.0;     ///< execute to the second reversal [s]
};

/// The response to one heading step (docs/vessels.md, "Heading steps"): the change is from
/// the heading at the step to its ψ_ref, the interval from the step to the next one (or the
/// end). Times from the step [s]; NaN where the interval ended first.
struct HeadingStepIndices {
  double time = 0.0;                ///< of the step [s]
  double from_heading = 0.0;        ///< ψ at the step [rad]
  double to_heading = 0.0;          ///< ψ_ref [rad]
  double rise_time = 0.0;           ///< from 10 % to 90 % of the change [s] (crossings interpolated)
  double time_to_90_percent = 0.0;  ///< to 90 % of the change [s]
  /// How far the heading went past ψ_ref in the step's direction [rad], >= 0 (0: it never did).
  double overshoot = 0.0;
  /// The last time the heading was outside ψ_ref ± settling_band [s]: it stays inside after.
  double settling_time = 0.0;
  double max_tracking_error = 0.0;  ///< max |ψ − ψ_d| over the interval [rad]
  double max_yaw_input = 0.0;       ///< max |yaw input| over the interval [rad, or N m]
};

/// The band around ψ_ref of the heading steps' settling time [rad]: 1°, the resolution at
/// which a helmsman or a compass card reads a heading.
inline constexpr double heading_settling_band = 0.017453292519943295;

/// A trial's trajectory and its indices (those of its type; the others stay 0 or empty).
struct ManoeuvreResult {
  ManoeuvreParams params;
  std::vector<ManoeuvreSample> samples;  ///< every step, from 0 to the duration
  TrialOrigin origin;                    ///< what the indices are measured from
  TurningCircleIndices turning_circle;
  ZigzagIndices zigzag;
  std::vector<HeadingStepIndices> heading_steps;  ///< one per step, in order
};

/// Runs the trial `params` on the scenario's vessel in its environment (the yaw disturbance
/// and the sea), from `initial` at the vessel's nominal speed, with the scenario's step and
/// rudder limits. The path is not used; the controller only by the heading steps: its PID
/// (controller.omega_n, zeta, pid, the design model) and its reference model
/// (controller.reference), run as a digital autopilot at the step (docs/vessels.md).
/// @throws ParameterError if the scenario's vessel, environment or step, or `params`, are
/// invalid, or for heading steps the controller's design model is missing or its PID or
/// reference model invalid; RunStopped if stop_requested() ended it (sim/stop.hpp).
[[nodiscard]] ManoeuvreResult run_manoeuvre(const Scenario& scenario, const ManoeuvreParams& params);

/// What run_manoeuvre checks before it runs, for a caller that must refuse a trial before it
/// writes anything (the CLI, before it claims its output directory).
/// @throws ParameterError as run_manoeuvre does.
void validate_manoeuvre(const Scenario& scenario, const ManoeuvreParams& params);

/// The indices of a turning circle from its samples (execute at `execute_time` [s]).
[[nodiscard]] TurningCircleIndices turning_circle_indices(const std::vector<ManoeuvreSample>& samples,
                                                          double execute_time) noexcept;
/// The indices of a zig-zag from its samples and the heading change that reverses it [rad].
[[nodiscard]] ZigzagIndices zigzag_indices(const std::vector<ManoeuvreSample>& samples, double execute_time,
                                           double heading_change) noexcept;
/// The indices of each of `steps` from a heading-steps trial's samples.
[[nodiscard]] std::vector<HeadingStepIndices> heading_step_indices(const std::vector<ManoeuvreSample>& samples,
                                                                   const std::vector<HeadingStep>& steps);

}  // namespace trackline
