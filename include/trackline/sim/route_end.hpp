#pragma once
/// @file
/// The instant a run's route ends (model.md M39), observed at the step boundaries and placed
/// inside the step by linear interpolation of the end condition: a waypoint route ends when
/// the vessel, on its last leg, passes the normal through the last waypoint; a circle after
/// one lap about its centre; a line never.

#include <cmath>
#include <limits>
#include <numbers>

#include "trackline/core/angle.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/waypoint_route.hpp"

namespace trackline {

/// Watches the step boundaries of one run for the end of its path `P` (M39). The
/// interpolation is the one place the end time departs from the n h grid: a metric, unlike a
/// switch, does not change the trajectory, so locating it by bisection would buy nothing but
/// cost; linear interpolation between boundaries is second order in h. noexcept,
/// allocation-free.
template <Path P>
class RouteEndClock {
 public:
  /// Observes the boundary at `time` [s] after the path's switches of the step that ended
  /// there (`path` in its state then), with the vessel at `pose` and `frame` = path.frame(pose).
  void observe(const P& path, const Pose& pose, const PathFrame& frame, double time) noexcept {
    if (!std::isnan(end_time_)) return;
    if constexpr (std::same_as<P, WaypointRoute>) {
      (void)frame;
      // The end condition exists only on the last segment: a lawn-mower route passes the
      // last waypoint's normal at the end of every other leg.
      const bool on_last = path.active_segment() + 1 == path.segment_count();
      const double value = on_last ? path.end_function(pose) : nan;
      // A crossing from < 0 to >= 0; a start already past the normal is none.
      if (observed_ && value >= 0.0 && !(previous_ >= 0.0))
        // NaN before: reached the last leg already past the normal (a switch radius longer
        // than the distance left): the route ended within this step, at its end at the latest.
        end_time_ = std::isnan(previous_) ? time : crossing(previous_, value, time);
      previous_ = value;
    } else if constexpr (std::same_as<P, CirclePath>) {
      (void)pose;
      // Swept angle about the centre in the direction of travel, from the tangent's change
      // (chi_p = phi + d pi/2, M27): ssa unwraps it, exact while a step sweeps less than pi.
      if (observed_) {
        const double swept = swept_ + path.direction_sign() * ssa(frame.tangent - previous_);
        constexpr double lap = 2.0 * std::numbers::pi;
        if (swept >= lap) end_time_ = crossing(swept_ - lap, swept - lap, time);
        swept_ = swept;
      }
      previous_ = frame.tangent;
    } else {
      (void)path, (void)pose, (void)frame;
    }
    previous_time_ = time;
    observed_ = true;
  }

  /// The end instant [s], NaN until it has come.
  [[nodiscard]] double end_time() const noexcept { return end_time_; }

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();

  /// The zero of the line through (previous_time_, before < 0) and (time, after >= 0).
  [[nodiscard]] double crossing(double before, double after, double time) const noexcept {
    return previous_time_ + (time - previous_time_) * (before / (before - after));
  }

  double previous_ = nan;       ///< the end function, or the tangent [rad], at the last boundary
  double previous_time_ = 0.0;  ///< that boundary's time [s]
  double swept_ = 0.0;          ///< a circle's swept angle so far [rad]
  double end_time_ = nan;
  bool observed_ = false;
};

}  // namespace trackline
