#pragma once
/// @file
/// The sampled (real-time) mode shared by every controller (model.md section 6).
/// `update(measurement, dt)` first advances the controller's internal states over the past
/// interval of dt seconds — from the previous measurement to this one, linearly interpolated,
/// with the rudder that was held over it — by one RK4 step, then evaluates the law on the
/// new measurement and returns the rudder to hold until the next call.

#include "trackline/core/rk4.hpp"
#include "trackline/core/signals.hpp"

namespace trackline {

/// Internal state of a controller in sampled mode: starts unset, latched from the first
/// valid measurement after `reset()`.
///
/// Faulty input: a measurement with a NaN or infinite field, or a dt that is not finite and
/// > 0, is ignored. The call returns the last valid output (rudder 0 before the first one)
/// with status `invalid_measurement` and leaves the internal state unchanged bit for bit.
/// When valid data returns, the states advance over that call's dt from the last valid
/// measurement: the nominal trajectory and the observers pause during an outage rather than
/// integrate blind.
template <class State>
class SampledState {
 public:
  void reset() noexcept {
    initialised_ = false;
    last_ = ControlOutput{};
  }

  /// One sampled update of controller `law` (its continuous-time interface) at measurement
  /// `m`, taken `dt` [s] after the previous one (ignored on the first call after reset).
  template <class Law>
  ControlOutput update(const Law& law, const Measurement& m, double dt) noexcept {
    if (!is_finite(m) || !(dt > 0.0 && dt * 0.0 == 0.0)) {
      ControlOutput held = last_;
      held.status = UpdateStatus::invalid_measurement;
      return held;
    }
    if (!initialised_) {
      state_ = law.initial_state(m);
      initialised_ = true;
    } else {
      // Integrating over the interval just past, against the measurements at both ends,
      // keeps the observers second-order accurate in dt; integrating ahead against a
      // frozen measurement would make their error first order (reproduction.md §5).
      const Measurement from = previous_;
      const double rudder = last_.rudder;
      state_ = rk4_step(
          [&](double fraction, const State& s) {
            const Measurement at{from.cross_track + fraction * (m.cross_track - from.cross_track),
                                 from.heading + fraction * (m.heading - from.heading),
                                 from.yaw_rate + fraction * (m.yaw_rate - from.yaw_rate)};
            return law.derivative(at, s, law.evaluate(at, s), rudder);
          },
          state_, dt);
      law.constrain(state_);
    }
    const ControlOutput out = law.evaluate(m, state_).output;
    previous_ = m;
    last_ = out;
    return out;
  }

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }

 private:
  State state_{};
  Measurement previous_{};
  ControlOutput last_{};  ///< the output of the last valid call; its rudder is held since [rad]
  bool initialised_ = false;
};

}  // namespace trackline
