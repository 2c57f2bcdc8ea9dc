#include "trackline/plant/disturbance.hpp"

#include <string>
#include <utility>

#include "trackline/core/error.hpp"

namespace trackline {

void DisturbanceParams::validate(const char* where) const {
  const std::string prefix(where);
  require_finite(constant, prefix + ".constant");
  for (std::size_t i = 0; i < sines.size(); ++i) {
    const std::string item = prefix + ".sine[" + std::to_string(i) + "].";
    require_finite(sines[i].amplitude, item + "amplitude");
    require_nonnegative(sines[i].frequency, item + "frequency");
    require_finite(sines[i].phase, item + "phase");
  }
}

Disturbance::Disturbance(DisturbanceParams params) : params_(std::move(params)) { params_.validate(); }

}  // namespace trackline
