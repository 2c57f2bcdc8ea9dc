#pragma once
/// @file
/// The two-input fuzzy system of the FDO: 7 Gaussian memberships per input, 49 product
/// rules, normalised basis (paper eq. 13-14 and 63, model.md M17).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

/// Membership shape: mu_i(x) = exp(-((x - c_i)/width)^2), c_i = spacing (i - 4), i = 1..7.
/// The paper's eq. 63 is width 1, spacing 0.1.
struct FuzzyParams {
  /// Largest spacing / width: beyond it exp(-2 (spacing/width)^2) nears underflow and the
  /// basis' recurrence (FuzzyBasis::grades) would divide 0 by 0.
  static constexpr double max_spacing_ratio = 16.0;
  /// Gaussian width [unit of the input] (paper eq. 63): finite, > 0, 1/width finite.
  double membership_width = 1.0;
  /// Distance between centres [unit of the input] (paper eq. 63): finite, > 0 and
  /// <= max_spacing_ratio * membership_width.
  double membership_spacing = 0.1;
  /// Throws `ParameterError` naming `where`.field unless both are in their ranges above.
  void validate(const char* where = "controller.fdo") const;
};

/// FuzzyParams' fields (core/fields.hpp), keys of `controller.fdo` (FdoParams embeds them).
[[nodiscard]] constexpr auto fields(std::type_identity<FuzzyParams>) noexcept {
  return std::tuple{
      number<&FuzzyParams::membership_width>({.unit = "rad, rad/s",
                                              .range = Range::positive(),
                                              .doc = "Gaussian membership width",
                                              .source = "paper eq. 63"}),
      number<&FuzzyParams::membership_spacing>({.unit = "rad, rad/s",
                                                .range = Range::positive(),
                                                .doc = "distance between membership centres",
                                                .source = "paper eq. 63",
                                                .extra_rule = ", ≤ 16 `membership_width`"}),
  };
}

/// The fuzzy basis's per-stage arithmetic (M17): the grades of one input, generic over the
/// scalar. FuzzyBasis is its double form; the lane form is packed from N bases
/// (core/lanes.hpp), each lane the double computation of its case.
template <class T>
class FuzzyKernel {
 public:
  static constexpr std::size_t sets_per_input = 7;
  static constexpr std::size_t rules = sets_per_input * sets_per_input;

  /// The basis as the outer product it is: the normaliser factorises,
  /// sum_ij mu_i(x1) mu_j(x2) = (sum_i mu_i(x1)) (sum_j mu_j(x2)), so
  /// vartheta_{7i+j} = first_i second_j with each factor normalised to sum 1 (M17).
  /// Controllers work on the 14 factors instead of the 49 products.
  struct Factors {
    std::array<T, sets_per_input> first;   ///< mu_i(x1) / sum_i mu_i(x1)
    std::array<T, sets_per_input> second;  ///< mu_j(x2) / sum_j mu_j(x2)
    /// vartheta of rule 7 i + j.
    [[nodiscard]] T operator()(std::size_t rule) const noexcept {
      return first[rule / sets_per_input] * second[rule % sets_per_input];
    }
  };

  /// One input's 7 grades divided by the largest (which is 1), and the inverse of their
  /// sum: the normalised grades are scaled_i * inverse_sum. Kept apart so that a sum over
  /// the grades need not wait for the division (FdoTlc's estimate).
  struct Grades {
    std::array<T, sets_per_input> scaled;
    T inverse_sum;
    [[nodiscard]] std::array<T, sets_per_input> normalised() const noexcept {
      std::array<T, sets_per_input> out;  // every element is written below
      for (std::size_t i = 0; i < sets_per_input; ++i) out[i] = scaled[i] * inverse_sum;
      return out;
    }
  };

  /// The grades of input x [rad or rad/s] (M17): from one exponential and a recurrence.
  [[nodiscard]] Grades grades(T x) const noexcept;

  /// Centre of set i (0-based; i = 3 is "ZE").
  [[nodiscard]] T centre(std::size_t i) const noexcept { return spacing_ * (static_cast<double>(i) - 3.0); }

 protected:
  template <class>
  friend class FuzzyKernel;

  /// The nearest centre to `position` = x / spacing + 3 (0 .. 6 at the centres); a NaN
  /// lands on 0 and yields a NaN basis.
  [[nodiscard]] static std::size_t nearest_centre(double position) noexcept {
    if (position >= 5.5) return sets_per_input - 1;
    if (position >= 0.5) return static_cast<std::size_t>(position + 0.5);
    return 0;
  }

  /// The recurrence of grades() from the nearest centre K (grade 1), with
  /// up = mu_{K+1} / mu_K. A constant K keeps the grades in registers (a run-time start
  /// index would store them one by one and make the sum wait on those stores).
  template <std::size_t K>
  [[nodiscard, gnu::always_inline]] Grades anchored(T up) const noexcept {
    Grades g;
    auto& mu = g.scaled;
    mu[K] = 1.0;
    T ratio = up;
    for (std::size_t i = K + 1; i < sets_per_input; ++i, ratio *= decay_) mu[i] = mu[i - 1] * ratio;
    ratio = decay_ / up;  // mu_{K-1} / mu_K
    for (std::size_t i = K; i-- > 0; ratio *= decay_) mu[i] = mu[i + 1] * ratio;
    g.inverse_sum = 1.0 / (((mu[0] + mu[1]) + (mu[2] + mu[3])) + ((mu[4] + mu[5]) + mu[6]));
    return g;
  }
  /// anchored<k> for a k known at run time.
  [[nodiscard, gnu::always_inline]] Grades anchored_at(std::size_t k, T up) const noexcept {
    switch (k) {
      case 0:
        return anchored<0>(up);
      case 1:
        return anchored<1>(up);
      case 2:
        return anchored<2>(up);
      case 3:
        return anchored<3>(up);
      case 4:
        return anchored<4>(up);
      case 5:
        return anchored<5>(up);
      default:
        return anchored<6>(up);
    }
  }

  T inv_width_ = 1.0;
  T spacing_ = 1.0;
  T step_ = 1.0;   ///< d = spacing / width
  T decay_ = 1.0;  ///< q = exp(-2 d^2)

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&FuzzyKernel::inv_width_, &FuzzyKernel::spacing_, &FuzzyKernel::step_,
                                         &FuzzyKernel::decay_};
};

/// The grades divided by the largest one (M17). The common factor cancels in the normalised
/// basis, and with the largest grade at 1 the basis stays finite however far x is from the
/// sets. With equally spaced centres, u_i = (x - c_i)/w falls by d = spacing/w from set to
/// set, so the ratio of neighbouring grades mu_{i+1}/mu_i = exp(2 u_i d - d^2) itself changes
/// by the constant factor q = exp(-2 d^2) per set: starting from the nearest centre k
/// (grade 1), one exponential gives rho = mu_{k+1}/mu_k, and mu_{k-1}/mu_k = q / rho.
/// Lanes whose nearest centres differ run the recurrence lane by lane (the double code).
template <class T>
[[gnu::always_inline]] inline typename FuzzyKernel<T>::Grades FuzzyKernel<T>::grades(T x) const noexcept {
  const T position = x / spacing_ + 3.0;  // 0 .. 6 at the centres
  if constexpr (!is_lanes<T>) {
    const std::size_t k = nearest_centre(position);
    const T u = (x - centre(k)) * inv_width_;
    const T up = math::exp(2.0 * u * step_ - step_ * step_);  // mu_{k+1} / mu_k
    return anchored_at(k, up);
  } else {
    constexpr std::size_t n = lane_count<T>;
    std::array<std::size_t, n> k;
    T centres;
    bool one_centre = true;
    for (std::size_t i = 0; i < n; ++i) {
      k[i] = nearest_centre(lane(position, i));
      one_centre = one_centre && k[i] == k[0];
      set_lane(centres, i, lane(spacing_, i) * (static_cast<double>(k[i]) - 3.0));
    }
    const T u = (x - centres) * inv_width_;
    const T up = math::exp(2.0 * u * step_ - step_ * step_);
    if (one_centre) return anchored_at(k[0], up);
    // The grades at every distance d from an anchor, chain[6 + d] (d = -6 .. 6): what
    // anchored<K> computes for mu[K + d], the same products in the same order whatever K;
    // each lane then takes the seven of its own anchor.
    std::array<T, 2 * sets_per_input - 1> chain;
    constexpr std::size_t at = sets_per_input - 1;
    chain[at] = 1.0;
    T ratio = up;
    for (std::size_t d = 1; d < sets_per_input; ++d, ratio *= decay_) chain[at + d] = chain[at + d - 1] * ratio;
    ratio = decay_ / up;
    for (std::size_t d = 1; d < sets_per_input; ++d, ratio *= decay_) chain[at - d] = chain[at - d + 1] * ratio;
    Grades g;
    auto& mu = g.scaled;
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < sets_per_input; ++i) set_lane(mu[i], j, lane(chain[at + i - k[j]], j));
    g.inverse_sum = 1.0 / (((mu[0] + mu[1]) + (mu[2] + mu[3])) + ((mu[4] + mu[5]) + mu[6]));
    return g;
  }
}

/// The normalised 49-rule basis vartheta(x1, x2) of eta_hat = theta^T vartheta.
class FuzzyBasis : public FuzzyKernel<double> {
 public:
  using Vector = std::array<double, rules>;

  /// @throws ParameterError if `params` is invalid.
  explicit FuzzyBasis(const FuzzyParams& params) : FuzzyBasis(Validated<FuzzyParams>(params)) {}
  /// From parameters already checked (FdoTlc's constructor): no second check.
  explicit FuzzyBasis(const Validated<FuzzyParams>& params);

  /// The two normalised factors at (x1, x2) = (w_e [rad], r [rad/s]).
  [[nodiscard]] Factors factors(double x1, double x2) const noexcept {
    return Factors{grades(x1).normalised(), grades(x2).normalised()};
  }

  /// The normalised basis at (x1, x2); rule index 7 i + j pairs set i of x1 with set j of
  /// x2. Sums to 1 (M17).
  [[nodiscard]] Vector operator()(double x1, double x2) const noexcept {
    const Factors f = factors(x1, x2);
    Vector basis{};
    for (std::size_t rule = 0; rule < rules; ++rule) basis[rule] = f(rule);
    return basis;
  }

  /// The 7 membership grades of one input (paper eq. 63).
  [[nodiscard]] std::array<double, sets_per_input> memberships(double x) const noexcept {
    std::array<double, sets_per_input> mu{};
    for (std::size_t i = 0; i < sets_per_input; ++i) mu[i] = math::exp(-exponent(x, i));
    return mu;
  }

 private:
  /// ((x - c_i) / width)^2.
  [[nodiscard]] double exponent(double x, std::size_t i) const noexcept {
    const double u = (x - centre(i)) * inv_width_;
    return u * u;
  }
};

}  // namespace trackline
