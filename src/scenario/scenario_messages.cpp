// The degrees warning of the scenario parser (its messages' format is
// scenario/reader_error.hpp's compose_message), one line each (docs/scenario-format.md, "Errors and limits").
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"

namespace trackline::io {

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
