// The floor of paper case 3's closed-loop step (issue 26, requirement 4): the arithmetic of
// `trackline run scenarios/paper-case3.yaml` with TLC or FDO-TLC, written by hand as plain
// functions over plain doubles, without trackline's loop (runner, recorder, stage records,
// path and vessel concepts, invariant checks). The same RK4 over the same stacked state
// (vessel, controller, the three metric integrals), the same operations in the same order,
// the same math functions; so the ITAE w_e it prints equals the CLI's (tests/cli/floor_tests.cmake
// asserts 1e-14 relative), and the difference in time between the two is the loop's overhead
// (bench/floor-ratio.sh, docs/performance.md "Issue 26 requirement 4").
//
// Usage: trackline_floor_case3 tlc|fdo-tlc STEP_S DURATION_S
// Prints: the math functions used, controller, steps, ITAE w_e, IAE y, ITAE y and the final (x, y, psi, r), 17 digits
// each.
//
// The case (scenarios/paper-case3.yaml with trackline's defaults, docs/reproduction.md): the
// Nomoto vessel K = 0.707 1/s, T = 0.332 s, alpha = 0.001 s^2, U = 5 m/s (model.md M1-M4) from
// (x, y, psi, r) = (0, 300 m, 0, 0) on the x axis; eta(t) = 0.2 sin(0.1 t) + 0.3 sin(0.3 t)
// (paper eq. 66); no rudder limits, a calm sea, exact sensors; the design model is the vessel;
// the gains are the paper's (k = 0.005 1/m, zeta = 0.7, omega_n = 3 rad/s, T_s = 2.3885 s,
// epsilon = 1.6 1/s, beta = 1000, M_theta = 10, Q = I, Gaussian memberships of width 1 and
// spacing 0.1), which `controller.gains: derived` reproduces on this vessel (docs/tuning.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
// The loop's math functions (SLEEF's deterministic family): its per-step code calls no other.
#include "trackline/core/math.hpp"

namespace {

// ---- the math functions: the loop's (one block, so that switching them is one change) ----
namespace fm {
using SinCos = trackline::math::SineCosine;
using trackline::math::atan;
using trackline::math::exp;
using trackline::math::sincos;
constexpr const char* name = "trackline::math";
}  // namespace fm

// ---- the case ------------------------------------------------------------------------------
constexpr double K = 0.707, T = 0.332, alpha = 0.001, U = 5.0;           // vessel = design model
constexpr double k = 0.005;                                              // controller.k = metrics.k [1/m]
constexpr double zeta = 0.7, omega_n = 3.0, Ts = 2.3885;                 // TLC (M9-M14)
constexpr double epsilon = 1.6, beta = 1000.0, M_theta = 10.0, q = 1.0;  // FDO (M17-M19)
constexpr double width = 1.0, spacing = 0.1;                             // memberships (eq. 63)
constexpr double y0 = 300.0;
constexpr double A1 = 0.2, w1 = 0.1, A2 = 0.3, w2 = 0.3;  // eta (eq. 66), phases 0

constexpr int sets = 7, rules = sets * sets;
constexpr bool kFdo = true, kTlc = false;

/// Constants computed once, as trackline's constructors compute them.
struct Law {
  double invT, b, inv_b, tau1, tau2, invTs2, p21, p22, inv_beta, M2;
  double inv_width, step_d, decay;            // 1/w, d = spacing/w, q = exp(-2 d^2)
  double half_w1, full_w1, half_w2, full_w2;  // rotations of the two phases
  double ch1, sh1, cf1, sf1, ch2, sh2, cf2, sf2;
};

/// P of P A + A^T P = -q I for A = [[0, 1], [-tau1, -tau2]] by Cramer's rule on the three
/// unknowns (p11, p12, p22), as control/lyapunov.cpp solves it (M19).
void lyapunov(double tau1, double tau2, double& p21, double& p22) {
  const double a11 = 0.0, a12 = 1.0, a21 = -tau1, a22 = -tau2;
  const double M[3][3] = {{2 * a11, 2 * a21, 0.0}, {a12, a11 + a22, a21}, {0.0, 2 * a12, 2 * a22}};
  const double rhs[3] = {-q, -0.0, -q};
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(M);
  double p[3];
  for (int c = 0; c < 3; ++c) {
    double Mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Mk[i][j] = (j == c) ? rhs[i] : M[i][j];
    p[c] = det3(Mk) / d;
  }
  p21 = p[1];
  p22 = p[2];
}

Law make_law(double h) {
  Law L{};
  L.invT = 1.0 / T;
  L.b = K / T;
  L.inv_b = 1.0 / (K / T);
  L.tau1 = omega_n * omega_n;
  L.tau2 = 2.0 * zeta * omega_n;
  L.invTs2 = 1.0 / (Ts * Ts);
  lyapunov(L.tau1, L.tau2, L.p21, L.p22);
  L.inv_beta = 1.0 / beta;
  L.M2 = M_theta * M_theta;
  L.inv_width = 1.0 / width;
  L.step_d = spacing / width;
  L.decay = fm::exp(-2.0 * L.step_d * L.step_d);
  const fm::SinCos h1 = fm::sincos(0.5 * w1 * h), f1 = fm::sincos(w1 * h);
  const fm::SinCos h2 = fm::sincos(0.5 * w2 * h), f2 = fm::sincos(w2 * h);
  L.ch1 = h1.cos, L.sh1 = h1.sin, L.cf1 = f1.cos, L.sf1 = f1.sin;
  L.ch2 = h2.cos, L.sh2 = h2.sin, L.cf2 = f2.cos, L.sf2 = f2.sin;
  return L;
}

// ---- the stacked state: vessel (x, y, psi, r), controller, metrics (ITAE w_e, IAE y, ITAE y) --
// TLC's controller state is the SOLD (s1, s2); FDO-TLC's adds the observer (xi1, xi2) and the
// 49 weights theta (row i of w_e's sets, column j of r's).
struct X {
  double v[4];
  double c[4 + rules];
  double m[3];
};

/// The 7 grades of one input divided by the largest, and the inverse of their sum (M17):
/// one exponential and a recurrence from the nearest centre C (control/fuzzy.hpp's method),
/// with C a constant in each branch, so that the grades stay in registers.
struct Grades {
  double mu[sets];
  double inv_sum;
};
template <int C>
inline Grades anchored(const Law& L, double up) noexcept {
  Grades g;
  double* mu = g.mu;
  mu[C] = 1.0;
  double ratio = up;
  for (int i = C + 1; i < sets; ++i, ratio *= L.decay) mu[i] = mu[i - 1] * ratio;
  ratio = L.decay / up;
  for (int i = C - 1; i >= 0; --i, ratio *= L.decay) mu[i] = mu[i + 1] * ratio;
  g.inv_sum = 1.0 / (((mu[0] + mu[1]) + (mu[2] + mu[3])) + ((mu[4] + mu[5]) + mu[6]));
  return g;
}
inline Grades grades(const Law& L, double x) noexcept {
  const double position = x / spacing + 3.0;
  int c = 0;
  if (position >= 5.5)
    c = sets - 1;
  else if (position >= 0.5)
    c = static_cast<int>(position + 0.5);
  const double u = (x - spacing * (static_cast<double>(c) - 3.0)) * L.inv_width;
  const double up = fm::exp(2.0 * u * L.step_d - L.step_d * L.step_d);
  switch (c) {
    case 0:
      return anchored<0>(L, up);
    case 1:
      return anchored<1>(L, up);
    case 2:
      return anchored<2>(L, up);
    case 3:
      return anchored<3>(L, up);
    case 4:
      return anchored<4>(L, up);
    case 5:
      return anchored<5>(L, up);
    default:
      return anchored<6>(L, up);
  }
}

/// sum_i sum_j a_i theta_ij b_j as sum_j b_j (sum_i a_i theta_ij), both sums as pairwise trees.
inline double weighted_sum(const double* th, const double* a, const double* b) noexcept {
  double col[sets];
  for (int j = 0; j < sets; ++j) {
    const double* t = th + j;
    col[j] =
        ((a[0] * t[0] + a[1] * t[7]) + (a[2] * t[14] + a[3] * t[21])) + ((a[4] * t[28] + a[5] * t[35]) + a[6] * t[42]);
  }
  return ((col[0] * b[0] + col[1] * b[1]) + (col[2] * b[2] + col[3] * b[3])) +
         ((col[4] * b[4] + col[5] * b[5]) + col[6] * b[6]);
}

/// sum of a_i b_i over n elements with four interleaved partial sums (core/rk4.hpp's dot).
inline double dot49(const double* a, const double* b) noexcept {
  double p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
  int i = 0;
  for (; i + 4 <= rules; i += 4) {
    p0 += a[i] * b[i];
    p1 += a[i + 1] * b[i + 1];
    p2 += a[i + 2] * b[i + 2];
    p3 += a[i + 3] * b[i + 3];
  }
  p0 += a[i] * b[i];  // 49 = 12 * 4 + 1
  return (p0 + p1) + (p2 + p3);
}

/// The closed loop's right-hand side at stage time t with eta, into d; returns the rudder.
template <bool Fdo>
inline double derivative(const Law& L, double t, const X& x, double eta, X& d) noexcept {
  const double psi = x.v[2], r = x.v[3], y = x.v[1];
  const fm::SinCos hs = fm::sincos(psi);
  const double atan_ky = fm::atan(k * y);  // shared by the controller and the metrics (k = k_m)
  const double s1 = x.c[0], s2 = x.c[1];
  // TLC (M5-M14), on the line: y_e = y, psi_e = psi, kappa = 0.
  const double output_we = psi + atan_ky;
  const double nominal_heading = s1 - atan_ky;
  const double ky = k * y;
  const double inv = 1.0 / (1.0 + ky * ky);
  const fm::SinCos ns = fm::sincos(nominal_heading);
  const double kU_inv = k * U * inv;
  const double nominal_h = kU_inv * ns.sin;
  const double dh_dwe = kU_inv * ns.cos;
  const double dh_dy = -k * kU_inv * inv * (ns.cos + 2.0 * ky * ns.sin);
  const double sold_acceleration = (0.0 - s1 - 2.0 * Ts * s2) * L.invTs2;
  const double cross_track_rate = U * hs.sin;
  const double measured_drift = kU_inv * hs.sin;
  const double nominal_rate = s2 - nominal_h;
  const double nominal_rate_dot = sold_acceleration - dh_dwe * s2 - dh_dy * cross_track_rate;
  const double yaw_drift_nominal = -(nominal_rate + alpha * nominal_rate * nominal_rate * nominal_rate) * L.invT;
  const double nominal_control = (nominal_rate_dot - yaw_drift_nominal) * L.inv_b;
  const double a11 = dh_dwe;
  const double a2 = -(1.0 + 3.0 * alpha * nominal_rate * nominal_rate) * L.invT;
  const double a21 = -a11 * a2;
  const double a22 = a11 + a2;
  const double error_we = output_we - s1;
  const double error_rate = r - nominal_rate;
  const double z2 = a11 * error_we + error_rate;
  const double stabilising_control = (-(L.tau1 + a21) * error_we - (L.tau2 + a22) * z2) * L.inv_b;
  double rudder;
  d.c[0] = s2;
  d.c[1] = sold_acceleration;
  if constexpr (!Fdo) {
    rudder = nominal_control + stabilising_control;  // paper eq. 34
  } else {
    // FDO (M17-M19, paper eq. 40, 48, 53-54).
    const Grades ga = grades(L, output_we);
    const Grades gb = grades(L, r);
    double a[sets], bb[sets];
    for (int i = 0; i < sets; ++i) a[i] = ga.mu[i] * ga.inv_sum;
    for (int j = 0; j < sets; ++j) bb[j] = gb.mu[j] * gb.inv_sum;
    const double* theta = x.c + 4;
    const double estimate = weighted_sum(theta, ga.mu, gb.mu) * (ga.inv_sum * gb.inv_sum);
    const double lyapunov_error = L.p21 * error_we + L.p22 * error_rate;
    const double robust = lyapunov_error * L.inv_beta;
    rudder = nominal_control + stabilising_control - (estimate + robust) * L.inv_b;
    const double chi2 = r - x.c[3];
    d.c[2] = epsilon * (output_we - x.c[2]) + r + measured_drift;
    d.c[3] = epsilon * chi2 + (-(r + alpha * r * r * r) * L.invT) + L.b * rudder + estimate;
    const double gain = beta * (chi2 + lyapunov_error);
    double* dtheta = d.c + 4;
    for (int i = 0; i < sets; ++i) {
      const double row = gain * a[i];
      for (int j = 0; j < sets; ++j) dtheta[i * sets + j] = row * bb[j];
    }
    // Projection (M18): the radial rate theta^T theta' = gain eta_hat; the norm only if outward.
    const double outward = gain * estimate;
    if (outward > 0.0) {
      const double norm2 = dot49(theta, theta);
      if (norm2 >= L.M2 * (1.0 - 1e-12)) {
        const double c = outward / norm2;
        for (int i = 0; i < rules; ++i) dtheta[i] -= c * theta[i];
      }
    }
  }
  // The vessel (M1-M4) and the metric integrals (M22-M23); no rudder limits.
  d.v[0] = U * hs.cos;
  d.v[1] = U * hs.sin;
  d.v[2] = r;
  d.v[3] = -(r + alpha * r * r * r) * L.invT + L.b * rudder + eta;
  const double abs_y = std::abs(y);
  d.m[0] = t * std::abs(psi + atan_ky);
  d.m[1] = abs_y;
  d.m[2] = t * abs_y;
  return rudder;
}

template <int N>
inline void axpy(double* out, const double* x, double a, const double* d) noexcept {
  for (int i = 0; i < N; ++i) out[i] = x[i] + a * d[i];
}

template <bool Fdo>
inline void stage_argument(X& out, const X& x, double a, const X& d) noexcept {
  axpy<4>(out.v, x.v, a, d.v);
  axpy<Fdo ? 4 + rules : 2>(out.c, x.c, a, d.c);
  axpy<3>(out.m, x.m, a, d.m);
}

template <int N>
inline void combine(double* x, double sixth, const double* k1, const double* k2, const double* k3,
                    const double* k4) noexcept {
  for (int i = 0; i < N; ++i) x[i] = x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

struct Result {
  long long steps;
  double itae_we, iae_y, itae_y;
  double x, y, psi, r;  // the final vessel state (x is read by nothing else: printed, it stays computed)
};

template <bool Fdo>
Result run(double h, double duration) {
  const Law L = make_law(h);
  const long long n_steps = std::llround(duration / h);
  X x{};
  x.v[1] = y0;
  x.c[0] = 0.0 + fm::atan(k * y0);     // SOLD from the output, s2 = 0 (reproduction.md gap 1)
  if constexpr (Fdo) x.c[2] = x.c[0];  // xi = X(0), theta = 0
  X k1, k2, k3, k4, xs;
  for (long long n = 0; n < n_steps; ++n) {
    const double t = static_cast<double>(n) * h;
    // eta at t, t + h/2 and t + h: one sin/cos per sine, the later phases by rotation.
    const fm::SinCos e1 = fm::sincos(w1 * t + 0.0);
    const fm::SinCos e2 = fm::sincos(w2 * t + 0.0);
    const double eta0 = 0.0 + A1 * e1.sin + A2 * e2.sin;
    const double eta_half = 0.0 + A1 * (e1.sin * L.ch1 + e1.cos * L.sh1) + A2 * (e2.sin * L.ch2 + e2.cos * L.sh2);
    const double eta_full = 0.0 + A1 * (e1.sin * L.cf1 + e1.cos * L.sf1) + A2 * (e2.sin * L.cf2 + e2.cos * L.sf2);
    const double t_half = t + 0.5 * h, t_full = static_cast<double>(n + 1) * h;
    derivative<Fdo>(L, t, x, eta0, k1);
    stage_argument<Fdo>(xs, x, 0.5 * h, k1);
    derivative<Fdo>(L, t_half, xs, eta_half, k2);
    stage_argument<Fdo>(xs, x, 0.5 * h, k2);
    derivative<Fdo>(L, t_half, xs, eta_half, k3);
    stage_argument<Fdo>(xs, x, h, k3);
    derivative<Fdo>(L, t_full, xs, eta_full, k4);
    const double sixth = h / 6.0;
    combine<4>(x.v, sixth, k1.v, k2.v, k3.v, k4.v);
    combine<Fdo ? 4 + rules : 2>(x.c, sixth, k1.c, k2.c, k3.c, k4.c);
    combine<3>(x.m, sixth, k1.m, k2.m, k3.m, k4.m);
    if constexpr (Fdo) {
      // theta back onto its ball after a step that overshot it (M18).
      double* theta = x.c + 4;
      const double norm2 = dot49(theta, theta);
      if (norm2 > L.M2) {
        const double scale = M_theta / std::sqrt(norm2);
        for (int i = 0; i < rules; ++i) theta[i] *= scale;
      }
    }
  }
  return {n_steps, x.m[0], x.m[1], x.m[2], x.v[0], x.v[1], x.v[2], x.v[3]};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s tlc|fdo-tlc STEP_S DURATION_S\n", argv[0]);
    return 64;
  }
  const bool fdo = std::strcmp(argv[1], "fdo-tlc") == 0;
  if (!fdo && std::strcmp(argv[1], "tlc") != 0) {
    std::fprintf(stderr, "%s: controller must be tlc or fdo-tlc, not %s\n", argv[0], argv[1]);
    return 64;
  }
  const double h = std::strtod(argv[2], nullptr);
  const double duration = std::strtod(argv[3], nullptr);
  if (!(h > 0.0 && duration >= 0.0 && duration / h < 1e12)) {
    std::fprintf(stderr, "%s: need STEP_S > 0 and DURATION_S >= 0\n", argv[0]);
    return 64;
  }
  const Result r = fdo ? run<kFdo>(h, duration) : run<kTlc>(h, duration);
  std::printf(
      "math %s\ncontroller %s\nsteps %lld\nitae_we %.17g\niae_y %.17g\nitae_y %.17g\nfinal_state %.17g %.17g %.17g "
      "%.17g\n",
      fm::name, argv[1], r.steps, r.itae_we, r.iae_y, r.itae_y, r.x, r.y, r.psi, r.r);
  return 0;
}
