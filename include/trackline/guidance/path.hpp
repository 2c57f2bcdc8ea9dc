#pragma once
/// @file
/// What the closed loop needs of a path (docs/architecture.md, "Concepts"): the path frame
/// at a pose, and for paths with discrete state (waypoint legs) a switching function whose
/// zero crossing the runner locates inside a step, and the `advance` it applies there. The
/// straight line (guidance/straight_line.hpp) is the first model.

#include <cmath>
#include <concepts>
#include <limits>
#include <string>

#include "trackline/core/angle.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/pose.hpp"

namespace trackline {

/// A vessel's position relative to a path, at the path point nearest to it (model.md M0).
template <class T>
struct BasicPathFrame {
  /// Signed cross-track error y_e [m], positive to starboard of the path's direction (east
  /// of a northbound line, paper Figure 1).
  T cross_track = 0.0;
  T along_track = 0.0;  ///< x_e [m]: distance along the path from its origin
  T tangent = 0.0;      ///< path tangent angle chi_p [rad], clockwise from north
  T curvature = 0.0;    ///< kappa [1/m], positive turning to starboard; 0 on a line
  /// cos chi_p and sin chi_p [-], which every path has at hand (a line stores them, an arc
  /// has them from its radial unit vector), so the heading error's sine costs no libm call.
  T cos_tangent = 1.0;
  T sin_tangent = 0.0;
};
using PathFrame = BasicPathFrame<double>;

/// A path: `frame(pose)` gives the path frame of a pose (noexcept, allocation-free).
template <class P>
concept Path = requires(const P p, const Pose pose) {
  { p.frame(pose) } noexcept -> std::same_as<PathFrame>;
};

/// A path with discrete state, e.g. the active leg of a route. `switching_function(pose)`
/// uses the pose's position and heading only (the runner may pass a pose without its
/// direction cosines, Nomoto::position) and is continuous along a trajectory; when it crosses from < 0 to >= 0 inside a step, the
/// runner locates the crossing (bisection on the step fraction), integrates to it, calls
/// `advance()` and integrates the rest of the step with the new state. A path that never
/// switches does not model this concept.
template <class P>
concept SwitchingPath = Path<P> && requires(P p, const P cp, const Pose pose) {
  { cp.switching_function(pose) } noexcept -> std::same_as<double>;
  { p.advance() } noexcept;
};

/// The end of a path that never ends (a line): its route-end metric stays NaN (model.md M39).
/// Every path part names its end clock `P::EndClock` (RegisteredPath): an object that
/// observes the step boundaries of one run, `observe(path, pose, frame, time)` with the path
/// in its state after that step's switches and frame = path.frame(pose), and tells the end
/// instant `end_time()` [s], NaN until it has come. noexcept, allocation-free.
template <class P>
struct NeverEnds {
  void observe(const P&, const Pose&, const PathFrame&, double) noexcept {}
  [[nodiscard]] double end_time() const noexcept { return std::numeric_limits<double>::quiet_NaN(); }
};

namespace detail {
template <class P>
struct end_clock {
  using type = NeverEnds<P>;
};
template <class P>
  requires requires { typename P::EndClock; }
struct end_clock<P> {
  using type = typename P::EndClock;
};
}  // namespace detail

/// The end clock of path P: its own `P::EndClock`, or NeverEnds for a path that names none (a
/// path built for a test; every registered path names one).
template <class P>
using EndClockOf = typename detail::end_clock<P>::type;

/// The zero of the line through (`before_time`, `before` < 0) and (`time`, `after` >= 0):
/// where an end clock places an end inside a step (M39). Linear interpolation between step
/// boundaries is second order in h; a metric, unlike a switch, does not change the
/// trajectory, so locating it by bisection would buy nothing but cost.
[[nodiscard]] constexpr double interpolated_crossing(double before_time, double before, double time,
                                                     double after) noexcept {
  return before_time + (time - before_time) * (before / (before - after));
}

/// The end of a path of segments that ends past its last one (M39): the vessel, on the last
/// segment, passes the normal through the path's end, a crossing of `path.end_function(pose)`
/// [m] from < 0 to >= 0 observed at step boundaries and placed inside the step by
/// interpolated_crossing. P offers active_segment(), segment_count() and end_function(pose):
/// the waypoint route's end clock, and the spline's (each names it `P::EndClock`).
template <class P>
class LastSegmentEndClock {
 public:
  void observe(const P& path, const Pose& pose, const PathFrame&, double time) noexcept {
    if (!std::isnan(end_time_)) return;
    // The end condition exists only on the last segment: a lawn-mower route passes the last
    // waypoint's normal at the end of every other leg.
    const bool on_last = path.active_segment() + 1 == path.segment_count();
    const double value = on_last ? path.end_function(pose) : nan;
    // A crossing from < 0 to >= 0; a start already past the normal is none.
    if (observed_ && value >= 0.0 && !(previous_ >= 0.0))
      // NaN before: reached the last segment already past the normal (a switch radius longer
      // than the distance left): the path ended within this step, at its end at the latest.
      end_time_ = std::isnan(previous_) ? time : interpolated_crossing(previous_time_, previous_, time, value);
    previous_ = value;
    previous_time_ = time;
    observed_ = true;
  }
  [[nodiscard]] double end_time() const noexcept { return end_time_; }

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double previous_ = nan;       ///< the end function at the last boundary [m]
  double previous_time_ = 0.0;  ///< that boundary's time [s]
  double end_time_ = nan;
  bool observed_ = false;
};

/// The scenario coordinate of a path farthest from the origin: its key below the `path`
/// section ("x0", "points[3]") and |coordinate| [m], for the rule that a step must still move
/// the vessel at that distance (Scenario::validate, docs/reliability.md section 19).
struct FarthestCoordinate {
  std::string key;
  double magnitude = 0.0;
  /// Keeps the larger of the two (the first of equals).
  void consider(const std::string& name, double value) {
    if (std::abs(value) > magnitude) {
      magnitude = std::abs(value);
      key = name;
    }
  }
};

/// The active segment of a path with segments (a route's `active_segment()`), else 0.
template <Path P>
[[nodiscard]] constexpr std::size_t active_segment_of(const P& path) noexcept {
  if constexpr (requires { { path.active_segment() } -> std::convertible_to<std::size_t>; })
    return path.active_segment();
  else
    return 0;
}

/// What a path-following controller measures: the path frame's cross-track error and the
/// heading relative to the path tangent, and the yaw rate (model.md M0); the speed over
/// ground (M75).
/// The heading error is wrapped, psi_e = ssa(psi - chi_p) (model.md M29), so that it stays
/// continuous however many turns a circle's tangent or the vessel's heading have made.
template <class T>
[[nodiscard]] inline BasicMeasurement<T> measure(const BasicPose<T>& pose, const BasicPathFrame<T>& frame) noexcept {
  return BasicMeasurement<T>{frame.cross_track, ssa(pose.heading - frame.tangent), pose.yaw_rate, frame.curvature,
                             pose.speed};
}

/// sin(psi - chi_p) from the pose's and the frame's direction cosines (exact when chi_p = 0).
template <class T>
[[nodiscard]] constexpr T relative_heading_sine(const BasicPose<T>& pose, const BasicPathFrame<T>& frame) noexcept {
  return pose.sin_heading * frame.cos_tangent - pose.cos_heading * frame.sin_tangent;
}

/// cos(psi - chi_p) from the same direction cosines (exact when chi_p = 0).
template <class T>
[[nodiscard]] constexpr T relative_heading_cosine(const BasicPose<T>& pose, const BasicPathFrame<T>& frame) noexcept {
  return pose.cos_heading * frame.cos_tangent + pose.sin_heading * frame.sin_tangent;
}

}  // namespace trackline
