#pragma once
/// @file
/// The RK4 step bound of a linear mode (model.md section 5.1): what each model contributes to
/// the largest stable step of a closed loop, so that a vessel or a controller states its own
/// modes next to its law.

namespace trackline {

/// RK4's stability function R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: a linear mode
/// x' = lambda x stays bounded under steps h with |R(lambda h)| <= 1. This is the radius of
/// that region along the ray z = rho e^{i angle} (the first rho where |R| exceeds 1), for
/// `angle` [rad] in [pi/2, pi]: 2.7853 on the negative real axis (angle = pi), 2.8284 on the
/// imaginary axis, 2.6156 at its smallest (angle 2.142 rad = 122.8 deg). model.md section 5.1.
[[nodiscard]] double rk4_stability_radius(double angle) noexcept;

/// The largest stable RK4 step of one closed-loop mode, and which mode it is.
struct StepBound {
  double max_step = 0.0;        ///< radius / |lambda| [s]
  double pole_magnitude = 0.0;  ///< |lambda| [1/s]
  double radius = 0.0;          ///< rk4_stability_radius along lambda's direction [-]
  /// The mode, e.g. "the TLC stabiliser's PD-eigenvalues (controller.omega_n and controller.zeta)"
  /// (a string literal).
  const char* mode = "";

  /// Keeps the tighter of this bound and `other`.
  constexpr void tighten(const StepBound& other) noexcept {
    if (other.max_step < max_step) *this = other;
  }
};

/// The bound of a real pole -|lambda| [1/s] (`mode` a string literal).
[[nodiscard]] StepBound real_pole_bound(double magnitude, const char* mode) noexcept;

/// The bound of the faster root of s^2 + 2 zeta omega s + omega^2 (omega [1/s], zeta [-],
/// both > 0): real omega (zeta + sqrt(zeta^2 - 1)) when zeta >= 1, else the pair of
/// magnitude omega at angle pi - acos(zeta).
[[nodiscard]] StepBound second_order_bound(double omega, double zeta, const char* mode) noexcept;

}  // namespace trackline
