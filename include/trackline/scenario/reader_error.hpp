#pragma once
/// @file
/// What the strict readers (yaml_reader.hpp, json_reader.hpp, scenario_file.hpp) refuse and
/// how they say so: the input limits and the errors they throw. Here, with the readers,
/// rather than in scenario_file.hpp, so that a reader does not depend on the scenario format.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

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

/// An invalid scenario: bad YAML, unknown/duplicate key, wrong type, out-of-range value,
/// bad --set, a file too large, not UTF-8 text or nested too deeply. `what()` is one line,
/// "file:line:col: key.path: problem" (control characters and bytes that are not UTF-8
/// escaped, so it never carries raw bytes of the input), e.g.
/// "case.yaml:7:3: controller.omgea_n: unknown key (did you mean 'omega_n'?)". The position
/// is left out when unknown and the key path when there is none (a YAML syntax error). For
/// an override, `file()` is "--set key.path=value" and there is no position; `what()` cuts
/// an override longer than 96 bytes to its first 80 and its length.
/// The CLI maps it to exit code 65.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem);
  /// The file name given to the parser, or "--set key.path=value" for an override.
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }      ///< 1-based, 0 if unknown
  [[nodiscard]] int column() const noexcept { return column_; }  ///< 1-based, 0 if unknown
  /// The key path, e.g. "disturbance.sine[1].amplitude"; empty for a syntax error.
  [[nodiscard]] const std::string& key_path() const noexcept { return key_path_; }
  /// The message without file, position and key path, e.g. "-1 must be finite and > 0".
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_, key_path_, problem_;
  int line_, column_;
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
