#include "trackline/core/error.hpp"

#include <array>
#include <charconv>
#include <cmath>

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
