#pragma once
/// @file
/// Rudder angle and rate limits (model.md M20). Off by default, as in the paper.

#include <algorithm>
#include <limits>

namespace trackline {

/// Saturation of the steering machine. Infinity means "no limit".
struct RudderLimits {
  double max_angle = std::numeric_limits<double>::infinity();  ///< |delta| bound [rad]: > 0, +inf = none
  double max_rate = std::numeric_limits<double>::infinity();   ///< |delta'| bound [rad/s]: > 0, +inf = none

  /// Throws `ParameterError` naming `where`.field unless both bounds are > 0 (NaN refused,
  /// +infinity allowed).
  void validate(const char* where = "rudder") const;

  /// The rudder actually applied `elapsed` [s] after the rudder was `previous` [rad], when
  /// `command` [rad] is asked for: rate limit relative to `previous`, then angle limit.
  [[nodiscard]] double apply(double command, double previous, double elapsed) const noexcept {
    double applied = command;
    if (max_rate < std::numeric_limits<double>::infinity()) {
      const double reach = max_rate * elapsed;
      applied = std::clamp(applied, previous - reach, previous + reach);
    }
    return std::clamp(applied, -max_angle, max_angle);
  }
};

}  // namespace trackline
