// The lane math on AVX-512 registers (8 doubles), SLEEF's `avx512fnofma` forms: compiled with
// -mavx512f, called only on a machine with AVX-512F (lane_math.cpp). See lane_math_kernels.hpp.
#include <immintrin.h>
#include <sleef.h>

#include <cstddef>

namespace trackline::math::lanes_avx512 {
#define TRACKLINE_LANE_WIDTH 8
#define TRACKLINE_LANE_WIDTH_NAME d8
#define TRACKLINE_LANE_SET_NAME avx512fnofma
#define TRACKLINE_LANE_LOAD(p) _mm512_loadu_pd(p)
#define TRACKLINE_LANE_STORE(p, v) _mm512_storeu_pd(p, v)
#include "lane_math_kernels.hpp"
}  // namespace trackline::math::lanes_avx512
