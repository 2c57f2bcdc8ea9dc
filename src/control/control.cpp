// Construction and validation of the controllers: the cold path, run once per setup.
#include <cmath>
#include <string>

#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"

namespace trackline {

namespace {
std::string field(const char* where, const char* name) { return std::string(where) + '.' + name; }
}  // namespace

void SoldParams::validate(const char* where) const {
  require_positive(time_constant, where);
  // The SOLD divides by T_s^2 (M9): it must neither overflow nor vanish.
  const double inverse_squared = 1.0 / (time_constant * time_constant);
  if (!(std::isfinite(inverse_squared) && inverse_squared > 0.0))
    throw_parameter_error(where, time_constant, "must have a finite, nonzero 1/T_s^2 (about 1.5e-154 < T_s < 1.3e154)");
}

Sold::Sold(const SoldParams& params)
    : time_constant_(params.time_constant),
      inv_time_constant_squared_(1.0 / (params.time_constant * params.time_constant)) {
  params.validate();
}

void TlcParams::validate(const char* where) const {
  model.validate(field(where, "model").c_str());
  require_positive(guidance_gain, field(where, "k"));
  require_positive(damping, field(where, "zeta"));
  require_positive(natural_frequency, field(where, "omega_n"));
  // A_cl must be Hurwitz in floating point too (M13): tau1 = omega_n^2 and tau2 = 2 zeta
  // omega_n finite and > 0, or the stabiliser's gains and FDO-TLC's P are not finite.
  const double tau1 = natural_frequency * natural_frequency;
  if (!(std::isfinite(tau1) && tau1 > 0.0))
    throw_parameter_error(field(where, "omega_n"), natural_frequency,
                          "must have a finite, nonzero tau1 = omega_n^2 (about 1.5e-154 < omega_n < 1.3e154)");
  const double tau2 = 2.0 * damping * natural_frequency;
  if (!(std::isfinite(tau2) && tau2 > 0.0))
    throw_parameter_error(field(where, "zeta"), damping,
                          "must have a finite, nonzero tau2 = 2 zeta omega_n (with controller.omega_n = " +
                              format_number(natural_frequency) + ")");
  sold.validate(field(where, "sold_time_constant").c_str());
  require_finite(command_we, field(where, "command_we"));
  if (sold_start != SoldStart::output && sold_start != SoldStart::command)
    throw_parameter_error(field(where, "sold_start"), static_cast<double>(sold_start), "must be output or command");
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

void NdoParams::validate(const char* where) const { require_positive(gain, field(where, "gain")); }

void NdoTlcParams::validate(const char* where) const {
  tlc.validate(where);
  ndo.validate(field(where, "ndo").c_str());
}

NdoTlc::NdoTlc(const NdoTlcParams& params) : law_((params.validate(), params.tlc)), gain_(params.ndo.gain) {}

void FuzzyParams::validate(const char* where) const {
  require_positive(membership_width, field(where, "membership_width"));
  require_positive(membership_spacing, field(where, "membership_spacing"));
  if (!std::isfinite(1.0 / membership_width))
    throw_parameter_error(field(where, "membership_width"), membership_width, "must be large enough that 1/width is finite");
  // The basis' recurrence divides neighbouring grades (M17); beyond d = spacing/width = 16,
  // exp(-2 d^2) approaches underflow and 0/0 turns the basis NaN between centres.
  if (!(membership_spacing <= max_spacing_ratio * membership_width))
    throw_parameter_error(field(where, "membership_spacing"), membership_spacing,
                          "must be <= 16 membership_width = " + format_number(max_spacing_ratio * membership_width) +
                              " (wider gaps make the normalised basis NaN between the centres)");
}

FuzzyBasis::FuzzyBasis(const FuzzyParams& params)
    : inv_width_((params.validate(), 1.0 / params.membership_width)),
      spacing_(params.membership_spacing),
      step_(params.membership_spacing / params.membership_width),
      decay_(std::exp(-2.0 * step_ * step_)) {}

void FdoParams::validate(const char* where) const {
  require_positive(epsilon, field(where, "epsilon"));
  require_positive(beta, field(where, "beta"));
  if (!std::isfinite(1.0 / beta))
    throw_parameter_error(field(where, "beta"), beta, "must be large enough that 1/beta is finite");
  require_positive(theta_bound, field(where, "theta_bound"));
  // The projection compares ||theta||^2 with M_theta^2 (M18).
  const double bound_squared = theta_bound * theta_bound;
  if (!(std::isfinite(bound_squared) && bound_squared > 0.0))
    throw_parameter_error(field(where, "theta_bound"), theta_bound,
                          "must have a finite, nonzero M_theta^2 (about 1.5e-154 < M_theta < 1.3e154)");
  require_positive(lyapunov_weight, field(where, "lyapunov_weight"));
  fuzzy.validate(where);
}

namespace {
/// P of M19 is finite (the closed form of model.md section 4, scaled by q).
void require_finite_lyapunov(const TlcParams& tlc, const FdoParams& fdo, const char* where) {
  const double tau1 = tlc.natural_frequency * tlc.natural_frequency;
  const double tau2 = 2.0 * tlc.damping * tlc.natural_frequency;
  const double q = fdo.lyapunov_weight;
  const double p11 = q * (tau2 / (2.0 * tau1) + (1.0 + tau1) / (2.0 * tau2));
  const double p12 = q / (2.0 * tau1);
  const double p22 = q * (1.0 + tau1) / (2.0 * tau1 * tau2);
  if (!(std::isfinite(p11) && std::isfinite(p12) && std::isfinite(p22)))
    throw_parameter_error(field(where, "fdo.lyapunov_weight"), q,
                          "gives a non-finite Lyapunov matrix P (M19) with controller.omega_n = " +
                              format_number(tlc.natural_frequency) + ", controller.zeta = " + format_number(tlc.damping));
}
}  // namespace

void FdoTlcParams::validate(const char* where) const {
  tlc.validate(where);
  fdo.validate(field(where, "fdo").c_str());
  require_finite_lyapunov(tlc, fdo, where);
}

FdoTlc::FdoTlc(const FdoTlcParams& params)
    : law_((params.validate(), params.tlc)),
      basis_(params.fdo.fuzzy),
      lyapunov_(solve_lyapunov({{{0.0, 1.0}, {-law_.tau1(), -law_.tau2()}}},
                               {{{params.fdo.lyapunov_weight, 0.0}, {0.0, params.fdo.lyapunov_weight}}})),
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

std::string_view display_name(ControllerType type) noexcept {
  switch (type) {
    case ControllerType::tlc: return "TLC";
    case ControllerType::ndo_tlc: return "NDO-TLC";
    case ControllerType::fdo_tlc: return "FDO-TLC";
  }
  return "unknown";
}

std::optional<ControllerType> parse_controller_type(std::string_view name) noexcept {
  for (ControllerType t : {ControllerType::tlc, ControllerType::ndo_tlc, ControllerType::fdo_tlc})
    if (to_string(t) == name) return t;
  return std::nullopt;
}

void ControllerParams::validate(const char* where) const {
  if (type != ControllerType::tlc && type != ControllerType::ndo_tlc && type != ControllerType::fdo_tlc)
    throw_parameter_error(field(where, "type"), static_cast<double>(type), "must be tlc, ndo-tlc or fdo-tlc");
  // All of them, not only those `type` uses: a scenario stays valid when only the type changes.
  tlc.validate(where);
  ndo.validate(field(where, "ndo").c_str());
  fdo.validate(field(where, "fdo").c_str());
  require_finite_lyapunov(tlc, fdo, where);
}

Controller make_controller(const ControllerParams& params) {
  switch (params.type) {
    case ControllerType::tlc: return make_controller_of<Tlc>(params);
    case ControllerType::ndo_tlc: return make_controller_of<NdoTlc>(params);
    case ControllerType::fdo_tlc: return make_controller_of<FdoTlc>(params);
  }
  return make_controller_of<Tlc>(params);
}

}  // namespace trackline
