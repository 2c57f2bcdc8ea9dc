#pragma once
/// @file
/// A value of N cases side by side, one per SIMD lane (issue 26): the scalar type the batch
/// engine instantiates the per-step code with in place of `double` (sim/batch.hpp), the way
/// Drake templates its systems on the scalar. Arithmetic is element by element and IEEE exact
/// (+, −, ×, ÷, sqrt, min, max, comparisons), with no contraction into FMA (-ffp-contract=off
/// and no fused operation here), so a lane computes bitwise what the same code computes on one
/// double. The elementary functions are SLEEF's deterministic vector forms (core/math.hpp,
/// docs/model.md M0a), bitwise the scalar ones at every width.
///
/// Why GCC's vector extensions and not Highway's or xsimd's vector types: both libraries'
/// operations are only usable inside functions compiled for their instruction set (Highway's
/// HWY_ATTR; xsimd's per-target translation units), which would force every vessel, path and
/// controller into per-target headers. A vector-extension type has no instruction set of its
/// own: the per-step templates compile once, for the portable baseline, and the batch engine's
/// entry for AVX2 or AVX-512 (`[[gnu::target, gnu::flatten]]`, sim/batch.cpp) inlines them and
/// is compiled for that set; every out-of-line copy stays baseline code, so no function of the
/// wrong set can be picked by the linker. The instruction set is chosen at run time
/// (lane_instruction_set()), and the math calls SLEEF's widest form the machine has.

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

#include "trackline/core/math.hpp"
#include "trackline/core/math_functions.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
// SLEEF's AVX and AVX-512F forms, which sleef.h declares only where __AVX__ / __AVX512F__ is
// defined (a translation unit compiled for that set), declared with sleef.h's types for the
// lane types that call them in place (below).
#ifndef Sleef___m256d_2_DEFINED
typedef struct {
  __m256d x, y;
} Sleef___m256d_2;
#define Sleef___m256d_2_DEFINED
#endif
#ifndef Sleef___m512d_2_DEFINED
typedef struct {
  __m512d x, y;
} Sleef___m512d_2;
#define Sleef___m512d_2_DEFINED
#endif
#define TRACKLINE_DECLARE_SLEEF_UNARY(name, accuracy)              \
  __m256d Sleef_cinz_##name##d4_##accuracy##avx(__m256d) noexcept; \
  __m512d Sleef_cinz_##name##d8_##accuracy##avx512fnofma(__m512d) noexcept;
#define TRACKLINE_DECLARE_SLEEF_BINARY(name, accuracy)                      \
  __m256d Sleef_cinz_##name##d4_##accuracy##avx(__m256d, __m256d) noexcept; \
  __m512d Sleef_cinz_##name##d8_##accuracy##avx512fnofma(__m512d, __m512d) noexcept;
#define TRACKLINE_DECLARE_SLEEF_SINCOS_(accuracy)                        \
  Sleef___m256d_2 Sleef_cinz_sincosd4_##accuracy##avx(__m256d) noexcept; \
  Sleef___m512d_2 Sleef_cinz_sincosd8_##accuracy##avx512fnofma(__m512d) noexcept;
#define TRACKLINE_DECLARE_SLEEF_SINCOS(accuracy) TRACKLINE_DECLARE_SLEEF_SINCOS_(accuracy)
extern "C" {
TRACKLINE_MATH_UNARY_FUNCTIONS(TRACKLINE_DECLARE_SLEEF_UNARY)
TRACKLINE_MATH_BINARY_FUNCTIONS(TRACKLINE_DECLARE_SLEEF_BINARY)
TRACKLINE_DECLARE_SLEEF_SINCOS(TRACKLINE_MATH_SINCOS_ACCURACY)
}
#undef TRACKLINE_DECLARE_SLEEF_UNARY
#undef TRACKLINE_DECLARE_SLEEF_BINARY
#undef TRACKLINE_DECLARE_SLEEF_SINCOS
#undef TRACKLINE_DECLARE_SLEEF_SINCOS_
#endif  // __x86_64__

namespace trackline {

/// The widest vector instructions the lanes' math may use on this machine.
enum class LaneInstructionSet : std::uint8_t {
  sse2,    ///< 2 doubles a register: every x86-64 machine
  avx2,    ///< 4 doubles (AVX2: the batch engine's integer masks; its math needs AVX alone)
  avx512,  ///< 8 doubles (AVX-512F)
};

/// The name of an instruction set as docs and the CLI write it ("sse2", "avx2", "avx512").
[[nodiscard]] const char* to_string(LaneInstructionSet set) noexcept;

/// The widest set this machine supports (CPUID and the operating system's register saving),
/// lowered by limit_lane_instruction_set().
[[nodiscard]] LaneInstructionSet lane_instruction_set() noexcept;

/// Uses at most `set` from now on (for tests comparing the widths, and `--lanes`); a set the
/// machine lacks is not raised to. Not thread-safe against lanes running: call before.
void limit_lane_instruction_set(LaneInstructionSet set) noexcept;

/// The vector types of N doubles and of N 64-bit masks. Spelled out per width: GCC drops a
/// vector_size attribute whose size depends on a template parameter.
template <std::size_t N>
struct LaneVectors;
template <>
struct LaneVectors<2> {
  typedef double values __attribute__((vector_size(16)));
  typedef std::int64_t masks __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<4> {
  typedef double values __attribute__((vector_size(32)));
  typedef std::int64_t masks __attribute__((vector_size(32)));
};
template <>
struct LaneVectors<8> {
  typedef double values __attribute__((vector_size(64)));
  typedef std::int64_t masks __attribute__((vector_size(64)));
};

/// A mask of N lanes: each lane all ones (true) or zero (false).
template <std::size_t N>
struct LaneMask {
  using Vector = typename LaneVectors<N>::masks;
  Vector bits;

  [[nodiscard]] bool operator[](std::size_t i) const noexcept { return bits[i] != 0; }
  [[nodiscard]] friend LaneMask operator&&(LaneMask a, LaneMask b) noexcept { return {a.bits & b.bits}; }
  [[nodiscard]] friend LaneMask operator||(LaneMask a, LaneMask b) noexcept { return {a.bits | b.bits}; }
  [[nodiscard]] friend LaneMask operator!(LaneMask a) noexcept { return {~a.bits}; }
};

/// How a lane type calls its elementary functions (core/math.hpp's, SLEEF's deterministic
/// forms: the same bits in every one).
enum class LaneMath : std::uint8_t {
  /// Through lanes_detail, on the machine's widest set (lane_instruction_set()): usable from
  /// any code, at the price of a call and a trip through memory per function.
  dispatched,
  sse2,     ///< SLEEF's 2-lane SSE2 forms, called in place (any x86-64 code)
  avx,      ///< SLEEF's 4-lane AVX forms, called in place: only inside code compiled for AVX2
  avx512f,  ///< SLEEF's 8-lane AVX-512F forms, called in place: only inside code for AVX-512F
};

/// N doubles, one per lane. An aggregate: Lanes<4>{} is four zeros. `M` says how its math is
/// called: the batch engine's entry for an instruction set (sim/batch.hpp) runs on the lane
/// type of that set, whose functions call SLEEF's form for the set in place (a twelfth of
/// FDO-TLC's step on AVX2 went to the dispatch); every other user has the dispatched form.
template <std::size_t N, LaneMath M = LaneMath::dispatched>
struct Lanes {
  static_assert(N == 2 || N == 4 || N == 8, "the lane widths of SSE2, AVX and AVX-512");
  using Vector = typename LaneVectors<N>::values;
  static constexpr std::size_t size = N;
  Vector v;

  Lanes() noexcept = default;
  /// Every lane x (so that scalar constants mix with lanes as they do with doubles).
  constexpr Lanes(double x) noexcept : v(Vector{} + x) {}  // NOLINT: implicit like a double
  constexpr explicit Lanes(Vector x) noexcept : v(x) {}

  [[nodiscard]] static Lanes load(const double* p) noexcept {
    Lanes r;
    __builtin_memcpy(&r.v, p, sizeof(Vector));
    return r;
  }
  void store(double* p) const noexcept { __builtin_memcpy(p, &v, sizeof(Vector)); }
  [[nodiscard]] double operator[](std::size_t i) const noexcept { return v[i]; }
  void set(std::size_t i, double x) noexcept { v[i] = x; }

  [[nodiscard]] friend Lanes operator+(Lanes a, Lanes b) noexcept { return Lanes(a.v + b.v); }
  [[nodiscard]] friend Lanes operator-(Lanes a, Lanes b) noexcept { return Lanes(a.v - b.v); }
  [[nodiscard]] friend Lanes operator*(Lanes a, Lanes b) noexcept { return Lanes(a.v * b.v); }
  [[nodiscard]] friend Lanes operator/(Lanes a, Lanes b) noexcept { return Lanes(a.v / b.v); }
  [[nodiscard]] friend Lanes operator-(Lanes a) noexcept { return Lanes(-a.v); }
  Lanes& operator+=(Lanes b) noexcept { return v += b.v, *this; }
  Lanes& operator-=(Lanes b) noexcept { return v -= b.v, *this; }
  Lanes& operator*=(Lanes b) noexcept { return v *= b.v, *this; }
  Lanes& operator/=(Lanes b) noexcept { return v /= b.v, *this; }

  [[nodiscard]] friend LaneMask<N> operator<(Lanes a, Lanes b) noexcept { return {a.v < b.v}; }
  [[nodiscard]] friend LaneMask<N> operator<=(Lanes a, Lanes b) noexcept { return {a.v <= b.v}; }
  [[nodiscard]] friend LaneMask<N> operator>(Lanes a, Lanes b) noexcept { return {a.v > b.v}; }
  [[nodiscard]] friend LaneMask<N> operator>=(Lanes a, Lanes b) noexcept { return {a.v >= b.v}; }
  [[nodiscard]] friend LaneMask<N> operator==(Lanes a, Lanes b) noexcept { return {a.v == b.v}; }
  [[nodiscard]] friend LaneMask<N> operator!=(Lanes a, Lanes b) noexcept { return {a.v != b.v}; }
};

/// The mask type of a scalar type: bool for double.
template <class T>
struct MaskOfT {
  using type = bool;
};
template <std::size_t N, LaneMath M>
struct MaskOfT<Lanes<N, M>> {
  using type = LaneMask<N>;
};
template <class T>
using MaskOf = typename MaskOfT<T>::type;

/// Lane by lane: a where `mask`, else b (the branch of scalar code, taken per lane).
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> select(LaneMask<N> mask, Lanes<N, M> a, Lanes<N, M> b) noexcept {
  return Lanes<N, M>(mask.bits ? a.v : b.v);
}
[[nodiscard]] constexpr double select(bool mask, double a, double b) noexcept { return mask ? a : b; }

/// True when some lane / every lane of `mask` is set (a bool is its own).
template <std::size_t N>
[[nodiscard]] bool any(LaneMask<N> mask) noexcept {
  std::int64_t r = 0;
  for (std::size_t i = 0; i < N; ++i) r |= mask.bits[i];
  return r != 0;
}
template <std::size_t N>
[[nodiscard]] bool all(LaneMask<N> mask) noexcept {
  std::int64_t r = -1;
  for (std::size_t i = 0; i < N; ++i) r &= mask.bits[i];
  return r != 0;
}
[[nodiscard]] constexpr bool any(bool mask) noexcept { return mask; }
[[nodiscard]] constexpr bool all(bool mask) noexcept { return mask; }

/// True where a and b have the same bits (a NaN equals itself, −0 differs from +0): the test
/// of a stored value's argument (core/signals.hpp, SharedTerms::atan).
[[nodiscard]] inline bool same_bits(double a, double b) noexcept {
  return __builtin_bit_cast(std::uint64_t, a) == __builtin_bit_cast(std::uint64_t, b);
}
template <std::size_t N, LaneMath M>
[[nodiscard]] LaneMask<N> same_bits(Lanes<N, M> a, Lanes<N, M> b) noexcept {
  using Bits = typename LaneVectors<N>::masks;
  return {__builtin_bit_cast(Bits, a.v) == __builtin_bit_cast(Bits, b.v)};
}

/// v limited to [lo, hi], std::clamp's comparisons in its order (v < lo ? lo : hi < v ? hi : v),
/// for a double or lane by lane.
template <class T>
[[nodiscard, gnu::always_inline]] inline T clamp(T v, T lo, T hi) noexcept {
  return select(v < lo, lo, select(hi < v, hi, v));
}

/// |x|, sqrt x, copysign, min and max lane by lane; each exactly what std's give on one double (min and
/// max as std::min/std::max: (b < a) ? b : a and (a < b) ? b : a, NaN handling included).
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> abs(Lanes<N, M> x) noexcept {
  Lanes<N, M> r;
  for (std::size_t i = 0; i < N; ++i) r.v[i] = __builtin_fabs(x.v[i]);
  return r;
}
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> sqrt(Lanes<N, M> x) noexcept {
  Lanes<N, M> r;
  for (std::size_t i = 0; i < N; ++i) r.v[i] = __builtin_sqrt(x.v[i]);
  return r;
}
/// The IEEE remainder x - n y (n the integer nearest x/y, ties to even), lane by lane: exact,
/// std::remainder's call for each lane (no vector form; a fillet arc's swept angle, the only
/// user in lanes, calls it once a stage).
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> remainder(Lanes<N, M> x, Lanes<N, M> y) noexcept {
  Lanes<N, M> r;
  for (std::size_t i = 0; i < N; ++i) r.v[i] = __builtin_remainder(x.v[i], y.v[i]);
  return r;
}
/// |magnitude| with the sign bit of `sign`, lane by lane: std::copysign's bits.
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> copysign(Lanes<N, M> magnitude, Lanes<N, M> sign) noexcept {
  Lanes<N, M> r;
  for (std::size_t i = 0; i < N; ++i) r.v[i] = __builtin_copysign(magnitude.v[i], sign.v[i]);
  return r;
}
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> min(Lanes<N, M> a, Lanes<N, M> b) noexcept {
  return select(b < a, b, a);
}
template <std::size_t N, LaneMath M>
[[nodiscard]] Lanes<N, M> max(Lanes<N, M> a, Lanes<N, M> b) noexcept {
  return select(a < b, b, a);
}

/// The cases a scalar carries: 1 for a double, N for Lanes<N>.
template <class T>
inline constexpr std::size_t lane_count = 1;
template <std::size_t N, LaneMath M>
inline constexpr std::size_t lane_count<Lanes<N, M>> = N;
template <class T>
inline constexpr bool is_lanes = lane_count<T> > 1;

/// Lane i of a scalar (a double is its own only lane), and setting it.
[[nodiscard]] constexpr double lane(double x, std::size_t) noexcept { return x; }
template <std::size_t N, LaneMath M>
[[nodiscard]] double lane(Lanes<N, M> x, std::size_t i) noexcept {
  return x[i];
}
[[nodiscard]] constexpr bool lane(bool m, std::size_t) noexcept { return m; }
template <std::size_t N>
[[nodiscard]] bool lane(LaneMask<N> m, std::size_t i) noexcept {
  return m[i];
}
constexpr void set_lane(double& x, std::size_t, double value) noexcept { x = value; }
template <std::size_t N, LaneMath M>
void set_lane(Lanes<N, M>& x, std::size_t i, double value) noexcept {
  x.set(i, value);
}

// ---- packing cases into lanes ------------------------------------------------------------
// A model's per-stage part (a "kernel", docs/architecture.md) is a class template over the
// scalar whose data members are scalars, std::arrays of scalars or other kernels, listed in
// `static constexpr std::tuple components` (member pointers, like an RK4 state's, declared
// after the members). Its lane form is filled from N validated double models, member by
// member: lane k of each member is case k's. A model's options that choose code are not
// members of a kernel; the batch engine groups cases by them (sim/batch.hpp).

namespace lanes_detail {
template <class A>
inline constexpr bool is_array = false;
template <class E, std::size_t M>
inline constexpr bool is_array<std::array<E, M>> = true;
template <class X>
inline constexpr std::size_t component_count = std::tuple_size_v<std::remove_cvref_t<decltype(X::components)>>;
}  // namespace lanes_detail

/// Lane `k` of `out` set from `in`: a double scalar, array or kernel of the same shape.
template <class Out, class In>
void pack_lane(Out& out, std::size_t k, const In& in) noexcept {
  if constexpr (std::is_arithmetic_v<In>) {
    set_lane(out, k, static_cast<double>(in));
  } else if constexpr (lanes_detail::is_array<In>) {
    for (std::size_t i = 0; i < in.size(); ++i) pack_lane(out[i], k, in[i]);
  } else {
    static_assert(lanes_detail::component_count<Out> == lanes_detail::component_count<In>,
                  "a kernel's lane form lists the members its double form lists");
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (pack_lane(out.*std::get<I>(Out::components), k, in.*std::get<I>(In::components)), ...);
    }
    (std::make_index_sequence<lanes_detail::component_count<In>>{});
  }
}

/// `out` (a double scalar, array or kernel) set from lane `k` of `in`.
template <class Out, class In>
void unpack_lane(Out& out, const In& in, std::size_t k) noexcept {
  if constexpr (std::is_arithmetic_v<Out>) {
    out = lane(in, k);
  } else if constexpr (lanes_detail::is_array<Out>) {
    for (std::size_t i = 0; i < out.size(); ++i) unpack_lane(out[i], in[i], k);
  } else {
    static_assert(lanes_detail::component_count<Out> == lanes_detail::component_count<In>,
                  "a kernel's lane form lists the members its double form lists");
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (unpack_lane(out.*std::get<I>(Out::components), in.*std::get<I>(In::components), k), ...);
    }
    (std::make_index_sequence<lanes_detail::component_count<Out>>{});
  }
}

/// Calls f(into_value, from_value) on each pair of Lanes<N> of two values of one lane form
/// (a Lanes, a std::array of them or a kernel listing `components`), member by member: the
/// lane-to-lane copies and selects of the batch engine (sim/batch.hpp).
template <class X, class F>
void for_each_lane_value(X& into, const X& from, F&& f) noexcept {
  if constexpr (std::is_arithmetic_v<X>) {
    // the element type of an empty part (std::array<double, 0>): nothing to visit
  } else if constexpr (is_lanes<X>) {
    f(into, from);
  } else if constexpr (lanes_detail::is_array<X>) {
    for (std::size_t i = 0; i < into.size(); ++i) for_each_lane_value(into[i], from[i], f);
  } else {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (for_each_lane_value(into.*std::get<I>(X::components), from.*std::get<I>(X::components), f), ...);
    }
    (std::make_index_sequence<lanes_detail::component_count<X>>{});
  }
}

namespace math {

/// The lane forms of core/math.hpp's functions, on the widest vectors the machine has
/// (src/core/lane_math*.cpp): `count` doubles (2, 4 or 8) from `x` (and `y`) into `out`.
namespace lanes_detail {
void sin(const double* x, double* out, std::size_t count) noexcept;
void cos(const double* x, double* out, std::size_t count) noexcept;
void sincos(const double* x, double* sin_out, double* cos_out, std::size_t count) noexcept;
void tan(const double* x, double* out, std::size_t count) noexcept;
void atan(const double* x, double* out, std::size_t count) noexcept;
void atan2(const double* y, const double* x, double* out, std::size_t count) noexcept;
void acos(const double* x, double* out, std::size_t count) noexcept;
void exp(const double* x, double* out, std::size_t count) noexcept;
void tanh(const double* x, double* out, std::size_t count) noexcept;
void pow(const double* x, const double* y, double* out, std::size_t count) noexcept;
void hypot(const double* x, const double* y, double* out, std::size_t count) noexcept;
}  // namespace lanes_detail

/// sin and cos of N angles.
template <std::size_t N, LaneMath M = LaneMath::dispatched>
struct LaneSineCosine {
  Lanes<N, M> sin;
  Lanes<N, M> cos;
};

#define TRACKLINE_LANE_UNARY(name)                                                                 \
  template <std::size_t N>                                                                         \
  [[nodiscard]] Lanes<N> name(Lanes<N> x) noexcept {                                               \
    Lanes<N> r;                                                                                    \
    lanes_detail::name(reinterpret_cast<const double*>(&x.v), reinterpret_cast<double*>(&r.v), N); \
    return r;                                                                                      \
  }
#define TRACKLINE_LANE_BINARY(name)                                                                  \
  template <std::size_t N>                                                                           \
  [[nodiscard]] Lanes<N> name(Lanes<N> a, Lanes<N> b) noexcept {                                     \
    Lanes<N> r;                                                                                      \
    lanes_detail::name(reinterpret_cast<const double*>(&a.v), reinterpret_cast<const double*>(&b.v), \
                       reinterpret_cast<double*>(&r.v), N);                                          \
    return r;                                                                                        \
  }
TRACKLINE_LANE_UNARY(sin)
TRACKLINE_LANE_UNARY(cos)
TRACKLINE_LANE_UNARY(tan)
TRACKLINE_LANE_UNARY(atan)
TRACKLINE_LANE_UNARY(acos)
TRACKLINE_LANE_UNARY(exp)
TRACKLINE_LANE_UNARY(tanh)
TRACKLINE_LANE_BINARY(atan2)
TRACKLINE_LANE_BINARY(pow)
TRACKLINE_LANE_BINARY(hypot)
#undef TRACKLINE_LANE_UNARY
#undef TRACKLINE_LANE_BINARY

template <std::size_t N>
[[nodiscard]] LaneSineCosine<N> sincos(Lanes<N> x) noexcept {
  LaneSineCosine<N> r;
  lanes_detail::sincos(reinterpret_cast<const double*>(&x.v), reinterpret_cast<double*>(&r.sin.v),
                       reinterpret_cast<double*>(&r.cos.v), N);
  return r;
}

#if defined(__x86_64__)
// ---- the lane types whose math is called in place -----------------------------------------
// Each calls SLEEF's form for its set directly, its vector in registers. The AVX and AVX-512F
// forms take 256- and 512-bit registers: they are called only from the batch engine's entry
// for that set, which inlines everything it runs (`flatten`, sim/batch.hpp) and is compiled
// for the set; an out-of-line copy of such a function (baseline code) is never called.
#define TRACKLINE_LANE_IN_PLACE_UNARY_(name, accuracy, width, math, set, type)                                         \
  [[nodiscard]] inline Lanes<width, LaneMath::math> name(Lanes<width, LaneMath::math> x) noexcept {                    \
    return Lanes<width, LaneMath::math>(__builtin_bit_cast(                                                            \
        typename Lanes<width>::Vector, Sleef_cinz_##name##d##width##_##accuracy##set(__builtin_bit_cast(type, x.v)))); \
  }
#define TRACKLINE_LANE_IN_PLACE_BINARY_(name, accuracy, width, math, set, type)                                        \
  [[nodiscard]] inline Lanes<width, LaneMath::math> name(Lanes<width, LaneMath::math> a,                               \
                                                         Lanes<width, LaneMath::math> b) noexcept {                    \
    return Lanes<width, LaneMath::math>(__builtin_bit_cast(                                                            \
        typename Lanes<width>::Vector,                                                                                 \
        Sleef_cinz_##name##d##width##_##accuracy##set(__builtin_bit_cast(type, a.v), __builtin_bit_cast(type, b.v)))); \
  }
#define TRACKLINE_LANE_IN_PLACE_SINCOS_(accuracy, width, math, set, type)                                      \
  [[nodiscard]] inline LaneSineCosine<width, LaneMath::math> sincos(Lanes<width, LaneMath::math> x) noexcept { \
    using V = typename Lanes<width>::Vector;                                                                   \
    const auto r = Sleef_cinz_sincosd##width##_##accuracy##set(__builtin_bit_cast(type, x.v));                 \
    return {Lanes<width, LaneMath::math>(__builtin_bit_cast(V, r.x)),                                          \
            Lanes<width, LaneMath::math>(__builtin_bit_cast(V, r.y))};                                         \
  }
#define TRACKLINE_LANE_IN_PLACE_SINCOS(accuracy, width, math, set, type) \
  TRACKLINE_LANE_IN_PLACE_SINCOS_(accuracy, width, math, set, type)
#define TRACKLINE_LANE_SSE2_UNARY(name, accuracy) TRACKLINE_LANE_IN_PLACE_UNARY_(name, accuracy, 2, sse2, sse2, __m128d)
#define TRACKLINE_LANE_AVX_UNARY(name, accuracy) TRACKLINE_LANE_IN_PLACE_UNARY_(name, accuracy, 4, avx, avx, __m256d)
#define TRACKLINE_LANE_AVX512_UNARY(name, accuracy) \
  TRACKLINE_LANE_IN_PLACE_UNARY_(name, accuracy, 8, avx512f, avx512fnofma, __m512d)
#define TRACKLINE_LANE_SSE2_BINARY(name, accuracy) \
  TRACKLINE_LANE_IN_PLACE_BINARY_(name, accuracy, 2, sse2, sse2, __m128d)
#define TRACKLINE_LANE_AVX_BINARY(name, accuracy) TRACKLINE_LANE_IN_PLACE_BINARY_(name, accuracy, 4, avx, avx, __m256d)
#define TRACKLINE_LANE_AVX512_BINARY(name, accuracy) \
  TRACKLINE_LANE_IN_PLACE_BINARY_(name, accuracy, 8, avx512f, avx512fnofma, __m512d)
TRACKLINE_MATH_UNARY_FUNCTIONS(TRACKLINE_LANE_SSE2_UNARY)
TRACKLINE_MATH_UNARY_FUNCTIONS(TRACKLINE_LANE_AVX_UNARY)
TRACKLINE_MATH_UNARY_FUNCTIONS(TRACKLINE_LANE_AVX512_UNARY)
TRACKLINE_MATH_BINARY_FUNCTIONS(TRACKLINE_LANE_SSE2_BINARY)
TRACKLINE_MATH_BINARY_FUNCTIONS(TRACKLINE_LANE_AVX_BINARY)
TRACKLINE_MATH_BINARY_FUNCTIONS(TRACKLINE_LANE_AVX512_BINARY)
TRACKLINE_LANE_IN_PLACE_SINCOS(TRACKLINE_MATH_SINCOS_ACCURACY, 2, sse2, sse2, __m128d)
TRACKLINE_LANE_IN_PLACE_SINCOS(TRACKLINE_MATH_SINCOS_ACCURACY, 4, avx, avx, __m256d)
TRACKLINE_LANE_IN_PLACE_SINCOS(TRACKLINE_MATH_SINCOS_ACCURACY, 8, avx512f, avx512fnofma, __m512d)
#undef TRACKLINE_LANE_SSE2_UNARY
#undef TRACKLINE_LANE_AVX_UNARY
#undef TRACKLINE_LANE_AVX512_UNARY
#undef TRACKLINE_LANE_SSE2_BINARY
#undef TRACKLINE_LANE_AVX_BINARY
#undef TRACKLINE_LANE_AVX512_BINARY
#undef TRACKLINE_LANE_IN_PLACE_SINCOS
#undef TRACKLINE_LANE_IN_PLACE_SINCOS_
#undef TRACKLINE_LANE_IN_PLACE_UNARY_
#undef TRACKLINE_LANE_IN_PLACE_BINARY_
#endif  // __x86_64__

}  // namespace math
}  // namespace trackline
