#pragma once
/// @file
/// The two-input fuzzy system of the FDO: 7 Gaussian memberships per input, 49 product
/// rules, normalised basis (paper eq. 13-14 and 63, model.md M17).

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <cstddef>

namespace trackline {

/// Membership shape: mu_i(x) = exp(-((x - c_i)/width)^2), c_i = spacing (i - 4), i = 1..7.
/// The paper's eq. 63 is width 1, spacing 0.1.
struct FuzzyParams {
  double membership_width = 1.0;    ///< Gaussian width [unit of the input] (paper eq. 63)
  double membership_spacing = 0.1;  ///< distance between centres [unit of the input] (paper eq. 63)
  /// Throws `ParameterError` unless both are finite and > 0.
  void validate(const char* where = "controller.fdo") const;
};

/// The normalised 49-rule basis vartheta(x1, x2) of eta_hat = theta^T vartheta.
class FuzzyBasis {
 public:
  static constexpr std::size_t sets_per_input = 7;
  static constexpr std::size_t rules = sets_per_input * sets_per_input;
  using Vector = std::array<double, rules>;

  explicit FuzzyBasis(const FuzzyParams& params);

  /// The normalised basis at (x1, x2) = (w_e [rad], r [rad/s]); rule index 7 i + j pairs
  /// set i of x1 with set j of x2. Sums to 1 (M17). The normaliser factorises:
  /// sum_ij mu_i(x1) mu_j(x2) = (sum_i mu_i(x1)) (sum_j mu_j(x2)), so it is an outer product.
  [[nodiscard]] Vector operator()(double x1, double x2) const noexcept {
    const std::array<double, sets_per_input> m1 = scaled_memberships(x1);
    const std::array<double, sets_per_input> m2 = scaled_memberships(x2);
    double sum1 = 0.0;
    double sum2 = 0.0;
    for (std::size_t i = 0; i < sets_per_input; ++i) {
      sum1 += m1[i];
      sum2 += m2[i];
    }
    const double scale = 1.0 / (sum1 * sum2);
    Vector basis{};
    for (std::size_t i = 0; i < sets_per_input; ++i) {
      const double row = m1[i] * scale;
      for (std::size_t j = 0; j < sets_per_input; ++j) basis[i * sets_per_input + j] = row * m2[j];
    }
    return basis;
  }

  /// The 7 membership grades of one input (paper eq. 63).
  [[nodiscard]] std::array<double, sets_per_input> memberships(double x) const noexcept {
    std::array<double, sets_per_input> mu{};
    for (std::size_t i = 0; i < sets_per_input; ++i) mu[i] = std::exp(-exponent(x, i));
    return mu;
  }

  /// Centre of set i (0-based; i = 3 is "ZE").
  [[nodiscard]] double centre(std::size_t i) const noexcept {
    return spacing_ * (static_cast<double>(i) - 3.0);
  }

 private:
  /// ((x - c_i) / width)^2.
  [[nodiscard]] double exponent(double x, std::size_t i) const noexcept {
    const double u = (x - centre(i)) * inv_width_;
    return u * u;
  }

  /// The grades divided by the largest one. The common factor cancels in the normalised
  /// basis; dividing it out keeps the largest grade at 1, so the basis stays finite far
  /// outside the sets (beyond |x| of about 27 every raw grade underflows to 0 and the basis
  /// would be 0/0).
  [[nodiscard]] std::array<double, sets_per_input> scaled_memberships(double x) const noexcept {
    std::array<double, sets_per_input> e{};
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sets_per_input; ++i) {
      e[i] = exponent(x, i);
      smallest = std::min(smallest, e[i]);
    }
    std::array<double, sets_per_input> mu{};
    for (std::size_t i = 0; i < sets_per_input; ++i) mu[i] = std::exp(smallest - e[i]);
    return mu;
  }

  double inv_width_;
  double spacing_;
};

}  // namespace trackline
