// core/lanes.hpp: a lane computes bitwise what the scalar code computes on one double, for the
// arithmetic and for every elementary function, at every width (2, 4, 8) and on every
// instruction set this machine has (SSE2, AVX, AVX-512): the ground of issue 26 requirement 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "trackline/core/angle.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/vessel.hpp"

namespace test_lanes {

using namespace trackline;

/// The same bits, or both NaN: SLEEF's widths may give a NaN of another sign (sincos of ±inf on
/// AVX against SSE2), which every output writes as the one word nan and which ends a run as a
/// numerical fault wherever it appears (docs/model.md M0a).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}

std::vector<double> arguments(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-20, 10);
  std::vector<double> x(count);
  for (double& v : x) v = (random() & 1 ? -1.0 : 1.0) * std::ldexp(mantissa(random), exponent(random));
  // The special values among them.
  const double inf = std::numeric_limits<double>::infinity();
  const double specials[] = {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1e-310, 710.0, -746.0};
  std::copy(std::begin(specials), std::end(specials), x.begin());
  return x;
}

/// Restores the machine's instruction set after a test that lowered it.
struct SetGuard {
  ~SetGuard() { limit_lane_instruction_set(LaneInstructionSet::avx512); }
};

/// The instruction sets this machine has, narrowest first.
std::vector<LaneInstructionSet> sets_here() {
  limit_lane_instruction_set(LaneInstructionSet::avx512);
  const LaneInstructionSet widest = lane_instruction_set();
  std::vector<LaneInstructionSet> sets{LaneInstructionSet::sse2};
  if (widest != LaneInstructionSet::sse2) sets.push_back(LaneInstructionSet::avx2);
  if (widest == LaneInstructionSet::avx512) sets.push_back(LaneInstructionSet::avx512);
  return sets;
}

/// The results of every function of Lanes<N, M> on x[i..i+N) (and y), function by function:
/// out[f * N + k] is function f of lane k, in the order of scalar_functions.
constexpr std::size_t function_count = 12;
template <std::size_t N, LaneMath M>
[[gnu::always_inline]] inline void lane_functions(const double* x, const double* y, double* out) noexcept {
  using L = Lanes<N, M>;
  L a, b;
  for (std::size_t k = 0; k < N; ++k) a.set(k, x[k]), b.set(k, y[k]);
  const math::LaneSineCosine<N, M> sc = math::sincos(a);
  const L results[function_count] = {math::sin(a),
                                     math::cos(a),
                                     math::tan(a),
                                     math::atan(a),
                                     math::tanh(a),
                                     math::exp(a / 8.0),
                                     math::acos(a / 1024.0),
                                     math::atan2(a, b),
                                     math::hypot(a, b),
                                     math::pow(abs(a), b / 64.0),
                                     sc.sin,
                                     sc.cos};
  for (std::size_t f = 0; f < function_count; ++f)
    for (std::size_t k = 0; k < N; ++k) out[f * N + k] = results[f][k];
}
const char* const function_names[function_count] = {"sin",  "cos",   "tan",   "atan", "tanh",       "exp",
                                                    "acos", "atan2", "hypot", "pow",  "sincos.sin", "sincos.cos"};
void scalar_functions(double u, double w, double* out) {
  const double results[function_count] = {math::sin(u),           math::cos(u),
                                          math::tan(u),           math::atan(u),
                                          math::tanh(u),          math::exp(u / 8.0),
                                          math::acos(u / 1024.0), math::atan2(u, w),
                                          math::hypot(u, w),      math::pow(std::abs(u), w / 64.0),
                                          math::sincos(u).sin,    math::sincos(u).cos};
  std::copy(std::begin(results), std::end(results), out);
}

/// Every value of x (and y) through `lanes` (lane_functions of one lane type, N at a time)
/// against the scalar functions, bit for bit.
template <std::size_t N, class F>
void expect_functions_match_scalar(const std::vector<double>& x, const std::vector<double>& y, F lanes) {
  for (std::size_t i = 0; i + N <= x.size(); i += N) {
    double out[function_count * N];
    lanes(&x[i], &y[i], out);
    for (std::size_t k = 0; k < N; ++k) {
      double expected[function_count];
      scalar_functions(x[i + k], y[i + k], expected);
      for (std::size_t f = 0; f < function_count; ++f)
        ASSERT_TRUE(same_bits(out[f * N + k], expected[f]))
            << function_names[f] << ' ' << x[i + k] << ' ' << y[i + k] << " lane " << k;
    }
  }
}
template <std::size_t N>
void expect_functions_match_scalar(const std::vector<double>& x, const std::vector<double>& y) {
  expect_functions_match_scalar<N>(x, y, lane_functions<N, LaneMath::dispatched>);
}

// The in-place forms of AVX and AVX-512F, compiled for their sets as the batch engine's entries
// are (sim/batch.hpp), and called only where the machine has them.
[[gnu::target("avx2"), gnu::flatten]] void avx_functions(const double* x, const double* y, double* out) {
  lane_functions<4, LaneMath::avx>(x, y, out);
}
[[gnu::target("avx512f"), gnu::flatten]] void avx512_functions(const double* x, const double* y, double* out) {
  lane_functions<8, LaneMath::avx512f>(x, y, out);
}

TEST(Lanes, EveryFunctionIsTheScalarOneBitForBitAtEveryWidthAndInstructionSet) {
  const SetGuard guard;
  const std::vector<double> x = arguments(40000, 11), y = arguments(40000, 12);
  for (LaneInstructionSet set : sets_here()) {
    limit_lane_instruction_set(set);
    ASSERT_EQ(lane_instruction_set(), set);
    SCOPED_TRACE(to_string(set));
    expect_functions_match_scalar<2>(x, y);
    expect_functions_match_scalar<4>(x, y);
    expect_functions_match_scalar<8>(x, y);
  }
}

TEST(Lanes, TheInPlaceFormsOfEachSetAreTheScalarFunctionsBitForBit) {
  const SetGuard guard;
  const std::vector<double> x = arguments(40000, 13), y = arguments(40000, 14);
  expect_functions_match_scalar<2>(x, y, lane_functions<2, LaneMath::sse2>);
  const std::vector<LaneInstructionSet> sets = sets_here();
  if (sets.size() >= 2) expect_functions_match_scalar<4>(x, y, avx_functions);
  if (sets.size() >= 3) expect_functions_match_scalar<8>(x, y, avx512_functions);
  if (sets.size() < 3) GTEST_SKIP() << "this machine lacks " << (sets.size() < 2 ? "AVX2 and AVX-512F" : "AVX-512F");
}

TEST(Lanes, ArithmeticIsTheScalarArithmeticBitForBit) {
  const std::vector<double> x = arguments(4000, 13), y = arguments(4000, 14);
  for (std::size_t i = 0; i + 4 <= x.size(); i += 4) {
    const Lanes<4> a = Lanes<4>::load(&x[i]), b = Lanes<4>::load(&y[i]);
    const Lanes<4> sum = a + b, difference = a - 2.0 * b, product = a * b, quotient = a / b, root = sqrt(abs(a));
    const Lanes<4> low = min(a, b), high = max(a, b), chosen = select(a < b, a * 3.0, -b);
    Lanes<4> accumulated = a;
    accumulated += b;
    accumulated *= 0.5;
    for (std::size_t k = 0; k < 4; ++k) {
      const double u = x[i + k], w = y[i + k];
      ASSERT_TRUE(same_bits(sum[k], u + w));
      ASSERT_TRUE(same_bits(difference[k], u - 2.0 * w));
      ASSERT_TRUE(same_bits(product[k], u * w));
      ASSERT_TRUE(same_bits(quotient[k], u / w));
      ASSERT_TRUE(same_bits(root[k], std::sqrt(std::abs(u))));
      ASSERT_TRUE(same_bits(low[k], std::min(u, w)));
      ASSERT_TRUE(same_bits(high[k], std::max(u, w)));
      ASSERT_TRUE(same_bits(chosen[k], u < w ? u * 3.0 : -w));
      ASSERT_TRUE(same_bits(accumulated[k], (u + w) * 0.5));
    }
  }
}

TEST(Lanes, MasksCombineLaneByLane) {
  const Lanes<4> a = Lanes<4>(Lanes<4>::Vector{1.0, 2.0, 3.0, 4.0});
  const LaneMask<4> low = a < 2.5, odd = a == 1.0 || a == 3.0;
  EXPECT_TRUE(low[0] && low[1] && !low[2] && !low[3]);
  EXPECT_TRUE(any(low) && !all(low) && all(low || !low));
  const LaneMask<4> both = low && odd;
  EXPECT_TRUE(both[0] && !both[1] && !both[2] && !both[3]);
  EXPECT_FALSE(any(a > 4.0));
}

TEST(Lanes, TheInstructionSetCanBeLoweredNeverRaised) {
  const SetGuard guard;
  limit_lane_instruction_set(LaneInstructionSet::sse2);
  EXPECT_EQ(lane_instruction_set(), LaneInstructionSet::sse2);
  limit_lane_instruction_set(LaneInstructionSet::avx512);
  const LaneInstructionSet widest = lane_instruction_set();
  EXPECT_EQ(sets_here().back(), widest);
  EXPECT_STRNE(to_string(widest), "?");
}

/// Lane k of four scalar values.
Lanes<4> lanes_of(double a, double b, double c, double d) { return Lanes<4>(Lanes<4>::Vector{a, b, c, d}); }

TEST(Lanes, AngleWrappingIsTheScalarOneInEveryLane) {
  // Lanes in range and out of it side by side: the in-range lanes come back bit for bit.
  const std::vector<double> angles = arguments(4000, 15);
  for (std::size_t i = 0; i + 4 <= angles.size(); i += 4) {
    const Lanes<4> a = lanes_of(angles[i], angles[i + 1] * 1e-3, angles[i + 2], 3.0);
    const Lanes<4> wrapped = ssa(a);
    for (std::size_t k = 0; k < 4; ++k) ASSERT_TRUE(same_bits(wrapped[k], ssa(a[k]))) << a[k];
  }
  const Lanes<4> inside = lanes_of(0.1, -0.2, 3.0, -3.1);
  EXPECT_TRUE(all(same_bits(ssa(inside), inside)));
}

TEST(Lanes, TheSharedValueTypesAreTheScalarOnesInEveryLane) {
  // Pose, path frame, measurement and shared terms over Lanes<4>: each lane is the double
  // computation of that lane's values (what the batch engine relies on, issue 26).
  const std::vector<double> x = arguments(400, 16), y = arguments(400, 17);
  for (std::size_t i = 0; i + 4 <= x.size(); i += 4) {
    BasicPose<Lanes<4>> pose;
    BasicPathFrame<Lanes<4>> frame;
    pose.heading = lanes_of(x[i], x[i + 1], x[i + 2], x[i + 3]) * 0.01;
    pose.yaw_rate = lanes_of(y[i], y[i + 1], y[i + 2], y[i + 3]);
    const auto heading = math::sincos(pose.heading);
    pose.sin_heading = heading.sin;
    pose.cos_heading = heading.cos;
    frame.tangent = lanes_of(y[i + 3], y[i + 2], y[i + 1], y[i]) * 0.01;
    const auto tangent = math::sincos(frame.tangent);
    frame.sin_tangent = tangent.sin;
    frame.cos_tangent = tangent.cos;
    frame.cross_track = lanes_of(x[i + 2], y[i], x[i], y[i + 1]);
    const BasicMeasurement<Lanes<4>> m = measure(pose, frame);
    const Lanes<4> sine = relative_heading_sine(pose, frame), cosine = relative_heading_cosine(pose, frame);
    const BasicSharedTerms<Lanes<4>> shared = BasicSharedTerms<Lanes<4>>::of(m, 0.005);
    const Lanes<4> stored = shared.atan(0.005 * m.cross_track), other = shared.atan(0.007 * m.cross_track);
    for (std::size_t k = 0; k < 4; ++k) {
      Pose p;
      PathFrame f;
      p.heading = pose.heading[k];
      p.yaw_rate = pose.yaw_rate[k];
      p.sin_heading = math::sincos(p.heading).sin;
      p.cos_heading = math::sincos(p.heading).cos;
      f.tangent = frame.tangent[k];
      f.sin_tangent = math::sincos(f.tangent).sin;
      f.cos_tangent = math::sincos(f.tangent).cos;
      f.cross_track = frame.cross_track[k];
      const Measurement ms = measure(p, f);
      ASSERT_TRUE(same_bits(m.heading[k], ms.heading) && same_bits(m.cross_track[k], ms.cross_track) &&
                  same_bits(m.yaw_rate[k], ms.yaw_rate));
      ASSERT_TRUE(same_bits(sine[k], relative_heading_sine(p, f)) &&
                  same_bits(cosine[k], relative_heading_cosine(p, f)));
      const SharedTerms ss = SharedTerms::of(ms, 0.005);
      ASSERT_TRUE(same_bits(shared.sin_heading[k], ss.sin_heading) && same_bits(shared.atan_value[k], ss.atan_value));
      ASSERT_TRUE(same_bits(stored[k], ss.atan(0.005 * ms.cross_track)));
      ASSERT_TRUE(same_bits(other[k], ss.atan(0.007 * ms.cross_track)));
    }
  }
}

TEST(Lanes, RudderLimitsPerLaneAreTheScalarOnes) {
  // Lanes with and without a rate limit side by side, elapsed 0 included (a sub-step's start):
  // each lane is RudderLimits::apply of its own limits.
  const double inf = std::numeric_limits<double>::infinity();
  const Lanes<4> max_angle = lanes_of(0.6, inf, 0.3, 0.61), max_rate = lanes_of(0.1, 0.2, inf, inf);
  const std::vector<double> x = arguments(4000, 18);
  for (std::size_t i = 0; i + 4 <= x.size(); i += 4) {
    const Lanes<4> command = Lanes<4>::load(&x[i]) * 0.01, previous = lanes_of(0.2, -0.5, 0.0, 0.59);
    for (double elapsed : {0.0, 0.005, 0.01, inf}) {
      const Lanes<4> applied = limited_rudder(command, previous, Lanes<4>(elapsed), max_angle, max_rate);
      for (std::size_t k = 0; k < 4; ++k) {
        const RudderLimits limits{max_angle[k], max_rate[k]};
        ASSERT_TRUE(same_bits(applied[k], limits.apply(command[k], previous[k], elapsed))) << k << ' ' << elapsed;
      }
    }
  }
}

TEST(Lanes, TheEnvironmentSampleSaysWhichLanesHaveACurrent) {
  BasicEnvironmentSample<Lanes<4>> environment;
  environment.current_north = lanes_of(0.0, 0.5, 0.0, -0.0);
  environment.current_east = lanes_of(0.0, 0.0, -0.2, 0.0);
  const LaneMask<4> current = environment.has_current();
  EXPECT_TRUE(!current[0] && current[1] && current[2] && !current[3]);
  EXPECT_FALSE(EnvironmentSample{}.has_current());
}

}  // namespace test_lanes
