#pragma once
/// @file
/// Angle wrapping: the smallest signed angle (Fossen 2021, "ssa"; model.md M29).

#include <cmath>
#include <numbers>

#include "trackline/core/lanes.hpp"

namespace trackline {

/// The angle equal to `angle` [rad] modulo 2 pi in [-pi, pi). Exact (returns `angle` bit for
/// bit) when it is already in range, so wrapping costs nothing on the paper's line; NaN and
/// inf give NaN. Generic over the scalar (double or Lanes<N>, core/lanes.hpp): each lane is
/// what the double gives, the wrapping computed only when some lane is out of range.
template <class T>
[[nodiscard]] inline T ssa(T angle) noexcept {
  using std::floor;
  constexpr double pi = std::numbers::pi;
  const auto in_range = angle >= -pi && angle < pi;
  if (all(in_range)) return angle;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  T wrapped = angle - two_pi * floor((angle + pi) / two_pi);
  // Round-off can leave the result an ulp outside [-pi, pi).
  wrapped = select(wrapped >= pi, wrapped - two_pi, wrapped);
  wrapped = select(wrapped < -pi, wrapped + two_pi, wrapped);
  return select(in_range, angle, wrapped);
}

}  // namespace trackline
