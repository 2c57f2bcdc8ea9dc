#pragma once
/// @file
/// Run-time invariants of a closed loop (docs/reliability.md, "Invariant harness"): what must
/// hold at every step of every simulation, whatever the scenario.
///
/// - the controller's output (rudder command, w_e, w̄_e, eta_hat) is finite;
/// - the rudder applied is finite and within |delta| <= max_angle and, over a step of h
///   seconds, |delta_n - delta_{n-1}| <= max_rate h (model.md M20);
/// - every controller state is finite, and FDO-TLC's adaptive weights stay in their ball
///   ||theta|| <= M_theta, hence |eta_hat| <= M_theta (M18: the basis is normalised, so
///   ||vartheta|| <= 1);
/// - a run does not end non_finite.
///
/// The checks are pure functions, usable as a fuzzing oracle. The runner applies them at every
/// step boundary when the harness is enabled (`invariant_checks_enabled()`), which the test
/// suite does for every simulation it runs; a violation there is a bug in trackline, not bad
/// input, so it aborts with a message (Drake's "abort on broken invariants" tier). Bad input is
/// refused earlier, by validation.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <concepts>
#include <cstddef>

#include "trackline/core/finite.hpp"
#include "trackline/core/invariant.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/sim/closed_loop.hpp"

namespace trackline {

namespace detail {
[[nodiscard]] inline bool finite(double v) noexcept { return is_finite(v); }
}  // namespace detail

/// Controllers with invariants of their own on their state (FDO-TLC's theta ball, say).
template <class C>
concept HasStateInvariants = requires(const C c, const typename C::State s) {
  { c.state_violation(s) } noexcept -> std::same_as<std::optional<InvariantViolation>>;
};

/// Controllers with a-priori bounds on their output (FDO-TLC's |eta_hat| <= M_theta, say).
template <class C>
concept HasOutputInvariants = requires(const C c, const ControlOutput out) {
  { c.output_violation(out) } noexcept -> std::same_as<std::optional<InvariantViolation>>;
};

/// The controller output must be finite.
[[nodiscard]] inline std::optional<InvariantViolation> check_output(const ControlOutput& out) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!detail::finite(out.rudder)) return InvariantViolation{"rudder command finite", out.rudder, nan};
  if (!detail::finite(out.output_we)) return InvariantViolation{"w_e finite", out.output_we, nan};
  if (!detail::finite(out.nominal_we)) return InvariantViolation{"nominal w_e finite", out.nominal_we, nan};
  if (!detail::finite(out.disturbance_estimate))
    return InvariantViolation{"eta_hat finite", out.disturbance_estimate, nan};
  return std::nullopt;
}

/// The rudder `applied` [rad], `elapsed` [s] after the rudder was `previous` [rad], must be
/// finite and within the limits (the rate bound is checked only when elapsed is finite).
[[nodiscard]] inline std::optional<InvariantViolation> check_rudder(const RudderLimits& limits, double applied,
                                                                    double previous, double elapsed) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!detail::finite(applied)) return InvariantViolation{"applied rudder finite", applied, nan};
  if (std::abs(applied) > limits.max_angle)
    return InvariantViolation{"|rudder| <= rudder.max_angle", applied, limits.max_angle};
  if (detail::finite(limits.max_rate) && detail::finite(elapsed)) {
    const double reach = limits.max_rate * elapsed;
    // apply() clamps to previous +- reach, so the change is reach up to one rounding of the sum.
    if (std::abs(applied - previous) > reach * (1.0 + invariant_slack) + 4e-16 * std::abs(previous))
      return InvariantViolation{"|rudder change| <= rudder.max_rate * step", applied - previous, reach};
  }
  return std::nullopt;
}

/// Every state of controller `c` finite, and the controller's own state invariants.
template <class C>
[[nodiscard]] std::optional<InvariantViolation> check_controller_state(const C& c,
                                                                       const typename C::State& s) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < state_size_v<typename C::State>; ++i)
    if (!detail::finite(s[i])) return InvariantViolation{"controller state finite", s[i], nan};
  if constexpr (HasStateInvariants<C>) return c.state_violation(s);
  (void)c;
  return std::nullopt;
}

/// The controller's own bounds on its output (none beyond finiteness for most).
template <class C>
[[nodiscard]] std::optional<InvariantViolation> check_estimate(const C& c, const ControlOutput& out) noexcept {
  if constexpr (HasOutputInvariants<C>) return c.output_violation(out);
  (void)c;
  (void)out;
  return std::nullopt;
}

/// All checks of one step boundary: the output, the rudder, the states and the estimate.
template <class C>
[[nodiscard]] std::optional<InvariantViolation> check_step(const C& c, const typename C::State& s,
                                                           const ControlOutput& out, const RudderLimits& limits,
                                                           double applied, double previous, double elapsed) noexcept {
  if (auto v = check_output(out)) return v;
  if (auto v = check_rudder(limits, applied, previous, elapsed)) return v;
  if (auto v = check_controller_state(c, s)) return v;
  return check_estimate(c, out);
}

/// Whether the runner applies the checks: set by `set_invariant_checks`, initially on when the
/// environment variable TRACKLINE_CHECK_INVARIANTS is set to anything but "" or "0".
[[nodiscard]] bool invariant_checks_enabled() noexcept;
void set_invariant_checks(bool enabled) noexcept;

/// Reports `violation` at step n (time t [s]) on stderr and aborts. Not for bad input.
[[noreturn]] void invariant_failure(const InvariantViolation& violation, std::int64_t step, double time) noexcept;

}  // namespace trackline
