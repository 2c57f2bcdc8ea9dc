#pragma once
/// @file
/// Rudder angle and rate limits (model.md M20). Off by default, as in the paper.

#include <algorithm>
#include <limits>
#include <numbers>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/lanes.hpp"

namespace trackline {

/// The range of rudder.max_angle [rad]: a bound on |delta| is at most a right angle (a rudder
/// turned further steers the other way), or inf for no limit. As rudder_servo_angle_range.
inline constexpr Range rudder_angle_range = Range::positive()
                                                .at_most(std::numbers::pi / 2.0, "π/2")
                                                .or_infinite()
                                                .because_above("a rudder turned beyond 90° steers the other way");

/// The rudder applied `elapsed` [s] after it was `previous` [rad] when `command` [rad] is asked
/// for, under the angle limit `max_angle` [rad] and the rate limit `max_rate` [rad/s] (+inf:
/// none): rate limit relative to `previous`, then angle limit (model.md M20). Generic over the
/// scalar (core/lanes.hpp): each lane's rudder, limits included, is the double's of that lane;
/// clamp is std::clamp's comparison order, so a double gives what std::clamp gave.
template <class T>
[[nodiscard, gnu::always_inline]] inline T limited_rudder(T command, T previous, T elapsed, T max_angle,
                                                          T max_rate) noexcept {
  const auto rate_limited = max_rate < std::numeric_limits<double>::infinity();
  T applied = command;
  if (any(rate_limited)) {
    const T reach = max_rate * elapsed;
    applied = select(rate_limited, clamp(command, previous - reach, previous + reach), command);
  }
  return clamp(applied, -max_angle, max_angle);
}

/// Saturation of the steering machine. Infinity means "no limit". Generic over the scalar
/// (per-lane limits, core/lanes.hpp); RudderLimits is the double form, the scenario's.
template <class T>
struct BasicRudderLimits {
  T max_angle = std::numeric_limits<double>::infinity();  ///< |delta| bound [rad]: in (0, pi/2], +inf = none
  T max_rate = std::numeric_limits<double>::infinity();   ///< |delta'| bound [rad/s]: > 0, +inf = none

  /// The rudder actually applied `elapsed` [s] after the rudder was `previous` [rad], when
  /// `command` [rad] is asked for: rate limit relative to `previous`, then angle limit.
  /// Always inlined: FDO-TLC's called stage function (sim/runner.hpp) called it otherwise.
  [[nodiscard, gnu::always_inline]] T apply(T command, T previous, T elapsed) const noexcept {
    return limited_rudder(command, previous, elapsed, max_angle, max_rate);
  }

  static constexpr std::tuple components{&BasicRudderLimits::max_angle, &BasicRudderLimits::max_rate};
};
using RudderLimits = BasicRudderLimits<double>;

/// RudderLimits' fields (core/fields.hpp): the scenario's `rudder` section.
[[nodiscard]] constexpr auto fields(std::type_identity<RudderLimits>) noexcept {
  return std::tuple{
      number<&RudderLimits::max_angle>(
          {.unit = "rad", .range = rudder_angle_range, .doc = "bound on |δ|", .source = "no limit, as in the paper"}),
      number<&RudderLimits::max_rate>({.unit = "rad/s",
                                       .range = Range::positive_or_infinite(),
                                       .doc = "bound on |δ'|",
                                       .source = "no limit, as in the paper"}),
  };
}

}  // namespace trackline
