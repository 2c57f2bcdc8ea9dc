#include "trackline/plant/rudder.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void RudderLimits::validate(const char* where) const {
  const std::string prefix(where);
  // NaN fails `> 0`; +inf passes and means "no limit".
  if (!(max_angle > 0.0)) throw_parameter_error(prefix + ".max_angle", max_angle, "must be > 0 (or inf for no limit)");
  if (!(max_rate > 0.0)) throw_parameter_error(prefix + ".max_rate", max_rate, "must be > 0 (or inf for no limit)");
}

}  // namespace trackline
