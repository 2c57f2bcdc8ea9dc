#pragma once
/// @file
/// The one finiteness test of trackline: v * 0 is 0 for a finite v and NaN for an infinite
/// or NaN one, so a sum of such products is 0 exactly when every value is finite. One comparison for a whole state, no
/// branch per element and no libm call.

#include <array>
#include <cstddef>

namespace trackline {

/// 0 when `v` is finite, NaN otherwise.
[[nodiscard]] constexpr double finite_probe(double v) noexcept { return v * 0.0; }

/// 0 when every element is finite, NaN otherwise. State types of their own provide
/// `finite_probe` beside them (found by argument-dependent lookup).
template <std::size_t N>
[[nodiscard]] constexpr double finite_probe(const std::array<double, N>& values) noexcept {
  // Two interleaved sums, which the compiler keeps in one 2-wide vector, rather than one
  // chain of N dependent additions (the order cannot matter: the result is 0 or NaN).
  double even = 0.0, odd = 0.0;
  std::size_t i = 0;
  for (; i + 2 <= N; i += 2) {
    even += values[i] * 0.0;
    odd += values[i + 1] * 0.0;
  }
  if (i < N) even += values[i] * 0.0;
  return even + odd;
}

/// True when `v` is finite.
[[nodiscard]] constexpr bool is_finite(double v) noexcept { return v * 0.0 == 0.0; }

/// True when every value of every argument is finite (each a double, a std::array or a
/// state type with a `finite_probe` overload).
template <class... T>
[[nodiscard]] constexpr bool all_finite(const T&... values) noexcept {
  return (0.0 + ... + finite_probe(values)) == 0.0;
}

}  // namespace trackline
