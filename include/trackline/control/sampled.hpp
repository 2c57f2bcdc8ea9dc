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
///
/// Numerical faults: finite input can still overflow (|r| = 1e200 cubed, or an RK4 step dt
/// far beyond the stability bound of model.md section 5.1 that lets an observer grow until
/// it is infinite). A step whose new state or output has a non-finite value is refused
/// exactly like an invalid measurement — state unchanged bit for bit, last valid output held
/// — with status `numerical_fault`; the first call after reset() that faults leaves the
/// controller unset, so the next good measurement initialises it. Hence every `ok` output
/// and every state the controller keeps is finite (found by fuzz/controller_step.cpp).
template <class State>
class SampledState {
 public:
  void reset() noexcept {
    initialised_ = false;
    last_ = ControlOutput{};
  }

  /// One sampled update of controller `law` (its continuous-time interface) at measurement
  /// `m`, taken `dt` [s] after the previous one (ignored on the first call after reset),
  /// assuming the last command was applied as given (no actuator saturation).
  template <class Law>
  ControlOutput update(const Law& law, const Measurement& m, double dt) noexcept {
    return update(law, m, dt, last_.rudder);
  }

  /// update() told the rudder actually applied over the past interval, `applied_rudder`
  /// [rad] (its mean; from the steering machine's feedback). With a saturating steering
  /// machine this is what keeps the observers from winding up: they model the rudder the
  /// vessel felt, as in the continuous mode (model.md M20), not the one that was asked for.
  /// A non-finite applied_rudder is a faulty measurement.
  template <class Law>
  ControlOutput update(const Law& law, const Measurement& m, double dt, double applied_rudder) noexcept {
    if (!is_finite(m) || !(dt > 0.0 && dt * 0.0 == 0.0) || !(applied_rudder * 0.0 == 0.0))
      return held(UpdateStatus::invalid_measurement);
    State next;
    if (!initialised_) {
      next = law.initial_state(m);
    } else {
      // Integrating over the interval just past, against the measurements at both ends,
      // keeps the observers second-order accurate in dt; integrating ahead against a
      // frozen measurement would make their error first order (reproduction.md §5).
      const Measurement from = previous_;
      const double rudder = applied_rudder;
      next = rk4_step(
          [&](double fraction, const State& s) {
            const Measurement at{from.cross_track + fraction * (m.cross_track - from.cross_track),
                                 from.heading + fraction * (m.heading - from.heading),
                                 from.yaw_rate + fraction * (m.yaw_rate - from.yaw_rate)};
            return law.derivative(at, s, law.evaluate(at, s), rudder);
          },
          state_, dt);
      law.constrain(next);
    }
    const ControlOutput out = law.evaluate(m, next).output;
    // Adopt nothing non-finite: a NaN state would never recover, and a NaN command is
    // worse than the last good one.
    if (!all_finite(next) || !all_finite(out)) return held(UpdateStatus::numerical_fault);
    state_ = next;
    initialised_ = true;
    previous_ = m;
    last_ = out;
    return out;
  }

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }

 private:
  /// The last valid output with `status`.
  [[nodiscard]] ControlOutput held(UpdateStatus status) const noexcept {
    ControlOutput out = last_;
    out.status = status;
    return out;
  }
  // x * 0 is 0 for finite x and NaN otherwise (see is_finite(Measurement)).
  [[nodiscard]] static bool all_finite(const State& s) noexcept {
    double zero = 0.0;
    for (double v : s) zero += v * 0.0;
    return zero == 0.0;
  }
  [[nodiscard]] static bool all_finite(const ControlOutput& o) noexcept {
    return o.rudder * 0.0 + o.output_we * 0.0 + o.nominal_we * 0.0 + o.disturbance_estimate * 0.0 == 0.0;
  }

  State state_{};
  Measurement previous_{};
  ControlOutput last_{};  ///< the output of the last valid call; its rudder is held since [rad]
  bool initialised_ = false;
};

}  // namespace trackline
