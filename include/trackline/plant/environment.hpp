#pragma once
/// @file
/// The environment a vessel moves in, evaluated by the runner and passed to the vessel's
/// derivative (plant/vessel.hpp). Today the yaw-channel uncertainty eta(t) of model.md M4;
/// current and waves join it here.

#include <utility>

#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/vessel.hpp"

namespace trackline {

/// eta(t) and, later, the sea state. Setup may allocate; evaluation never does.
class Environment {
 public:
  /// No disturbance.
  Environment() : Environment(Disturbance(DisturbanceParams{})) {}
  /// The environment whose only action is the yaw disturbance `yaw` (paper eq. 4).
  Environment(Disturbance yaw) : yaw_(std::move(yaw)) {}  // NOLINT: implicit, a Disturbance is an environment

  /// The environment at the three distinct times of an RK4 step from t [s]: t, t + h/2
  /// (stages 2 and 3) and t + h, for the step h the disturbance was built for.
  struct StepSamples {
    EnvironmentSample start, middle, end;
  };
  [[nodiscard]] StepSamples over_step(double time) const noexcept {
    const Disturbance::StepValues eta = yaw_.over_step(time);
    return {EnvironmentSample{eta.start}, EnvironmentSample{eta.middle}, EnvironmentSample{eta.end}};
  }

  /// The environment at time t [s], evaluated directly (for steps of another length).
  [[nodiscard]] EnvironmentSample operator()(double time) const noexcept { return EnvironmentSample{yaw_(time)}; }

  [[nodiscard]] const Disturbance& yaw_disturbance() const noexcept { return yaw_; }

 private:
  Disturbance yaw_;
};

}  // namespace trackline
