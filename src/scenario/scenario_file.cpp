// Strict YAML scenario files (docs/scenario-format.md).
//
// The core's field tables (core/fields.hpp: key, unit, doc, source and accessor of every
// parameter, beside each params struct) are the only description of the keys: the reader,
// the resolved writer, the commented defaults, the --set overrides and the sweep's key paths
// (ScenarioTemplate::key) all walk them, so a key cannot be known to one of them and missing
// from another. The scenario files add only the YAML: positions, did-you-mean, the sine
// list's replace/patch semantics, the omitted design model and the units numbers are given in.
//
// One job a file (scenario_parts.hpp, what they share): this file, the public entry points
// (ScenarioTemplate, parse_scenario, load_scenario) and the --set overrides;
// scenario_reader.cpp reads YAML onto a Scenario, scenario_writer.cpp writes one,
// key_paths.cpp finds a value by its key path, scenario_rules.cpp checks the scenario once
// read, scenario_messages.cpp the units of numbers (kept, and suggested for a bare number).
#include "trackline/scenario/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io {

namespace {

using scenario_parts::Access;
using scenario_parts::fail;
using scenario_parts::joined_key_path;
using scenario_parts::KeyPath;
using scenario_parts::locate_in;
using scenario_parts::nest;
using scenario_parts::Origin;
using scenario_parts::ParseState;
using scenario_parts::Reader;
using scenario_parts::require_complete_sines;
using scenario_parts::resolve_design_model;
using scenario_parts::resolve_gains;
using scenario_parts::resolve_geography;
using scenario_parts::SetContext;
using scenario_parts::split_key_path;
using scenario_parts::validate;
using scenario_parts::wrap_initial_heading;

// ---- parsing ----------------------------------------------------------------------------

/// Applies one "key.path=value" override, through the same Reader as the file.
void apply_override(ParseState& state, Scenario& scenario, const std::string& text, detail::ErrorCollector* errors) {
  const Origin origin{"--set " + text, 0, 0};
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) fail(origin, "", "expected key.path=value");
  std::string path = text.substr(0, equals);
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  path.erase(std::find_if_not(path.rbegin(), path.rend(), space).base(), path.end());
  path.erase(path.begin(), std::find_if_not(path.begin(), path.end(), space));
  if (path.empty()) fail(origin, "", "expected key.path=value, got no key path");
  const KeyPath key = split_key_path(path, origin);
  path = joined_key_path(key);  // messages name the key by its one spelling

  // The same checks and dialect as a file (yaml_reader.hpp), and one document only.
  const YAML::Node value = detail::load_value_document(std::string_view(text).substr(equals + 1), origin, path);

  // "list[i]...": item i alone is read (Reader::indexed), the rest of the list untouched.
  Reader reader(state, origin.file, false, errors);
  if (key.indexed_segment)
    reader.indexed(key, 0, "", value, scenario);
  else
    reader.mapping(nest(key.segments, value), "", scenario);
}

}  // namespace

// ---- LoadedScenario -----------------------------------------------------------------------

namespace {
const Scenario& scenario_of(const std::variant<Validated<Scenario>, Scenario>& checked) {
  if (const auto* closed_loop = std::get_if<Validated<Scenario>>(&checked)) return **closed_loop;
  return std::get<Scenario>(checked);
}
}  // namespace

LoadedScenario::LoadedScenario(std::variant<Validated<Scenario>, Scenario> checked, std::vector<std::string> notes_,
                               std::vector<std::string> warnings_, std::vector<std::string> warning_keys_)
    : checked_(std::move(checked)),
      scenario(scenario_of(checked_)),
      notes(std::move(notes_)),
      warnings(std::move(warnings_)),
      warning_keys(std::move(warning_keys_)) {}

LoadedScenario::LoadedScenario(const LoadedScenario& other)
    : checked_(other.checked_),
      scenario(scenario_of(checked_)),
      notes(other.notes),
      warnings(other.warnings),
      warning_keys(other.warning_keys) {}

LoadedScenario::LoadedScenario(LoadedScenario&& other)
    : checked_(std::move(other.checked_)),
      scenario(scenario_of(checked_)),
      notes(std::move(other.notes)),
      warnings(std::move(other.warnings)),
      warning_keys(std::move(other.warning_keys)) {}

const Validated<Scenario>& LoadedScenario::validated() const {
  if (const auto* closed_loop = std::get_if<Validated<Scenario>>(&checked_)) return *closed_loop;
  throw std::logic_error("LoadedScenario::validated: the scenario was read for ScenarioUse::vessel_only, not "
                         "validated for a closed loop");
}

// ---- ScenarioTemplate ---------------------------------------------------------------------

struct ScenarioTemplate::State {
  std::string file;
  Scenario scenario;  ///< as read: the design model not yet resolved, not validated
  ParseState parse;
};

struct ScenarioTemplate::Key::Access {
  io::Access<Scenario> access;
};

ScenarioValue ScenarioTemplate::Key::value_in(const Scenario& scenario) const {
  if (!access_) throw std::invalid_argument("ScenarioTemplate::Key::value_in: an empty key");
  return access_->access.get(scenario);
}

ScenarioTemplate::ScenarioTemplate() : state_(std::make_unique<State>()) {}

ScenarioTemplate::ScenarioTemplate(std::string_view text, const std::string& file_name,
                                   const std::vector<std::string>& overrides)
    : state_(std::make_unique<State>()) {
  state_->file = file_name;
  // A text, syntax or dialect problem is the one error: nothing after it is meaningful.
  const YAML::Node document = detail::load_mapping_document(text, file_name, "scenario");
  // Every independent error at once (reader_error.hpp, scenario_max_errors): each entry, each
  // list item, each override on its own.
  detail::ErrorCollector errors;
  Reader(state_->parse, file_name, true, &errors).mapping(document, "", state_->scenario);
  for (const std::string& override_text : overrides)
    (void)errors.attempt([&] { apply_override(state_->parse, state_->scenario, override_text, &errors); });
  if (errors.empty()) return;  // values out of range are resolve()'s, after ScenarioTemplate::set
  // With them, the values out of range as the rules would refuse them (on the scenario as
  // far as it was read: each value is its key's alone).
  const Scenario& read = state_->scenario;
  for (ScenarioProblem& e : range_errors(state_->parse, read, file_name, [&] {
         (void)validate(state_->parse, read, file_name, ScenarioUse::vessel_only);
       }))
    errors.add(std::move(e));
  errors.throw_if_any();
}

ScenarioTemplate::ScenarioTemplate(const ScenarioTemplate& other) : state_(std::make_unique<State>(*other.state_)) {}

ScenarioTemplate& ScenarioTemplate::operator=(const ScenarioTemplate& other) {
  if (this != &other) state_ = std::make_unique<State>(*other.state_);
  return *this;
}

ScenarioTemplate::ScenarioTemplate(ScenarioTemplate&&) noexcept = default;
ScenarioTemplate& ScenarioTemplate::operator=(ScenarioTemplate&&) noexcept = default;
ScenarioTemplate::~ScenarioTemplate() = default;

ScenarioTemplate::Key ScenarioTemplate::key(const std::string& path) const {
  const Origin origin{"--set " + path, 0, 0};
  const KeyPath parsed = split_key_path(path, origin);
  Access<Scenario> access = locate_in(state_->scenario, parsed, 0, "", origin);
  Key key;
  key.path_ = joined_key_path(parsed);
  key.number_ = access.number;
  key.unit_ = access.unit;
  key.access_ = std::make_shared<const Key::Access>(Key::Access{std::move(access)});
  return key;
}

ScenarioTemplate& ScenarioTemplate::set(const Key& key, const ScenarioValue& value) {
  if (!key.access_) throw std::invalid_argument("ScenarioTemplate::set: an empty key");
  // Given as the override "path=value" would be: messages name it so.
  Origin& origin = state_->parse.origins[key.path_];
  origin = Origin{"--set " + key.path_ + "=" + yaml_scalar(value), 0, 0};
  SetContext context{state_->parse, origin, key.path_};
  key.access_->access.set(state_->scenario, value, context);
  return *this;
}

ScenarioTemplate& ScenarioTemplate::set_controller(ControllerType type) {
  state_->scenario.controller.type = type;
  state_->parse.origins["controller.type"] = Origin{"--set controller.type=" + std::string(to_string(type)), 0, 0};
  return *this;
}

LoadedScenario ScenarioTemplate::resolve(ScenarioUse use) const {
  // Every value out of its key's range at once, before the rules across keys (which stop at
  // the first): when the rules refuse the scenario, range_errors gives them all.
  std::optional<LoadedScenario> accepted;
  const std::vector<ScenarioProblem> out_of_range =
      range_errors(state_->parse, state_->scenario, state_->file, [&] { accepted.emplace(resolve_checked(use)); });
  if (!out_of_range.empty()) {
    detail::ErrorCollector errors;
    for (const ScenarioProblem& e : out_of_range) errors.add(e);
    errors.throw_if_any();
  }
  if (accepted) return std::move(*accepted);
  return resolve_checked(use);
}

LoadedScenario ScenarioTemplate::resolve_checked(ScenarioUse use) const {
  Scenario scenario = state_->scenario;
  std::vector<std::string> notes;
  resolve_geography(state_->parse, state_->file, scenario, notes);
  resolve_design_model(state_->parse, scenario, notes);
  resolve_gains(state_->parse, scenario);
  require_complete_sines(state_->parse, scenario);
  std::map<std::string, std::string> warnings = state_->parse.warnings;
  wrap_initial_heading(state_->parse, state_->file, scenario, warnings);
  // The numbers given with a unit, for the writer to write back as given.
  scenario.given_units = state_->parse.units;
  // The one check of the scenario (its refusal placed at the key), kept with it as its proof.
  std::variant<Validated<Scenario>, Scenario> checked = validate(state_->parse, scenario, state_->file, use);
  std::vector<std::string> warning_lines, warning_keys;
  for (auto& [path, warning] : warnings) {
    warning_lines.push_back(std::move(warning));
    warning_keys.push_back(path);
  }
  return LoadedScenario(std::move(checked), std::move(notes), std::move(warning_lines), std::move(warning_keys));
}

LoadedScenario parse_scenario(std::string_view text, const std::string& file_name,
                              const std::vector<std::string>& overrides, ScenarioUse use) {
  return ScenarioTemplate(text, file_name, overrides).resolve(use);
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                             ScenarioUse use) {
  return parse_scenario(detail::read_text_file(file, "scenario", scenario_max_bytes), file.string(), overrides, use);
}

}  // namespace trackline::io
