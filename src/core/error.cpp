#include "trackline/core/error.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>

namespace trackline {

ParameterError::ParameterError(std::string where, std::string message)
    : std::invalid_argument(std::move(message)), where_(std::move(where)) {}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

namespace {

/// to_chars's text of `value` in `format` with `precision`: printf's, without its locale.
std::string to_chars_text(double value, std::chars_format format, int precision) {
  // Room for the longest: a sign, 309 digits before the point of 1.8e308, the point and
  // `precision` digits after it (fixed), or fewer (general).
  std::string text(std::size_t{320} + static_cast<std::size_t>(precision > 0 ? precision : 0), '\0');
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value, format, precision);
  text.resize(static_cast<std::size_t>(result.ptr - text.data()));
  return text;
}

}  // namespace

std::string format_short(double value, int significant) {
  return to_chars_text(value, std::chars_format::general, significant);
}

std::string format_bound_down(double value, int significant) {
  if (!(std::isfinite(value) && value > 0.0)) return format_number(value);
  const double scale = std::pow(10.0, std::floor(std::log10(value)) - static_cast<double>(significant - 1));
  return format_short(std::floor(value / scale) * scale, significant);
}

std::string format_fixed(double value, int decimals) {
  return to_chars_text(value, std::chars_format::fixed, decimals);
}

void throw_parameter_error(std::string_view where, double value, std::string_view rule) {
  std::string message(where);
  message += " = ";
  message += format_number(value);
  message += ' ';
  message += rule;
  throw ParameterError(std::string(where), std::move(message));
}

void require_positive(double value, std::string_view where) {
  if (!(std::isfinite(value) && value > 0.0)) throw_parameter_error(where, value, "must be finite and > 0");
}

void require_nonnegative(double value, std::string_view where) {
  if (!(std::isfinite(value) && value >= 0.0)) throw_parameter_error(where, value, "must be finite and >= 0");
}

void require_finite(double value, std::string_view where) {
  if (!std::isfinite(value)) throw_parameter_error(where, value, "must be finite");
}

void require_nonzero(double value, std::string_view where) {
  if (!(std::isfinite(value) && value != 0.0)) throw_parameter_error(where, value, "must be finite and != 0");
}

void throw_too_large_for_memory(std::int64_t rows, std::size_t row_bytes) {
  throw ParameterError("simulation.duration",
                       "simulation.duration: the trajectory's " + std::to_string(rows) + " rows (" +
                           format_number(std::round(static_cast<double>(rows) * static_cast<double>(row_bytes) / 1e6) / 1e3) +
                           " GB) do not fit in memory: shorten simulation.duration or raise output.interval");
}

}  // namespace trackline
