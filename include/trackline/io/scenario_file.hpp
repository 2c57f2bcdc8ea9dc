#pragma once
/// @file
/// Scenario files in YAML: strict parsing (unknown keys, duplicate keys, wrong types and
/// out-of-range values are errors naming file:line:col and the key path), `--set`
/// overrides, and writing a resolved or a commented default scenario.
/// Format reference: docs/scenario-format.md.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// An invalid scenario: bad YAML, unknown/duplicate key, wrong type, out-of-range value,
/// bad --set. `what()` is one line: "file:line:col: key.path: problem[ (did you mean 'x'?)]".
/// The CLI maps it to exit code 65.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }      ///< 1-based, 0 if unknown
  [[nodiscard]] int column() const noexcept { return column_; }  ///< 1-based, 0 if unknown
  [[nodiscard]] const std::string& key_path() const noexcept { return key_path_; }
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_, key_path_, problem_;
  int line_, column_;
};

/// A scenario file that does not exist or cannot be read. The CLI maps it to exit code 66.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed scenario and what the parser noticed on the way.
struct LoadedScenario {
  Scenario scenario;
  std::vector<std::string> notes;     ///< e.g. "controller.model omitted: the design model equals the vessel"
  std::vector<std::string> warnings;  ///< suspicious but valid, e.g. a value that looks like degrees
};

/// Parses scenario text. `file_name` is used in messages only. Each override is
/// "key.path=value" with the value parsed as YAML and applied after the file (a list
/// replaces the whole list). Keys absent from the text keep the library defaults.
/// @throws ScenarioError on any invalid content or override.
[[nodiscard]] LoadedScenario parse_scenario(std::string_view text, const std::string& file_name,
                                            const std::vector<std::string>& overrides = {});

/// Reads and parses a scenario file.
/// @throws InputError if the file is missing or unreadable; ScenarioError as parse_scenario.
[[nodiscard]] LoadedScenario load_scenario(const std::filesystem::path& file,
                                           const std::vector<std::string>& overrides = {});

/// The scenario as YAML that parse_scenario reads back to an identical Scenario; with
/// `comments`, each key carries its unit, meaning and source as a trailing comment.
[[nodiscard]] std::string to_yaml(const Scenario& scenario, bool comments = true);

/// A complete, commented scenario with every default, for controller `type`.
[[nodiscard]] std::string defaults_yaml(ControllerType type);

}  // namespace trackline::io
