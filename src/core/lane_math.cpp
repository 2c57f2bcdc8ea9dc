// The lane math's entry points (core/lanes.hpp): each call runs on the widest registers of the
// instruction set chosen once (lane_instruction_set()), SSE2's kernels defined here,
// AVX's and AVX-512's in lane_math_avx.cpp and lane_math_avx512.cpp. Every width gives the same
// bits (SLEEF's deterministic forms; tests/unit/test_lanes.cpp), so the choice is speed only.
#include <emmintrin.h>
#include <sleef.h>

#include <atomic>
#include <cstddef>

#include "trackline/core/lanes.hpp"

namespace trackline::math {

namespace lanes_sse2 {
#define TRACKLINE_LANE_WIDTH 2
#define TRACKLINE_LANE_WIDTH_NAME d2
#define TRACKLINE_LANE_SET_NAME sse2
#define TRACKLINE_LANE_LOAD(p) _mm_loadu_pd(p)
#define TRACKLINE_LANE_STORE(p, v) _mm_storeu_pd(p, v)
#include "lane_math_kernels.hpp"
#undef TRACKLINE_LANE_WIDTH
#undef TRACKLINE_LANE_WIDTH_NAME
#undef TRACKLINE_LANE_SET_NAME
#undef TRACKLINE_LANE_LOAD
#undef TRACKLINE_LANE_STORE
}  // namespace lanes_sse2

// The other sets' kernels (their files are compiled for them).
#define TRACKLINE_DECLARE_KERNELS                                          \
  void sin(const double*, double*, std::size_t) noexcept;                  \
  void cos(const double*, double*, std::size_t) noexcept;                  \
  void tan(const double*, double*, std::size_t) noexcept;                  \
  void atan(const double*, double*, std::size_t) noexcept;                 \
  void acos(const double*, double*, std::size_t) noexcept;                 \
  void exp(const double*, double*, std::size_t) noexcept;                  \
  void tanh(const double*, double*, std::size_t) noexcept;                 \
  void atan2(const double*, const double*, double*, std::size_t) noexcept; \
  void pow(const double*, const double*, double*, std::size_t) noexcept;   \
  void hypot(const double*, const double*, double*, std::size_t) noexcept; \
  void sincos(const double*, double*, double*, std::size_t) noexcept;
namespace lanes_avx {
TRACKLINE_DECLARE_KERNELS
}
namespace lanes_avx512 {
TRACKLINE_DECLARE_KERNELS
}
#undef TRACKLINE_DECLARE_KERNELS

}  // namespace trackline::math

namespace trackline {

namespace {

LaneInstructionSet detected() noexcept {
  __builtin_cpu_init();
  // GCC's checks read CPUID and whether the operating system saves the wider registers.
  if (__builtin_cpu_supports("avx512f")) return LaneInstructionSet::avx512;
  // AVX2 (the batch engine's integer masks; the math kernels need AVX, which it implies).
  if (__builtin_cpu_supports("avx2")) return LaneInstructionSet::avx2;
  return LaneInstructionSet::sse2;
}

/// The machine's set, lowered by limit_lane_instruction_set(); relaxed: it is set before lanes
/// run and read on every call.
std::atomic<LaneInstructionSet>& chosen() noexcept {
  static std::atomic<LaneInstructionSet> set{detected()};
  return set;
}

}  // namespace

const char* to_string(LaneInstructionSet set) noexcept {
  switch (set) {
    case LaneInstructionSet::sse2:
      return "sse2";
    case LaneInstructionSet::avx2:
      return "avx2";
    case LaneInstructionSet::avx512:
      return "avx512";
  }
  return "?";
}

LaneInstructionSet lane_instruction_set() noexcept { return chosen().load(std::memory_order_relaxed); }

void limit_lane_instruction_set(LaneInstructionSet set) noexcept {
  const LaneInstructionSet machine = detected();
  chosen().store(static_cast<std::uint8_t>(set) < static_cast<std::uint8_t>(machine) ? set : machine,
                 std::memory_order_relaxed);
}

namespace math::lanes_detail {

// `count` is 2, 4 or 8: the widest registers that divide it.
#define TRACKLINE_DISPATCH(name, ...)                                                              \
  const LaneInstructionSet set = lane_instruction_set();                                           \
  if (set == LaneInstructionSet::avx512 && count % 8 == 0) return lanes_avx512::name(__VA_ARGS__); \
  if (set != LaneInstructionSet::sse2 && count % 4 == 0) return lanes_avx::name(__VA_ARGS__);      \
  return lanes_sse2::name(__VA_ARGS__);

void sin(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(sin, x, out, count) }
void cos(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(cos, x, out, count) }
void tan(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(tan, x, out, count) }
void atan(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(atan, x, out, count) }
void acos(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(acos, x, out, count) }
void exp(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(exp, x, out, count) }
void tanh(const double* x, double* out, std::size_t count) noexcept { TRACKLINE_DISPATCH(tanh, x, out, count) }
void atan2(const double* y, const double* x, double* out, std::size_t count) noexcept {
  TRACKLINE_DISPATCH(atan2, y, x, out, count)
}
void pow(const double* x, const double* y, double* out, std::size_t count) noexcept {
  TRACKLINE_DISPATCH(pow, x, y, out, count)
}
void hypot(const double* x, const double* y, double* out, std::size_t count) noexcept {
  TRACKLINE_DISPATCH(hypot, x, y, out, count)
}
void sincos(const double* x, double* sin_out, double* cos_out, std::size_t count) noexcept {
  TRACKLINE_DISPATCH(sincos, x, sin_out, cos_out, count)
}
#undef TRACKLINE_DISPATCH

}  // namespace math::lanes_detail
}  // namespace trackline
