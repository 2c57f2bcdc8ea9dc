#pragma once
/// @file
/// A straight track line and the path frame of a vessel relative to it (paper Figure 1: the
/// track line is the x axis; model.md M0). The first model of the Path concept
/// (guidance/path.hpp).

#include <cmath>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/path_sketch.hpp"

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
      number<&StraightLinePath::x0>(
          {.unit = "m", .doc = "a point of the line, north", .source = "paper Figure 1: the x axis"}),
      number<&StraightLinePath::y0>({.unit = "m", .doc = "a point of the line, east", .source = "paper Figure 1"}),
      number<&StraightLinePath::course>(
          {.unit = "rad", .range = signed_angle_range, .doc = "course χ of the line", .source = "paper Figure 1"}),
  };
}

/// The line's per-stage arithmetic (the path frame, model.md M0), generic over the scalar:
/// StraightLine is its double form; its lane form is packed from N lines (core/lanes.hpp).
template <class T>
class StraightLineKernel {
 public:
  /// The path frame of `pose` (model.md M0): cross-track error
  /// y_e = -(x - x0) sin chi + (y - y0) cos chi [m] (positive to starboard), along-track
  /// position x_e = (x - x0) cos chi + (y - y0) sin chi [m], tangent chi, curvature 0.
  [[nodiscard]] BasicPathFrame<T> frame(const BasicPose<T>& pose) const noexcept {
    const T dx = pose.x - x0_;
    const T dy = pose.y - y0_;
    return BasicPathFrame<T>{-dx * sin_course_ + dy * cos_course_,
                             dx * cos_course_ + dy * sin_course_,
                             course_,
                             0.0,
                             cos_course_,
                             sin_course_};
  }

 protected:
  T x0_ = 0.0;          ///< a point on the line, north [m]
  T y0_ = 0.0;          ///< a point on the line, east [m]
  T course_ = 0.0;      ///< chi [rad]
  T cos_course_ = 1.0;  ///< cos chi, computed once
  T sin_course_ = 0.0;  ///< sin chi

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&StraightLineKernel::x0_, &StraightLineKernel::y0_,
                                         &StraightLineKernel::course_, &StraightLineKernel::cos_course_,
                                         &StraightLineKernel::sin_course_};
};

/// The line with its direction's cosine and sine computed once, for the per-step path.
class StraightLine : public StraightLineKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = StraightLineKernel<S>;
  using Params = StraightLinePath;
  /// The scenario's `path.type` (the path registry, guidance/path_params.hpp).
  static constexpr std::string_view name = "line";
  /// A line never ends (M39).
  using EndClock = NeverEnds<StraightLine>;

  /// Any finite values make a line; the scenario checks them (StraightLinePath::validate).
  explicit StraightLine(const StraightLinePath& path) noexcept : path_(path) {
    const math::SineCosine direction = math::sincos(path.course);
    x0_ = path.x0;
    y0_ = path.y0;
    course_ = path.course;
    cos_course_ = direction.cos;
    sin_course_ = direction.sin;
  }
  /// From parameters already checked (a validated scenario's `path`), as the registry builds it.
  explicit StraightLine(const Validated<StraightLinePath>& path) noexcept : StraightLine(*path) {}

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

  /// The point (x0, y0)'s larger coordinate.
  [[nodiscard]] static FarthestCoordinate farthest_coordinate(const StraightLinePath& path);
  /// The segment of the line that spans the projection of the tracks' box onto it, with
  /// span_margin each side; 0 to 100 m from (x0, y0) without tracks.
  [[nodiscard]] static PathSketch sketch(const StraightLinePath& path, const TrackReach& tracks);
  /// The points sketch() draws: the segment's two ends.
  [[nodiscard]] static std::size_t sketch_points(const StraightLinePath&) noexcept { return 2; }

 private:
  StraightLinePath path_;
};

static_assert(Path<StraightLine> && !SwitchingPath<StraightLine>);

}  // namespace trackline
