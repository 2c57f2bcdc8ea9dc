#pragma once
/// @file
/// The classical fourth-order Runge-Kutta step on a fixed-size state (model.md M21).

#include <array>
#include <cstddef>

namespace trackline {

/// x + h * d, element-wise, for fixed-size states.
template <std::size_t N>
[[nodiscard]] constexpr std::array<double, N> axpy(const std::array<double, N>& x, double h,
                                                   const std::array<double, N>& d) noexcept {
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h * d[i];
  return out;
}

/// One RK4 step of x' = f(c, x) from x over a step h, where c in {0, 1/2, 1/2, 1} is the
/// stage's fraction of the step (so f can evaluate time-dependent inputs at t + c h).
/// The weights are applied as (k1 + 2 k2 + 2 k3 + k4) h / 6 in this fixed order, so results
/// are reproducible bit for bit.
template <std::size_t N, class F>
[[nodiscard]] std::array<double, N> rk4_step(F&& f, const std::array<double, N>& x, double h) noexcept {
  const std::array<double, N> k1 = f(0.0, x);
  const std::array<double, N> k2 = f(0.5, axpy(x, 0.5 * h, k1));
  const std::array<double, N> k3 = f(0.5, axpy(x, 0.5 * h, k2));
  const std::array<double, N> k4 = f(1.0, axpy(x, h, k3));
  std::array<double, N> out{};
  const double sixth = h / 6.0;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

}  // namespace trackline
