#pragma once
/// @file
/// What the strict readers (yaml_reader.hpp, json_reader.hpp, scenario_file.hpp) refuse and
/// how they say so: the input limits and the errors they throw. Here, with the readers,
/// rather than in scenario_file.hpp, so that a reader does not depend on the scenario format.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackline::io {

/// The largest scenario file accepted, in bytes (1 MiB); a larger one is refused before it is
/// read. A scenario is a few kB, and yaml-cpp needs about 240 bytes of memory per byte of a
/// long flow list, so this bounds a parse at about 250 MB and 2.5 s (docs/scenario-format.md,
/// "Errors and limits").
inline constexpr std::uintmax_t scenario_max_bytes = 1u << 20;

/// The deepest nesting of collections accepted, the top-level mapping counting as one
/// (disturbance.sine[i] is the deepest a scenario needs: 4). Deeper input is refused before
/// yaml-cpp, which recurses once per level, sees it.
inline constexpr int scenario_max_nesting = 64;

/// The most values (scalars, lists and mappings) one YAML input may hold: a scenario file, a
/// sweep spec or one --set value. Counted by an event pass before yaml-cpp builds a node
/// (some 500 bytes each), so that a 1 MiB flow list of `0,0,...` (500,000 values) cannot
/// take 250 MB, or 640 MB as a sweep spec's `set` that is parsed a second time as an
/// override. The shipped scenarios hold at most a few hundred; 100,000 is a route of 30,000
/// waypoints (docs/scenario-format.md, "Errors and limits"; docs/reliability.md, section 11).
inline constexpr std::size_t scenario_max_values = 100'000;

/// The most errors one ScenarioError carries (and `check`/`run` print) from one scenario file
/// and its overrides. 20 fills a terminal screen with the summary line and covers a file
/// rewritten by hand or an old file against renamed keys (a dozen changes at most), while a
/// file that is wrong throughout (the wrong kind of file, keys of another tool) still gives
/// one screen, not 500 lines; the count of all that were found is kept
/// (docs/scenario-format.md, "Errors and limits").
inline constexpr std::size_t scenario_max_errors = 20;

/// One problem of a scenario, as ScenarioError reports it ("file:line:col: key.path: problem").
struct ScenarioProblem {
  std::string file;      ///< the file name, or "--set key.path=value" for an override
  int line = 0;          ///< 1-based, 0 if unknown
  int column = 0;        ///< 1-based, 0 if unknown
  std::string key_path;  ///< empty for a syntax error
  std::string problem;   ///< without file, position and key path
};

/// An invalid scenario: bad YAML, unknown/duplicate key, wrong type, out-of-range value,
/// bad --set, a file too large, not UTF-8 text or nested too deeply. `what()` is one line,
/// "file:line:col: key.path: problem" (control characters and bytes that are not UTF-8
/// escaped, so it never carries raw bytes of the input), e.g.
/// "case.yaml:7:3: controller.omgea_n: unknown key (did you mean 'omega_n'?)". The position
/// is left out when unknown and the key path when there is none (a YAML syntax error). For
/// an override, `file()` is "--set key.path=value" and there is no position; `what()` cuts
/// an override longer than 96 bytes to its first 80 and its length.
/// The CLI maps it to exit code 65.
///
/// The scenario reader reports every independent error of a file and its overrides at once
/// (each mapping entry, list item and override; scenario_file.hpp says which): errors()
/// holds them in position order, at most scenario_max_errors, and error_count() how many
/// were found. file(), line(), column(), key_path(), problem() and what() are the first's, so
/// a caller that knows one error reads the first; report() gives all of them.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem);
  /// Several errors, shown in the order given (the first is what() and the accessors'): at
  /// most scenario_max_errors of them are kept; `found` (at least errors.size()) is how many
  /// there were. `errors` must not be empty.
  ScenarioError(std::vector<ScenarioProblem> errors, std::size_t found);
  /// The file name given to the parser, or "--set key.path=value" for an override.
  [[nodiscard]] const std::string& file() const noexcept { return errors_.front().file; }
  [[nodiscard]] int line() const noexcept { return errors_.front().line; }      ///< 1-based, 0 if unknown
  [[nodiscard]] int column() const noexcept { return errors_.front().column; }  ///< 1-based, 0 if unknown
  /// The key path, e.g. "disturbance.sine[1].amplitude"; empty for a syntax error.
  [[nodiscard]] const std::string& key_path() const noexcept { return errors_.front().key_path; }
  /// The message without file, position and key path, e.g. "-1 must be finite and > 0".
  [[nodiscard]] const std::string& problem() const noexcept { return errors_.front().problem; }
  /// Every error kept, the first being the accessors' above; one for most errors.
  [[nodiscard]] const std::vector<ScenarioProblem>& errors() const noexcept { return errors_; }
  /// How many errors were found: errors().size(), or more when they were cut to
  /// scenario_max_errors.
  [[nodiscard]] std::size_t error_count() const noexcept { return found_; }
  /// what() for one error; for several, one line per error as what() gives it, then "N
  /// errors", or "first 20 of N errors shown" when cut. What the CLI prints and the Python
  /// ScenarioError's message.
  [[nodiscard]] std::string report() const;

 private:
  std::vector<ScenarioProblem> errors_;  ///< never empty: the first is what() and the accessors'
  std::size_t found_;
};

/// A scenario file that does not exist or cannot be read (a directory cannot):
/// "cannot read scenario 'path': No such file or directory". The CLI maps it to exit code 66.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// "file:line:col: key.path: problem" as ScenarioError::what() gives it (and the scenario's
/// warnings): the position left out when line is 0, the key path when empty, an override's
/// text cut past a line, every byte printable.
[[nodiscard]] std::string compose_message(const std::string& file, int line, int column, const std::string& key_path,
                                          const std::string& problem);
}  // namespace detail

}  // namespace trackline::io
