#pragma once
/// @file
/// The classical fourth-order Runge-Kutta step on a fixed-size state (model.md M21).

#include <array>
#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace trackline {

/// sum_i a_i b_i in a fixed order with four interleaved partial sums: the same result on
/// every build (no reassociation by the compiler), and four independent chains the CPU and
/// the vectoriser can run side by side, where one running sum would serialise every add.
template <std::size_t N, class S = double>
[[nodiscard]] constexpr S dot(const S* a, const S* b) noexcept {
  S partial[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= N; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) partial[lane] += a[i + lane] * b[i + lane];
  for (; i < N; ++i) partial[i % 4] += a[i] * b[i];
  return (partial[0] + partial[1]) + (partial[2] + partial[3]);
}

namespace detail {
/// The scalars a state is made of: double, or a lane type of core/lanes.hpp (a class with a
/// static `size` and the arithmetic of double), each lane a case of its own.
template <class S>
concept StateScalar = std::same_as<S, double> || requires(S a) {
  { S::size } -> std::convertible_to<std::size_t>;
  { a + a* a } -> std::same_as<S>;
};
template <class X>
inline constexpr bool is_scalar_array = false;
template <StateScalar S, std::size_t N>
inline constexpr bool is_scalar_array<std::array<S, N>> = true;
}  // namespace detail

/// A state RK4 can step (model.md M21): a scalar (double or lanes), a std::array of scalars,
/// or a struct that lists its parts, in declaration order, in `static constexpr ...
/// components` (a std::array of `S X::*` for a scalar S, or a std::tuple of member pointers
/// whose members are again such states). The vector algebra below is then written once for
/// every vessel, controller and loop state, and for one case (double) or one per lane.
template <class X>
concept Rk4State = detail::StateScalar<X> || detail::is_scalar_array<X> || requires {
  std::tuple_size<std::remove_cvref_t<decltype(X::components)>>::value;
};

namespace detail {

/// The number of parts a struct state lists.
template <class X>
inline constexpr std::size_t part_count = std::tuple_size_v<std::remove_cvref_t<decltype(X::components)>>;

template <class A>
inline constexpr bool is_std_array = false;
template <class E, std::size_t N>
inline constexpr bool is_std_array<std::array<E, N>> = true;

/// True for a struct whose parts are all scalars (a std::array of `S X::*`).
template <class X>
concept FlatState = is_std_array<std::remove_cvref_t<decltype(X::components)>>;

// A state of doubles (a std::array, or a struct of doubles) is combined by plain constexpr
// functions, as each state's hand-written ones were, which GCC inlines and vectorises as
// before; only a state of parts (the loop's) is forced inline part by part (rk4_step's
// comment). Forcing every level inline instead cost 266 instructions a step of case 3
// (callgrind).

template <class X, class H, std::size_t... I>
[[nodiscard]] constexpr X flat_axpy(const X& x, H h, const X& d, std::index_sequence<I...>) noexcept {
  return X{(x.*X::components[I] + h * d.*X::components[I])...};
}

template <class X, class H, std::size_t... I>
[[nodiscard]] constexpr X flat_combine(const X& x, H h, const X& k1, const X& k2, const X& k3, const X& k4,
                                       std::index_sequence<I...>) noexcept {
  const H sixth = h / 6.0;
  return X{(x.*X::components[I] + sixth * (k1.*X::components[I] + 2.0 * k2.*X::components[I] +
                                           2.0 * k3.*X::components[I] + k4.*X::components[I]))...};
}

template <class S, std::size_t N, class H>
[[nodiscard]] constexpr std::array<S, N> array_axpy(const std::array<S, N>& x, H h,
                                                    const std::array<S, N>& d) noexcept {
  std::array<S, N> out;  // every element is written below
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h * d[i];
  return out;
}

template <class S, std::size_t N, class H>
[[nodiscard]] constexpr std::array<S, N> array_combine(const std::array<S, N>& x, H h, const std::array<S, N>& k1,
                                                       const std::array<S, N>& k2, const std::array<S, N>& k3,
                                                       const std::array<S, N>& k4) noexcept {
  std::array<S, N> out;  // every element is written below
  const H sixth = h / 6.0;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

}  // namespace detail

/// x + h * d, element by element (the RK4 stage argument). The step h is a double, or for a
/// state of lanes one step per lane (H the lane type).
template <Rk4State X, class H>
[[nodiscard, gnu::always_inline]] constexpr X axpy(const X& x, H h, const X& d) noexcept;

/// x + h/6 (k1 + 2 k2 + 2 k3 + k4), element by element, in this fixed order so that results
/// are reproducible bit for bit.
template <Rk4State X, class H>
[[nodiscard, gnu::always_inline]] constexpr X rk4_combine(const X& x, H h, const X& k1, const X& k2, const X& k3,
                                                          const X& k4) noexcept;

namespace detail {

template <class X, class H, std::size_t... I>
[[nodiscard, gnu::always_inline]] constexpr X parts_axpy(const X& x, H h, const X& d,
                                                         std::index_sequence<I...>) noexcept {
  return X{axpy(x.*std::get<I>(X::components), h, d.*std::get<I>(X::components))...};
}

template <class X, class H, std::size_t... I>
[[nodiscard, gnu::always_inline]] constexpr X parts_combine(const X& x, H h, const X& k1, const X& k2, const X& k3,
                                                            const X& k4, std::index_sequence<I...>) noexcept {
  return X{rk4_combine(x.*std::get<I>(X::components), h, k1.*std::get<I>(X::components),
                       k2.*std::get<I>(X::components), k3.*std::get<I>(X::components),
                       k4.*std::get<I>(X::components))...};
}

}  // namespace detail

template <Rk4State X, class H>
constexpr X axpy(const X& x, H h, const X& d) noexcept {
  if constexpr (detail::StateScalar<X>)
    return x + h * d;
  else if constexpr (detail::is_scalar_array<X>)
    return detail::array_axpy(x, h, d);
  else if constexpr (detail::FlatState<X>)
    return detail::flat_axpy(x, h, d, std::make_index_sequence<detail::part_count<X>>{});
  else
    return detail::parts_axpy(x, h, d, std::make_index_sequence<detail::part_count<X>>{});
}

template <Rk4State X, class H>
constexpr X rk4_combine(const X& x, H h, const X& k1, const X& k2, const X& k3, const X& k4) noexcept {
  if constexpr (detail::StateScalar<X>)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  else if constexpr (detail::is_scalar_array<X>)
    return detail::array_combine(x, h, k1, k2, k3, k4);
  else if constexpr (detail::FlatState<X>)
    return detail::flat_combine(x, h, k1, k2, k3, k4, std::make_index_sequence<detail::part_count<X>>{});
  else
    return detail::parts_combine(x, h, k1, k2, k3, k4, std::make_index_sequence<detail::part_count<X>>{});
}

/// Component i of a struct state listed in `components` as doubles, in that order; an i past
/// the end gives the last (for tests and tools: the loop never indexes).
template <class S>
[[nodiscard]] constexpr double& state_component(S& s, std::size_t i) noexcept {
  constexpr std::size_t n = S::components.size();
  return s.*S::components[i < n ? i : n - 1];
}
template <class S>
[[nodiscard]] constexpr double state_component(const S& s, std::size_t i) noexcept {
  constexpr std::size_t n = S::components.size();
  return s.*S::components[i < n ? i : n - 1];
}

/// The same step when the caller has already evaluated the first stage k1 = f(0, x).
/// Always inlined: the stage derivatives then stay in the caller's frame instead of being
/// returned through memory (TLC's closed-loop step 12 % faster, docs/performance.md).
template <class X, class F, class H = double>
[[nodiscard, gnu::always_inline]] inline X rk4_step(F&& f, const X& x, const X& k1, H h) noexcept {
  const X k2 = f(0.5, axpy(x, 0.5 * h, k1));
  const X k3 = f(0.5, axpy(x, 0.5 * h, k2));
  const X k4 = f(1.0, axpy(x, h, k3));
  return rk4_combine(x, h, k1, k2, k3, k4);
}

/// One RK4 step of x' = f(c, x) from x over a step h, where c in {0, 1/2, 1/2, 1} is the
/// stage's fraction of the step (so f can evaluate time-dependent inputs at t + c h).
/// X is an Rk4State (above) or any type with `axpy` and `rk4_combine` overloads found by
/// argument-dependent lookup.
template <class X, class F>
[[nodiscard]] X rk4_step(F&& f, const X& x, double h) noexcept {
  return rk4_step(f, x, f(0.0, x), h);
}

}  // namespace trackline
