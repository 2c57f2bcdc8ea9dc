#include "trackline/plant/disturbance.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

void DisturbanceParams::validate(const char* where) const {
  check_fields(*this, where);
  const std::string prefix(where);
  for (std::size_t i = 0; i < sine.size(); ++i) check_fields(sine[i], prefix + ".sine[" + std::to_string(i) + ']');
}

Disturbance::Disturbance(const Validated<DisturbanceParams>& params, double step) : params_(*params), step_(step) {
  rotations_.reserve(params_.sine.size());
  for (const SineComponent& sine : params_.sine) {
    const double half = 0.5 * sine.frequency * step;
    const double full = sine.frequency * step;
    const math::SineCosine h = math::sincos(half), f = math::sincos(full);
    rotations_.push_back({h.cos, h.sin, f.cos, f.sin});
  }
}

}  // namespace trackline
