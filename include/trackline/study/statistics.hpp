#pragma once
/// @file
/// Descriptive statistics of a sample of run metrics (used by batch studies: mean, spread
/// and quantiles per controller). Deterministic: the same values in the same order give the
/// same bits, on every platform (no parallel or compensated reductions whose order varies).

#include <array>
#include <cstddef>
#include <span>

namespace trackline {

/// The probabilities of the quantiles that `Statistics` reports: 5, 25, 50, 75, 95 %.
inline constexpr std::array<double, 5> summary_probabilities{0.05, 0.25, 0.50, 0.75, 0.95};

/// Summary of a sample x_0..x_{n-1}. With n = 0 every value is NaN; `standard_deviation` is NaN for n < 2.
struct Statistics {
  std::size_t count = 0;            ///< n
  double mean = 0.0;                ///< (sum of x_i, summed in the given order) / n
  double standard_deviation = 0.0;  ///< sample standard deviation, sqrt(sum (x_i - mean)^2 / (n - 1))
  double min = 0.0;                 ///< smallest x_i
  double max = 0.0;                 ///< largest x_i
  std::array<double, summary_probabilities.size()> quantiles{};  ///< `quantile` at each summary probability
};

/// The p-quantile of `sorted` (ascending, finite) by linear interpolation between order
/// statistics, Hyndman & Fan (1996) type 7 (R's and NumPy's default): with h = (n - 1) p,
/// Q(p) = x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). NaN if `sorted` is empty.
/// @throws std::invalid_argument unless 0 <= p <= 1.
[[nodiscard]] double quantile(std::span<const double> sorted, double p);

/// Describes `values` (any order).
/// @throws std::invalid_argument if a value is not finite: a failed run has no metric to
/// average, so callers leave failed runs out.
[[nodiscard]] Statistics describe(std::span<const double> values);

}  // namespace trackline
