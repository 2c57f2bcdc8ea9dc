#pragma once
/// @file
/// Numbers written with a unit: "35 deg", "35°", "35deg", "0.61 rad", "5 deg/s". The units
/// a field takes follow from its SI unit (NumberInfo::unit, core/fields.hpp), so that no
/// table states them: a field in rad takes rad, deg and °; one in rad/s takes rad/s, deg/s
/// and °/s; every other field takes a bare number only. A bare number is in the field's SI
/// unit. What the scenario reader, the sweep specs and the Python bindings read values with
/// (docs/scenario-format.md, "Units"). Standard library only.

#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace trackline {

/// One degree [rad]: x deg is x * degree rad (the factor Python's math.radians uses, so that
/// `35 deg` reads as math.radians(35) = 0.6108652381980153).
inline constexpr double degree = std::numbers::pi / 180.0;

/// A unit a number may be written in: its spelling, the SI unit of the fields that take it,
/// and the factor to that SI unit.
struct UnitSpelling {
  std::string_view text;
  std::string_view si;
  double factor = 1.0;
};

/// Every unit a value may carry, the first of each SI unit being its own spelling.
inline constexpr std::array<UnitSpelling, 6> unit_spellings{{
    {"rad", "rad", 1.0},
    {"deg", "rad", degree},
    {"\u00b0", "rad", degree},
    {"rad/s", "rad/s", 1.0},
    {"deg/s", "rad/s", degree},
    {"\u00b0/s", "rad/s", degree},
}};

/// The spelling of degrees ("deg", "deg/s") for a field in `si`, empty if it takes none:
/// what the "cannot be radians" refusal suggests.
[[nodiscard]] constexpr std::string_view degree_spelling(std::string_view si) noexcept {
  for (const UnitSpelling& u : unit_spellings)
    if (u.si == si && u.factor != 1.0) return u.text;
  return {};
}

/// A number as it was written with a unit: the number, the unit as written (one of
/// unit_spellings' texts) and the value it converts to in the field's SI unit.
struct Quantity {
  double number = 0.0;  ///< as written, in `unit`
  std::string unit;     ///< as written: "deg", "°", "rad", "deg/s", ...
  double value = 0.0;   ///< number * the unit's factor [the field's SI unit]
  friend bool operator==(const Quantity&, const Quantity&) = default;
};

/// What parse_quantity found: a quantity, or a problem (a unit that does not fit the field,
/// a number out of range, a non-finite number), or neither when `text` is no number followed
/// by a unit at all (a bare number, a word), which the caller reports in its own words.
struct QuantityRead {
  std::optional<Quantity> quantity;
  std::string problem;  ///< empty when `quantity` is set or the text is no quantity
};

/// Reads `text` as a decimal number (sign, digits, point, exponent) followed by a unit, with
/// optional spaces or tabs between and around them, for a field whose SI unit is `si`. The
/// unit must be one of unit_spellings whose SI unit is `si`; the number must be finite, and
/// so is the value (every factor is at most 1).
[[nodiscard]] QuantityRead parse_quantity(std::string_view text, std::string_view si);

/// `number` and `unit` as the scenario writer writes them back: "35 deg", "35°" (the
/// number in its shortest round-trip form, format_number).
[[nodiscard]] std::string quantity_text(double number, std::string_view unit);

}  // namespace trackline
