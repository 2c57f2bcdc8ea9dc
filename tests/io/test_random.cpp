// The portable random numbers of Monte Carlo studies (study/random.hpp, docs/sweep.md):
// splitmix64, xoshiro256**, the uniform and normal draws, portable_log and the case seeds.
//
// The reference values of the random numbers come from an independent Python implementation
// of the same published algorithms (Python integers and IEEE doubles), kept here so that it
// can be run again:
//
//   import math; M = (1 << 64) - 1
//   def mix(z):
//       z = ((z ^ (z >> 30)) * 0xbf58476d1ce4e5b9) & M
//       z = ((z ^ (z >> 27)) * 0x94d049bb133111eb) & M
//       return z ^ (z >> 31)
//   def splitmix(seed, n):
//       out = []
//       for _ in range(n): seed = (seed + 0x9e3779b97f4a7c15) & M; out.append(mix(seed))
//       return out
//   rotl = lambda x, k: ((x << k) | (x >> (64 - k))) & M
//   class Xoshiro:  # xoshiro256** 1.0
//       def __init__(self, seed): self.s = splitmix(seed, 4)
//       def next(self):
//           s = self.s; r = (rotl((s[1] * 5) & M, 7) * 9) & M; t = (s[1] << 17) & M
//           s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
//           return r
//       def uniform(self): return (self.next() >> 11) * 2.0**-53
//       def normal(self):
//           while True:
//               u = 2 * self.uniform() - 1; v = 2 * self.uniform() - 1; q = u * u + v * v
//               if 0 < q < 1: return u * math.sqrt(-2 * plog(q) / q)
//   def plog(x):  # portable_log
//       m, e = math.frexp(x)
//       if m < 0.70710678118654752440: m *= 2; e -= 1
//       s = (m - 1) / (m + 1); s2 = s * s; series = 1 / 25
//       for k in range(11, -1, -1): series = 1 / (2 * k + 1) + s2 * series
//       return e * 6.93147180369123816490e-01 + (e * 1.90821492927058770002e-10 + 2 * s * series)
//   case_seed = lambda seed, i: mix(seed ^ mix(i))
//
// The same Python gives xoshiro256** from the state {1, 2, 3, 4} as 11520, 0, 1509978240,
// 1215971899390074240 (the published test vector) and splitmix64 from 1234567 as Vigna's
// splitmix64.c does.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "trackline/study/random.hpp"

namespace trackline::io {
namespace test_random {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(SweepRandom, Splitmix64MatchesTheReferenceSequence) {
  std::uint64_t state = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                    4593380528125082431ULL, 16408922859458223821ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(splitmix64_next(state), e);
}

TEST(SweepRandom, Xoshiro256StarStarSeededBySplitmixMatchesTheReference) {
  Random random(42);
  EXPECT_EQ(random.next(), 1546998764402558742ULL);
  EXPECT_EQ(random.next(), 6990951692964543102ULL);
  EXPECT_EQ(random.next(), 12544586762248559009ULL);
}

TEST(SweepRandom, UniformIsTheTop53BitsAndMatchesTheReference) {
  Random random(42);
  EXPECT_EQ(random.uniform(), 0.08386297105988216);
  EXPECT_EQ(random.uniform(), 0.3789802506626686);
  EXPECT_EQ(random.uniform(), 0.6800434110281394);
  Random again(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = again.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_EQ(std::ldexp(u, 53), std::floor(std::ldexp(u, 53)));  // a multiple of 2^-53
  }
}

TEST(SweepRandom, NormalMatchesTheReferenceBitForBit) {
  Random random(42);
  EXPECT_EQ(bits(random.normal()), bits(-0.7262191382447857));
  EXPECT_EQ(bits(random.normal()), bits(0.22162270150359337));
  EXPECT_EQ(bits(random.normal()), bits(0.46417731016247366));
}

TEST(SweepRandom, NormalHasMeanZeroAndVarianceOne) {
  Random random(20180601);
  constexpr int n = 200000;
  double sum = 0.0, squares = 0.0;
  int beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double z = random.normal();
    sum += z;
    squares += z * z;
    beyond_two += std::abs(z) > 2.0;
  }
  // Standard errors: mean 1/sqrt(n) = 0.0022, variance sqrt(2/n) = 0.0032; 5 sigma.
  EXPECT_NEAR(sum / n, 0.0, 0.011);
  EXPECT_NEAR(squares / n, 1.0, 0.016);
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.0025);  // P(|z| > 2)
}

TEST(SweepRandom, PortableLogIsWithinTwoUlpOfTheLibrary) {
  const auto ulp_distance = [](double a, double b) {
    const auto ia = static_cast<std::int64_t>(bits(a)), ib = static_cast<std::int64_t>(bits(b));
    return ia > ib ? ia - ib : ib - ia;
  };
  Random random(1);
  std::vector<double> xs{1.0,
                         2.0,
                         0.5,
                         10.0,
                         0.1,
                         std::nextafter(1.0, 2.0),
                         std::nextafter(1.0, 0.0),
                         std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max(),
                         0.70710678118654752440,
                         1.4142135623730951};
  for (int i = 0; i < 100000; ++i)
    xs.push_back(std::ldexp(random.uniform() + 0.5, static_cast<int>(random.next() % 200) - 100));
  for (double x : xs) ASSERT_LE(ulp_distance(portable_log(x), std::log(x)), 2) << "x = " << x;
  EXPECT_EQ(portable_log(1.0), 0.0);
  EXPECT_TRUE(std::isnan(portable_log(-1.0)));
  EXPECT_EQ(portable_log(0.0), -std::numeric_limits<double>::infinity());
}

TEST(SweepRandom, CaseSeedsMatchTheReferenceAndDifferBetweenNearbySeeds) {
  EXPECT_EQ(case_seed(7, 0), 1346066267577507604ULL);
  EXPECT_EQ(case_seed(7, 1), 16081153144031733784ULL);
  EXPECT_EQ(case_seed(7, 2), 17499658949911634529ULL);
  // With seed ^ index, case 1 of seed 0 would be case 0 of seed 1.
  EXPECT_NE(case_seed(0, 1), case_seed(1, 0));
}

}  // namespace test_random
}  // namespace trackline::io
