#pragma once
/// @file
/// What a vessel with a surge input tells a speed controller of its surge dynamics
/// (model.md section 12, M77-M78): the linearised surge equation m' u' = -d(u) + tau_X + ...
/// and the range of surge force its propulsion can deliver. Plain values; the Otter fills
/// them (plant/otter.hpp), the speed controller (control/speed.hpp) designs from them; in
/// core/ because both plant/ and control/ read them (docs/architecture.md, the dependency rule).

#include <cmath>

namespace trackline {

/// The surge equation a speed controller designs with: m' u' = -d(u) + tau_X, with the
/// drag d(u) = linear_drag u + quadratic_drag |u| u [N] (model.md M77).
struct SurgeModel {
  double mass = 1.0;            ///< m' = m + added mass in surge, -X_udot [kg]
  double linear_drag = 0.0;     ///< d_1 = -X_u [kg/s]
  double quadratic_drag = 0.0;  ///< d_2 = -X_|u|u [kg/m]

  /// d(u) [N] at surge speed u [m/s].
  [[nodiscard]] constexpr double drag(double u) const noexcept { return linear_drag * u + quadratic_drag * std::fabs(u) * u; }
  /// d'(u) = d_1 + 2 d_2 |u| [kg/s]: the slope the gains are placed on (M78).
  [[nodiscard]] constexpr double drag_slope(double u) const noexcept {
    return linear_drag + 2.0 * quadratic_drag * std::fabs(u);
  }
};

/// The surge forces [N] the propulsion can deliver at all (both propellers at their shaft
/// limits): the speed controller's saturation (M79).
struct SurgeForceLimits {
  double min = 0.0;  ///< astern [N], <= 0
  double max = 0.0;  ///< ahead [N], > 0
};

}  // namespace trackline
