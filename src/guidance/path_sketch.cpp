#include "trackline/guidance/path_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trackline/core/math.hpp"

namespace trackline {

void PlaneExtent::add(double x, double y) noexcept {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  min_x = std::min(min_x, x);
  max_x = std::max(max_x, x);
  min_y = std::min(min_y, y);
  max_y = std::max(max_y, y);
}

void PlaneExtent::add(const PlaneExtent& other) noexcept {
  if (other.empty()) return;
  add(other.min_x, other.min_y);
  add(other.max_x, other.max_y);
}

Polyline circle_points(std::array<double, 2> center, double radius) {
  Polyline points;
  constexpr int chords = static_cast<int>(circle_sketch_points) - 1;
  for (int i = 0; i <= chords; ++i) {
    const double a = 2.0 * std::numbers::pi * i / chords;
    points.push_back({center[0] + radius * math::sincos(a).cos, center[1] + radius * math::sincos(a).sin});
  }
  return points;
}

std::optional<std::array<double, 2>> projected_span(const std::array<double, 2>& origin, double c, double s,
                                                    const PlaneExtent& extent) {
  if (extent.empty()) return std::nullopt;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double x : {extent.min_x, extent.max_x})
    for (double y : {extent.min_y, extent.max_y}) {
      const double along = (x - origin[0]) * c + (y - origin[1]) * s;
      lo = std::min(lo, along);
      hi = std::max(hi, along);
    }
  return std::array{lo, hi};
}

double span_margin(const std::array<double, 2>& span) { return std::max(0.05 * (span[1] - span[0]), 10.0); }

}  // namespace trackline
