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

#include "trackline/core/lanes.hpp"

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
  if (widest != LaneInstructionSet::sse2) sets.push_back(LaneInstructionSet::avx);
  if (widest == LaneInstructionSet::avx512) sets.push_back(LaneInstructionSet::avx512);
  return sets;
}

template <std::size_t N>
void expect_functions_match_scalar(const std::vector<double>& x, const std::vector<double>& y) {
  for (std::size_t i = 0; i + N <= x.size(); i += N) {
    const Lanes<N> a = Lanes<N>::load(&x[i]), b = Lanes<N>::load(&y[i]);
    const Lanes<N> s = math::sin(a), c = math::cos(a), t = math::tan(a), at = math::atan(a), th = math::tanh(a);
    const Lanes<N> e = math::exp(a / 8.0), ac = math::acos(a / 1024.0);
    const Lanes<N> a2 = math::atan2(a, b), hy = math::hypot(a, b), pw = math::pow(abs(a), b / 64.0);
    const math::LaneSineCosine<N> sc = math::sincos(a);
    for (std::size_t k = 0; k < N; ++k) {
      const double u = x[i + k], w = y[i + k];
      ASSERT_TRUE(same_bits(s[k], math::sin(u))) << "sin " << u;
      ASSERT_TRUE(same_bits(c[k], math::cos(u))) << "cos " << u;
      ASSERT_TRUE(same_bits(t[k], math::tan(u))) << "tan " << u;
      ASSERT_TRUE(same_bits(at[k], math::atan(u))) << "atan " << u;
      ASSERT_TRUE(same_bits(th[k], math::tanh(u))) << "tanh " << u;
      ASSERT_TRUE(same_bits(e[k], math::exp(u / 8.0))) << "exp " << u;
      ASSERT_TRUE(same_bits(ac[k], math::acos(u / 1024.0))) << "acos " << u;
      ASSERT_TRUE(same_bits(a2[k], math::atan2(u, w))) << "atan2 " << u << ' ' << w;
      ASSERT_TRUE(same_bits(hy[k], math::hypot(u, w))) << "hypot " << u << ' ' << w;
      ASSERT_TRUE(same_bits(pw[k], math::pow(std::abs(u), w / 64.0))) << "pow " << u << ' ' << w;
      ASSERT_TRUE(same_bits(sc.sin[k], math::sincos(u).sin) && same_bits(sc.cos[k], math::sincos(u).cos)) << u;
    }
  }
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

}  // namespace test_lanes
