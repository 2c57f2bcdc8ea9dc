#pragma once
/// @file
/// The speed controller of a vessel with a surge input (model.md section 12, M77-M79;
/// docs/vessels.md, "Speed control"): the scenario's `controller.speed`. A PI on the surge
/// speed error with the vessel model's drag as feed-forward,
///   tau_X = d(u_d) + k_p (u_d - u) + k_i z,   z' = u_d - u   (M77),
/// its gains placed on the linearised surge dynamics (M78), saturated at the propulsion's
/// limits with conditional integration (M79). Its one state z lives in the closed loop's RK4
/// state (sim/closed_loop.hpp, LoopState::speed), integrated with the vessel.

#include <algorithm>
#include <array>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/surge.hpp"

namespace trackline {

/// What commands the vessel's surge input: `controller.speed.type`.
enum class SpeedControlType : unsigned char {
  /// The vessel's own constant surge command (the Otter's vessel.otter.surge_force, SIMotter's
  /// tau_X): every earlier result, bit for bit (default).
  none,
  /// The PI of M77-M79 to `controller.speed.desired`.
  pi,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<SpeedControlType>) noexcept {
  return std::array{Spelling{SpeedControlType::none, "none"}, Spelling{SpeedControlType::pi, "pi"}};
}

/// The speed controller's keys, `controller.speed.*`.
struct SpeedControlParams {
  SpeedControlType type = SpeedControlType::none;
  /// u_d [m/s], finite and > 0: the surge speed over ground to hold.
  double desired = 1.5;
  /// omega_s [rad/s], finite and > 0: the double pole of the linearised speed loop (M78).
  /// 1 rad/s: a decade below the Otter's propeller lag 1/T_n = 10 rad/s, which the design
  /// leaves out (so it costs the loop < 6 degrees of phase at omega_s), and at the open-loop
  /// surge pole -X_u/m' = 0.91 rad/s, so that the feedback k_p = 2 omega_s m' + X_u stays
  /// small (93 N s/m at SIMotter's payload).
  double bandwidth = 1.0;
};

/// SpeedControlParams' fields (core/fields.hpp): `controller.speed.*`.
[[nodiscard]] constexpr auto fields(std::type_identity<SpeedControlParams>) noexcept {
  return std::tuple{
      choice<all_values<SpeedControlType>, &SpeedControlParams::type>(
          {.doc = "the surge command: `none` keeps the vessel's own (vessel.otter.surge_force), `pi` holds "
                  "`desired` by a PI with drag feed-forward (M77-M79); a vessel with a surge input only",
           .source = "library: none, every earlier result"}),
      number<&SpeedControlParams::desired>({.unit = "m/s",
                                            .range = Range::positive(),
                                            .doc = "desired surge speed over ground u_d (`type: pi`), M77",
                                            .source = "library: about half the Otter's U_max = 3.09 m/s"}),
      number<&SpeedControlParams::bandwidth>(
          {.unit = "rad/s",
           .range = Range::positive(),
           .doc = "ω_s: the speed loop's critically damped double pole (`type: pi`), M78",
           .source = "library: a decade below the Otter's propeller lag 1/T_n = 10 rad/s"}),
  };
}

/// The PI's gains and feed-forward (M78).
struct SpeedPiGains {
  double feedforward = 0.0;   ///< d(u_d) [N]
  double proportional = 0.0;  ///< k_p = 2 omega_s m' - d'(u_d) [N s/m]
  double integral = 0.0;      ///< k_i = omega_s^2 m' [N/m]
};

/// Pole placement on m' e' = -d'(u_d) e - k_p e - k_i z, z' = e (e = u_d - u, M78): the
/// characteristic polynomial m' s^2 + (d'(u_d) + k_p) s + k_i with a double root at
/// -omega_s. A k_p < 0 (omega_s below d'/(2 m')) is still that loop: the drag alone damps it.
[[nodiscard]] constexpr SpeedPiGains speed_pi_gains(const SurgeModel& model, double desired,
                                                    double bandwidth) noexcept {
  return {model.drag(desired), 2.0 * bandwidth * model.mass - model.drag_slope(desired),
          bandwidth * bandwidth * model.mass};
}

/// The speed controller of one run: inactive (the vessel's own command) or the PI of M77-M79
/// designed for one vessel. Small and const; noexcept, allocation-free.
class SpeedController {
 public:
  /// Inactive: the vessel keeps its own surge command.
  SpeedController() noexcept = default;
  /// For `params` (valid) on a vessel of surge model `model` whose propulsion delivers
  /// `limits`: inactive unless params.type is pi.
  SpeedController(const SpeedControlParams& params, const SurgeModel& model, const SurgeForceLimits& limits) noexcept
      : active_(params.type == SpeedControlType::pi),
        desired_(params.desired),
        gains_(speed_pi_gains(model, params.desired, params.bandwidth)),
        limits_(limits),
        tolerance_(1e-6 * limits.max) {}

  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] double desired() const noexcept { return desired_; }
  [[nodiscard]] const SpeedPiGains& gains() const noexcept { return gains_; }
  [[nodiscard]] const SurgeForceLimits& limits() const noexcept { return limits_; }

  /// The PI at one stage: what it wants, what it commands (saturated) and the error.
  struct Command {
    double wanted;  ///< d(u_d) + k_p e + k_i z [N] (M77)
    double force;   ///< wanted clamped to the limits [N] (M79): the vessel's tau_X
    double error;   ///< e = u_d - u [m/s]
  };
  /// At surge speed `surge_speed` [m/s] and integral state `integral` [m] (M77, M79).
  [[nodiscard]] Command command(double surge_speed, double integral) const noexcept {
    const double error = desired_ - surge_speed;
    const double wanted = gains_.feedforward + gains_.proportional * error + gains_.integral * integral;
    return {wanted, std::clamp(wanted, limits_.min, limits_.max), error};
  }

  /// z' (M79): the error, except while the propulsion delivers less than wanted (by more
  /// than 1e-6 of the largest force: round-off of the allocation's square roots is not a
  /// shortfall) and the error asks for more, or delivers more and the error asks for less:
  /// conditional integration, so that z does not wind up while tau_X is saturated, by the
  /// clamp or by the allocation's shaft limits. `delivered` [N]: the surge force the
  /// allocation gives of `command.force` with the stage's yaw moment.
  [[nodiscard]] double integral_rate(const Command& command, double delivered) const noexcept {
    const double shortfall = command.wanted - delivered;
    if ((shortfall > tolerance_ && command.error > 0.0) || (shortfall < -tolerance_ && command.error < 0.0))
      return 0.0;
    return command.error;
  }

 private:
  bool active_ = false;
  double desired_ = 0.0;
  SpeedPiGains gains_{};
  SurgeForceLimits limits_{};
  double tolerance_ = 0.0;  ///< [N]
};

}  // namespace trackline
