#include "trackline/core/error.hpp"

#include <cmath>
#include <sstream>

namespace trackline {

ParameterError::ParameterError(std::string where, std::string message)
    : std::invalid_argument(std::move(message)), where_(std::move(where)) {}

void throw_parameter_error(std::string_view where, double value, std::string_view rule) {
  std::ostringstream message;
  message.precision(17);
  message << where << " = " << value << ' ' << rule;
  throw ParameterError(std::string(where), message.str());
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

}  // namespace trackline
