// The rules a scenario is checked against once it is read, file and overrides: the design
// model taken from the vessel, complete sine items, the initial heading wrapped, and
// Scenario::validate with its refusal placed at the key that caused it.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"
#include "trackline/sim/gain_design.hpp"

namespace trackline::io::scenario_parts {

/// controller.model keys not given are the Nomoto vessel's, after all overrides (so --set
/// vessel.K moves an omitted design model too). Another vessel type has no Nomoto parameters
/// to give: a design model given in part is refused, one not given at all is refused by
/// Scenario::validate with the advice to identify one.
void resolve_design_model(const ParseState& state, Scenario& scenario, std::vector<std::string>& notes) {
  std::vector<std::string> taken;
  std::string values;
  std::size_t keys = 0;
  // The vessel's own Nomoto parameters, for a model that is one (VesselWithDesignModel).
  const std::optional<NomotoParams> own_model = scenario.vessel.design_model();
  const bool nomoto_vessel = own_model.has_value();
  scenario.controller_model_inherited = 0;
  for_each_field(scenario.controller.tlc.model, [&](const auto& field, NomotoParams& model) {
    if constexpr (field_kinds::is_a<field_t<decltype(field)>, NumberField>) {
      const std::size_t index = keys++;
      const std::string path = join(std::string(kDesignModelPath), field.key);
      if (state.origins.contains(path)) return;
      taken.push_back(path);
      scenario.controller_model_inherited |= static_cast<std::uint8_t>(1u << index);
      if (!nomoto_vessel) return;
      field.set(model, field.get(*own_model));
      values += (values.empty() ? "" : ", ") + std::string(field.key) + '=' + format_number(field.get(*own_model));
    }
  });
  scenario.controller_model_from_vessel = taken.size() == keys;
  if (!nomoto_vessel && scenario.controller_model_from_vessel) {
    notes.push_back(std::string(kDesignModelPath) + " omitted: the " + std::string(to_string(scenario.vessel.type)) +
                    " vessel has no Nomoto parameters to take it from");
    return;
  }
  if (!nomoto_vessel && !taken.empty() && !scenario.controller_model_from_vessel)
    throw ParameterError(taken.front(), "is required when vessel.type is " + std::string(to_string(scenario.vessel.type)) +
                                            " and controller.model is given: the design model has no vessel to take "
                                            "it from (" + comma_list(taken) + " missing)");
  if (scenario.controller_model_from_vessel)
    notes.push_back(std::string(kDesignModelPath) + " omitted: " + std::string(scenario.vessel.design_model_origin()) + " (" + values + ")");
  else if (!taken.empty())
    notes.push_back(comma_list(taken) + " omitted: taken from the vessel (" + values + ")");
}

void resolve_gains(const ParseState& state, Scenario& scenario) {
  (void)derive_scenario_gains(
      scenario, [&](std::string_view key) { return state.origins.contains("controller." + std::string(key)); });
}

/// A sine item that leaves out its amplitude or frequency is refused: without an amplitude
/// it adds nothing, without a frequency it is the constant A sin(phi), so the item is a
/// mistake either way (it was a warning, which a sweep's log buries). The item's position
/// is the file's or the override's that gave it last. A left-out phase is the usual phi = 0.
void require_complete_sines(const ParseState& state, const Scenario& scenario) {
  const std::string list_path = "disturbance.sine";
  for (std::size_t i = 0; i < scenario.disturbance.sine.size(); ++i) {
    const std::string item_path = list_path + '[' + std::to_string(i) + ']';
    const auto item = state.origins.find(item_path);
    if (item == state.origins.end()) continue;  // not from this parse
    const auto require = [&](std::string_view key, std::string_view consequence) {
      const std::string path = join(item_path, key);
      if (!state.origins.contains(path))
        fail(item->second, path, "is missing: without it " + std::string(consequence) + " (give it, or remove the item)");
    };
    require("amplitude", "the item adds nothing");
    require("frequency", "the item is the constant amplitude * sin(phase), not a sine wave");
  }
}

/// An initial heading beyond +-pi [rad] is wrapped into [-pi, pi] with a warning: the
/// controllers regulate the heading error without wrapping it, so psi = 6 rad steered a full
/// turn back to 6 - 2 pi's direction. +-pi themselves are kept: the same heading, and the
/// sign the user chose picks the turn. Beyond a full turn, |psi| > 2 pi, the value is no
/// heading in rad (signed_angle_range): Scenario::validate refuses it, with the degrees.
void wrap_initial_heading(const ParseState& state, const std::string& file, Scenario& scenario,
                          std::map<std::string, std::string>& warnings) {
  double& psi = scenario.initial.psi;
  if (!(std::abs(psi) > std::numbers::pi && signed_angle_range.contains(psi))) return;
  const double given = psi;
  psi = std::remainder(given, 2.0 * std::numbers::pi);  // in [-pi, pi]
  const std::string path = "initial.psi";
  const auto given_at = state.origins.find(path);
  const Origin o = given_at != state.origins.end() ? given_at->second : Origin{file, 0, 0};
  const std::string wrapped = format_number(given) + " rad is outside [-pi, pi]: wrapped to " + format_number(psi) +
                              " rad, the same heading (otherwise the vessel turns a full circle)";
  warnings[path] = compose_message(o.file, o.line, o.column, path, wrapped);
}

namespace {

/// The nearest key path (itself, else an ancestor) that was given, for positions.
Origin origin_of(const ParseState& state, std::string path, const std::string& file) {
  while (!path.empty()) {
    if (const auto it = state.origins.find(path); it != state.origins.end()) return it->second;
    const std::size_t cut = path.find_last_of(".[");
    path.resize(cut == std::string::npos ? 0 : cut);
  }
  return Origin{file, 0, 0};
}

/// How recently a key was given: 0 not at all (its default), 1 in the file, 2 by an override.
int given_rank(const ParseState& state, const std::string& path) {
  const auto it = state.origins.find(path);
  if (it == state.origins.end()) return 0;
  return it->second.file.str().starts_with("--set ") ? 2 : 1;
}

/// The key paths a step bound's mode names ("the path mode k U_n (controller.k and
/// controller.model.speed)"): every word that starts with a section's name and a dot.
std::vector<std::string> keys_named_in(std::string_view mode) {
  std::vector<std::string> keys;
  const auto key_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.'; };
  for (std::size_t i = 0; i < mode.size();) {
    if (!key_char(mode[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < mode.size() && key_char(mode[end])) ++end;
    std::string word(mode.substr(i, end - i));
    while (!word.empty() && word.back() == '.') word.pop_back();
    for (std::string_view section : {"vessel.", "controller.", "rudder.", "simulation."})
      if (word.starts_with(section) && word.size() > section.size()) keys.push_back(word);
    i = end;
  }
  return keys;
}

/// The key a step bound's refusal blames: simulation.step, unless a key of the limiting mode
/// was given more recently (an override of controller.zeta over a file's step, a file's
/// controller.k over the default step). Then that key is what made the step too large.
std::string step_bound_culprit(const ParseState& state, const Scenario& scenario, ScenarioUse use) {
  const std::string step_path = "simulation.step";
  const ControllerParams resolved = scenario.resolved_controller();
  const StepBound bound = use == ScenarioUse::closed_loop
                              ? SimulationParams::stability_bound(scenario.vessel, resolved)
                              : scenario.vessel.step_bound();
  std::string culprit = step_path;
  int rank = given_rank(state, step_path);
  for (const std::string& key : keys_named_in(bound.mode)) {
    // A design-model key left out is the vessel's: vessel.speed moved controller.model.speed.
    std::string given = key;
    if (key.starts_with("controller.model.") && !state.origins.contains(key))
      given = "vessel." + key.substr(std::string_view("controller.model.").size());
    if (const int r = given_rank(state, given); r > rank) {
      culprit = given;
      rank = r;
    }
  }
  return culprit;
}

}  // namespace

std::vector<ScenarioProblem> range_errors(const ParseState& state, const Scenario& scenario, const std::string& file,
                                          const std::function<void()>& check) {
  std::vector<ScenarioProblem> found;
  for_each_number(scenario, [&](const std::string& path, const auto& field, const auto& owner) {
    if (!state.origins.contains(path)) return;  // a default is in range
    const double value = field.get(owner);
    if (field.range.contains(value)) return;
    // As validate() words the range's refusal (throw_out_of_range, "where = " cut off).
    std::string problem = format_number(value) + " " + field.range.message(value, field.unit);
    if (std::optional<std::string> degrees = degrees_hint(state, scenario, path, problem))
      problem = std::move(*degrees);
    const Origin at = origin_of(state, path, file);
    found.push_back(ScenarioProblem{at.file, at.line, at.column, path, std::move(problem)});
  });
  if (found.empty()) return found;
  try {
    check();
  } catch (const ScenarioError& refusal) {
    const auto same = std::find_if(found.begin(), found.end(),
                                   [&](const ScenarioProblem& e) { return e.key_path == refusal.key_path(); });
    ScenarioProblem first{refusal.file(), refusal.line(), refusal.column(), refusal.key_path(), refusal.problem()};
    if (same != found.end())
      *same = std::move(first);
    else if (found.size() == 1)
      found.front() = std::move(first);
    return found;
  }
  return {};
}

/// Scenario::validate. It checks the parameters of every controller type, not only those
/// `controller.type` uses (ControllerParams::validate), so the file stays valid under
/// --set controller.type=...
std::variant<Validated<Scenario>, Scenario> validate(const ParseState& state, const Scenario& scenario,
                                                     const std::string& file, ScenarioUse use) {
  try {
    if (use == ScenarioUse::closed_loop) return Validated<Scenario>(scenario);
    scenario.validate(use);
    return scenario;
  } catch (const ParameterError& e) {
    // ParameterError says "where = value rule"; the key path is already in our prefix.
    std::string problem = e.what();
    if (const std::string prefix = e.where() + " = "; problem.starts_with(prefix)) problem.erase(0, prefix.size());
    if (e.where() == "simulation.step" && problem.find("RK4 stability bound") != std::string::npos) {
      if (const std::string culprit = step_bound_culprit(state, scenario, use); culprit != e.where())
        fail(origin_of(state, culprit, file), culprit,
             "gives an RK4 step bound below simulation.step = " + format_number(scenario.simulation.step) +
                 " s: the step " + problem + "; change this value or lower simulation.step");
    }
    if (std::optional<std::string> degrees = degrees_hint(state, scenario, e.where(), problem))
      problem = std::move(*degrees);
    fail(origin_of(state, e.where(), file), e.where(), problem);
  }
}

}  // namespace trackline::io::scenario_parts
