#pragma once
/// @file
/// The pose a vessel reports: the one type that vessels, paths, controllers and metrics share
/// (core, so that plant/ and guidance/ need not include each other).

#include "trackline/core/lanes.hpp"

namespace trackline {

/// Where a vessel is and how it moves, in the earth-fixed frame of paper Figure 1 (x north,
/// y east, angles clockwise from north). What paths, controllers and metrics see of a vessel.
/// T is the scalar: double, or Lanes<N> for N cases side by side (core/lanes.hpp, issue 26).
template <class T>
struct BasicPose {
  T x = 0.0;         ///< north position [m]
  T y = 0.0;         ///< east position [m]
  T heading = 0.0;   ///< psi [rad], not wrapped (the measurement wraps psi - chi_p, model.md M29)
  T yaw_rate = 0.0;  ///< r [rad/s]
  T course = 0.0;    ///< course over ground chi [rad] (= psi for a vessel without drift)
  T speed = 0.0;     ///< speed over ground [m/s]
  /// cos psi and sin psi [-]: every vessel's kinematics needs them, and the path frame and
  /// the controller reuse them, so each stage computes them once.
  T cos_heading = 1.0;
  T sin_heading = 0.0;
  /// The velocity over ground in the earth frame [m/s]: through the water plus the current.
  /// What the kinematics integrate (x' = velocity_north, y' = velocity_east), so that the
  /// pose and the derivative cannot disagree about the current.
  T velocity_north = 0.0;
  T velocity_east = 0.0;
};

using Pose = BasicPose<double>;

/// a where `mask` holds, else b, field by field (a double's mask is a bool: one of the two
/// poses whole; lanes choose lane by lane, core/lanes.hpp).
template <class T, class Mask>
[[nodiscard]] BasicPose<T> select_pose(Mask mask, const BasicPose<T>& a, const BasicPose<T>& b) noexcept {
  return BasicPose<T>{select(mask, a.x, b.x),
                      select(mask, a.y, b.y),
                      select(mask, a.heading, b.heading),
                      select(mask, a.yaw_rate, b.yaw_rate),
                      select(mask, a.course, b.course),
                      select(mask, a.speed, b.speed),
                      select(mask, a.cos_heading, b.cos_heading),
                      select(mask, a.sin_heading, b.sin_heading),
                      select(mask, a.velocity_north, b.velocity_north),
                      select(mask, a.velocity_east, b.velocity_east)};
}

}  // namespace trackline
