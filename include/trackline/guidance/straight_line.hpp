#pragma once
/// @file
/// A straight track line and the errors a path-following controller sees relative to it
/// (paper Figure 1: the track line is the x axis; model.md section 1). Later paths (curves,
/// waypoints) provide the same `errors()` so controllers stay unchanged.

#include <cmath>

#include "trackline/core/signals.hpp"

namespace trackline {

/// Parameters of the line through (x0, y0) with course chi. The paper's line is
/// x0 = y0 = chi = 0.
struct StraightLinePath {
  double x0 = 0.0;      ///< a point on the line, north [m], finite
  double y0 = 0.0;      ///< a point on the line, east [m], finite
  double course = 0.0;  ///< direction of travel along the line [rad], finite (any angle)

  /// Throws `ParameterError` naming `where`.field unless all three values are finite.
  void validate(const char* where = "path") const;

  /// Cross-track error and heading relative to the line (see StraightLine::errors).
  [[nodiscard]] Measurement errors(double x, double y, double psi, double r) const noexcept;
};

/// The line with its direction's cosine and sine computed once, for the per-step path.
class StraightLine {
 public:
  explicit StraightLine(const StraightLinePath& path) noexcept
      : path_(path), cos_course_(std::cos(path.course)), sin_course_(std::sin(path.course)) {}

  /// Cross-track error y_e = -(x - x0) sin chi + (y - y0) cos chi [m] (positive to starboard),
  /// heading psi - chi [rad] and yaw rate r [rad/s] of a vessel at (x, y) with heading psi.
  /// The heading is not wrapped: the output w_e of model.md M5 must stay continuous.
  [[nodiscard]] Measurement errors(double x, double y, double psi, double r) const noexcept {
    return Measurement{-(x - path_.x0) * sin_course_ + (y - path_.y0) * cos_course_, psi - path_.course, r};
  }

  /// sin(psi - chi) from sin psi and cos psi, so that the plant's trigonometry serves the
  /// controller too (exact when chi = 0).
  [[nodiscard]] double relative_heading_sine(double sin_psi, double cos_psi) const noexcept {
    return sin_psi * cos_course_ - cos_psi * sin_course_;
  }

  [[nodiscard]] const StraightLinePath& params() const noexcept { return path_; }

 private:
  StraightLinePath path_;
  double cos_course_;
  double sin_course_;
};

inline Measurement StraightLinePath::errors(double x, double y, double psi, double r) const noexcept {
  return StraightLine(*this).errors(x, y, psi, r);
}

}  // namespace trackline
