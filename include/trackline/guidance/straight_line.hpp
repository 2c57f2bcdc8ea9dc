#pragma once
/// @file
/// A straight track line and the errors a path-following controller sees relative to it
/// (paper Figure 1: the track line is the x axis; model.md M5). Later paths (curves,
/// waypoints) provide the same `errors()` so controllers stay unchanged.

#include <cmath>

#include "trackline/core/signals.hpp"

namespace trackline {

/// The line through (x0, y0) with course chi. The paper's line is x0 = y0 = chi = 0.
struct StraightLinePath {
  double x0 = 0.0;      ///< a point on the line, north [m]
  double y0 = 0.0;      ///< a point on the line, east [m]
  double course = 0.0;  ///< direction of travel along the line [rad]

  /// Throws `ParameterError` unless all three values are finite.
  void validate(const char* where = "path") const;

  /// Cross-track error and heading relative to the line, plus the yaw rate, for a vessel at
  /// (x, y) with heading psi [rad] and yaw rate r [rad/s]. The heading is not wrapped: the
  /// output w_e of model.md M5 must stay continuous through a run.
  [[nodiscard]] Measurement errors(double x, double y, double psi, double r) const noexcept {
    const double c = std::cos(course);
    const double s = std::sin(course);
    return Measurement{-(x - x0) * s + (y - y0) * c, psi - course, r};
  }
};

}  // namespace trackline
