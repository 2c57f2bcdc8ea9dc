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
#include <type_traits>

#include "trackline/control/fdo_tlc.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

/// The first broken invariant: which rule, the offending value and the bound it broke.
struct InvariantViolation {
  std::string_view rule;  ///< e.g. "|rudder| <= rudder.max_angle" (a string literal)
  double value;           ///< what was found
  double bound;           ///< the limit (NaN for "must be finite")
};

namespace detail {
/// Relative slack for bounds that round-off may touch (a clamp is exact; a sum of states is not).
inline constexpr double invariant_slack = 1e-9;
[[nodiscard]] inline bool finite(double v) noexcept { return v * 0.0 == 0.0; }
}  // namespace detail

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
    if (std::abs(applied - previous) > reach * (1.0 + detail::invariant_slack) + 4e-16 * std::abs(previous))
      return InvariantViolation{"|rudder change| <= rudder.max_rate * step", applied - previous, reach};
  }
  return std::nullopt;
}

/// Every state of controller `c` finite; FDO-TLC's theta within its ball (M18).
template <class C>
[[nodiscard]] std::optional<InvariantViolation> check_controller_state(const C& c,
                                                                       const typename C::State& s) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : s)
    if (!detail::finite(v)) return InvariantViolation{"controller state finite", v, nan};
  if constexpr (std::is_same_v<C, FdoTlc>) {
    const double norm2 = dot<FdoTlc::rules>(s.data() + FdoTlc::theta_offset, s.data() + FdoTlc::theta_offset);
    const double bound = c.theta_bound();
    if (norm2 > bound * bound * (1.0 + detail::invariant_slack))
      return InvariantViolation{"||theta|| <= controller.fdo.theta_bound", std::sqrt(norm2), bound};
  }
  return std::nullopt;
}

/// FDO-TLC's estimate obeys |eta_hat| <= M_theta (Cauchy-Schwarz with ||vartheta|| <= 1);
/// other controllers' estimates have no a-priori bound beyond being finite.
template <class C>
[[nodiscard]] std::optional<InvariantViolation> check_estimate(const C& c, const ControlOutput& out) noexcept {
  if constexpr (std::is_same_v<C, FdoTlc>) {
    if (std::abs(out.disturbance_estimate) > c.theta_bound() * (1.0 + detail::invariant_slack))
      return InvariantViolation{"|eta_hat| <= controller.fdo.theta_bound", out.disturbance_estimate, c.theta_bound()};
  }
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
