// Validation and construction of the second-order Levant differentiator (SOLD, M9).
#include <cmath>

#include "control_parts.hpp"
#include "trackline/control/sold.hpp"
#include "trackline/core/error.hpp"

namespace trackline {

void SoldParams::validate(const char* where) const {
  check_number(time_constant_info, time_constant, where);
  // The SOLD divides by T_s^2 (M9): it must neither overflow nor vanish.
  const double inverse_squared = 1.0 / (time_constant * time_constant);
  if (!(std::isfinite(inverse_squared) && inverse_squared > 0.0))
    throw_parameter_error(where, time_constant, control_parts::finite_square_rule("1/T_s^2", "T_s"));
}

Sold::Sold(const Validated<SoldParams>& params) noexcept {
  time_constant_ = params->time_constant;
  inv_time_constant_squared_ = 1.0 / (params->time_constant * params->time_constant);
}

}  // namespace trackline
