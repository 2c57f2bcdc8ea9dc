// Validation, construction and step bound of the TLC law (M13), which NDO-TLC and FDO-TLC
// build on.
#include <cmath>
#include <string>

#include "control_parts.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/error.hpp"

namespace trackline {

using control_parts::field;

void TlcParams::validate(const char* where) const {
  model.validate(field(where, "model").c_str());
  check_fields(*this, where);  // k, zeta, omega_n, sold_time_constant, sold_start, command_we
  // A_cl must be Hurwitz in floating point too (M13): tau1 = omega_n^2 and tau2 = 2 zeta
  // omega_n finite and > 0, or the stabiliser's gains and FDO-TLC's P are not finite.
  const double tau1 = omega_n * omega_n;
  if (!(std::isfinite(tau1) && tau1 > 0.0))
    throw_parameter_error(field(where, "omega_n"), omega_n,
                          control_parts::finite_square_rule("tau1 = omega_n^2", "omega_n"));
  const double tau2 = 2.0 * zeta * omega_n;
  if (!(std::isfinite(tau2) && tau2 > 0.0))
    throw_parameter_error(field(where, "zeta"), zeta,
                          "must have a finite, nonzero tau2 = 2 zeta omega_n (with controller.omega_n = " +
                              format_number(omega_n) + ")");
  sold.validate(field(where, "sold_time_constant").c_str());  // 1/T_s^2 (M9)
}

TlcLaw::TlcLaw(const Validated<TlcParams>& checked) : params_(checked.get()) {
  redefinition_ = OutputRedefinition{params_.k, params_.model.speed};
  sold_ = Sold(part_of(checked, params_.sold));  // TlcParams::validate checks the SOLD's T_s
  command_we_ = params_.command_we;
  alpha_ = params_.model.alpha;
  measured_speed_ = params_.speed_source == SpeedSource::measured ? 1.0 : 0.0;
  b_ = params_.model.rudder_effectiveness();
  inv_b_ = 1.0 / params_.model.rudder_effectiveness();
  inv_T_ = 1.0 / params_.model.T;
  tau1_ = params_.omega_n * params_.omega_n;
  tau2_ = 2.0 * params_.zeta * params_.omega_n;
}

StepBound Tlc::step_bound(const TlcParams& tlc) noexcept {
  StepBound bound = second_order_bound(tlc.omega_n, tlc.zeta,
                                       "the TLC stabiliser's PD-eigenvalues (controller.omega_n and controller.zeta)");
  bound.tighten(real_pole_bound(1.0 / tlc.sold.time_constant, "the SOLD's double pole 1/T_s (controller.sold_time_constant)"));
  bound.tighten(real_pole_bound(tlc.k * tlc.model.speed, "the path mode k U_n (controller.k and controller.model.speed)"));
  return bound;
}

}  // namespace trackline
