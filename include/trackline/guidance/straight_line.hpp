#pragma once
/// @file
/// A straight track line and the path frame of a vessel relative to it (paper Figure 1: the
/// track line is the x axis; model.md M0). The first model of the Path concept
/// (guidance/path.hpp).

#include <cmath>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/guidance/path.hpp"

namespace trackline {

/// Parameters of the line through (x0, y0) with course chi. The paper's line is
/// x0 = y0 = chi = 0.
struct StraightLinePath {
  double x0 = 0.0;      ///< a point on the line, north [m], finite
  double y0 = 0.0;      ///< a point on the line, east [m], finite
  double course = 0.0;  ///< direction of travel along the line [rad], finite (any angle)

  /// Throws `ParameterError` naming `where`.field unless all three values are finite.
  void validate(const char* where = "path") const;
};

/// StraightLinePath's fields (core/fields.hpp): the scenario's `path` section.
[[nodiscard]] constexpr auto fields(std::type_identity<StraightLinePath>) noexcept {
  return std::tuple{
      number<&StraightLinePath::x0>({.key = "x0",
                                     .unit = "m",
                                     .range = Range::finite(),
                                     .doc = "a point of the line, north",
                                     .source = "paper Figure 1: the x axis"}),
      number<&StraightLinePath::y0>({.key = "y0",
                                     .unit = "m",
                                     .range = Range::finite(),
                                     .doc = "a point of the line, east",
                                     .source = "paper Figure 1"}),
      number<&StraightLinePath::course>({.key = "course",
                                         .unit = "rad",
                                         .range = Range::finite(),
                                         .doc = "course χ of the line",
                                         .source = "paper Figure 1",
                                         .angle = true,
                                         .extra_rule = "; degrees warning if 2π < |χ| ≤ 360"}),
  };
}

/// The line with its direction's cosine and sine computed once, for the per-step path.
class StraightLine {
 public:
  using Params = StraightLinePath;

  explicit StraightLine(const StraightLinePath& path) noexcept
      : path_(path), cos_course_(std::cos(path.course)), sin_course_(std::sin(path.course)) {}

  /// The path frame of `pose` (model.md M0): cross-track error
  /// y_e = -(x - x0) sin chi + (y - y0) cos chi [m] (positive to starboard), along-track
  /// position x_e = (x - x0) cos chi + (y - y0) sin chi [m], tangent chi, curvature 0.
  [[nodiscard]] PathFrame frame(const Pose& pose) const noexcept {
    const double dx = pose.x - path_.x0;
    const double dy = pose.y - path_.y0;
    return PathFrame{-dx * sin_course_ + dy * cos_course_, dx * cos_course_ + dy * sin_course_, path_.course, 0.0,
                     cos_course_, sin_course_};
  }

  /// What a controller measures of a vessel at (x, y) [m] with heading psi [rad] and yaw rate
  /// r [rad/s]: cross-track error, heading ssa(psi - chi) and r (model.md M0, M29).
  [[nodiscard]] Measurement errors(double x, double y, double psi, double r) const noexcept {
    Pose pose;
    pose.x = x;
    pose.y = y;
    pose.heading = psi;
    pose.yaw_rate = r;
    return measure(pose, frame(pose));
  }

  [[nodiscard]] const StraightLinePath& params() const noexcept { return path_; }

 private:
  StraightLinePath path_;
  double cos_course_;
  double sin_course_;
};

static_assert(Path<StraightLine> && !SwitchingPath<StraightLine>);

}  // namespace trackline
