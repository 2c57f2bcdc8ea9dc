#include "trackline/plant/disturbance.hpp"

#include <cmath>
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

Disturbance::Disturbance(DisturbanceParams params, double step) : params_(std::move(params)) {
  params_.validate();
  rotations_.reserve(params_.sines.size());
  for (const SineComponent& sine : params_.sines) {
    const double half = 0.5 * sine.frequency * step;
    const double full = sine.frequency * step;
    rotations_.push_back({std::cos(half), std::sin(half), std::cos(full), std::sin(full)});
  }
}

}  // namespace trackline
