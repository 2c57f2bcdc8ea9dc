#pragma once
/// @file
/// The path frame of a vessel relative to a circular arc (model.md M27): the one formula that
/// CirclePath (guidance/circle_path.hpp) and a WaypointRoute's fillet arcs
/// (guidance/waypoint_route.hpp) share. They differ only in where the along-track position
/// is measured from, so each passes its own.

#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "trackline/core/math.hpp"
#include "trackline/core/pose.hpp"
#include "trackline/guidance/path.hpp"

namespace trackline {

/// The path frame of `pose` relative to the arc with centre c = `center` (north, east) [m],
/// radius R = `radius` [m] > 0, direction d = `direction` (+1 turning to starboard, -1 to
/// port) and curvature kappa = `curvature` (d / R, which the caller has computed once)
/// [1/m]. With phi = atan2(y - c_y, x - c_x) [rad] in (-pi, pi] and rho = |(x, y) - c| [m]:
///   cross-track  y_e = d (R - rho) [m] (positive to starboard of the direction of travel),
///   along-track  x_e = along_track(phi) [m] (the circle's d R phi, a fillet's R times its
///                swept angle),
///   tangent      chi_p = phi + d pi/2 [rad],
///   curvature    kappa [1/m],
///   cos chi_p = -d sin phi, sin chi_p = d cos phi, from the radial unit vector (no libm call).
/// At the exact centre (rho = 0) the frame is undefined; it then takes phi = 0 (atan2(0, 0))
/// and the radial unit vector (1, 0), so the result is finite.
/// Always inlined: both paths call it in every RK4 stage, and a call would return the frame
/// through memory. The numbers are taken by reference so that, inlined, each is read from
/// the path where it is used, after the atan2 call, instead of being held across it (no
/// floating-point register survives a call, so it would go to the stack and back): passed
/// by value, a fillet arc's step took up to 0.5 % more instructions (callgrind).
/// Generic over the scalar (core/lanes.hpp): each lane is the double's frame, the centre's
/// case taken per lane.
template <class T, class AlongTrack>
requires std::is_nothrow_invocable_r_v<T, AlongTrack, T>
[[nodiscard, gnu::always_inline]] inline BasicPathFrame<T> arc_frame(const std::array<T, 2>& center, const T& radius,
                                                                     const T& direction, const T& curvature,
                                                                     const BasicPose<T>& pose,
                                                                     AlongTrack along_track) noexcept {
  using std::sqrt;  // and trackline's for lanes, by argument-dependent lookup
  const T dx = pose.x - center[0];
  const T dy = pose.y - center[1];
  const T rho = sqrt(dx * dx + dy * dy);
  T ux = 1.0;
  T uy = 0.0;
  T phi = 0.0;
  const auto off_centre = rho > 0.0;
  if (any(off_centre)) {
    ux = select(off_centre, dx / rho, ux);
    uy = select(off_centre, dy / rho, uy);
    phi = select(off_centre, math::atan2(dy, dx), phi);
  }
  const T d = direction;
  return BasicPathFrame<T>{d * (radius - rho), along_track(phi), phi + d * std::numbers::pi / 2.0,
                           curvature,          -d * uy,          d * ux};
}

}  // namespace trackline
