// Validation, construction and step bound of NDO-TLC: the TLC law with the nonlinear
// disturbance observer.
#include "control_parts.hpp"
#include "trackline/control/ndo_tlc.hpp"

namespace trackline {

using control_parts::field;

void NdoTlcParams::validate(const char* where) const {
  validate_params(tlc, where);
  validate_params(ndo, field(where, "ndo").c_str());
}

NdoTlc::NdoTlc(const Validated<NdoTlcParams>& params)
    : NdoTlcKernel(TlcLaw(part_of(params, params->tlc)), params->ndo.gain) {}

StepBound NdoTlc::step_bound(const NdoTlcParams& params) noexcept {
  StepBound bound = Tlc::step_bound(params.tlc);
  bound.tighten(real_pole_bound(params.ndo.gain, "the NDO pole c (controller.ndo.gain)"));
  return bound;
}

}  // namespace trackline
