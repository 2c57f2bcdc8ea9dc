#pragma once
/// @file
/// The design rule (control/design.hpp, docs/tuning.md) applied to a scenario: its design
/// model, the yaw input's limits of its vessel and rudder, and which gains it derives.

#include "trackline/control/design.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline {

/// The limits of the yaw input the scenario's controllers command: the scenario's `rudder`
/// and the vessel's own (a ship's servo angle and rate, the Otter's allocation's largest yaw
/// moment at its surge force). `scenario.vessel` must be valid.
[[nodiscard]] YawInputLimits yaw_input_limits(const Scenario& scenario);

/// Whether the scenario's gain `key` (design.hpp's gain_keys) was derived by the rule
/// (Scenario::controller_gains_derived).
[[nodiscard]] bool gain_derived(const Scenario& scenario, std::string_view key) noexcept;

/// The rule on the scenario's resolved design model and limits, deriving the gains that
/// Scenario::controller_gains_derived marks (the others "given"). The scenario must be valid
/// for a closed loop.
[[nodiscard]] GainDesign scenario_gain_design(const Scenario& scenario);

/// With `controller.gains: derived`, derives every gain for which `given(key)` is false and
/// records which in Scenario::controller_gains_derived; with `given`, clears that record.
/// Returns false (and changes nothing) when the vessel or the design model is not valid or
/// missing: Scenario::validate then says why.
bool derive_scenario_gains(Scenario& scenario, const std::function<bool(std::string_view key)>& given);

}  // namespace trackline
