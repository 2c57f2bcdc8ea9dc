// The throwing side of core/fields.hpp: the only place a table check builds a string.
#include "trackline/core/fields.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

std::string Range::message(double value) const {
  std::string text(rule());
  if (value < 0.0 && !reason_if_negative.empty()) {
    text += " (";
    text += reason_if_negative;
    text += ')';
  }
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

void throw_out_of_range(std::string_view where, std::string_view key, double value, const Range& range) {
  throw_parameter_error(key_path(where, key), value, range.message(value));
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
