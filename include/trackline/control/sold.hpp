#pragma once
/// @file
/// Second-order linear differentiator (SOLD, paper eq. 25-26, model.md M9): produces the
/// nominal output w̄_e and its derivative from the command w_e*.

#include <array>
#include <tuple>

#include "trackline/core/fields.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

/// SOLD parameters. The paper reuses the letter T for this time constant; it is not the
/// vessel's T.
struct SoldParams {
  /// T_s [s]: finite, > 0, with 1/T_s^2 finite and > 0. 2.3885 s is calibrated to Table 2
  /// case 1 (3 atan(1.5) T_s^2 = 16.82), see docs/reproduction.md; the paper does not print it.
  double time_constant = 2.3885;
  /// The description of `time_constant` (core/fields.hpp). Its key is the scenario's: the
  /// field is `controller.sold_time_constant` in TlcParams' table.
  static constexpr NumberInfo time_constant_info{.key = "sold_time_constant",
                                                 .unit = "s",
                                                 .range = Range::positive(),
                                                 .doc = "SOLD time constant T_s, M9",
                                                 .source = "calibrated to Table 2: 3 atan(1.5) T_s² = 16.82"};
  /// Throws `ParameterError` unless the time constant is in its range and 1/T_s^2 is finite
  /// and > 0. `where` is the full name of the one field (the scenario spells it
  /// `controller.sold_time_constant`).
  void validate(const char* where = "SoldParams.time_constant") const;
};

/// The SOLD as a pure law on its state s = (s1, s2) = (w̄_e, w̄_e'):
/// s1' = s2, T_s^2 s2' = -(s1 - w_e*) - 2 T_s s2 (model.md M9).
/// Generic over the scalar (core/lanes.hpp); Sold is the double form built from SoldParams.
template <class T>
class BasicSold {
 public:
  /// s2' [rad/s^2] for command w_e* [rad].
  [[nodiscard]] T acceleration(T s1, T s2, T command) const noexcept {
    return (command - s1 - 2.0 * time_constant_ * s2) * inv_time_constant_squared_;
  }

  [[nodiscard]] T time_constant() const noexcept { return time_constant_; }

 protected:
  T time_constant_ = 1.0;              ///< T_s [s]
  T inv_time_constant_squared_ = 1.0;  ///< 1/T_s^2 [1/s^2]

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&BasicSold::time_constant_, &BasicSold::inv_time_constant_squared_};
};

class Sold : public BasicSold<double> {
 public:
  /// @throws ParameterError if `params` is invalid.
  explicit Sold(const SoldParams& params) : Sold(Validated<SoldParams>(params)) {}
  /// From parameters already checked: no second check.
  explicit Sold(const Validated<SoldParams>& params) noexcept;
};

}  // namespace trackline
