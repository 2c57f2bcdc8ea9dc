#pragma once
/// @file
/// The sampled (real-time) mode shared by every controller: `update(measurement, dt)`
/// evaluates the law on the latest measurement, then advances the controller's internal
/// state over dt with that measurement and the issued rudder held (zero-order hold), by one
/// RK4 step (model.md section 6).

#include "trackline/core/rk4.hpp"
#include "trackline/core/signals.hpp"

namespace trackline {

/// Internal state of a controller in sampled mode: starts unset, latched from the first
/// measurement after `reset()`.
template <class State>
class SampledState {
 public:
  void reset() noexcept { initialised_ = false; }

  /// One sampled update of controller `law` (continuous-time interface) at measurement `m`,
  /// holding it for `dt` [s]. Returns the output computed before the state is advanced.
  template <class Law>
  ControlOutput update(const Law& law, const Measurement& m, double dt) noexcept {
    if (!initialised_) {
      state_ = law.initial_state(m);
      initialised_ = true;
    }
    const auto now = law.evaluate(m, state_);
    const double rudder = now.output.rudder;
    state_ = rk4_step(
        [&](double fraction, const State& s) {
          return fraction == 0.0 ? law.derivative(m, s, now, rudder) : law.derivative(m, s, law.evaluate(m, s), rudder);
        },
        state_, dt);
    law.constrain(state_);
    return now.output;
  }

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] bool initialised() const noexcept { return initialised_; }

 private:
  State state_{};
  bool initialised_ = false;
};

}  // namespace trackline
