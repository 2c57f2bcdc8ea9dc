#pragma once
/// @file
/// Angle wrapping: the smallest signed angle (Fossen 2021, "ssa"; model.md M29).

#include <cmath>
#include <numbers>

namespace trackline {

/// The angle equal to `angle` [rad] modulo 2 pi in [-pi, pi). Exact (returns `angle` bit for
/// bit) when it is already in range, so wrapping costs nothing on the paper's line; NaN and
/// inf give NaN.
[[nodiscard]] inline double ssa(double angle) noexcept {
  constexpr double pi = std::numbers::pi;
  if (angle >= -pi && angle < pi) return angle;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = angle - two_pi * std::floor((angle + pi) / two_pi);
  // Round-off can leave the result an ulp outside [-pi, pi).
  if (wrapped >= pi) wrapped -= two_pi;
  if (wrapped < -pi) wrapped += two_pi;
  return wrapped;
}

}  // namespace trackline
