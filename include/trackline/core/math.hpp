#pragma once
/// @file
/// The elementary functions of the simulation (docs/model.md section 0, "Elementary functions";
/// M0a): sin, cos, sincos, tan, atan, atan2, acos, exp, tanh, pow and hypot from SLEEF's
/// deterministic family (libsleef-dev, `Sleef_cinz_*`: no FMA, the same bits at every vector
/// width and on every x86-64 machine), with SLEEF's bound of 1.0 ulp (0.5 ulp for hypot).
///
/// Why not libm: the batch engine (sim/batch.hpp) advances cases in SIMD lanes with SLEEF's
/// vector functions, and a case must give the same bytes in a lane as on its own (issue 26,
/// requirement 2). SLEEF's deterministic functions give bitwise the same result in their 1-,
/// 2-, 4- and 8-lane forms (tests/unit/test_math.cpp checks it on this machine's widths), so the
/// scalar code calls the same functions. glibc's are not guaranteed to: it picks an FMA variant
/// of sin, cos, exp and atan on machines that have FMA, so a run could differ in its last bits
/// between the nodes of a cluster; these do not.
///
/// The one-value forms call SLEEF's 2-lane SSE2 functions with the value in lane 0 (SSE2 is
/// part of x86-64; on another architecture the portable C form, the same bits). Everything
/// in the per-step code (plant, guidance, control, metrics, sim) calls these, never std::sin
/// and the like; sqrt, fabs, floor and remainder are exact in IEEE arithmetic and stay std's.

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <sleef.h>

namespace trackline::math {

/// sin and cos of one angle.
struct SineCosine {
  double sin;
  double cos;
};

#if defined(__SSE2__)
namespace detail {
[[nodiscard, gnu::always_inline]] inline __m128d in_lane0(double x) noexcept { return _mm_set_sd(x); }
[[nodiscard, gnu::always_inline]] inline double lane0(__m128d v) noexcept { return _mm_cvtsd_f64(v); }
}  // namespace detail

/// sin x (x [rad]).
[[nodiscard]] inline double sin(double x) noexcept {
  return detail::lane0(Sleef_cinz_sind2_u35sse2(detail::in_lane0(x)));
}
/// cos x (x [rad]).
[[nodiscard]] inline double cos(double x) noexcept {
  return detail::lane0(Sleef_cinz_cosd2_u35sse2(detail::in_lane0(x)));
}
/// sin x and cos x in one call (x [rad]), each within 3.5 ulp. SLEEF computes them together,
/// so they are not always bitwise what sin and cos give (a third of values differ in the last
/// bits):
/// code that needs both of one angle calls this, in scalar and in lanes alike.
[[nodiscard]] inline SineCosine sincos(double x) noexcept {
  const Sleef___m128d_2 r = Sleef_cinz_sincosd2_u35sse2(detail::in_lane0(x));
  return {detail::lane0(r.x), detail::lane0(r.y)};
}
/// tan x (x [rad]).
[[nodiscard]] inline double tan(double x) noexcept {
  return detail::lane0(Sleef_cinz_tand2_u35sse2(detail::in_lane0(x)));
}
/// atan x [rad], in (−π/2, π/2).
[[nodiscard]] inline double atan(double x) noexcept {
  return detail::lane0(Sleef_cinz_atand2_u35sse2(detail::in_lane0(x)));
}
/// The angle of the vector (x, y) [rad], in [−π, π] (std::atan2's argument order: y first).
[[nodiscard]] inline double atan2(double y, double x) noexcept {
  return detail::lane0(Sleef_cinz_atan2d2_u35sse2(detail::in_lane0(y), detail::in_lane0(x)));
}
/// acos x [rad], in [0, π].
[[nodiscard]] inline double acos(double x) noexcept {
  return detail::lane0(Sleef_cinz_acosd2_u35sse2(detail::in_lane0(x)));
}
/// e^x.
[[nodiscard]] inline double exp(double x) noexcept {
  return detail::lane0(Sleef_cinz_expd2_u10sse2(detail::in_lane0(x)));
}
/// tanh x.
[[nodiscard]] inline double tanh(double x) noexcept {
  return detail::lane0(Sleef_cinz_tanhd2_u35sse2(detail::in_lane0(x)));
}
/// x^y.
[[nodiscard]] inline double pow(double x, double y) noexcept {
  return detail::lane0(Sleef_cinz_powd2_u10sse2(detail::in_lane0(x), detail::in_lane0(y)));
}
/// sqrt(x² + y²) without overflow or underflow in the squares.
[[nodiscard]] inline double hypot(double x, double y) noexcept {
  return detail::lane0(Sleef_cinz_hypotd2_u35sse2(detail::in_lane0(x), detail::in_lane0(y)));
}
#else
[[nodiscard]] inline double sin(double x) noexcept { return Sleef_cinz_sind1_u35purec(x); }
[[nodiscard]] inline double cos(double x) noexcept { return Sleef_cinz_cosd1_u35purec(x); }
[[nodiscard]] inline SineCosine sincos(double x) noexcept {
  const Sleef_double_2 r = Sleef_cinz_sincosd1_u35purec(x);
  return {r.x, r.y};
}
[[nodiscard]] inline double tan(double x) noexcept { return Sleef_cinz_tand1_u35purec(x); }
[[nodiscard]] inline double atan(double x) noexcept { return Sleef_cinz_atand1_u35purec(x); }
[[nodiscard]] inline double atan2(double y, double x) noexcept { return Sleef_cinz_atan2d1_u35purec(y, x); }
[[nodiscard]] inline double acos(double x) noexcept { return Sleef_cinz_acosd1_u35purec(x); }
[[nodiscard]] inline double exp(double x) noexcept { return Sleef_cinz_expd1_u10purec(x); }
[[nodiscard]] inline double tanh(double x) noexcept { return Sleef_cinz_tanhd1_u35purec(x); }
[[nodiscard]] inline double pow(double x, double y) noexcept { return Sleef_cinz_powd1_u10purec(x, y); }
[[nodiscard]] inline double hypot(double x, double y) noexcept { return Sleef_cinz_hypotd1_u35purec(x, y); }
#endif

}  // namespace trackline::math
