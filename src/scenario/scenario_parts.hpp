#pragma once
/// @file
/// What the parts of the scenario file code share (src/scenario/scenario_file.cpp and the
/// files beside it, one job each: scenario_messages.cpp, scenario_reader.cpp,
/// scenario_writer.cpp, key_paths.cpp, scenario_rules.cpp). Private to src/scenario: not
/// installed, not an API. In namespace `scenario_parts`, so that these names (fail, join,
/// Reader, ...) cannot meet another file's of the same name in trackline::io.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io::scenario_parts {

using detail::describe;
using detail::Origin;
using detail::YamlReader;

// ---- messages (scenario_messages.cpp) ------------------------------------------------------

/// "file:line:col: key.path: problem" (scenario/reader_error.hpp).
using detail::compose_message;

/// The one way the parser reports an invalid scenario.
[[noreturn, gnu::cold]] inline void fail(const Origin& at, std::string key_path, std::string problem) {
  YamlReader::fail(at, std::move(key_path), std::move(problem));
}

/// A list of names, for the messages.
template <class Range>
std::string comma_list(const Range& names) {
  const std::vector<std::string_view> views(std::begin(names), std::end(names));
  return detail::comma_list(views);
}

inline std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + '.' + std::string(key);
}

/// What the parser learns across the file and the overrides.
struct ParseState {
  std::map<std::string, Origin> origins;        ///< key path -> where it was last given
  std::map<std::string, std::string> warnings;  ///< key path -> warning; a later value replaces it
  /// key path -> the number as given with a unit ("35 deg"); a bare value given later erases
  /// it. Becomes Scenario::given_units, which the writer writes back.
  std::map<std::string, Quantity> units;
};

/// Records `quantity`, just set at `path`, as the spelling to write back (or forgets the
/// path's spelling for a bare number).
void note_unit(ParseState& state, const std::string& path, Quantity quantity);

/// The refusal of a bare number that cannot be in the field's SI unit but fits it in
/// degrees ("35 cannot be radians: it must be ...; write `35 deg` for degrees"), for the
/// number at `path` of `scenario` that Scenario::validate refused with `problem` ("35 must
/// be ..."); nullopt when `problem` is not the range's refusal (another rule about the key),
/// the degrees would not fit either, the value was given with a unit, or the field takes no
/// degrees.
std::optional<std::string> degrees_hint(const ParseState& state, const Scenario& scenario, const std::string& path,
                                        const std::string& problem);

// ---- key paths (key_paths.cpp) -----------------------------------------------------------

/// "a.b[2].c" as segments; `index` of the one segment that carries "[n]", if any.
struct KeyPath {
  std::vector<std::string> segments;
  std::optional<std::size_t> indexed_segment;
  std::size_t index = 0;
};

/// Splits a key path into segments. Spaces around the dots and brackets and leading zeros of
/// the index are not part of the key: "sine [00] . amplitude" is "sine[0].amplitude", so
/// that every spelling of one key is one key (canonical_key_path).
KeyPath split_key_path(const std::string& path, const Origin& origin);

/// The one spelling of a split key path: "a.b[2].c".
std::string joined_key_path(const KeyPath& key);

/// What setting one value needs besides the value: where the setting was given (for
/// messages) and the state it updates.
struct SetContext {
  ParseState& state;
  const Origin& origin;
  const std::string& path;
};

/// How to reach one value of a struct `S` found by its key path (ScenarioTemplate::key).
template <class S>
struct Access {
  bool number = false;
  std::string_view unit{};  ///< of a number: its SI unit (the units it may be given in, core/quantity.hpp)
  std::function<void(S&, const ScenarioValue&, SetContext&)> set;
  std::function<ScenarioValue(const S&)> get;
};

/// `inner` (an access within the member that `member`, callable on S& and const S&,
/// selects) as an access of `S`.
template <class S, class T, class Member>
Access<S> within(Access<T> inner, Member member) {
  return Access<S>{inner.number, inner.unit,
                   [set = inner.set, member](S& s, const ScenarioValue& v, SetContext& c) { set(member(s), v, c); },
                   [get = inner.get, member](const S& s) { return get(member(s)); }};
}

// ---- walking the core's field tables -------------------------------------------------------
//
// The keys, units, docs and sources are the core's (core/fields.hpp, the tables beside each
// params struct); io adds only the YAML: how each kind of field is read, written and reached
// by a key path.

namespace field_kinds = ::trackline::detail;  // is_a, member

template <class F>
using field_t = std::remove_cvref_t<F>;

/// The keys of `object`'s table (embedded structs' keys spliced in), in file order.
template <class S>
std::vector<std::string_view> keys_of(const S& object) {
  std::vector<std::string_view> keys;
  for_each_field(object, [&](const auto& field, const auto&) { keys.push_back(field.key); });
  return keys;
}

/// The scenario spelling of a choice's value ("?" if it is not one of the field's values).
template <class S, class E>
std::string_view name_of(const ChoiceField<S, E>& field, E value) {
  return field.contains(value) ? field.name(value) : std::string_view("?");
}

/// The value of `field` named `name`, else "'name' is not one of ..." at `origin`.
template <class S, class E>
E choose(const ChoiceField<S, E>& field, const std::string& name, const Origin& origin, const std::string& path) {
  std::vector<std::string_view> valid;
  for (const E& value : field.values) {
    if (field.name(value) == name) return value;
    valid.push_back(field.name(value));
  }
  const auto hint = detail::closest_name(name, valid);
  fail(origin, path,
       "'" + name + "' is not one of " + comma_list(valid) + (hint ? " (did you mean '" + *hint + "'?)" : ""));
}

/// The access to the value that segments i... of `key` name below `current`; an unknown key
/// is an error with "did you mean". Instantiated for Scenario in key_paths.cpp.
template <class S>
Access<S> locate_in(const S& current, const KeyPath& key, std::size_t i, const std::string& parent,
                    const Origin& origin);
extern template Access<Scenario> locate_in<Scenario>(const Scenario& current, const KeyPath& key, std::size_t i,
                                                     const std::string& parent, const Origin& origin);

// ---- reader (scenario_reader.cpp) ---------------------------------------------------------

/// `segments` as nested single-key mappings around `value` (`value` itself for none).
YAML::Node nest(std::span<const std::string> segments, const YAML::Node& value);

/// Converts one YAML document (the file, or one override) onto a Scenario through the
/// strict YamlReader. Every key it accepts is recorded with its origin, for the messages of
/// later checks. The member templates are defined in scenario_reader.cpp, which instantiates
/// mapping() and indexed() for Scenario, the one target read from outside it.
class Reader {
 public:
  /// `positions`: false for an override, whose nodes are reported as the override as a whole.
  /// With `errors`, the independent parts (each mapping entry, each list item) are read on
  /// their own, their errors recorded there (scenario_file.hpp, ScenarioTemplate).
  Reader(ParseState& state, detail::SourceName source, bool positions, detail::ErrorCollector* errors = nullptr);

  /// Reads `node` as a mapping of the keys of S's table onto `target`; keys absent keep
  /// their current value. Unknown and duplicate keys are errors.
  template <class S>
  void mapping(const YAML::Node& node, const std::string& path, S& target);

  /// Reads the override "list[i].rest=value" (`key`, `value`) onto `target`: walks the
  /// field tables (segments i... of `key`, below `parent`) to the list and reads `value`
  /// onto its item alone, through the same reads as a file. Instantiated for Scenario.
  template <class S>
  void indexed(const KeyPath& key, std::size_t i, const std::string& parent, const YAML::Node& value, S& target);

 private:
  [[nodiscard]] Origin at(const YAML::Mark& mark) const;
  [[nodiscard]] Origin at_value(const YAML::Node& value, const std::string& path) const;
  [[nodiscard]] std::string text(const YAML::Node& value, const std::string& path) const;

  template <class S>
  void read(const NumberField<S>& field, const YAML::Node& value, const std::string& path, S& owner);
  template <class S, class E>
  void read(const ChoiceField<S, E>& field, const YAML::Node& value, const std::string& path, S& owner);
  template <class S>
  void read(const TextField<S>& field, const YAML::Node& value, const std::string& path, S& owner);
  template <class S, class T>
  void read(const SectionField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner);
  template <class S, class T>
  void read(const CoordinatesField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner);
  template <class S, class T>
  void read(const ListField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner);

  template <class S, class T>
  void item(const ListField<S, T>& field, const KeyPath& key, const std::string& path, const YAML::Node& value,
            S& owner);
  template <class S, class T>
  void item(const CoordinatesField<S, T>& field, const KeyPath& key, const std::string& path, const YAML::Node& value,
            S& owner);
  std::string item_path_of(const KeyPath& key, const std::string& list_path, std::size_t size, const YAML::Node& value);

  std::array<double, 2> point(const YAML::Node& value, const std::string& path);
  void forget_items(const std::string& list_path);
  void forget_item(const std::string& item_path);

  ParseState& state_;
  YamlReader yaml_;
};

extern template void Reader::mapping<Scenario>(const YAML::Node& node, const std::string& path, Scenario& target);
extern template void Reader::indexed<Scenario>(const KeyPath& key, std::size_t i, const std::string& parent,
                                               const YAML::Node& value, Scenario& target);

// ---- writer (scenario_writer.cpp) ---------------------------------------------------------

constexpr std::string_view kDesignModelPath = "controller.model";

/// Double-quoted YAML string that reads back as `text` (scenario_writer.cpp says how).
std::string quote(std::string_view text);

/// `scenario` as block YAML, every key of the core's tables in their order; with `comments`,
/// "[unit] doc (source)" on each line. `model_from_vessel`: the design model is omitted
/// (commented out with comments); `inherited`: Scenario::controller_model_inherited, the
/// design-model keys taken from the vessel (written as comments, or left out).
std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel, std::uint8_t inherited = 0);

// ---- rules after reading (scenario_rules.cpp) -----------------------------------------------

/// controller.model keys not given are the Nomoto vessel's, after all overrides.
void resolve_design_model(const ParseState& state, Scenario& scenario, std::vector<std::string>& notes);
/// controller.gains: derived sets each gain key not given (file or override) by the design
/// rule (sim/gain_design.hpp, docs/tuning.md), after the design model is resolved
/// (`trackline design` lists them with their reasons).
void resolve_gains(const ParseState& state, Scenario& scenario);

/// A geographic path (path.frame geodetic, path.file) into metres at path.origin, frame
/// `ned` (geography.cpp; docs/scenario-format.md, "Geographic routes"): before validation.
void resolve_geography(const ParseState& state, const std::string& file, Scenario& scenario,
                       std::vector<std::string>& notes);

/// A sine item that leaves out its amplitude or frequency is refused.
void require_complete_sines(const ParseState& state, const Scenario& scenario);

/// An initial heading beyond +-pi [rad] is wrapped into [-pi, pi] with a warning.
void wrap_initial_heading(const ParseState& state, const std::string& file, Scenario& scenario,
                          std::map<std::string, std::string>& warnings);

/// The numbers given (file or override, as recorded in `state`) that are outside their
/// field's range (core/fields.hpp), each as Scenario::validate words it (with the degrees
/// hint of a bare angle), at the key: what the reader reports beside its own errors, since a
/// value out of range is independent of every other key. Only when `check` (the rules,
/// Scenario::validate among them) refuses the scenario too, so that no scenario it accepts is
/// refused (a key of a part the section's type does not use is not checked); its refusal
/// replaces the entry of the key it names, or the one entry, so that a single mistake reads
/// exactly as the rules say it. None if `check` accepts.
std::vector<ScenarioProblem> range_errors(const ParseState& state, const Scenario& scenario, const std::string& file,
                                          const std::function<void()>& check);

/// Scenario::validate, its refusal as a ScenarioError at the key's position: a
/// Validated<Scenario> for ScenarioUse::closed_loop, the scenario as it is for vessel_only
/// (whose check is not a closed loop's).
std::variant<Validated<Scenario>, Scenario> validate(const ParseState& state, const Scenario& scenario,
                                                     const std::string& file, ScenarioUse use);

}  // namespace trackline::io::scenario_parts
