#pragma once
/// @file
/// The scenario as `trackline report`'s page shows it: in words, as a small table of the parts
/// in use, and in full with the parts in use open and the others collapsed. Built from the
/// parsed Scenario and its field tables (core/fields.hpp: keys, units, docs) and the
/// registries (which part a key belongs to, which sections a controller is assembled from),
/// never from the YAML text. Angles are shown in degrees (issue 25: figures and human tables
/// in degrees, data files in SI), labelled so.

#include <string>
#include <string_view>
#include <vector>

#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// One or two sentences: the vessel and its speed, the path (its sketch's title, waypoints and
/// length), the sea (the channels that act), the controller and its gains, the run (duration,
/// step, stop rule). `use` vessel_only (manoeuvre, identify) leaves out the path and the
/// controller, which those trials do not use.
[[nodiscard]] std::string scenario_in_words(const Scenario& scenario, ScenarioUse use);

/// A row of the scenario's table: the part ("vessel", "sea: current") and its settings in use
/// as people read them ("speed 7.72 m/s, max_rudder 40°, ...").
struct ScenarioRow {
  std::string part;
  std::string setting;
};

/// The table's rows: the vessel model and its parameters in use, the path, each channel of the
/// sea that acts, the rudder limits when finite, the controller and its gains, the simulation.
[[nodiscard]] std::vector<ScenarioRow> scenario_rows(const Scenario& scenario, ScenarioUse use);

/// Whether the controller of `scenario.controller.type` uses the `controller` section `key`
/// ("ndo", "fdo", "los", "reference", "pid", "speed"): a section is used when the controller's
/// Params, assembled from the sections (params_for), refuse it as invalid once its numbers are
/// NaN; `speed` when its `type` runs a speed loop. The sections embedded at `controller`'s top
/// level (the TLC keys, the connection) are every controller's.
[[nodiscard]] bool controller_uses_section(const Scenario& scenario, std::string_view key);

/// The resolved scenario as HTML: a `<details>` element per section, open for the parts in use
/// (the vessel of `vessel.type`, the path of `path.type`, the controller sections its type
/// uses, the sea channels that act) and closed for the rest, each key with its value (angles
/// also in degrees), unit and doc.
[[nodiscard]] std::string scenario_details_html(const Scenario& scenario, ScenarioUse use);

/// A number for people: 4 significant digits, an angle [rad] in degrees ("40°"), a rate of an
/// angle in °/s when `unit` is rad/s and `angle` is set.
[[nodiscard]] std::string shown_value(double value, std::string_view unit, bool angle);

}  // namespace trackline::io
