#pragma once
/// @file
/// Scenario files in YAML: strict parsing (unknown keys, duplicate keys, wrong types and
/// out-of-range values are errors naming file:line:col and the key path), `--set`
/// overrides, and writing a resolved or a commented default scenario.
/// Format reference: docs/scenario-format.md.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/scenario/reader_error.hpp"  // ScenarioError, InputError and the input limits, for users
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

class ScenarioTemplate;

/// A parsed, validated scenario and what the parser noticed on the way.
///
/// The scenario is validated once, here at the boundary: parse_scenario, load_scenario,
/// ScenarioTemplate::resolve and SweepSpec::case_scenario make it (Scenario::validate, the
/// refusal placed at the key), and it keeps that check as a Validated<Scenario>. Pass
/// `validated()` to simulate() and the study functions, which then check nothing again.
/// `scenario` reads it and cannot change it: a changed copy is a new Scenario, to be
/// validated again (Validated<Scenario>(changed)).
struct LoadedScenario {
  // `scenario` refers to this object's own scenario: a copy binds it anew, and nothing
  // assigns one (a reference is not rebound; read another scenario into a new object).
  LoadedScenario(const LoadedScenario& other);
  LoadedScenario(LoadedScenario&& other);
  LoadedScenario& operator=(const LoadedScenario&) = delete;
  LoadedScenario& operator=(LoadedScenario&&) = delete;
  ~LoadedScenario() = default;

  /// The scenario validated for a closed loop: what simulate(), plan_comparison and
  /// simulate_recorded take.
  /// @throws std::logic_error if it was read for ScenarioUse::vessel_only, which does not
  /// check the closed loop's rules.
  [[nodiscard]] const Validated<Scenario>& validated() const;
  /// What it was validated for (the `use` it was read with).
  [[nodiscard]] ScenarioUse use() const noexcept {
    return std::holds_alternative<Validated<Scenario>>(checked_) ? ScenarioUse::closed_loop : ScenarioUse::vessel_only;
  }

 private:
  friend class ScenarioTemplate;  // the one maker: resolve() validates
  /// A scenario validated for a closed loop, or one read for ScenarioUse::vessel_only (and
  /// validated so by Scenario::validate(ScenarioUse::vessel_only)).
  std::variant<Validated<Scenario>, Scenario> checked_;

  LoadedScenario(std::variant<Validated<Scenario>, Scenario> checked, std::vector<std::string> notes,
                 std::vector<std::string> warnings, std::vector<std::string> warning_keys);

 public:
  const Scenario& scenario;  ///< resolved: every key, the design model filled in; to read
  /// Facts worth showing, e.g. "controller.model omitted: the design model equals the vessel
  /// (K=0.707, T=0.332, alpha=0.001, speed=5)".
  std::vector<std::string> notes;
  /// Suspicious but valid, one line each in the ScenarioError format, e.g.
  /// "case.yaml:4:8: initial.psi: 4 rad is outside [-pi, pi]: wrapped to ...".
  std::vector<std::string> warnings;
  /// The key path each warning is about, in the order of `warnings` (a sweep counts them by key).
  std::vector<std::string> warning_keys;
};

/// Parses scenario text (docs/scenario-format.md). `file_name` is used in messages only.
/// Keys absent from the text keep the library defaults. Each override is "key.path=value",
/// applied in order after the file, with the value parsed as YAML: a mapping merges into the
/// section, a list replaces the whole list, and "list[i].key=value" changes one item.
/// controller.model keys given by neither are then taken from the vessel (and
/// `Scenario::controller_model_from_vessel` says whether all four were). Finally the
/// scenario is validated: `Scenario::validate()`, and the observer parameters of every
/// controller type, so the file stays valid under --set controller.type=...
/// @throws ScenarioError on any invalid content or override.
[[nodiscard]] LoadedScenario parse_scenario(std::string_view text, const std::string& file_name,
                                            const std::vector<std::string>& overrides = {},
                                            ScenarioUse use = ScenarioUse::closed_loop);

/// Reads and parses a scenario file.
/// @throws InputError if the file is missing or unreadable; ScenarioError as parse_scenario.
[[nodiscard]] LoadedScenario load_scenario(const std::filesystem::path& file,
                                           const std::vector<std::string>& overrides = {},
                                           ScenarioUse use = ScenarioUse::closed_loop);

/// A value given to one key: a number, or the text of a string or enumeration key
/// (controller.sold_start, name).
using ScenarioValue = std::variant<double, std::string>;

/// A scenario read once (text and overrides), from which variants are built by setting
/// values at key paths through the field tables, without reading text again: the cases of a
/// sweep. `resolve()` then does what parse_scenario does after the overrides, so
/// `ScenarioTemplate(text, file, overrides).set(key, v).resolve()` equals
/// `parse_scenario(text, file, overrides + {"key=v"})`, notes, messages and all (warnings
/// are those of the text and the overrides: a value set later draws none). Copyable; a copy
/// is independent.
class ScenarioTemplate {
 public:
  /// One value of the scenario, named by a key path ("vessel.K", "disturbance.sine[0].phase")
  /// and checked once by `key()`, to be set many times.
  class Key {
   public:
    Key() = default;
    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    /// True if the key takes a number, false for a text (a string or an enumeration).
    [[nodiscard]] bool is_number() const noexcept { return number_; }
    /// A number's SI unit ("rad", "m/s"; empty for a text): the units a value may be given
    /// in follow from it (core/quantity.hpp: a key in rad takes `35 deg`).
    [[nodiscard]] std::string_view unit() const noexcept { return unit_; }
    /// The key's value in `scenario`.
    [[nodiscard]] ScenarioValue value_in(const Scenario& scenario) const;

   private:
    friend class ScenarioTemplate;
    struct Access;
    std::string path_;
    bool number_ = false;
    std::string_view unit_{};               ///< from the core's tables (static storage)
    std::shared_ptr<const Access> access_;  ///< how to reach the value; immutable, shared by copies
  };

  /// The default scenario, as `parse_scenario("{}", "")` reads it.
  ScenarioTemplate();
  /// Reads `text` and applies `overrides` exactly as parse_scenario does, without resolving
  /// the design model or validating yet.
  /// @throws ScenarioError on invalid content or an invalid override (not on a rule that
  /// only `resolve()` checks). It carries every independent error (ScenarioError::errors(),
  /// at most scenario_max_errors, by position): each mapping entry (unknown or duplicate
  /// key, wrong type, bad unit), list item and override is read on its own, a section whose
  /// `type` is bad is skipped after that error, and, when there is any such error, the values
  /// out of their key's range are added. A text, syntax or YAML dialect problem, or a file
  /// too large, not UTF-8 or nested too deeply, is the one error.
  ScenarioTemplate(std::string_view text, const std::string& file_name, const std::vector<std::string>& overrides = {});
  ScenarioTemplate(const ScenarioTemplate& other);
  ScenarioTemplate& operator=(const ScenarioTemplate& other);
  ScenarioTemplate(ScenarioTemplate&&) noexcept;
  ScenarioTemplate& operator=(ScenarioTemplate&&) noexcept;
  ~ScenarioTemplate();

  /// The key at `path`, which must name one value (not a section or a list) of this
  /// scenario; a list item's index must be within the list. The messages are those of
  /// `--set path=...` (unknown key with "did you mean", index out of range), or "is a
  /// section, not a value: ..." / "is a list, not a value: ...".
  /// @throws ScenarioError whose file() is "--set path", key_path() the offending part.
  [[nodiscard]] Key key(const std::string& path) const;

  /// Sets `key` to `value`, as the override "path=value" would; an enumeration's text must
  /// be one of its names and a number key needs a number, or a text that is a number with a
  /// unit the key takes ("35 deg", core/quantity.hpp).
  /// @throws ScenarioError as the override would (key_path() is the key's path).
  ScenarioTemplate& set(const Key& key, const ScenarioValue& value);

  /// Sets controller.type, as the override "controller.type=..." would.
  ScenarioTemplate& set_controller(ControllerType type);

  /// Resolves the design model (the controller.model keys given by neither the text, the
  /// overrides nor set() are the vessel's) and validates, as parse_scenario does.
  /// @throws ScenarioError on a rule the scenario breaks: every value out of its key's range
  /// (core/fields.hpp's tables) at once; else the first rule across keys it breaks.
  [[nodiscard]] LoadedScenario resolve(ScenarioUse use = ScenarioUse::closed_loop) const;

 private:
  /// resolve() after the range check: the rules, each first-error-only.
  [[nodiscard]] LoadedScenario resolve_checked(ScenarioUse use) const;
  struct State;
  std::unique_ptr<State> state_;
};

/// The one spelling of the key path `path` (as --set, a sweep's set, grid and draws take
/// it): spaces around dots and brackets dropped, the index without leading zeros, so
/// "disturbance.sine [00] .amplitude" is "disturbance.sine[0].amplitude". The one function
/// every reader of key paths uses, so that two spellings are one key.
/// @throws ScenarioError (file "--set <path>") if `path` is not a key path.
[[nodiscard]] std::string canonical_key_path(const std::string& path);

/// `value` as YAML: the shortest text that reads back to the same double
/// (trackline::format_number), with YAML's .inf, -.inf and .nan for the specials. The one
/// place where a number is spelt for YAML: the scenario writer and the sweep overrides use it.
[[nodiscard]] std::string yaml_number(double value);

/// `value` as a YAML scalar that reads back as the same value: a number as yaml_number, a
/// text double-quoted (so "null", "1e3" or "a: b" stay texts).
[[nodiscard]] std::string yaml_scalar(const ScenarioValue& value);

/// The scenario as YAML with every key, which parse_scenario reads back to an identical
/// Scenario (doubles in their shortest round-trip form). With `comments`, each line carries
/// "# [unit] meaning (source)", where the source is that of the default value, and a value
/// that differs from the default names it. When `controller_model_from_vessel` is true the
/// design model is omitted (with comments: shown commented out), so that it is still taken
/// from the vessel on reading; it is assumed to equal the vessel then.
[[nodiscard]] std::string to_yaml(const Scenario& scenario, bool comments = true);

/// A complete, commented scenario with every default and controller.type = `type`; it parses
/// back to `Scenario{}` with that type. Used by `trackline defaults`.
[[nodiscard]] std::string defaults_yaml(ControllerType type);

}  // namespace trackline::io
