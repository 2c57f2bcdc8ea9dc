// Descriptive statistics of the sweep summaries (study/statistics.hpp): type 7 quantiles,
// the mean in the given order and the sample standard deviation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "trackline/study/statistics.hpp"

namespace trackline {
namespace test_statistics {

TEST(SweepStatistics, QuantileIsType7) {
  // NumPy's documented example: np.percentile([[10, 7, 4], [3, 2, 1]], 50) == 3.5.
  const std::vector<double> numpy{1, 2, 3, 4, 7, 10};
  EXPECT_EQ(quantile(numpy, 0.5), 3.5);
  const std::vector<double> four{1, 2, 3, 4};
  EXPECT_EQ(quantile(four, 0.0), 1.0);
  EXPECT_EQ(quantile(four, 0.25), 1.75);  // h = 0.75
  EXPECT_EQ(quantile(four, 0.75), 3.25);  // h = 2.25
  EXPECT_EQ(quantile(four, 1.0), 4.0);
  const std::vector<double> one{5};
  EXPECT_EQ(quantile(one, 0.95), 5.0);
  EXPECT_TRUE(std::isnan(quantile(std::vector<double>{}, 0.5)));
  EXPECT_THROW((void)quantile(four, 1.5), std::invalid_argument);
  EXPECT_THROW((void)quantile(four, std::nan("")), std::invalid_argument);
}

TEST(SweepStatistics, DescribeGivesMeanSampleStdAndQuantiles) {
  const std::vector<double> x{9, 2, 4, 4, 5, 4, 7, 5};
  const Statistics s = describe(x);
  EXPECT_EQ(s.count, 8u);
  EXPECT_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  EXPECT_EQ(s.quantiles[2], 4.5);         // median of 2 4 4 4 5 5 7 9
  EXPECT_DOUBLE_EQ(s.quantiles[0], 2.7);  // h = 0.35: 2 + 0.35 (4 - 2)
  EXPECT_DOUBLE_EQ(s.quantiles[4], 8.3);  // h = 6.65: 7 + 0.65 (9 - 7)
  const Statistics empty = describe(std::vector<double>{});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_TRUE(std::isnan(empty.mean) && std::isnan(empty.quantiles[2]));
  EXPECT_TRUE(std::isnan(describe(std::vector<double>{1.0}).standard_deviation));
  EXPECT_THROW((void)describe(std::vector<double>{1.0, std::nan("")}), std::invalid_argument);
}

}  // namespace test_statistics
}  // namespace trackline
