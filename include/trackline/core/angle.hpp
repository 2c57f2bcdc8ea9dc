#pragma once
/// @file
/// Angle wrapping: the smallest signed angle (Fossen 2021, "ssa"; model.md M29).

#include <cmath>
#include <numbers>

#include "trackline/core/lanes.hpp"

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
/// The same lane by lane: each lane the double's wrap.
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> ssa_wrap(Lanes<N, M> angle) noexcept {
  Lanes<N, M> wrapped;
  for (std::size_t i = 0; i < N; ++i) wrapped.set(i, ssa_wrap(angle[i]));
  return wrapped;
}
}  // namespace detail

/// The angle equal to `angle` [rad] modulo 2 pi in [-pi, pi). Exact (returns `angle` bit for
/// bit) when it is already in range, so wrapping costs nothing on the paper's line; NaN and
/// inf give NaN. Generic over the scalar (double or Lanes<N>, core/lanes.hpp): each lane is
/// what the double gives.
/// The in-range test is inlined into every stage that measures a heading (GCC left the whole
/// function out of line, a call per stage); the wrap itself is the cold path.
template <class T>
[[nodiscard, gnu::always_inline]] inline T ssa(T angle) noexcept {
  constexpr double pi = std::numbers::pi;
  const auto in_range = angle >= -pi && angle < pi;
  if (all(in_range)) [[likely]]
    return angle;
  return select(in_range, angle, detail::ssa_wrap(angle));
}

}  // namespace trackline
