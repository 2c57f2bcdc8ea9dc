#include "trackline/plant/nomoto.hpp"

#include <cmath>

namespace trackline {

namespace {
/// The yaw rate [rad/s] at which the cubic term's local pole enters the step bound: 1 rad/s
/// (57 deg/s) is above what any vessel turns at, so the bound holds for every real run.
constexpr double nomoto_reference_yaw_rate = 1.0;
}  // namespace

Nomoto::Nomoto(const NomotoParams& params)
    : params_((params.validate("vessel"), params)),
      inverse_T_(1.0 / params.T),
      rudder_effectiveness_(params.rudder_effectiveness()) {}

StepBound Nomoto::step_bound(const NomotoParams& params) noexcept {
  StepBound bound = real_pole_bound(1.0 / std::abs(params.T), "the vessel's open-loop yaw pole 1/T (vessel.T)");
  // The cubic term's local pole -(1 + 3 alpha r^2)/T vanishes at rest but not once the vessel
  // turns: bounded at |r| = nomoto_reference_yaw_rate (vessel.alpha = 1e10 failed at once).
  const double r = nomoto_reference_yaw_rate;
  bound.tighten(real_pole_bound((1.0 + 3.0 * params.alpha * r * r) / std::abs(params.T),
                                "the cubic yaw term's local pole (1 + 3 alpha r^2)/T at |r| = 1 rad/s "
                                "(vessel.alpha and vessel.T)"));
  return bound;
}

}  // namespace trackline
