#pragma once
/// @file
/// The elementary functions trackline calls in lanes and the accuracy of the SLEEF form each
/// uses (docs/model.md M0a), listed once for the code that names SLEEF's lane functions:
/// core/lanes.hpp (called in place) and src/core/lane_math_kernels.hpp (dispatched). X(name,
/// accuracy) names Sleef_cinz_<name>d<width>_<accuracy><set>; sincos is listed apart (two
/// results). core/math.hpp's one-value forms use the same accuracies (its tests compare them
/// with the lanes' bit for bit, tests/unit/test_math.cpp). Macros only: the header is included
/// by translation units compiled for AVX and AVX-512, which must define no inline function
/// that baseline code could share (core/lanes.hpp).

#define TRACKLINE_MATH_UNARY_FUNCTIONS(X) \
  X(sin, u35)                             \
  X(cos, u35)                             \
  X(tan, u35)                             \
  X(atan, u35)                            \
  X(acos, u35)                            \
  X(exp, u10)                             \
  X(tanh, u35)
#define TRACKLINE_MATH_BINARY_FUNCTIONS(X) \
  X(atan2, u35)                            \
  X(pow, u10)                              \
  X(hypot, u35)
#define TRACKLINE_MATH_SINCOS_ACCURACY u35
