// The lane math's kernels for one instruction set, included by lane_math_{sse2,avx,avx512}.cpp
// with TRACKLINE_LANE_* defined (the register type, its width, SLEEF's suffix and the load and
// store intrinsics; the functions and accuracies are core/math_functions.hpp's): one definition of the loop over
// registers for every set, so the three files differ only in what they name. Each kernel maps `count` doubles (a
// multiple of the width) register by register. No C++ inline function of the project is used here: these files are
// compiled for their instruction set, and nothing they define is shared with the baseline code (core/lanes.hpp says
// why).
#include "trackline/core/math_functions.hpp"

#define TRACKLINE_PASTE4_(a, b, c, d) a##b##c##d
#define TRACKLINE_PASTE4(a, b, c, d) TRACKLINE_PASTE4_(a, b, c, d)
// Sleef_cinz_<function>d<width>_<accuracy><set>, e.g. Sleef_cinz_sind4_u10avx; the functions
// and their accuracies are core/math_functions.hpp's list.
#define TRACKLINE_SLEEF(name, accuracy) TRACKLINE_SLEEF_(name, accuracy)
#define TRACKLINE_SLEEF_(name, accuracy) \
  TRACKLINE_PASTE4(Sleef_cinz_##name, TRACKLINE_LANE_WIDTH_NAME, _##accuracy, TRACKLINE_LANE_SET_NAME)

#define TRACKLINE_KERNEL_UNARY(name, accuracy)                                                    \
  void name(const double* x, double* out, std::size_t count) noexcept {                           \
    for (std::size_t i = 0; i < count; i += TRACKLINE_LANE_WIDTH)                                 \
      TRACKLINE_LANE_STORE(out + i, TRACKLINE_SLEEF(name, accuracy)(TRACKLINE_LANE_LOAD(x + i))); \
  }
#define TRACKLINE_KERNEL_BINARY(name, accuracy)                                                                      \
  void name(const double* x, const double* y, double* out, std::size_t count) noexcept {                             \
    for (std::size_t i = 0; i < count; i += TRACKLINE_LANE_WIDTH)                                                    \
      TRACKLINE_LANE_STORE(out + i,                                                                                  \
                           TRACKLINE_SLEEF(name, accuracy)(TRACKLINE_LANE_LOAD(x + i), TRACKLINE_LANE_LOAD(y + i))); \
  }

TRACKLINE_MATH_UNARY_FUNCTIONS(TRACKLINE_KERNEL_UNARY)
TRACKLINE_MATH_BINARY_FUNCTIONS(TRACKLINE_KERNEL_BINARY)

void sincos(const double* x, double* sin_out, double* cos_out, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; i += TRACKLINE_LANE_WIDTH) {
    const auto r = TRACKLINE_SLEEF(sincos, TRACKLINE_MATH_SINCOS_ACCURACY)(TRACKLINE_LANE_LOAD(x + i));
    TRACKLINE_LANE_STORE(sin_out + i, r.x);
    TRACKLINE_LANE_STORE(cos_out + i, r.y);
  }
}

#undef TRACKLINE_KERNEL_UNARY
#undef TRACKLINE_KERNEL_BINARY
#undef TRACKLINE_SLEEF
#undef TRACKLINE_SLEEF_
#undef TRACKLINE_PASTE4
#undef TRACKLINE_PASTE4_
