#include "trackline/study/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "trackline/core/error.hpp"

namespace trackline {

double quantile(std::span<const double> sorted, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p = " + format_number(p) + " must be in [0, 1]");
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const double lower = std::floor(h);
  const auto i = static_cast<std::size_t>(lower);
  // At p = 1 (or where h lands on the last order statistic) there is no upper neighbour.
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - lower) * (sorted[i + 1] - sorted[i]);
}

Statistics describe(std::span<const double> values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Statistics s;
  s.count = values.size();
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("describe: value " + format_number(v) + " is not finite");
    sum += v;
  }
  if (values.empty()) {
    s.mean = s.standard_deviation = s.min = s.max = nan;
    s.quantiles.fill(nan);
    return s;
  }
  const double n = static_cast<double>(values.size());
  s.mean = sum / n;
  // Two passes: the squares of deviations from the mean, not sum x^2 - n mean^2, which
  // cancels catastrophically when the spread is small against the mean.
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation = values.size() < 2 ? nan : std::sqrt(squares / (n - 1.0));
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  for (std::size_t k = 0; k < summary_probabilities.size(); ++k)
    s.quantiles[k] = quantile(sorted, summary_probabilities[k]);
  return s;
}

}  // namespace trackline
