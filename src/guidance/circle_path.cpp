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

CirclePath::CirclePath(const Validated<CirclePathParams>& params) noexcept
    : params_(*params), d_(params->direction == CircleDirection::ccw ? 1.0 : -1.0), curvature_(d_ / params->radius) {}

void CirclePath::validate_start(const Validated<CirclePathParams>& params, double start_x, double start_y,
                                const char* key) {
  if (CirclePath(params).too_close_to_centre(start_x, start_y))
    throw ParameterError(key, "the start (" + format_number(start_x) + ", " + format_number(start_y) +
                                  ") is within 1 % of path.radius of the circle's centre, where the path frame is "
                                  "undefined (model.md M27)");
}

FarthestCoordinate CirclePath::farthest_coordinate(const CirclePathParams& params) {
  FarthestCoordinate farthest;
  for (const double c : params.center) farthest.consider("center", std::abs(c) + params.radius);
  return farthest;
}

PathSketch CirclePath::sketch(const CirclePathParams& params, const TrackReach&) {
  PathSketch sketch;
  sketch.lines.push_back(circle_points(params.center, params.radius));
  sketch.title = "circle, R = " + format_number(params.radius) + " m, " + std::string(to_string(params.direction));
  return sketch;
}

}  // namespace trackline
