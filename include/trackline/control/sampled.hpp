#pragma once
/// @file
/// The sampled (real-time) mode shared by every controller (model.md section 6).
/// `update(measurement, dt)` first advances the controller's internal states over the past
/// interval of dt seconds — from the previous measurement to this one, linearly interpolated,
/// with the rudder that was held over it — by one RK4 step, then evaluates the law on the
/// new measurement and returns the rudder to hold until the next call.

#include <utility>

#include "trackline/core/finite.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/signals.hpp"

namespace trackline {

/// Controller C (its continuous-time law) run in sampled mode, as a real-time loop runs it:
/// the one wrapper every controller shares. Its internal state starts unset and is latched
/// from the first valid measurement after `reset()`.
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
template <class C>
class Sampled {
 public:
  using Law = C;
  using State = typename C::State;

  /// @throws ParameterError if `params` is invalid (C's constructor).
  template <class Law = C>
    requires requires { typename Law::Params; }
  explicit Sampled(const typename Law::Params& params) : law_(params) {}
  explicit Sampled(C law) noexcept : law_(std::move(law)) {}

  void reset() noexcept {
    initialised_ = false;
    last_ = ControlOutput{};
  }

  /// One sampled update at measurement `m`, taken `dt` [s] after the previous one (ignored
  /// on the first call after reset), assuming the last command was applied as given (no
  /// actuator saturation).
  ControlOutput update(const Measurement& m, double dt) noexcept { return update(m, dt, last_.rudder); }

  /// update() told the rudder actually applied over the past interval, `applied_rudder`
  /// [rad] (its mean; from the steering machine's feedback). With a saturating steering
  /// machine this is what keeps the observers from winding up: they model the rudder the
  /// vessel felt, as in the continuous mode (model.md M20), not the one that was asked for.
  /// A non-finite applied_rudder is a faulty measurement.
  ControlOutput update(const Measurement& m, double dt, double applied_rudder) noexcept {
    if (!all_finite(m, dt, applied_rudder) || !(dt > 0.0)) return held(UpdateStatus::invalid_measurement);
    State next;
    if (!initialised_) {
      next = law_.initial_state(m);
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
                                 from.yaw_rate + fraction * (m.yaw_rate - from.yaw_rate),
                                 m.curvature};  // piecewise constant: the segment's
            return law_.derivative(at, s, law_.evaluate(at, s), rudder);
          },
          state_, dt);
      law_.constrain(next);
    }
    const ControlOutput out = law_.evaluate(m, next).output;
    // Adopt nothing non-finite: a NaN state would never recover, and a NaN command is
    // worse than the last good one.
    if (!all_finite(next, out)) return held(UpdateStatus::numerical_fault);
    state_ = next;
    initialised_ = true;
    previous_ = m;
    last_ = out;
    return out;
  }

  /// The path switched segment at the sample just given to update(): `before` is that
  /// sample's measurement in the old path's frame (the one update() was given), `after` the
  /// same instant in the new frame. Applies the controller's switch rule (model.md M31),
  /// makes `after` the interval start of the next update(), and returns the command for the
  /// new frame, which replaces the one update() returned. A real-time loop switches at its
  /// samples. Before the first valid update(), or with a non-finite `after`, nothing changes
  /// and the last output is returned with status invalid_measurement.
  ControlOutput path_switched(const Measurement& before, const Measurement& after) noexcept {
    if (!initialised_ || !all_finite(before, after)) return held(UpdateStatus::invalid_measurement);
    State next = state_;
    law_.on_path_switch(next, before, after);
    const ControlOutput out = law_.evaluate(after, next).output;
    if (!all_finite(next, out)) return held(UpdateStatus::numerical_fault);
    state_ = next;
    previous_ = after;
    last_ = out;
    return out;
  }

  /// The internal state (meaningful once a valid measurement has latched it).
  [[nodiscard]] const State& state() const noexcept { return state_; }
  /// The continuous-time law being run.
  [[nodiscard]] const C& law() const noexcept { return law_; }

 private:
  /// The last valid output with `status`.
  [[nodiscard]] ControlOutput held(UpdateStatus status) const noexcept {
    ControlOutput out = last_;
    out.status = status;
    return out;
  }

  C law_;
  State state_{};
  Measurement previous_{};
  ControlOutput last_{};  ///< the output of the last valid call; its rudder is held since [rad]
  bool initialised_ = false;
};

}  // namespace trackline
