#include "trackline/plant/mariner.hpp"

#include <cmath>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

// The nondimensional (prime-system) mass and
// hydrodynamic derivatives of Chislett & Strøm-Tejsen (1965), as in MSS mariner.m (revision
// 736a3d1). Forces are scaled by rho/2 L^2 U^2, moments by rho/2 L^3 U^2, masses by rho/2 L^3,
// inertia by rho/2 L^5; u' = (u - U0)/U, v' = v/U, r' = r L/U, and the rudder has the
// hydrodynamic sign (N_delta < 0).
constexpr double e5 = 1e-5;
constexpr double mass = 798 * e5, inertia_z = 39.2 * e5, x_g = -0.023;
constexpr double X_udot = -42 * e5, Y_vdot = -748 * e5, Y_rdot = -9.354 * e5, N_vdot = 4.646 * e5,
                 N_rdot = -43.8 * e5;

// Surge, in the order of Mariner::derivative's surge monomials:
// u, u^2, u^3, v^2, r^2, r v, d^2, u d^2, v d, u v d.
constexpr std::array<double, Mariner::surge_terms> X_coefficients{
    -184 * e5, -110 * e5, -215 * e5, -899 * e5, 18 * e5, 798 * e5, -95 * e5, -190 * e5, 93 * e5, 93 * e5};
// Sway and yaw, in the order of the lateral monomials:
// v, r, v^3, v^2 r, v u, r u, d, d^3, u d, u^2 d, v d^2, v^2 d, 1, u, u^2.
// The last three (Y0, N0 and their speed dependence) are the single-screw ship's asymmetry:
// a constant yaw moment at zero rudder (docs/vessels.md, "straight running").
constexpr std::array<double, Mariner::lateral_terms> Y_coefficients{
    -1160 * e5, -499 * e5, -8078 * e5, 15356 * e5, -1160 * e5, -499 * e5, 278 * e5, -90 * e5,
    556 * e5,   278 * e5,  -4 * e5,    1190 * e5,  -4 * e5,    -8 * e5,   -4 * e5};
constexpr std::array<double, Mariner::lateral_terms> N_coefficients{
    -264 * e5, -166 * e5, 1636 * e5, -5483 * e5, -264 * e5, -166 * e5, -139 * e5, 45 * e5,
    -278 * e5, -139 * e5, 13 * e5,   -489 * e5,  3 * e5,    6 * e5,    3 * e5};

// The mass matrix (rigid body plus added mass) of surge and of sway-yaw, M51a.
constexpr double m11 = mass - X_udot;
constexpr double m22 = mass - Y_vdot;
constexpr double m23 = mass * x_g - Y_rdot;
constexpr double m32 = mass * x_g - N_vdot;
constexpr double m33 = inertia_z - N_rdot;
constexpr double det_lateral = m22 * m33 - m23 * m32;

/// The rate coefficients of Mariner::derivative (M51b): the rows of M^-1 and the scaling
/// back to dimensional rates folded into each monomial's coefficient.
struct RateCoefficients {
  std::array<double, Mariner::surge_terms> surge;
  std::array<double, Mariner::lateral_terms> sway, yaw;
};

RateCoefficients rate_coefficients() noexcept {
  constexpr double L = Mariner::length;
  RateCoefficients c{};
  for (std::size_t k = 0; k < Mariner::surge_terms; ++k) c.surge[k] = X_coefficients[k] / (m11 * L);
  for (std::size_t k = 0; k < Mariner::lateral_terms; ++k) {
    c.sway[k] = (m33 * Y_coefficients[k] - m23 * N_coefficients[k]) / (det_lateral * L);
    c.yaw[k] = (-m32 * Y_coefficients[k] + m22 * N_coefficients[k]) / (det_lateral * L * L);
  }
  return c;
}

}  // namespace

void MarinerParams::validate(const char* where) const {
  check_fields(*this, where);  // speed
  validate_params(servo, where);  // its keys are this section's
}

Mariner::Mariner(const Validated<MarinerParams>& params) noexcept : params_(*params) {
  speed_ = params->speed;
  servo_ = RudderServo(params->servo);
  const RateCoefficients c = rate_coefficients();
  surge_rate_ = c.surge;
  sway_rate_ = c.sway;
  yaw_rate_ = c.yaw;
}

StepBound Mariner::step_bound(const Params& params) noexcept {
  StepBound bound = params.servo.step_bound("the Mariner's rudder servo 1/T_delta (vessel.mariner.rudder_time_constant)");
  // Linearised about straight running at U = U0 (du = v = r = delta = 0; Y0 and N0 only
  // shift the operating point): every rate is U^2 sum c_k m_k with m_k = v/U, r L/U, ..., so
  // the Jacobian of (u, v, r) is U times the linear coefficients (L for the r columns).
  const RateCoefficients c = rate_coefficients();
  const double U = params.speed, L = Mariner::length;
  bound.tighten(real_pole_bound(std::fabs(U * c.surge[0]), "the Mariner's surge mode at vessel.mariner.speed"));
  const double a11 = U * c.sway[0], a12 = U * L * c.sway[1], a21 = U * c.yaw[0], a22 = U * L * c.yaw[1];
  const double half_trace = 0.5 * (a11 + a22), determinant = a11 * a22 - a12 * a21;
  const double discriminant = half_trace * half_trace - determinant;
  constexpr const char* lateral = "the Mariner's linearised sway-yaw modes at vessel.mariner.speed";
  if (discriminant >= 0.0) {
    // Two real eigenvalues half_trace +- sqrt(discriminant); the larger magnitude binds.
    bound.tighten(real_pole_bound(std::fabs(half_trace) + std::sqrt(discriminant), lateral));
  } else {
    const double magnitude = std::sqrt(determinant);
    const double radius = rk4_stability_radius(math::atan2(std::sqrt(-discriminant), half_trace));
    bound.tighten(StepBound{radius / magnitude, magnitude, radius, lateral});
  }
  return bound;
}

}  // namespace trackline
