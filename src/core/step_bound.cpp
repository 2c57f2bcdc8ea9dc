#include "trackline/core/step_bound.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "trackline/core/math.hpp"

namespace trackline {

namespace {

/// |R(rho e^{i angle})| of RK4's stability function (model.md section 5.1), in Horner form.
double rk4_amplification(double rho, double angle) noexcept {
  const std::complex<double> z = std::polar(rho, angle);
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

/// The step bound of a mode of magnitude |lambda| [1/s] along direction `angle` [rad].
StepBound mode_bound(double magnitude, double angle, const char* mode) noexcept {
  const double radius = rk4_stability_radius(angle);
  return StepBound{radius / magnitude, magnitude, radius, mode};
}

}  // namespace

double rk4_stability_radius(double angle) noexcept {
  // Only the left half-plane's directions are meaningful here; NaN lands on the real axis.
  const double direction = std::isnan(angle) ? std::numbers::pi : std::clamp(angle, std::numbers::pi / 2.0, std::numbers::pi);
  // March out to the first exit from |R| <= 1, then bisect it to round-off. The region is
  // bounded by |z| < 3 along every direction of the left half-plane.
  constexpr double stride = 1.0 / 64.0;
  double inside = 0.0;
  while (inside < 4.0 && rk4_amplification(inside + stride, direction) <= 1.0) inside += stride;
  double outside = inside + stride;
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (inside + outside);
    (rk4_amplification(middle, direction) <= 1.0 ? inside : outside) = middle;
  }
  return inside;
}

StepBound real_pole_bound(double magnitude, const char* mode) noexcept {
  return mode_bound(magnitude, std::numbers::pi, mode);
}

StepBound second_order_bound(double omega, double zeta, const char* mode) noexcept {
  if (zeta >= 1.0) return mode_bound(omega * (zeta + std::sqrt(zeta * zeta - 1.0)), std::numbers::pi, mode);
  return mode_bound(omega, std::numbers::pi - math::acos(zeta), mode);
}

}  // namespace trackline
