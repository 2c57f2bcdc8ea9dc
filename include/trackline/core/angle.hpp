#pragma once
/// @file
/// Angle wrapping: the smallest signed angle (Fossen 2021, "ssa"; model.md M29).

#include <cmath>
#include <numbers>

namespace trackline {

namespace detail {
/// ssa for an angle outside [-pi, pi): out of line, so that the in-range test inlines.
[[nodiscard, gnu::noinline, gnu::cold]] inline double ssa_wrap(double angle) noexcept {
  constexpr double pi = std::numbers::pi;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = angle - two_pi * std::floor((angle + pi) / two_pi);
  // Round-off can leave the result an ulp outside [-pi, pi).
  if (wrapped >= pi) wrapped -= two_pi;
  if (wrapped < -pi) wrapped += two_pi;
  return wrapped;
}
}  // namespace detail

/// The angle equal to `angle` [rad] modulo 2 pi in [-pi, pi). Exact (returns `angle` bit for
/// bit) when it is already in range, so wrapping costs nothing on the paper's line; NaN and
/// inf give NaN.
/// The in-range test is inlined into every stage that measures a heading (GCC left the whole
/// function out of line, a call per stage); the wrap itself is the cold path.
[[nodiscard, gnu::always_inline]] inline double ssa(double angle) noexcept {
  constexpr double pi = std::numbers::pi;
  if (angle >= -pi && angle < pi) [[likely]]
    return angle;
  return detail::ssa_wrap(angle);
}
}  // namespace trackline
