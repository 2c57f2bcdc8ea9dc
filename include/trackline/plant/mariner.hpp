#pragma once
/// @file
/// The Mariner-class cargo ship (L = 160.93 m): nonlinear surge-sway-yaw manoeuvring model
/// with the nondimensional hydrodynamic derivatives of Chislett & Strøm-Tejsen (1965), as
/// tabulated in Fossen (2021, Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed.) and MSS (revision 736a3d1, mariner.m), and its rudder servo. docs/vessels.md,
/// equation M51. A model of the Vessel concept (plant/vessel.hpp), stateless like Nomoto.
///
/// Conventions are trackline's (paper Figure 1): x north, y east, psi clockwise from north,
/// and a positive rudder angle turns the ship to starboard (r and psi increase). The velocities
/// of the state are relative to the water; the current only enters the kinematics.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/rudder_servo.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/core/yaw_input.hpp"

namespace trackline {

/// The Mariner's operating point and its rudder servo.
struct MarinerParams {
  /// U0 [m/s], the speed the derivatives were measured about (15 knots): the surge
  /// perturbation of the hydrodynamic model is u - U0. In the table's range.
  double speed = 7.7175;
  /// The rudder servo (MSS mariner.m): |delta| <= 40 deg (the IMO 35 deg rudder execute),
  /// |delta'| <= 5 deg/s, T_delta = 1 s.
  RudderServoParams servo{.max_rudder = 40.0 * std::numbers::pi / 180.0,
                          .max_rudder_rate = 5.0 * std::numbers::pi / 180.0,
                          .rudder_time_constant = 1.0};

  /// Throws `ParameterError` naming `where`.key unless every field is in its table's range.
  void validate(const char* where = "MarinerParams") const;
};

/// MarinerParams' fields (core/fields.hpp): the speed, then the servo's keys at this level.
[[nodiscard]] constexpr auto fields(std::type_identity<MarinerParams>) noexcept {
  return std::tuple{
      number<&MarinerParams::speed>({.unit = "m/s",
                                     .range = Range::between(1.0, 15.0).because_outside(
                                         "the model's forces divide by the speed, and its expansion is about 7.7 m/s"),
                                     .doc = "nominal speed U0 the derivatives are expanded about",
                                     .source = "Chislett & Strøm-Tejsen (1965); Fossen (2021); MSS mariner.m"}),
      embed<&MarinerParams::servo>(),
  };
}

/// The Mariner's state: velocities through the water in the body frame, pose in the earth
/// frame, and the actual rudder angle.
struct MarinerState {
  static constexpr std::size_t size = 7;
  double u = 0.0;      ///< surge velocity through the water [m/s], total (not u - U0)
  double v = 0.0;      ///< sway velocity through the water [m/s], positive to starboard
  double r = 0.0;      ///< yaw rate [rad/s], positive clockwise seen from above
  double x = 0.0;      ///< north position [m]
  double y = 0.0;      ///< east position [m]
  double psi = 0.0;    ///< heading [rad], clockwise from north, not wrapped
  double delta = 0.0;  ///< actual rudder angle [rad], trackline's sign (> 0 turns to starboard)

  /// The parts RK4 steps (core/rk4.hpp), in declaration order.
  static constexpr std::array<double MarinerState::*, size> components{
      &MarinerState::u, &MarinerState::v,   &MarinerState::r,    &MarinerState::x,
      &MarinerState::y, &MarinerState::psi, &MarinerState::delta};

  /// Component i in the order u, v, r, x, y, psi, delta (tests and tools, not the loop).
  [[nodiscard]] double& operator[](std::size_t i) noexcept { return state_component(*this, i); }
  [[nodiscard]] double operator[](std::size_t i) const noexcept { return state_component(*this, i); }
};

/// 0 when every field is finite (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const MarinerState& s) noexcept {
  return (s.u * 0.0 + s.v * 0.0 + s.r * 0.0 + s.x * 0.0) + (s.y * 0.0 + s.psi * 0.0 + s.delta * 0.0);
}

/// The Mariner-class cargo ship (docs/vessels.md, M51). Construct once (validates and
/// precomputes every state-independent combination of coefficients), then call `pose` and
/// `derivative` freely: both are noexcept, allocation-free and O(1).
class Mariner {
 public:
  using Params = MarinerParams;
  using State = MarinerState;
  /// The scenario's `vessel.type` (the vessel registry, plant/vessel_type.hpp).
  static constexpr std::string_view name = "mariner";
  /// Its keys: `vessel.mariner.*`.
  static constexpr FieldDoc section{.key = "mariner",
                                    .doc = "the Mariner-class cargo ship (vessel.type mariner)",
                                    .source = "docs/vessels.md M51; Chislett and Strøm-Tejsen (1965)"};
  /// The key of its servo's angle bound in its Params (a manoeuvre trial is bounded by it).
  static constexpr std::string_view max_rudder_key = "max_rudder";
  /// ns per RK4 step of a run without a controller (output/cost.hpp; docs/reliability.md
  /// section 17: the measured rate times 1.25, rounded up to 50 ns).
  static constexpr double step_cost_ns = 900.0;
  /// Its yaw input: the rudder angle delta [rad] (core/yaw_input.hpp).
  static constexpr YawInput steered_by = rudder_angle_input;
  /// U0 [m/s]: a run starts at the nominal speed.
  [[nodiscard]] static double start_speed(const MarinerParams& params) noexcept { return params.speed; }

  static constexpr double length = 160.93;  ///< L [m], length between perpendiculars

  /// @throws ParameterError if `params` breaks MarinerParams::validate.
  explicit Mariner(const MarinerParams& params) : Mariner(Validated<MarinerParams>(params, "vessel.mariner")) {}
  /// From parameters already checked (a validated scenario's `vessel.mariner`): no check.
  explicit Mariner(const Validated<MarinerParams>& params) noexcept;

  /// The pose: heading, yaw rate, and the velocity over ground = R(psi) (u, v) + V_c (M51c).
  /// The course includes the drift angle (chi = psi + atan2(v, u) in still water).
  [[nodiscard]] Pose pose(const State& s, const EnvironmentSample& environment) const noexcept {
    // Its sqrt of the speed through the water is derivative()'s, which then reuses it.
    return pose_through_water(s.x, s.y, s.psi, s.r, s.u, s.v, environment);
  }
  /// The pose in still water.
  [[nodiscard]] Pose pose(const State& s) const noexcept { return pose(s, EnvironmentSample{}); }
  /// Position, heading and yaw rate only (course, speed, direction cosines and velocities
  /// NaN): what a switching function needs, without trigonometry (like Nomoto::position).
  [[nodiscard]] Pose position(const State& s) const noexcept { return position_only(s.x, s.y, s.psi, s.r); }

  /// Time derivative of the state for the rudder command `rudder_command` [rad] (the servo's
  /// input; the servo limits it) in `environment` at time t [s], with `pose` = pose(s,
  /// environment) already computed (M51).
  [[nodiscard]] State derivative(const State& s, const Pose& pose, double rudder_command,
                                 const EnvironmentSample& environment, double /*t*/) const noexcept {
    const double speed_squared = s.u * s.u + s.v * s.v;
    // U through the water [m/s]: pose() computed the same sqrt when there is no current.
    const double speed = environment.has_current() ? std::sqrt(speed_squared) : pose.speed;
    const double inverse_speed = 1.0 / speed;
    // Nondimensional (prime-system) states: u' = (u - U0)/U, v' = v/U, r' = r L/U.
    const double du = (s.u - params_.speed) * inverse_speed;
    const double v = s.v * inverse_speed;
    const double r = s.r * length * inverse_speed;
    // THE rudder sign mapping (one place): the published derivatives use the hydrodynamic
    // sign, in which a positive rudder gives a negative yaw moment (N_delta < 0); trackline's
    // positive rudder turns to starboard. MSS does the same with delta_c = -ui.
    const double d = -s.delta;

    const double du2 = du * du, v2 = v * v, d2 = d * d;
    const std::array<double, surge_terms> surge{du, du2, du2 * du, v2, r * r, r * v, d2, du * d2, v * d, du * v * d};
    const std::array<double, lateral_terms> lateral{v,      r,      v2 * v, v2 * r,  v * du, r * du, d,  d2 * d,
                                                    du * d, du2 * d, v * d2, v2 * d, 1.0,    du,     du2};
    const double u_rate = dot<surge_terms>(surge_rate_.data(), surge.data()) * speed_squared;
    const double v_rate = dot<lateral_terms>(sway_rate_.data(), lateral.data()) * speed_squared;
    const double r_rate = dot<lateral_terms>(yaw_rate_.data(), lateral.data()) * speed_squared +
                          environment.yaw_acceleration;
    return State{u_rate,           v_rate, r_rate, pose.velocity_north, pose.velocity_east, s.r,
                 rudder_rate(rudder_command, s.delta)};
  }

  /// derivative() computing the pose itself.
  [[nodiscard]] State derivative(const State& s, double rudder_command, const EnvironmentSample& environment,
                                 double t) const noexcept {
    return derivative(s, pose(s, environment), rudder_command, environment, t);
  }

  /// The servo (M51d, plant/rudder_servo.hpp): delta' = clamp((clamp(delta_c, ±max_rudder) -
  /// delta)/T_delta, ±max_rudder_rate) [rad/s].
  [[nodiscard]] double rudder_rate(double rudder_command, double delta) const noexcept {
    return servo_.rate(rudder_command, delta);
  }

  /// Straight running at U0 from the start's position, heading and yaw rate: u = U0, v = 0,
  /// rudder 0.
  [[nodiscard]] State initial_state(const VesselState& start) const noexcept {
    return State{params_.speed, 0.0, start.r, start.x, start.y, start.psi, 0.0};
  }

  /// The servo's angle and rate bounds, as the loop applies them to the command (RudderServo::limits).
  [[nodiscard]] RudderLimits rudder_limits() const noexcept { return servo_.limits(); }

  /// The actual rudder angle [rad] (trackline's sign).: the yaw input the servo delivers (plant/vessel.hpp,
  /// yaw_input_of).
  [[nodiscard]] double yaw_input(const State& s) const noexcept { return s.delta; }

  /// The largest stable RK4 step: the tightest of the servo pole 1/T_delta and the surge and
  /// sway-yaw modes linearised about straight running at U0 (docs/vessels.md).
  [[nodiscard]] static StepBound step_bound(const Params& params) noexcept;

  [[nodiscard]] const MarinerParams& params() const noexcept { return params_; }

  static constexpr std::size_t surge_terms = 10;
  static constexpr std::size_t lateral_terms = 15;

 private:
  MarinerParams params_;
  RudderServo servo_;
  /// X'-coefficients times 1/(m11' L) [1/m]: u_rate = U^2 sum_k surge_rate_k monomial_k.
  std::array<double, surge_terms> surge_rate_;
  /// (m33' Y'_k - m23' N'_k)/(det' L) [1/m] and (-m32' Y'_k + m22' N'_k)/(det' L^2) [1/m^2]:
  /// the sway and yaw rows of M'^-1 folded into the coefficients of the lateral monomials.
  std::array<double, lateral_terms> sway_rate_;
  std::array<double, lateral_terms> yaw_rate_;
};

static_assert(Vessel<Mariner> && VesselTakesPose<Mariner>);

}  // namespace trackline
