#pragma once
/// @file
/// The classical fourth-order Runge-Kutta step on a fixed-size state (model.md M21).

#include <array>
#include <cstddef>

namespace trackline {

/// sum_i a_i b_i in a fixed order with four interleaved partial sums: the same result on
/// every build (no reassociation by the compiler), and four independent chains the CPU and
/// the vectoriser can run side by side, where one running sum would serialise every add.
template <std::size_t N>
[[nodiscard]] constexpr double dot(const double* a, const double* b) noexcept {
  double partial[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= N; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) partial[lane] += a[i + lane] * b[i + lane];
  for (; i < N; ++i) partial[i % 4] += a[i] * b[i];
  return (partial[0] + partial[1]) + (partial[2] + partial[3]);
}

/// x + h * d, element-wise, for fixed-size states.
template <std::size_t N>
[[nodiscard]] constexpr std::array<double, N> axpy(const std::array<double, N>& x, double h,
                                                   const std::array<double, N>& d) noexcept {
  std::array<double, N> out;  // every element is written below
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h * d[i];
  return out;
}

/// x + h/6 (k1 + 2 k2 + 2 k3 + k4), element-wise, in this fixed order so that results are
/// reproducible bit for bit.
template <std::size_t N>
[[nodiscard]] constexpr std::array<double, N> rk4_combine(const std::array<double, N>& x, double h,
                                                          const std::array<double, N>& k1,
                                                          const std::array<double, N>& k2,
                                                          const std::array<double, N>& k3,
                                                          const std::array<double, N>& k4) noexcept {
  std::array<double, N> out;  // every element is written below
  const double sixth = h / 6.0;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

/// The same step when the caller has already evaluated the first stage k1 = f(0, x).
/// Always inlined: the stage derivatives then stay in the caller's frame instead of being
/// returned through memory (TLC's closed-loop step 12 % faster, docs/performance.md).
template <class X, class F>
[[nodiscard, gnu::always_inline]] inline X rk4_step(F&& f, const X& x, const X& k1, double h) noexcept {
  const X k2 = f(0.5, axpy(x, 0.5 * h, k1));
  const X k3 = f(0.5, axpy(x, 0.5 * h, k2));
  const X k4 = f(1.0, axpy(x, h, k3));
  return rk4_combine(x, h, k1, k2, k3, k4);
}


/// One RK4 step of x' = f(c, x) from x over a step h, where c in {0, 1/2, 1/2, 1} is the
/// stage's fraction of the step (so f can evaluate time-dependent inputs at t + c h).
/// X is std::array<double, N> or any type with `axpy` and `rk4_combine` overloads found by
/// argument-dependent lookup (the closed loop's LoopState).
template <class X, class F>
[[nodiscard]] X rk4_step(F&& f, const X& x, double h) noexcept {
  return rk4_step(f, x, f(0.0, x), h);
}

}  // namespace trackline
