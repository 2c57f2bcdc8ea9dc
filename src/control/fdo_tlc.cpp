// Validation, construction and step bound of FDO-TLC: the TLC law with the fuzzy
// disturbance observer and its Lyapunov matrix P (M19).
#include <cmath>
#include <string>

#include "control_parts.hpp"
#include "trackline/control/fdo_tlc.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/finite.hpp"

namespace trackline {

using control_parts::field;
using control_parts::lyapunov_2x2;

void FdoParams::validate(const char* where) const {
  // epsilon, beta (>= min_fdo_beta: below it a high-gain loop that no step resolves),
  // theta_bound, lyapunov_weight; FuzzyParams below.
  check_fields(*this, where);
  // The projection compares ||theta||^2 with M_theta^2 (M18).
  const double bound_squared = theta_bound * theta_bound;
  if (!(std::isfinite(bound_squared) && bound_squared > 0.0))
    throw_parameter_error(field(where, "theta_bound"), theta_bound,
                          control_parts::finite_square_rule("M_theta^2", "M_theta"));
  fuzzy.validate(where);
}

namespace {

/// A_cl of the TLC stabiliser in canonical coordinates (M13) and Q = q I (M19).
Matrix2 lyapunov_of(const TlcParams& tlc, const FdoParams& fdo) noexcept {
  const double tau1 = tlc.omega_n * tlc.omega_n;
  const double tau2 = 2.0 * tlc.zeta * tlc.omega_n;
  const double q = fdo.lyapunov_weight;
  return lyapunov_2x2({{{0.0, 1.0}, {-tau1, -tau2}}}, {{{q, 0.0}, {0.0, q}}});
}

/// P of M19 is finite.
void require_finite_lyapunov(const TlcParams& tlc, const FdoParams& fdo, const char* where) {
  const Matrix2 P = lyapunov_of(tlc, fdo);
  if (!all_finite(P[0][0], P[0][1], P[1][1]))
    throw_parameter_error(field(where, "fdo.lyapunov_weight"), fdo.lyapunov_weight,
                          "gives a non-finite Lyapunov matrix P (M19) with controller.omega_n = " +
                              format_number(tlc.omega_n) + ", controller.zeta = " + format_number(tlc.zeta));
}
}  // namespace


Matrix2 FdoTlcParams::lyapunov_matrix() const { return lyapunov_of(tlc, fdo); }

void FdoTlcParams::validate(const char* where) const {
  tlc.validate(where);
  fdo.validate(field(where, "fdo").c_str());
  validate_across_sections(where);
}

void FdoTlcParams::validate_across_sections(const char* where) const { require_finite_lyapunov(tlc, fdo, where); }

FdoTlc::FdoTlc(const Validated<FdoTlcParams>& params)
    : FdoTlcKernel(TlcLaw(part_of(params, params->tlc)),
                   FuzzyBasis(part_of(params, params->fdo.fuzzy))),  // FdoParams::validate checks the basis
      lyapunov_(params->lyapunov_matrix()) {
  epsilon_ = params->fdo.epsilon;
  beta_ = params->fdo.beta;
  inv_beta_ = 1.0 / params->fdo.beta;
  theta_bound_ = params->fdo.theta_bound;
  theta_bound_squared_ = params->fdo.theta_bound * params->fdo.theta_bound;
  p21_ = lyapunov_[1][0];
  p22_ = lyapunov_[1][1];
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

}  // namespace trackline
