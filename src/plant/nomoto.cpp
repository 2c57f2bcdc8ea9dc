#include "trackline/plant/nomoto.hpp"

#include <cmath>

namespace trackline {

Nomoto::Nomoto(const Validated<NomotoParams>& params) noexcept : params_(*params) {
  speed_ = params->speed;
  alpha_ = params->alpha;
  inverse_T_ = 1.0 / params->T;
  rudder_effectiveness_ = params->rudder_effectiveness();
}

StepBound Nomoto::step_bound(const NomotoParams& params) noexcept {
  return real_pole_bound(1.0 / std::abs(params.T), "the vessel's open-loop yaw pole 1/T (vessel.T)");
}

}  // namespace trackline
