#include "trackline/plant/container.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

// Son & Nomoto (1981/82) as tabulated in Fossen (2021) and MSS container.m (revision
// 736a3d1): prime-system masses (rho/2 L^3), inertias (rho/2 L^5), forces (rho/2 L^2 U^2)
// and moments (rho/2 L^3 U^2); u' = u/U, v' = v/U, r' = r L/U, p' = p L/U.
constexpr double L = Container::length;
constexpr double mass = 0.00792, added_mass_x = 0.000238, added_mass_y = 0.007049;
constexpr double inertia_x = 0.0000176, inertia_z = 0.000456, added_inertia_x = 0.0000034,
                 added_inertia_z = 0.000419;
constexpr double alpha_y = 0.05, l_x = 0.0313, l_y = 0.0313;  // added-mass centres [-]

// Hull surge.
constexpr double X_uu = -0.0004226, X_vr = -0.00311, X_rr = 0.00020, X_phiphi = -0.00020, X_vv = -0.00386;

// Propeller, rudder and hull-rudder interaction.
constexpr double propeller_diameter = 6.533;                // D [m]
constexpr double thrust_deduction = 0.175;                  // t [-]
constexpr double wake_fraction = 0.184;                     // w_p [-]
constexpr double tau = 1.09, x_p = -0.526, c_pv = 0.0, c_pr = 0.0;  // wake at the propeller
constexpr double k_k = 0.631, epsilon = 0.921;              // rudder inflow from the slipstream
constexpr double gamma_R = 0.088, c_Rr = -0.156, c_Rrrr = -0.275, c_Rrrv = 1.96;  // flow straightening
constexpr double c_RX = 0.71, a_H = 0.237, z_R = 0.033, x_R = -0.5, x_H = -0.48;
constexpr double rudder_area = 33.0376;                     // A_R [m^2]
constexpr double rudder_aspect = 1.8219;                    // Lambda [-]
constexpr double K_T0 = 0.527, K_TJ = -0.455;               // K_T = K_T0 + K_TJ J

// Roll restoring: W GM phi with W = rho g nabla/(rho/2 L^2 U^2), GM' = GM/L.
constexpr double gravity = 9.81, displacement_volume = 21222.0, metacentric_height = 0.3;  // [m/s^2], [m^3], [m]

// The lateral monomials, in the order of Container::loads:
// v, r, p, phi, v^3, r^3, v^2 r, v r^2, v^2 phi, v phi^2, r^2 phi, r phi^2,
// F_N cos delta, u r, phi/U^2 (the last [s^2/m^2]).
constexpr double restoring = -2.0 * gravity * displacement_volume * (metacentric_height / L) / (L * L);
constexpr std::array<double, Container::lateral_terms> Y_coefficients{
    -0.0116,  0.00242,  0.0,      -0.000063, -0.109,         0.00177, 0.0214, -0.0405,
    0.04605,  0.00304,  0.009325, -0.001368, 1.0 + a_H, -(mass + added_mass_x), 0.0};
constexpr std::array<double, Container::lateral_terms> K_coefficients{
    0.0003026,  -0.000063,  -0.0000075, -0.000021, 0.002843,  -0.0000462,           -0.000588,
    0.0010565,  -0.0012012, -0.0000793, -0.000243, 0.00003569, -(1.0 + a_H) * z_R, added_mass_x * l_x,
    restoring};
constexpr std::array<double, Container::lateral_terms> N_coefficients{
    -0.0038545, -0.00222,   0.000213,   -0.0001424, 0.001492, -0.00229,       -0.0424, 0.00156,
    -0.019058,  -0.0053766, -0.0038592, 0.0024195,  x_R + a_H * x_H, 0.0, 0.0};

// The mass matrix of (u) and of (v, p, r): [m22 m32 m42; m32 m33 0; m42 0 m44] (M52a).
constexpr double m11 = mass + added_mass_x;
constexpr double m22 = mass + added_mass_y;
constexpr double m32 = -added_mass_y * l_y;
constexpr double m42 = added_mass_y * alpha_y;
constexpr double m33 = inertia_x + added_inertia_x;
constexpr double m44 = inertia_z + added_inertia_z;
constexpr double det_lateral = m22 * m33 * m44 - m32 * m32 * m44 - m42 * m42 * m33;

// Folded constants of Container::loads.
constexpr double normal_force = (6.13 * rudder_aspect) / (rudder_aspect + 2.25) * rudder_area / (L * L);
constexpr double thrust_scale = 2.0 * (propeller_diameter * propeller_diameter) *
                                (propeller_diameter * propeller_diameter) / (L * L);  // 2 D^4/L^2 [m^2]
constexpr double inflow_gain = 8.0 * k_k / std::numbers::pi;

/// The RK4 bound of the eigenvalue `lambda` [1/s].
StepBound eigenvalue_bound(std::complex<double> lambda, const char* mode) noexcept {
  const double magnitude = std::abs(lambda);
  const double radius = rk4_stability_radius(math::atan2(std::abs(lambda.imag()), lambda.real()));
  return StepBound{radius / magnitude, magnitude, radius, mode};
}

/// The four eigenvalues of the 4x4 matrix `a` (row-major): the characteristic polynomial
/// by Faddeev-LeVerrier, its roots by Durand-Kerner (cold code, for the step bound).
std::array<std::complex<double>, 4> eigenvalues4(const std::array<std::array<double, 4>, 4>& a) noexcept {
  using Matrix = std::array<std::array<double, 4>, 4>;
  std::array<double, 5> c{};  // det(sI - A) = s^4 + c[3] s^3 + c[2] s^2 + c[1] s + c[0]
  c[4] = 1.0;
  Matrix m{};  // M_0 = 0
  for (int k = 1; k <= 4; ++k) {
    Matrix next{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double sum = i == j ? c[5 - k] : 0.0;
        for (int l = 0; l < 4; ++l) sum += a[i][l] * m[l][j];
        next[i][j] = sum;
      }
    m = next;
    double trace = 0.0;
    for (int i = 0; i < 4; ++i)
      for (int l = 0; l < 4; ++l) trace += a[i][l] * m[l][i];
    c[4 - k] = -trace / k;
  }
  const auto poly = [&](std::complex<double> z) { return (((z + c[3]) * z + c[2]) * z + c[1]) * z + c[0]; };
  double bound = 1.0;
  for (int i = 0; i < 4; ++i) bound = std::fmax(bound, 1.0 + std::fabs(c[i]));
  std::array<std::complex<double>, 4> roots;
  const std::complex<double> seed(0.4, 0.9);
  std::complex<double> power = seed;
  for (auto& root : roots) {
    root = power * (0.5 * bound);
    power *= seed;
  }
  for (int iteration = 0; iteration < 2000; ++iteration)
    for (std::size_t i = 0; i < 4; ++i) {
      std::complex<double> denominator = 1.0;
      for (std::size_t j = 0; j < 4; ++j)
        if (j != i) denominator *= roots[i] - roots[j];
      roots[i] -= poly(roots[i]) / denominator;
    }
  return roots;
}

}  // namespace

struct Container::Loads {
  double X;                                   ///< nondimensional surge force
  std::array<double, lateral_terms> lateral;  ///< the lateral monomials
};

void ContainerParams::validate(const char* where) const {
  check_fields(*this, where);  // shaft_speed, start_speed
  validate_params(servo, where);  // its keys are this section's
  // Here, not only in the constructor, so that `check` refuses what `run` does, at the key's
  // place: a shaft too slow for the propeller model (0.001 rpm) has no straight-running speed.
  if (!std::isfinite(Container::steady_speed_of(*this)))
    throw_parameter_error(std::string(where) + ".shaft_speed", shaft_speed, "gives no straight-running speed");
}

Container::Container(const ContainerParams& params, Unchecked) noexcept
    : params_(params), servo_(params.servo) {
  for (std::size_t k = 0; k < lateral_terms; ++k) {
    const double Y = Y_coefficients[k], K = K_coefficients[k], N = N_coefficients[k];
    sway_rate_[k] = (m33 * m44 * Y - m32 * m44 * K - m42 * m33 * N) / (det_lateral * L);
    yaw_rate_[k] = (-m42 * m33 * Y + m32 * m42 * K + (m22 * m33 - m32 * m32) * N) / (det_lateral * L * L);
    roll_rate_[k] = (-m32 * m44 * Y + (m22 * m44 - m42 * m42) * K + m32 * m42 * N) / (det_lateral * L * L);
  }
  Y_ = Y_coefficients;
  K_ = K_coefficients;
  N_ = N_coefficients;
  // Straight running (v = r = p = phi = delta = 0, n = n_c): X(u) > 0 at low speed, where the
  // thrust ~ 1/U^2 dominates, and < 0 once the advance ratio makes K_T negative. Bracket by
  // doubling, then bisect to adjacent doubles: the root of the model's own X, to round-off.
  const auto surge_force = [&](double u) {
    return forces(State{u, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, params_.shaft_speed}).X;
  };
  double low = 1e-3, high = 1.0;
  while (high < 1e3 && !(surge_force(high) < 0.0)) high *= 2.0;
  if (!(surge_force(low) > 0.0 && surge_force(high) < 0.0)) {
    steady_speed_ = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    if (middle <= low || middle >= high) break;
    (surge_force(middle) > 0.0 ? low : high) = middle;
  }
  steady_speed_ = std::fabs(surge_force(low)) <= std::fabs(surge_force(high)) ? low : high;
}


Container::Loads Container::loads(const State& s, double inverse_speed) const noexcept {
  const double u = s.u * inverse_speed, v = s.v * inverse_speed;
  const double r = s.r * (L * inverse_speed), p = s.p * (L * inverse_speed), phi = s.phi;
  const double revolutions = s.n * (1.0 / 60.0);  // [rev/s]
  const auto [sin_delta, cos_delta] = math::sincos(s.delta);
  const double r2 = r * r, v2 = v * v, phi2 = phi * phi;

  // Propeller: wake-reduced inflow u_P, advance ratio J = u_P U/(n D) = u_P/q, thrust
  // coefficient K_T(J), thrust T' = 2 D^4/L^2 K_T n|n|/U^2.
  const double wake = v + x_p * r;
  const double u_P = u * ((1.0 - wake_fraction) + tau * (wake * wake + c_pv * v + c_pr * r));
  const double q = revolutions * propeller_diameter * inverse_speed;
  const double K_T = K_T0 + K_TJ * (u_P / q);
  const double inverse_speed2 = inverse_speed * inverse_speed;
  const double thrust = thrust_scale * K_T * revolutions * std::fabs(revolutions) * inverse_speed2;
  // Rudder: inflow u_R = eps u_P sqrt(1 + 8 k K_T/(pi J^2)), written with u_P/J = q so that no
  // 1/J^2 is formed; the flow-straightened v_R; the normal force
  // F_N = -c (u_R^2 + v_R^2) sin(delta + atan(v_R/u_R))
  //     = -c sign(u_R) sqrt(u_R^2 + v_R^2) (u_R sin delta + v_R cos delta),
  // the same identity without atan and sin (sin(atan z) = z/sqrt(1+z^2), cos = 1/sqrt(1+z^2)).
  const double u_R = epsilon * std::copysign(std::sqrt(u_P * u_P + inflow_gain * K_T * q * q), u_P);
  const double v_R = gamma_R * v + c_Rr * r + c_Rrrr * r2 * r + c_Rrrv * r2 * v;
  const double inflow = std::copysign(std::sqrt(u_R * u_R + v_R * v_R), u_R);
  const double F_N = -normal_force * inflow * (u_R * sin_delta + v_R * cos_delta);

  Loads out;
  out.X = X_uu * u * u + (1.0 - thrust_deduction) * thrust + (X_vr + mass + added_mass_y) * v * r + X_vv * v2 +
          X_rr * r2 + X_phiphi * phi2 + c_RX * F_N * sin_delta;
  out.lateral = {v,        r,        p,         phi,         v2 * v,         r2 * r, v2 * r, v * r2,
                 v2 * phi, v * phi2, r2 * phi,  r * phi2,    F_N * cos_delta, u * r, phi * inverse_speed2};
  return out;
}

Container::Forces Container::forces(const State& s) const noexcept {
  const Loads l = loads(s, 1.0 / std::sqrt(s.u * s.u + s.v * s.v));
  return Forces{l.X, dot<lateral_terms>(Y_.data(), l.lateral.data()), dot<lateral_terms>(K_.data(), l.lateral.data()),
                dot<lateral_terms>(N_.data(), l.lateral.data())};
}

Container::State Container::derivative(const State& s, const Pose& pose, double rudder_command,
                                       const EnvironmentSample& environment, double /*t*/) const noexcept {
  const double speed_squared = s.u * s.u + s.v * s.v;
  const Loads l = loads(s, 1.0 / std::sqrt(speed_squared));
  constexpr double surge_scale = 1.0 / (m11 * L);
  return State{l.X * surge_scale * speed_squared,
               dot<lateral_terms>(sway_rate_.data(), l.lateral.data()) * speed_squared,
               dot<lateral_terms>(yaw_rate_.data(), l.lateral.data()) * speed_squared + environment.yaw_acceleration,
               pose.velocity_north,
               pose.velocity_east,
               math::cos(s.phi) * s.r,  // psi' = r cos(phi) (theta = 0)
               dot<lateral_terms>(roll_rate_.data(), l.lateral.data()) * speed_squared,
               s.p,
               rudder_rate(rudder_command, s.delta),
               shaft_rate(s.n)};
}

StepBound Container::step_bound(const Params& params) noexcept {
  StepBound bound =
      params.servo.step_bound("the container ship's rudder servo 1/T_delta (vessel.container.rudder_time_constant)");
  // The shaft n' = (n_c - n) n/339 [rpm/s] linearised at n = n_c: pole n_c/339 (above 18 rpm).
  const double revolutions = params.shaft_speed / 60.0;
  bound.tighten(real_pole_bound(revolutions > 0.3 ? revolutions / 5.65 : 1.0 / 18.83,
                                "the container ship's shaft at vessel.container.shaft_speed"));
  // The hull linearised about straight running at the steady speed: surge decouples there
  // (X is even in v, r, phi), the rudder and shaft only drive the hull, so the hull's modes
  // are the surge pole and the four of (v, r, p, phi). Central differences of the model itself.
  const Container ship(params, Unchecked{});
  if (!std::isfinite(ship.steady_speed())) return bound;
  const State straight = ship.initial_state(VesselState{});
  const double U = straight.u;
  const auto rate = [&](std::size_t of, std::size_t by, double step) {
    State plus = straight, minus = straight;
    plus[by] += step;
    minus[by] -= step;
    return (ship.derivative(plus, 0.0, EnvironmentSample{}, 0.0)[of] -
            ship.derivative(minus, 0.0, EnvironmentSample{}, 0.0)[of]) /
           (2.0 * step);
  };
  bound.tighten(real_pole_bound(std::fabs(rate(0, 0, 1e-6 * U)), "the container ship's surge mode"));
  constexpr std::array<std::size_t, 4> lateral{1, 2, 6, 7};  // v, r, p, phi
  const std::array<double, 4> steps{1e-6 * U, 1e-6 * U / L, 1e-6 * U / L, 1e-6};
  std::array<std::array<double, 4>, 4> jacobian{};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) jacobian[i][j] = rate(lateral[i], lateral[j], steps[j]);
  for (const std::complex<double>& lambda : eigenvalues4(jacobian))
    bound.tighten(eigenvalue_bound(lambda, "the container ship's linearised sway-yaw-roll modes"));
  return bound;
}

}  // namespace trackline
