// The messages of the scenario parser: "file:line:col: key.path: problem" (ScenarioError)
// and the degrees warning, one line each (docs/scenario-format.md, "Errors and limits").
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"

namespace trackline::io {

namespace scenario_parts {

std::string compose_message(const std::string& file, int line, int column, const std::string& key_path,
                            const std::string& problem) {
  std::string message = file;
  // An override is named by its whole text; one longer than a line (a generated list, a
  // pasted mistake) is cut at a UTF-8 character boundary, with its length.
  if (constexpr std::size_t kShown = 80; file.starts_with("--set ") && file.size() > kShown + 16) {
    std::size_t cut = kShown;
    while (cut > 0 && (static_cast<unsigned char>(file[cut]) & 0xC0) == 0x80) --cut;
    message = file.substr(0, cut) + "... (" + std::to_string(file.size() - 6) + " bytes)";
  }
  if (line > 0) message += ':' + std::to_string(line) + ':' + std::to_string(column);
  message += ": ";
  if (!key_path.empty()) message += key_path + ": ";
  message += problem;
  return detail::printable_text(message);
}

}  // namespace scenario_parts

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem)
    : std::runtime_error(scenario_parts::compose_message(file, line, column, key_path, problem)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

namespace scenario_parts {

/// The largest magnitude [deg] that the degrees warning reads as degrees: beyond a full
/// turn a value is no more plausible in degrees than in radians, and the warning would
/// mislead (1e6 is a mistake, not 1e6 degrees).
constexpr double kMaxPlausibleDegrees = 360.0;

void check_angle(ParseState& state, const std::string& path, double value) {
  if (std::isfinite(value) && std::abs(value) > 2.0 * std::numbers::pi && std::abs(value) <= kMaxPlausibleDegrees) {
    const Origin& o = state.origins[path];
    state.warnings[path] =
        compose_message(o.file, o.line, o.column, path, format_number(value) + " looks like degrees; the unit is rad");
  } else {
    state.warnings.erase(path);
  }
}

}  // namespace scenario_parts

}  // namespace trackline::io
