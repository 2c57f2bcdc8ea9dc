// The lane math on AVX registers (4 doubles), SLEEF's `avx` forms: compiled with -mavx (and no
// FMA: SLEEF's deterministic forms use none), called only on a machine with AVX
// (lane_math.cpp). See lane_math_kernels.hpp.
#include <immintrin.h>
#include <sleef.h>

#include <cstddef>

namespace trackline::math::lanes_avx {
#define TRACKLINE_LANE_WIDTH 4
#define TRACKLINE_LANE_WIDTH_NAME d4
#define TRACKLINE_LANE_SET_NAME avx
#define TRACKLINE_LANE_LOAD(p) _mm256_loadu_pd(p)
#define TRACKLINE_LANE_STORE(p, v) _mm256_storeu_pd(p, v)
#include "lane_math_kernels.hpp"
}  // namespace trackline::math::lanes_avx
