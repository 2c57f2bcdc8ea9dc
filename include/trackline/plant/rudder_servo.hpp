#pragma once
/// @file
/// The rudder servo of the ship models (docs/vessels.md, M51d and M52f): the first-order
/// steering machine with angle and rate limits that the Mariner and the container ship share,
/// its parameters with their field rows, its law and the limits it reports to the loop. One
/// servo, written once; each ship embeds its parameters (so that the keys stay
/// `vessel.mariner.max_rudder`, `vessel.container.max_rudder`, ...) with its own defaults.

#include <algorithm>
#include <numbers>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

/// The range of a servo's angle bound [rad]: the ship models' rudder terms are odd
/// polynomials in delta identified within +-40 deg (the Mariner) or +-10 deg (the container);
/// beyond 90 deg they have no meaning at all.
inline constexpr Range rudder_servo_angle_range =
    Range::positive().at_most(std::numbers::pi / 2.0, "π/2").because_above(
        "90°: the ship models' rudder terms have no meaning beyond it");

/// A first-order rudder servo delta' = clamp((clamp(delta_c, ±max_rudder) - delta)/T_delta,
/// ±max_rudder_rate). The owner's defaults are MSS's (mariner.m, container.m).
struct RudderServoParams {
  double max_rudder = 0.0;            ///< bound on the actual rudder |delta| [rad] (rudder_servo_angle_range)
  double max_rudder_rate = 0.0;       ///< bound on the servo's rate |delta'| [rad/s], > 0
  double rudder_time_constant = 1.0;  ///< T_delta [s] of delta' = (delta_c - delta)/T_delta, > 0

  /// The RK4 bound of the servo's pole 1/T_delta, described as `mode` (which names the key).
  [[nodiscard]] StepBound step_bound(const char* mode) const noexcept {
    return real_pole_bound(1.0 / rudder_time_constant, mode);
  }
};

/// RudderServoParams' fields (core/fields.hpp), embedded in MarinerParams and ContainerParams.
[[nodiscard]] constexpr auto fields(std::type_identity<RudderServoParams>) noexcept {
  return std::tuple{
      number<&RudderServoParams::max_rudder>(
          {.unit = "rad",
           .range = rudder_servo_angle_range,
           .doc = "bound on the actual rudder |δ|",
           .source = "MSS: 40° in mariner.m, the IMO 35° rudder execute; 10° in container.m"}),
      number<&RudderServoParams::max_rudder_rate>({.unit = "rad/s",
                                                   .range = Range::positive(),
                                                   .doc = "bound on the servo rate |δ'| (5°/s)",
                                                   .source = "MSS mariner.m and container.m"}),
      number<&RudderServoParams::rudder_time_constant>({.unit = "s",
                                                        .range = Range::positive(),
                                                        .doc = "time constant T_δ of the first-order rudder servo",
                                                        .source = "MSS mariner.m and container.m (δ' = δ_c − δ)"}),
  };
}

/// The servo's law (M51d), generic over the scalar: RudderServo is its double form, built
/// from valid parameters; the lane form is packed from N servos (core/lanes.hpp), each lane
/// the double computation of its ship.
template <class T>
class RudderServoKernel {
 public:
  /// delta' [rad/s] for the command `rudder_command` [rad] at the actual rudder `delta` [rad].
  [[nodiscard, gnu::always_inline]] T rate(T rudder_command, T delta) const noexcept {
    // std::clamp's comparisons (core/lanes.hpp's clamp), not fmin/fmax: those are libm calls
    // under -fno-fast-math (NaN rules).
    const T target = clamp(rudder_command, -max_angle_, max_angle_);
    const T rate = (target - delta) * inverse_time_constant_;
    return clamp(rate, -max_rate_, max_rate_);
  }
  /// The steering machine's limits as the loop applies them to the command (plant/rudder.hpp):
  /// the servo's angle and rate bounds, so that a controller told the applied rudder knows
  /// when the servo saturates (its anti-windup and observers, model.md M20).
  [[nodiscard]] BasicRudderLimits<T> limits() const noexcept { return {max_angle_, max_rate_}; }

 protected:
  T max_angle_ = 0.0;              ///< [rad]
  T max_rate_ = 0.0;               ///< [rad/s]
  T inverse_time_constant_ = 1.0;  ///< 1/T_delta [1/s]

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&RudderServoKernel::max_angle_, &RudderServoKernel::max_rate_,
                                         &RudderServoKernel::inverse_time_constant_};
};

/// The servo's law, built once from valid parameters (the ship's constructor validates them):
/// noexcept, allocation-free, O(1).
class RudderServo : public RudderServoKernel<double> {
 public:
  explicit RudderServo(const RudderServoParams& params) noexcept {
    max_angle_ = params.max_rudder;
    max_rate_ = params.max_rudder_rate;
    inverse_time_constant_ = 1.0 / params.rudder_time_constant;
  }
};

}  // namespace trackline
