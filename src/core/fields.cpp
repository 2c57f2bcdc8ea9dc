// The throwing side of core/fields.hpp: the only place a table check builds a string.
#include "trackline/core/fields.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

std::string bound_text(const Bound& bound) {
  return bound.symbol.empty() ? format_number(bound.value) : std::string(bound.symbol);
}

namespace {

/// The bounds of a finite range, empty without any. The messages compare (">= 1 and <= 15",
/// "> 0"): a refusal is written into CSV cells and shell-quoted command lines, where the
/// comma and the unbalanced bracket of an interval get in the way. The docs write the
/// interval ("in [1, 15]", "≥ 0.001").
std::string bounds_text(const Range& range, bool for_docs) {
  const std::string lower = (range.lower.closed ? (for_docs ? "\u2265 " : ">= ") : "> ") + bound_text(range.lower);
  const std::string upper = (range.upper.closed ? (for_docs ? "\u2264 " : "<= ") : "< ") + bound_text(range.upper);
  if (range.has_lower && range.has_upper) {
    if (!for_docs) return lower + " and " + upper;
    return "in " + std::string(range.lower.closed ? "[" : "(") + bound_text(range.lower) + ", " +
           bound_text(range.upper) + (range.upper.closed ? "]" : ")");
  }
  if (range.has_lower) return lower;
  if (range.has_upper) return upper;
  return {};
}

/// True when a bound prints a number other than 0, which then needs its unit.
bool has_nonzero_bound(const Range& range) {
  return (range.has_lower && range.lower.value != 0.0) || (range.has_upper && range.upper.value != 0.0);
}

}  // namespace

namespace {
/// What rule() appends for a range with infinite_allowed; message() puts the unit before it.
constexpr std::string_view kOrInfinite = " or inf for no limit";
}  // namespace

std::string Range::rule() const {
  switch (kind) {
    case Kind::finite: break;
    case Kind::nonzero: return "must be finite and != 0";
    case Kind::positive_or_infinite: return "must be > 0 (or inf for no limit)";
  }
  const std::string bounds = bounds_text(*this, false);
  if (zero_allowed) return "must be 0 or " + bounds;
  if (infinite_allowed) return "must be finite and " + bounds + std::string(kOrInfinite);
  if (whole) return bounds.empty() ? "must be a whole number" : "must be a whole number " + bounds;
  return bounds.empty() ? "must be finite" : "must be finite and " + bounds;
}

std::string Range::docs() const {
  switch (kind) {
    case Kind::finite: break;
    case Kind::nonzero: return "finite, \u2260 0";
    case Kind::positive_or_infinite: return "> 0, `.inf` = no limit";
  }
  const std::string bounds = bounds_text(*this, true);
  if (zero_allowed) return "0 or " + bounds;
  if (infinite_allowed) return "finite, " + bounds + ", or `.inf` = no limit";
  const std::string what = whole ? "a whole number" : "finite";
  if (bounds.empty()) return what;
  return what + (whole && has_lower && has_upper ? " " : ", ") + bounds;
}

std::string Range::message(double value, std::string_view unit) const {
  std::string text = rule();
  const bool or_infinite = kind == Kind::finite && infinite_allowed && !zero_allowed;
  if (or_infinite) text.resize(text.size() - kOrInfinite.size());
  if (!unit.empty() && unit != "\u2013" && has_nonzero_bound(*this)) {
    text += ' ';
    text += unit;
  }
  if (or_infinite) text += kOrInfinite;
  std::string_view reason;
  if (value < 0.0 && !reason_if_negative.empty())
    reason = reason_if_negative;
  else if (below_lower(value))
    reason = reason_if_below;
  else if (above_upper(value))
    reason = reason_if_above;
  if (!reason.empty()) {
    text += " (";
    text += reason;
    text += ')';
  }
  return text;
}

std::string NumberInfo::docs_rule() const {
  std::string text = range.docs();
  text += extra_rule;
  return text;
}

namespace {
std::string key_path(std::string_view where, std::string_view key) {
  std::string path(where);
  if (!key.empty()) {
    if (!path.empty()) path += '.';
    path += key;
  }
  return path;
}
}  // namespace

void throw_out_of_range(std::string_view where, std::string_view key, double value, const Range& range,
                        std::string_view unit) {
  throw_parameter_error(key_path(where, key), value, range.message(value, unit));
}

void throw_not_finite_coordinate(std::string_view where, std::string_view key, std::size_t index, double value) {
  std::string path = key_path(where, key);
  if (index != std::string_view::npos) path += '[' + std::to_string(index) + ']';
  throw_parameter_error(path, value, "must be finite (each coordinate)");
}

void throw_not_one_of(std::string_view where, std::string_view key, double value,
                      std::span<const std::string_view> names) {
  std::string rule = "must be ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) rule += i + 1 == names.size() ? " or " : ", ";
    rule += names[i];
  }
  throw_parameter_error(key_path(where, key), value, rule);
}

}  // namespace trackline
