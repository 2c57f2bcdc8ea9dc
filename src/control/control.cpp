// Construction and validation of the controllers: the cold path, run once per setup.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/finite.hpp"

namespace trackline {

namespace {
std::string field(const char* where, const char* name) { return std::string(where) + '.' + name; }

/// The one derived rule of a value `symbol` whose square the law forms (`square`, e.g.
/// "tau1 = omega_n^2"): the square must be a finite, nonzero double, which holds for about
/// sqrt(DBL_MIN) < |value| < sqrt(DBL_MAX). Not a table range: the limits are the double's,
/// not the model's, and the exact edge is where the square rounds to 0 or inf.
std::string finite_square_rule(const char* square, const char* symbol) {
  char limits[64];
  std::snprintf(limits, sizeof limits, "%.2g < %s < %.2g", std::sqrt(std::numeric_limits<double>::min()), symbol,
                std::sqrt(std::numeric_limits<double>::max()));
  return std::string("must have a finite, nonzero ") + square + " (about " + limits + ")";
}
}  // namespace

void SoldParams::validate(const char* where) const {
  check_number(time_constant_info, time_constant, where);
  // The SOLD divides by T_s^2 (M9): it must neither overflow nor vanish.
  const double inverse_squared = 1.0 / (time_constant * time_constant);
  if (!(std::isfinite(inverse_squared) && inverse_squared > 0.0))
    throw_parameter_error(where, time_constant, finite_square_rule("1/T_s^2", "T_s"));
}

Sold::Sold(const SoldParams& params)
    : time_constant_(params.time_constant),
      inv_time_constant_squared_(1.0 / (params.time_constant * params.time_constant)) {
  params.validate();
}

void TlcParams::validate(const char* where) const {
  model.validate(field(where, "model").c_str());
  check_fields(*this, where);  // k, zeta, omega_n, sold_time_constant, sold_start, command_we
  // A_cl must be Hurwitz in floating point too (M13): tau1 = omega_n^2 and tau2 = 2 zeta
  // omega_n finite and > 0, or the stabiliser's gains and FDO-TLC's P are not finite.
  const double tau1 = natural_frequency * natural_frequency;
  if (!(std::isfinite(tau1) && tau1 > 0.0))
    throw_parameter_error(field(where, "omega_n"), natural_frequency,
                          finite_square_rule("tau1 = omega_n^2", "omega_n"));
  const double tau2 = 2.0 * damping * natural_frequency;
  if (!(std::isfinite(tau2) && tau2 > 0.0))
    throw_parameter_error(field(where, "zeta"), damping,
                          "must have a finite, nonzero tau2 = 2 zeta omega_n (with controller.omega_n = " +
                              format_number(natural_frequency) + ")");
  sold.validate(field(where, "sold_time_constant").c_str());  // 1/T_s^2 (M9)
}

TlcLaw::TlcLaw(const TlcParams& params)
    : params_((params.validate(), params)),
      redefinition_{params.guidance_gain, params.model.speed},
      sold_(params.sold),
      b_(params.model.rudder_effectiveness()),
      inv_b_(1.0 / params.model.rudder_effectiveness()),
      inv_T_(1.0 / params.model.T),
      tau1_(params.natural_frequency * params.natural_frequency),
      tau2_(2.0 * params.damping * params.natural_frequency) {}

void NdoParams::validate(const char* where) const { check_fields(*this, where); }

void NdoTlcParams::validate(const char* where) const {
  tlc.validate(where);
  ndo.validate(field(where, "ndo").c_str());
}

NdoTlc::NdoTlc(const NdoTlcParams& params) : law_((params.validate(), params.tlc)), gain_(params.ndo.gain) {}

void FuzzyParams::validate(const char* where) const {
  check_fields(*this, where);
  if (!std::isfinite(1.0 / membership_width))
    throw_parameter_error(field(where, "membership_width"), membership_width, "must be large enough that 1/width is finite");
  // The basis' recurrence divides neighbouring grades (M17); beyond d = spacing/width = 16,
  // exp(-2 d^2) approaches underflow and 0/0 turns the basis NaN between centres.
  if (!(membership_spacing <= max_spacing_ratio * membership_width))
    throw_parameter_error(field(where, "membership_spacing"), membership_spacing,
                          "must be <= " + format_number(max_spacing_ratio) +
                              " membership_width = " + format_number(max_spacing_ratio * membership_width) +
                              " (wider gaps make the normalised basis NaN between the centres)");
}

FuzzyBasis::FuzzyBasis(const FuzzyParams& params)
    : inv_width_((params.validate(), 1.0 / params.membership_width)),
      spacing_(params.membership_spacing),
      step_(params.membership_spacing / params.membership_width),
      decay_(std::exp(-2.0 * step_ * step_)) {}

void FdoParams::validate(const char* where) const {
  // epsilon, beta (>= min_fdo_beta: below it a high-gain loop that no step resolves),
  // theta_bound, lyapunov_weight; FuzzyParams below.
  check_fields(*this, where);
  // The projection compares ||theta||^2 with M_theta^2 (M18).
  const double bound_squared = theta_bound * theta_bound;
  if (!(std::isfinite(bound_squared) && bound_squared > 0.0))
    throw_parameter_error(field(where, "theta_bound"), theta_bound,
                          finite_square_rule("M_theta^2", "M_theta"));
  fuzzy.validate(where);
}

namespace {
/// P of P A + A^T P = -Q for a 2x2 A with det(M) != 0 (M19): the three distinct entries by
/// Cramer's rule; NaN or inf entries when the system is singular or overflows.
Matrix2 lyapunov_2x2(const Matrix2& A, const Matrix2& Q) noexcept;

/// A_cl of the TLC stabiliser in canonical coordinates (M13) and Q = q I (M19).
Matrix2 lyapunov_of(const TlcParams& tlc, const FdoParams& fdo) noexcept {
  const double tau1 = tlc.natural_frequency * tlc.natural_frequency;
  const double tau2 = 2.0 * tlc.damping * tlc.natural_frequency;
  const double q = fdo.lyapunov_weight;
  return lyapunov_2x2({{{0.0, 1.0}, {-tau1, -tau2}}}, {{{q, 0.0}, {0.0, q}}});
}

/// P of M19 is finite.
void require_finite_lyapunov(const TlcParams& tlc, const FdoParams& fdo, const char* where) {
  const Matrix2 P = lyapunov_of(tlc, fdo);
  if (!all_finite(P[0][0], P[0][1], P[1][1]))
    throw_parameter_error(field(where, "fdo.lyapunov_weight"), fdo.lyapunov_weight,
                          "gives a non-finite Lyapunov matrix P (M19) with controller.omega_n = " +
                              format_number(tlc.natural_frequency) + ", controller.zeta = " + format_number(tlc.damping));
}
}  // namespace

Matrix2 FdoTlcParams::lyapunov_matrix() const { return lyapunov_of(tlc, fdo); }

void FdoTlcParams::validate(const char* where) const {
  tlc.validate(where);
  fdo.validate(field(where, "fdo").c_str());
  require_finite_lyapunov(tlc, fdo, where);
}

FdoTlc::FdoTlc(const FdoTlcParams& params)
    : law_((params.validate(), params.tlc)),
      basis_(params.fdo.fuzzy),
      lyapunov_(params.lyapunov_matrix()),
      epsilon_(params.fdo.epsilon),
      beta_(params.fdo.beta),
      inv_beta_(1.0 / params.fdo.beta),
      theta_bound_(params.fdo.theta_bound),
      theta_bound_squared_(params.fdo.theta_bound * params.fdo.theta_bound),
      p21_(lyapunov_[1][0]),
      p22_(lyapunov_[1][1]) {}

Matrix2 solve_lyapunov(const Matrix2& A, const Matrix2& Q) {
  // Hurwitz test for 2x2: trace < 0 and det > 0.
  const double trace = A[0][0] + A[1][1];
  const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  if (!(trace < 0.0 && det > 0.0)) throw_parameter_error("solve_lyapunov: trace(A)", trace, "with det(A) > 0 required (A must be Hurwitz)");
  return lyapunov_2x2(A, Q);
}

namespace {
Matrix2 lyapunov_2x2(const Matrix2& A, const Matrix2& Q) noexcept {
  // Unknowns p = (p11, p12, p22); the three distinct entries of P A + A^T P = -Q:
  //   (1,1): 2 a11 p11 + 2 a21 p12                 = -q11
  //   (1,2): a12 p11 + (a11 + a22) p12 + a21 p22   = -q12
  //   (2,2): 2 a12 p12 + 2 a22 p22                 = -q22
  const double a11 = A[0][0], a12 = A[0][1], a21 = A[1][0], a22 = A[1][1];
  const double M[3][3] = {{2 * a11, 2 * a21, 0.0}, {a12, a11 + a22, a21}, {0.0, 2 * a12, 2 * a22}};
  const double rhs[3] = {-Q[0][0], -Q[0][1], -Q[1][1]};
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(M);
  double p[3];
  for (int k = 0; k < 3; ++k) {  // Cramer's rule: well conditioned for the 3x3 of a Hurwitz 2x2
    double Mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Mk[i][j] = (j == k) ? rhs[i] : M[i][j];
    p[k] = det3(Mk) / d;
  }
  return {{{p[0], p[1]}, {p[1], p[2]}}};
}
}  // namespace

StepBound Tlc::step_bound(const TlcParams& tlc) noexcept {
  StepBound bound = second_order_bound(tlc.natural_frequency, tlc.damping,
                                       "the TLC stabiliser's PD-eigenvalues (controller.omega_n and controller.zeta)");
  bound.tighten(real_pole_bound(1.0 / tlc.sold.time_constant, "the SOLD's double pole 1/T_s (controller.sold_time_constant)"));
  bound.tighten(real_pole_bound(tlc.guidance_gain * tlc.model.speed, "the path mode k U_n (controller.k and controller.model.speed)"));
  return bound;
}

StepBound NdoTlc::step_bound(const NdoTlcParams& params) noexcept {
  StepBound bound = Tlc::step_bound(params.tlc);
  bound.tighten(real_pole_bound(params.ndo.gain, "the NDO pole c (controller.ndo.gain)"));
  return bound;
}

StepBound FdoTlc::step_bound(const FdoTlcParams& params) noexcept {
  const FdoParams& fdo = params.fdo;
  StepBound bound = Tlc::step_bound(params.tlc);
  bound.tighten(real_pole_bound(fdo.epsilon, "the FDO observer pole epsilon (controller.fdo.epsilon)"));
  // The adaptive loop: eta_hat' = beta |vartheta|^2 (chi2 + Xi) against chi2' = -eps chi2 -
  // eta_hat and e2' = -eta_hat, with Xi ~ P22 e2, gives s^2 + eps s + beta |vartheta|^2
  // (1 + P22); |vartheta|^2 <= 1 (model.md section 5.1).
  const double p22 = lyapunov_of(params.tlc, fdo)[1][1];  // M19
  const double omega = std::sqrt(fdo.beta * (1.0 + p22));
  bound.tighten(second_order_bound(omega, fdo.epsilon / (2.0 * omega),
                                   "the FDO adaptive loop sqrt(beta (1 + P22)) at |vartheta| = 1 "
                                   "(controller.fdo.beta and controller.fdo.epsilon; P22 of M19 from controller.omega_n, "
                                   "controller.zeta and controller.fdo.lyapunov_weight)"));
  return bound;
}

void ConnectionParams::validate(const char* where) const {
  check_fields(*this, where);  // output, sample_time >= 0, delay a whole number in [0, max_delay]
  if (delay > 0.0 && !sampled())
    throw_parameter_error(field(where, "delay"), delay,
                          "needs controller.sample_time > 0: a continuous controller has no samples to delay");
}

void ControllerParams::validate(const char* where) const {
  check_fields(*this, where);  // type: one of the registry's (the sections below validate themselves)
  connection.validate(where);
  // Every section, not only those `type` uses: a scenario stays valid when only the type changes.
  tlc.validate(where);
  ndo.validate(field(where, "ndo").c_str());
  fdo.validate(field(where, "fdo").c_str());
  los.validate(field(where, "los").c_str());
  reference.validate(field(where, "reference").c_str());
  pid.validate(field(where, "pid").c_str());
  for_each_controller([&]<class C>(std::type_identity<C>) { params_for<C>(*this).validate(where); });
}

Controller make_controller(const ControllerParams& params) {
  params.validate();
  return visit_controller_type(params.type, [&]<class C>(std::type_identity<C>) -> Controller {
    return make_controller_of<C>(params);
  });
}

StepBound controller_step_bound(const ControllerParams& params) noexcept {
  return visit_controller_type(params.type, [&]<class C>(std::type_identity<C>) {
    return C::step_bound(params_for<C>(params));
  });
}

}  // namespace trackline
