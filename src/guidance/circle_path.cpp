#include "trackline/guidance/circle_path.hpp"

#include <cmath>
#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void CirclePathParams::validate(const char* where) const {
  if (!std::isfinite(center[0]) || !std::isfinite(center[1])) {
    const std::string name = std::string(where) + ".center";
    throw ParameterError(name, name + " = (" + format_number(center[0]) + ", " + format_number(center[1]) +
                                   ") must be finite");
  }
  check_fields(*this, where);
  // A subnormal radius passes > 0 but its curvature 1/R is infinite (1e-310 failed at run time).
  if (!std::isfinite(1.0 / radius))
    throw_parameter_error(std::string(where) + ".radius", radius, "must be large enough that the curvature 1/R is finite");
}

CirclePath::CirclePath(const CirclePathParams& params)
    : params_((params.validate("path"), params)),
      d_(params.direction == CircleDirection::ccw ? 1.0 : -1.0),
      curvature_(d_ / params.radius) {}

}  // namespace trackline
