#include "trackline/plant/otter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

using Matrix3 = OtterMatrix3;

/// S(a): S(a) b = a x b (MSS Smtrx.m).
Matrix3 skew(const OtterVector3& a) noexcept {
  return Matrix3{{{0.0, -a[2], a[1]}, {a[2], 0.0, -a[0]}, {-a[1], a[0], 0.0}}};
}

Matrix3 product3(const Matrix3& a, const Matrix3& b) noexcept {
  Matrix3 c{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

OtterMatrix6 product6(const OtterMatrix6& a, const OtterMatrix6& b) noexcept {
  OtterMatrix6 c{};
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j)
      for (std::size_t k = 0; k < 6; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

OtterMatrix6 transpose6(const OtterMatrix6& a) noexcept {
  OtterMatrix6 t{};
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) t[i][j] = a[j][i];
  return t;
}

/// H(r) = [I3 S(r)^T; 0 I3], which moves a matrix from a point r to the CO: H^T A H (MSS Hmtrx.m).
OtterMatrix6 transform(const OtterVector3& r) noexcept {
  OtterMatrix6 h{};
  for (std::size_t i = 0; i < 6; ++i) h[i][i] = 1.0;
  const Matrix3 s = skew(r);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) h[i][3 + j] = s[j][i];
  return h;
}

/// H(r)^T A H(r).
OtterMatrix6 moved(const OtterMatrix6& a, const OtterVector3& r) noexcept {
  const OtterMatrix6 h = transform(r);
  return product6(transpose6(h), product6(a, h));
}

/// The inverse by Gauss-Jordan elimination with partial pivoting (cold code: once per vessel).
template <std::size_t N>
std::array<std::array<double, N>, N> inverse(std::array<std::array<double, N>, N> a) noexcept {
  std::array<std::array<double, N>, N> x{};
  for (std::size_t i = 0; i < N; ++i) x[i][i] = 1.0;
  for (std::size_t col = 0; col < N; ++col) {
    std::size_t pivot = col;
    for (std::size_t row = col + 1; row < N; ++row)
      if (std::fabs(a[row][col]) > std::fabs(a[pivot][col])) pivot = row;
    std::swap(a[col], a[pivot]);
    std::swap(x[col], x[pivot]);
    const double scale = 1.0 / a[col][col];
    for (std::size_t j = 0; j < N; ++j) {
      a[col][j] *= scale;
      x[col][j] *= scale;
    }
    for (std::size_t row = 0; row < N; ++row) {
      if (row == col) continue;
      const double factor = a[row][col];
      if (factor == 0.0) continue;
      for (std::size_t j = 0; j < N; ++j) {
        a[row][j] -= factor * a[col][j];
        x[row][j] -= factor * x[col][j];
      }
    }
  }
  return x;
}

/// Hoerner's 2-D cross-flow drag coefficient of a section of beam B and draft T, by linear
/// interpolation in B/(2T) of MSS Hoerner.m's table (Hoerner 1965), constant beyond its end.
double hoerner_drag(double beam, double draft) noexcept {
  static constexpr std::array<std::array<double, 2>, 20> table{{{0.0108623, 1.96608},
                                                                {0.176606, 1.96573},
                                                                {0.353025, 1.89756},
                                                                {0.451863, 1.78718},
                                                                {0.472838, 1.58374},
                                                                {0.492877, 1.27862},
                                                                {0.493252, 1.21082},
                                                                {0.558473, 1.08356},
                                                                {0.646401, 0.998631},
                                                                {0.833589, 0.87959},
                                                                {0.988002, 0.828415},
                                                                {1.30807, 0.759941},
                                                                {1.63918, 0.691442},
                                                                {1.85998, 0.657076},
                                                                {2.31288, 0.630693},
                                                                {2.59998, 0.596186},
                                                                {3.00877, 0.586846},
                                                                {3.45075, 0.585909},
                                                                {3.7379, 0.559877},
                                                                {4.00309, 0.559315}}};
  const double ratio = beam / (2.0 * draft);
  if (ratio > table.back()[0]) return table.back()[1];
  // Below the table's start (a draft of 11 m, outside payload_mass's range) MSS gives NaN.
  if (!(ratio >= table.front()[0])) return std::numeric_limits<double>::quiet_NaN();
  std::size_t i = 0;
  while (ratio > table[i + 1][0]) ++i;
  const double fraction = (ratio - table[i][0]) / (table[i + 1][0] - table[i][0]);
  return table[i][1] + fraction * (table[i + 1][1] - table[i][1]);
}

constexpr std::size_t crossflow_strips = 20;  // dx = L/20, stations -L/2, ..., L/2 (21)

}  // namespace

OtterConstants otter_constants(const OtterParams& params) noexcept {
  OtterConstants c;
  // Data (otter.m:90-107).
  c.R44 = 0.4 * c.B;
  c.R55 = 0.25 * c.L;
  c.R66 = 0.25 * c.L;
  c.Umax = 6.0 * 0.5144;
  c.mp = params.payload_mass;
  c.rp = {params.payload_x, params.payload_y, params.payload_z};
  const OtterVector3 rg_hull{0.2, 0.0, -0.2};

  // Mass properties (M53c; otter.m:121-129): the payload a point mass, I_g about the total CG
  // by the parallel-axis theorem.
  c.mass_total = c.m + c.mp;
  c.nabla = c.mass_total / c.rho;
  c.T = c.nabla / (2.0 * c.Cb_pont * c.B_pont * c.L);
  for (std::size_t i = 0; i < 3; ++i) c.rg_total[i] = (c.m * rg_hull[i] + c.mp * c.rp[i]) / c.mass_total;
  OtterVector3 r_hull{}, r_payload{};
  for (std::size_t i = 0; i < 3; ++i) {
    r_hull[i] = rg_hull[i] - c.rg_total[i];
    r_payload[i] = c.rp[i] - c.rg_total[i];
  }
  const Matrix3 s_hull = skew(r_hull), s_payload = skew(r_payload);
  const Matrix3 s_hull2 = product3(s_hull, s_hull), s_payload2 = product3(s_payload, s_payload);
  const double radii[3] = {c.R44, c.R55, c.R66};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      c.Ig[i][j] = (i == j ? c.m * radii[i] * radii[i] : 0.0) - c.m * s_hull2[i][j] - c.mp * s_payload2[i][j];

  // Rigid body about the CG, moved to the CO (M53c; otter.m:143-150).
  OtterMatrix6 MRB_CG{};
  for (std::size_t i = 0; i < 3; ++i) {
    MRB_CG[i][i] = c.mass_total;
    for (std::size_t j = 0; j < 3; ++j) MRB_CG[3 + i][3 + j] = c.Ig[i][j];
  }
  c.MRB = moved(MRB_CG, c.rg_total);

  // Added mass (M53d; otter.m:153-160, addedMassSurge.m): surge, sway and heave of the hull
  // mass m only, the rotations of the payload-including I_g.
  c.Xudot = -2.7 * c.rho * math::pow(c.m / c.rho, 5.0 / 3.0) / (c.L * c.L);
  c.Yvdot = -1.5 * c.m;
  c.Zwdot = -1.0 * c.m;
  c.Kpdot = -0.2 * c.Ig[0][0];
  c.Mqdot = -0.8 * c.Ig[1][1];
  c.Nrdot = -1.7 * c.Ig[2][2];
  c.MA = {-c.Xudot, -c.Yvdot, -c.Zwdot, -c.Kpdot, -c.Mqdot, -c.Nrdot};
  c.M = c.MRB;
  for (std::size_t i = 0; i < 6; ++i) c.M[i][i] += c.MA[i];
  c.Minv = inverse(c.M);

  // Hydrostatics of the two pontoons (M53e; otter.m:174-194).
  c.Aw_pont = c.Cw_pont * c.L * c.B_pont;
  const double Cw = c.Cw_pont;
  c.I_T =
      2.0 * (1.0 / 12.0) * c.L * math::pow(c.B_pont, 3) * (6.0 * math::pow(Cw, 3) / ((1.0 + Cw) * (1.0 + 2.0 * Cw))) +
      2.0 * c.Aw_pont * c.y_pont * c.y_pont;
  c.I_L = 0.8 * 2.0 * (1.0 / 12.0) * c.B_pont * math::pow(c.L, 3);
  c.KB = (1.0 / 3.0) * (5.0 * c.T / 2.0 - 0.5 * c.nabla / (c.L * c.B_pont));
  c.BM_T = c.I_T / c.nabla;
  c.BM_L = c.I_L / c.nabla;
  c.KM_T = c.KB + c.BM_T;
  c.KM_L = c.KB + c.BM_L;
  c.KG = c.T - c.rg_total[2];
  c.GM_T = c.KM_T - c.KG;
  c.GM_L = c.KM_L - c.KG;
  c.G33 = c.rho * c.g * (2.0 * c.Aw_pont);
  c.G44 = c.rho * c.g * c.nabla * c.GM_T;
  c.G55 = c.rho * c.g * c.nabla * c.GM_L;
  OtterMatrix6 G_CF{};
  G_CF[2][2] = c.G33;
  G_CF[3][3] = c.G44;
  G_CF[4][4] = c.G55;
  c.G = moved(G_CF, OtterVector3{c.LCF, 0.0, 0.0});
  OtterMatrix3 G_block{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) G_block[i][j] = c.G[2 + i][2 + j];
  c.G_heave_pitch_inverse = inverse(G_block);

  // Damping (M53f; otter.m:197-207): linear terms from the natural frequencies, relative
  // damping factors and time constants; the nonlinear yaw term; Hoerner's C_d of one pontoon.
  c.w3 = std::sqrt(c.G33 / c.M[2][2]);
  c.w4 = std::sqrt(c.G44 / c.M[3][3]);
  c.w5 = std::sqrt(c.G55 / c.M[4][4]);
  c.Xu = -24.4 * c.g / c.Umax;
  c.Yv = -c.M[1][1] / c.T_sway;
  c.Zw = -2.0 * 0.3 * c.w3 * c.M[2][2];
  c.Kp = -2.0 * 0.2 * c.w4 * c.M[3][3];
  c.Mq = -2.0 * 0.4 * c.w5 * c.M[4][4];
  c.Nr = -c.M[5][5] / c.T_yaw;
  c.N_absr_r = 10.0 * c.Nr;
  c.Cd_2D = hoerner_drag(c.B_pont, c.T);

  // Propellers and the allocation matrix (M53h, M53i; otter.m:132-137, 211-214).
  c.k_pos = 0.02216 / 2.0;
  c.k_neg = 0.01289 / 2.0;
  c.n_max = std::sqrt((0.5 * 24.4 * c.g) / c.k_pos);
  c.n_min = -std::sqrt((0.5 * 13.6 * c.g) / c.k_neg);
  c.B_prop = {{{c.k_pos, c.k_pos}, {c.k_pos * c.y_pont, -c.k_pos * c.y_pont}}};
  const double det = c.B_prop[0][0] * c.B_prop[1][1] - c.B_prop[0][1] * c.B_prop[1][0];
  c.Binv = {{{c.B_prop[1][1] / det, -c.B_prop[0][1] / det}, {-c.B_prop[1][0] / det, c.B_prop[0][0] / det}}};
  return c;
}

void OtterParams::validate(const char* where) const { check_fields(*this, where); }

Otter::Otter(const Validated<OtterParams>& params) noexcept
    : params_(*params),
      constants_(otter_constants(*params)),
      inverse_time_constant_(1.0 / params->propeller_time_constant) {
  const OtterConstants& c = constants_;
  crossflow_coefficient_ = -0.5 * c.rho * c.T * c.Cd_2D * (c.L / static_cast<double>(crossflow_strips));
  payload_weight_ = c.mp * c.g;
}

double Otter::start_speed(const OtterParams& params) noexcept {
  if (params.initial_surge > 0.0) return params.initial_surge;
  // Straight running: thrust tau_X against the linear surge damping X_u (the cross-flow drag
  // has no surge component), u = tau_X/(-X_u) (M53k).
  return params.surge_force / (24.4 * 9.81 / (6.0 * 0.5144));
}

double Otter::thrust(double n) const noexcept {
  const double clamped = std::clamp(n, constants_.n_min, constants_.n_max);
  const double square = clamped * std::fabs(clamped);
  return clamped > 0.0 ? constants_.k_pos * square : constants_.k_neg * square;
}

OtterShaftCommand Otter::allocate(double surge_force, double yaw_moment) const noexcept {
  const OtterConstants& c = constants_;
  switch (params_.allocation) {
    case OtterAllocation::clip:
      break;
    case OtterAllocation::yaw_priority: {
      // In thrust space: T1 + T2 = tau_X, y_pont (T1 - T2) = tau_N, each T_i in
      // [k_neg n_min |n_min|, k_pos n_max^2] (M53h). Both fit for tau_X in
      // [2 T_min + 2|d|, 2 T_max - 2|d|], d = tau_N/(2 y_pont): move tau_X into it; when it is
      // empty (|tau_N| beyond the shafts' reach) take its middle, T_min + T_max, and clamp.
      const double thrust_max = c.k_pos * c.n_max * c.n_max, thrust_min = -c.k_neg * c.n_min * c.n_min;
      const double half_difference = 0.5 * yaw_moment / c.y_pont;
      const double from = 2.0 * (thrust_min + std::fabs(half_difference));
      const double to = 2.0 * (thrust_max - std::fabs(half_difference));
      const double surge = from <= to ? std::clamp(surge_force, from, to) : thrust_min + thrust_max;
      // The inverse of the thrust law, k_neg astern (where B_prop^-1 assumes k_pos).
      const auto shaft = [&](double thrust_wanted) noexcept {
        const double t = std::clamp(thrust_wanted, thrust_min, thrust_max);
        const double n = t >= 0.0 ? std::sqrt(t / c.k_pos) : -std::sqrt(-t / c.k_neg);
        return std::clamp(n, c.n_min, c.n_max);
      };
      return {shaft(0.5 * surge + half_difference), shaft(0.5 * surge - half_difference)};
    }
  }
  const auto& Binv = c.Binv;
  const double u1 = Binv[0][0] * surge_force + Binv[0][1] * yaw_moment;
  const double u2 = Binv[1][0] * surge_force + Binv[1][1] * yaw_moment;
  const auto shaft = [&](double u) noexcept {
    const double n = std::copysign(std::sqrt(std::fabs(u)), u);
    return std::clamp(n, c.n_min, c.n_max);
  };
  return {shaft(u1), shaft(u2)};
}

namespace {

/// The payload trim's heave, roll and pitch (z_0, phi_0, theta_0) of
/// eta_0 = [0 0 (G(3:5,3:5))^-1 g_0(3:5) 0], with the payload's weight and moment g_0 at the
/// state's own attitude (M53g).
struct Trim {
  double z0, phi0, theta0;
};

Trim trim_of(const OtterConstants& c, double payload_weight, double phi, double theta) noexcept {
  // f_p = R^T [0 0 m_p g] = m_p g (-sin theta, cos theta sin phi, cos theta cos phi): psi drops out.
  const auto [st, ct] = math::sincos(theta);
  const auto [sp, cp] = math::sincos(phi);
  const double f[3] = {-payload_weight * st, payload_weight * ct * sp, payload_weight * ct * cp};
  const OtterVector3& r = c.rp;
  // g_0(3:5) = (f_z, (r_p x f)_x, (r_p x f)_y).
  const double g0[3] = {f[2], r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2]};
  const auto& Gi = c.G_heave_pitch_inverse;
  return {Gi[0][0] * g0[0] + Gi[0][1] * g0[1] + Gi[0][2] * g0[2],
          Gi[1][0] * g0[0] + Gi[1][1] * g0[1] + Gi[1][2] * g0[2],
          Gi[2][0] * g0[0] + Gi[2][1] * g0[1] + Gi[2][2] * g0[2]};
}

/// The translational kinematics R(phi, theta, psi) nu1 (MSS Rzyx.m), each row.
struct Rotation {
  double cphi, sphi, cth, sth, cpsi, spsi;
  [[nodiscard]] double north(double u, double v, double w) const noexcept {
    return cpsi * cth * u + (-spsi * cphi + cpsi * sth * sphi) * v + (spsi * sphi + cpsi * cphi * sth) * w;
  }
  [[nodiscard]] double east(double u, double v, double w) const noexcept {
    return spsi * cth * u + (cpsi * cphi + sphi * sth * spsi) * v + (-cpsi * sphi + sth * spsi * cphi) * w;
  }
  [[nodiscard]] double down(double u, double v, double w) const noexcept {
    return -sth * u + cth * sphi * v + cth * cphi * w;
  }
};

Rotation rotation(double phi, double theta, double psi) noexcept {
  const math::SineCosine roll = math::sincos(phi), pitch = math::sincos(theta), yaw = math::sincos(psi);
  return {roll.cos, roll.sin, pitch.cos, pitch.sin, yaw.cos, yaw.sin};
}

}  // namespace

Pose Otter::pose(const State& s, const EnvironmentSample& /*environment*/) const noexcept {
  using I = Component;
  const Trim trim = trim_of(constants_, payload_weight_, s[I::phi], s[I::theta]);
  const Rotation R = rotation(s[I::phi] - trim.phi0, s[I::theta] - trim.theta0, s[I::psi]);
  Pose p{s[I::x], s[I::y], s[I::psi], s[I::r], 0.0, 0.0, R.cpsi, R.spsi, 0.0, 0.0};
  p.velocity_north = R.north(s[I::u], s[I::v], s[I::w]);
  p.velocity_east = R.east(s[I::u], s[I::v], s[I::w]);
  const double along = R.cpsi * p.velocity_north + R.spsi * p.velocity_east;
  const double across = R.cpsi * p.velocity_east - R.spsi * p.velocity_north;
  p.course = p.heading + math::atan2(across, along);
  p.speed = math::hypot(p.velocity_north, p.velocity_east);
  return p;
}

Otter::State Otter::derivative(const State& s, double yaw_moment_command, double surge_force,
                               const EnvironmentSample& environment, double /*t*/) const noexcept {
  using I = Component;
  const OtterConstants& c = constants_;
  const double u = s[I::u], v = s[I::v], w = s[I::w], p = s[I::p], q = s[I::q], r = s[I::r];
  const double phi = s[I::phi], theta = s[I::theta], psi = s[I::psi];

  // The current (M53b): otter.m's (V_c, beta_c) is the earth-frame (V_N, V_E) =
  // V_c (cos beta_c, sin beta_c), so u_c = V_c cos(beta_c - psi) = V_N cos psi + V_E sin psi
  // and v_c = V_c sin(beta_c - psi) = V_E cos psi - V_N sin psi (no atan2 needed).
  const auto [spsi, cpsi] = math::sincos(psi);
  const double u_c = environment.current_north * cpsi + environment.current_east * spsi;
  const double v_c = environment.current_east * cpsi - environment.current_north * spsi;
  const double ur = u - u_c, vr = v - v_c, wr = w;  // nu_r; the angular part is nu's

  // Propeller thrust from the current shaft speeds (M53h).
  const double thrust_left = thrust(s[I::n1]), thrust_right = thrust(s[I::n2]);
  double force[6] = {thrust_left + thrust_right, 0.0, 0.0, 0.0, 0.0, c.y_pont * (thrust_left - thrust_right)};

  // Linear damping in the relative velocity and the nonlinear yaw term (M53f).
  force[0] += c.Xu * ur;
  force[1] += c.Yv * vr;
  force[2] += c.Zw * wr;
  force[3] += c.Kp * p;
  force[4] += c.Mq * q;
  force[5] += c.Nr * (1.0 + 10.0 * std::fabs(r)) * r;

  // Cross-flow drag, strip theory over 21 stations of full weight dx (M53f; crossFlowDrag.m).
  double Y = 0.0, Z = 0.0, Mm = 0.0, N = 0.0;
  const double dx = c.L / static_cast<double>(crossflow_strips);
  for (std::size_t i = 0; i <= crossflow_strips; ++i) {
    const double xL = -0.5 * c.L + static_cast<double>(i) * dx;
    const double h = vr + xL * r, vv = wr + xL * q;
    const double U_h = std::fabs(h) * h, U_v = std::fabs(vv) * vv;
    Y += U_h;
    Z += U_v;
    Mm += xL * U_v;
    N += xL * U_h;
  }
  force[1] += crossflow_coefficient_ * Y;
  force[2] += crossflow_coefficient_ * Z;
  force[4] += crossflow_coefficient_ * Mm;
  force[5] += crossflow_coefficient_ * N;

  // Coriolis and centripetal forces C(nu_r) nu_r (M53d): C_RB(omega) = H^T C_RB,CG H about
  // the CO, applied as H^T (C_RB,CG (H nu_r)), and C_A(nu_r) by m2c (Theorem 3.2).
  const OtterVector3& rg = c.rg_total;
  {
    // H nu_r = (nu_r1 + omega x r_g, omega).
    const double a1 = ur + (q * rg[2] - r * rg[1]);
    const double a2 = vr + (r * rg[0] - p * rg[2]);
    const double a3 = wr + (p * rg[1] - q * rg[0]);
    // C_RB,CG: (m + m_p) omega x a, and -S(I_g omega) omega = omega x (I_g omega).
    const double b1 = c.mass_total * (q * a3 - r * a2);
    const double b2 = c.mass_total * (r * a1 - p * a3);
    const double b3 = c.mass_total * (p * a2 - q * a1);
    const double Iw1 = c.Ig[0][0] * p + c.Ig[0][1] * q + c.Ig[0][2] * r;
    const double Iw2 = c.Ig[1][0] * p + c.Ig[1][1] * q + c.Ig[1][2] * r;
    const double Iw3 = c.Ig[2][0] * p + c.Ig[2][1] * q + c.Ig[2][2] * r;
    const double b4 = q * Iw3 - r * Iw2, b5 = r * Iw1 - p * Iw3, b6 = p * Iw2 - q * Iw1;
    // H^T (b_lin, b_ang) = (b_lin, r_g x b_lin + b_ang).
    force[0] -= b1;
    force[1] -= b2;
    force[2] -= b3;
    force[3] -= (rg[1] * b3 - rg[2] * b2) + b4;
    force[4] -= (rg[2] * b1 - rg[0] * b3) + b5;
    force[5] -= (rg[0] * b2 - rg[1] * b1) + b6;
  }
  {
    // C_A nu_r = (-(A1 nu_r1) x omega, -(A1 nu_r1) x nu_r1 - (A2 omega) x omega).
    const double a1 = c.MA[0] * ur, a2 = c.MA[1] * vr, a3 = c.MA[2] * wr;
    const double b1 = c.MA[3] * p, b2 = c.MA[4] * q, b3 = c.MA[5] * r;
    force[0] += a2 * r - a3 * q;
    force[1] += a3 * p - a1 * r;
    force[2] += a1 * q - a2 * p;
    force[3] += (a2 * wr - a3 * vr) + (b2 * r - b3 * q);
    force[4] += (a3 * ur - a1 * wr) + (b3 * p - b1 * r);
    force[5] += (a1 * vr - a2 * ur) + (b1 * q - b2 * p);
  }

  // Restoring forces about the payload trim: G (eta - eta_0) (M53e, M53g). G is zero outside
  // its heave-roll-pitch block (its centre of flotation lies on the x axis).
  const Trim trim = trim_of(c, payload_weight_, phi, theta);
  const double eta_tilde[3] = {s[I::z] - trim.z0, phi - trim.phi0, theta - trim.theta0};
  for (std::size_t i = 0; i < 3; ++i)
    force[2 + i] -= c.G[2 + i][2] * eta_tilde[0] + c.G[2 + i][3] * eta_tilde[1] + c.G[2 + i][4] * eta_tilde[2];

  State d;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& row = c.Minv[i];
    d[i] = ((row[0] * force[0] + row[1] * force[1]) + (row[2] * force[2] + row[3] * force[3])) +
           (row[4] * force[4] + row[5] * force[5]);
  }
  // The current's acceleration in the body frame, nu_c' = -S(omega) nu_c (M53b).
  d[I::u] += r * v_c;
  d[I::v] -= r * u_c;
  d[I::w] += q * u_c - p * v_c;
  d[I::r] += environment.yaw_acceleration;

  // Kinematics J(eta_tilde) nu with the trim-shifted roll and pitch (M53a, as otter.m:255-258).
  const double phi_t = eta_tilde[1], theta_t = eta_tilde[2];
  const auto [sphi, cphi] = math::sincos(phi_t);
  const auto [sth, cth] = math::sincos(theta_t);
  const Rotation R{cphi, sphi, cth, sth, cpsi, spsi};
  d[I::x] = R.north(u, v, w);
  d[I::y] = R.east(u, v, w);
  d[I::z] = R.down(u, v, w);
  const double tth = sth / cth;
  d[I::phi] = p + sphi * tth * q + cphi * tth * r;
  d[I::theta] = cphi * q - sphi * r;
  d[I::psi] = (sphi / cth) * q + (cphi / cth) * r;

  // The shafts' lag towards the allocation of (surge_force, tau_N) (M53i, M53j).
  const OtterShaftCommand command = allocate(surge_force, yaw_moment_command);
  d[I::n1] = (command.left - s[I::n1]) * inverse_time_constant_;
  d[I::n2] = (command.right - s[I::n2]) * inverse_time_constant_;
  return d;
}

Otter::State Otter::initial_state(const VesselState& start) const noexcept {
  State s{};
  s[Component::u] = params_.initial_surge;
  s[Component::x] = start.x;
  s[Component::y] = start.y;
  s[Component::psi] = start.psi;
  s[Component::r] = start.r;
  return s;
}

namespace {

using Complex = std::complex<double>;
constexpr std::size_t hull_states = 12;
using HullMatrix = std::array<std::array<double, hull_states>, hull_states>;

/// The eigenvalues of the real matrix `a`: Householder reduction to Hessenberg form, then the
/// shifted QR algorithm in complex arithmetic (Givens rotations, Wilkinson shifts, deflation
/// at a negligible subdiagonal). Cold code, for the step bound: NaN if it does not converge.
std::array<Complex, hull_states> eigenvalues(HullMatrix a) noexcept {
  constexpr std::size_t n = hull_states;
  for (std::size_t k = 0; k + 2 < n; ++k) {
    std::array<double, n> v{};
    double norm = 0.0;
    for (std::size_t i = k + 1; i < n; ++i) norm += a[i][k] * a[i][k];
    norm = std::sqrt(norm);
    if (norm == 0.0) continue;
    const double alpha = a[k + 1][k] > 0.0 ? -norm : norm;
    double v_squared = 0.0;
    for (std::size_t i = k + 1; i < n; ++i) {
      v[i] = a[i][k] - (i == k + 1 ? alpha : 0.0);
      v_squared += v[i] * v[i];
    }
    if (v_squared == 0.0) continue;
    for (std::size_t j = 0; j < n; ++j) {  // P A, P = I - 2 v v^T/(v^T v)
      double dot_v = 0.0;
      for (std::size_t i = k + 1; i < n; ++i) dot_v += v[i] * a[i][j];
      const double f = 2.0 * dot_v / v_squared;
      for (std::size_t i = k + 1; i < n; ++i) a[i][j] -= f * v[i];
    }
    for (std::size_t i = 0; i < n; ++i) {  // (P A) P
      double dot_v = 0.0;
      for (std::size_t j = k + 1; j < n; ++j) dot_v += a[i][j] * v[j];
      const double f = 2.0 * dot_v / v_squared;
      for (std::size_t j = k + 1; j < n; ++j) a[i][j] -= f * v[j];
    }
  }
  std::array<std::array<Complex, n>, n> h{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) h[i][j] = (j + 1 >= i) ? Complex(a[i][j]) : Complex(0.0);

  std::array<Complex, n> values{};
  values.fill(Complex(std::numeric_limits<double>::quiet_NaN()));
  std::size_t hi = n - 1;
  int iterations = 0;
  constexpr double eps = 1e-15;
  while (hi > 0) {
    std::size_t lo = hi;
    while (lo > 0 && std::abs(h[lo][lo - 1]) > eps * (std::abs(h[lo][lo]) + std::abs(h[lo - 1][lo - 1]))) --lo;
    if (lo == hi) {
      values[hi] = h[hi][hi];
      --hi;
      iterations = 0;
      continue;
    }
    if (++iterations > 500) return values;  // NaN from here down: no convergence
    // Wilkinson's shift: the eigenvalue of the trailing 2x2 block nearer its last entry; now
    // and then an exceptional one, which breaks a cycle.
    const Complex p = h[hi - 1][hi - 1], q = h[hi - 1][hi], r = h[hi][hi - 1], d = h[hi][hi];
    const Complex half_trace = 0.5 * (p + d);
    const Complex root = std::sqrt(half_trace * half_trace - (p * d - q * r));
    const Complex mu1 = half_trace + root, mu2 = half_trace - root;
    Complex shift = std::abs(mu1 - d) < std::abs(mu2 - d) ? mu1 : mu2;
    if (iterations % 20 == 0) shift = d + Complex(std::abs(r), 0.0);
    for (std::size_t i = lo; i <= hi; ++i) h[i][i] -= shift;
    std::array<Complex, n> cs{}, sn{};
    for (std::size_t k = lo; k < hi; ++k) {  // H - shift I = Q R, rows of the active block
      const Complex x = h[k][k], y = h[k + 1][k];
      const double norm = std::sqrt(std::norm(x) + std::norm(y));
      const Complex c = norm == 0.0 ? Complex(1.0) : x / norm, s = norm == 0.0 ? Complex(0.0) : y / norm;
      cs[k] = c;
      sn[k] = s;
      for (std::size_t j = k; j <= hi; ++j) {
        const Complex top = h[k][j], bottom = h[k + 1][j];
        h[k][j] = std::conj(c) * top + std::conj(s) * bottom;
        h[k + 1][j] = -s * top + c * bottom;
      }
    }
    for (std::size_t k = lo; k < hi; ++k) {  // R Q
      const Complex c = cs[k], s = sn[k];
      const std::size_t last = std::min(k + 1, hi);
      for (std::size_t i = lo; i <= last; ++i) {
        const Complex left = h[i][k], right = h[i][k + 1];
        h[i][k] = left * c + right * s;
        h[i][k + 1] = -left * std::conj(s) + right * std::conj(c);
      }
    }
    for (std::size_t i = lo; i <= hi; ++i) h[i][i] += shift;
  }
  values[0] = h[0][0];
  return values;
}

}  // namespace

std::array<std::complex<double>, 12> Otter::hull_eigenvalues(const State& s, double yaw_moment) const noexcept {
  HullMatrix jacobian{};
  const EnvironmentSample still{};
  for (std::size_t j = 0; j < hull_states; ++j) {
    const double step = 1e-6 * std::max(1.0, std::fabs(s[j]));
    State plus = s, minus = s;
    plus[j] += step;
    minus[j] -= step;
    const State d_plus = derivative(plus, yaw_moment, still, 0.0), d_minus = derivative(minus, yaw_moment, still, 0.0);
    for (std::size_t i = 0; i < hull_states; ++i) jacobian[i][j] = (d_plus[i] - d_minus[i]) / (2.0 * step);
  }
  return eigenvalues(jacobian);
}

Otter::State Otter::straight_running(double surge) const noexcept {
  State s{};
  s[Component::u] = surge;
  // The payload trim at its own attitude: the fixed point of eta = eta_0(phi, theta) (M53g),
  // a contraction (eta_0 changes by the payload moment's cos of a few degrees).
  for (int k = 0; k < 50; ++k) {
    const Trim trim = trim_of(constants_, payload_weight_, s[Component::phi], s[Component::theta]);
    s[Component::z] = trim.z0;
    s[Component::phi] = trim.phi0;
    s[Component::theta] = trim.theta0;
  }
  const OtterShaftCommand command = allocate(params_.surge_force, 0.0);
  s[Component::n1] = command.left;
  s[Component::n2] = command.right;
  return s;
}

StepBound Otter::step_bound(const Params& params) noexcept {
  StepBound bound = real_pole_bound(1.0 / params.propeller_time_constant,
                                    "the Otter's shaft lag 1/T_n (vessel.otter.propeller_time_constant)");
  // The hull's modes: the eigenvalues of the 12-state Jacobian (central differences of
  // derivative()) at rest and in straight running at surge_force/(-X_u), both at the payload
  // trim, the shafts at the allocation of (surge_force, 0) (docs/vessels.md, "step bound").
  // The integrators x, y, psi (eigenvalue 0) and the unstable sway-roll-yaw mode of straight
  // running (+0.135 1/s: no step makes RK4 contract a growing mode) bound nothing.
  const Otter otter(Validated<OtterParams>(detail::PartOfValidated{}, params));  // params are valid
  for (const double surge : {0.0, params.surge_force / (-otter.constants_.Xu)}) {
    for (const Complex lambda : otter.hull_eigenvalues(otter.straight_running(surge), 0.0)) {
      const double magnitude = std::abs(lambda);
      if (!(lambda.real() < 0.0) || magnitude < 1e-6) continue;
      const double radius = rk4_stability_radius(math::atan2(std::fabs(lambda.imag()), lambda.real()));
      bound.tighten(StepBound{radius / magnitude, magnitude, radius,
                              "the Otter's hull modes linearised at rest and in straight running (vessel.otter)"});
    }
  }
  return bound;
}

NomotoParams Otter::design_model(const Params& params) noexcept {
  OtterParams at_origin = params;
  at_origin.payload_x = at_origin.payload_y = at_origin.payload_z = 0.0;
  const OtterConstants c = otter_constants(at_origin);
  NomotoParams model;
  model.T = 1.0;
  model.K = model.T / c.M[5][5];
  model.alpha = 0.0;
  model.speed = params.surge_force / (-c.Xu);
  return model;
}

}  // namespace trackline
