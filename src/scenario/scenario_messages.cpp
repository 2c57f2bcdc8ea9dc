// The units of the scenario parser's numbers (core/quantity.hpp): the spelling kept for the
// writer, and the refusal of a bare number that is degrees written where radians go, with
// the degrees suggested (docs/scenario-format.md, "Units"; the message format is
// scenario/reader_error.hpp's compose_message).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"

namespace trackline::io::scenario_parts {

void note_unit(ParseState& state, const std::string& path, Quantity quantity) {
  if (quantity.unit.empty())
    state.units.erase(path);
  else
    state.units[path] = std::move(quantity);
}

std::optional<std::string> degrees_hint(const ParseState& state, const Scenario& scenario, const std::string& path,
                                        const std::string& problem) {
  if (state.units.contains(path) || !state.origins.contains(path)) return std::nullopt;
  std::optional<std::string> hint;
  (void)with_number_at(scenario, path, [&](const auto& field, const auto& owner) {
    const std::string_view degrees = degree_spelling(field.unit);
    const double value = field.get(owner);
    if (degrees.empty() || !std::isfinite(value) || field.range.contains(value)) return;
    // Only the range's own refusal: another rule about the key (the Otter has no rudder) stands.
    if (problem != format_number(value) + " " + field.range.message(value, field.unit)) return;
    const QuantityRead as_degrees = parse_quantity(format_number(value) + " " + std::string(degrees), field.unit);
    if (!as_degrees.quantity || !field.range.contains(as_degrees.quantity->value)) return;
    // The range is the one rule (the field's table); the message only adds the reading.
    const std::string si = field.unit == "rad" ? std::string("radians") : "in " + std::string(field.unit);
    hint = format_number(value) + " cannot be " + si + ": it " + field.range.message(value, field.unit) + "; write `" +
           quantity_text(value, degrees) + "` for degrees";
  });
  return hint;
}

}  // namespace trackline::io::scenario_parts
