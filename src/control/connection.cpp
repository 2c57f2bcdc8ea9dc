// Validation of the controller's connection to the vessel: output, sampling and delay.
#include <cmath>

#include "control_parts.hpp"
#include "trackline/control/connection.hpp"
#include "trackline/core/error.hpp"

namespace trackline {

using control_parts::field;

void ConnectionParams::validate(const char* where) const {
  check_fields(*this, where);  // output, sample_time >= 0, delay a whole number in [0, max_delay]
  if (delay > 0.0 && !sampled())
    throw_parameter_error(field(where, "delay"), delay,
                          "needs controller.sample_time > 0: a continuous controller has no samples to delay");
}

}  // namespace trackline
