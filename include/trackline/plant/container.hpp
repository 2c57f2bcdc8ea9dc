#pragma once
/// @file
/// The high-speed container ship of Son & Nomoto (1981/82), L = 175 m: nonlinear
/// surge-sway-yaw manoeuvring model with the roll it couples (p, phi), the propeller and
/// shaft dynamics and the rudder servo, as in Fossen (2021, Handbook of Marine Craft
/// Hydrodynamics and Motion Control, 2nd ed.) and MSS (revision 736a3d1, container.m).
/// docs/vessels.md, equation M52. A model of the Vessel concept (plant/vessel.hpp).
///
/// Conventions are trackline's (paper Figure 1): x north, y east, psi clockwise from north,
/// a positive rudder angle turns the ship to starboard (container.m's sign already is), roll
/// positive starboard down. The velocities of the state are relative to the water; the current
/// only enters the kinematics.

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
#include "trackline/core/math.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/yaw_input.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/rudder_servo.hpp"
#include "trackline/plant/vessel.hpp"

namespace trackline {

/// The shaft's limit [rpm] (MSS container.m): the upper bound of `shaft_speed`. MSS
/// saturates the command there; a fixed command beyond it would be silently replaced, so it
/// is refused.
inline constexpr double container_max_shaft_speed = 160.0;

/// The container ship's shaft command and its rudder servo.
struct ContainerParams {
  /// Commanded shaft speed n_c [rpm], held fixed (70 rpm as MSS's SIMcontainer.m), in the
  /// table's range. Sets the straight-running speed (7.33 m/s at 70).
  double shaft_speed = 70.0;
  /// The rudder servo (MSS container.m): |delta| <= 10 deg, |delta'| <= 5 deg/s, T_delta = 1 s.
  RudderServoParams servo{.max_rudder = 10.0 * std::numbers::pi / 180.0,
                          .max_rudder_rate = 5.0 * std::numbers::pi / 180.0,
                          .rudder_time_constant = 1.0};
  /// Surge speed u at t = 0 [m/s]: 0 starts at the steady straight-running speed of
  /// shaft_speed (7.33 m/s at 70 rpm); MSS's SIMcontainer.m starts at 7 m/s and accelerates.
  double start_speed = 0.0;

  /// Throws `ParameterError` naming `where`.key unless every field is in its table's range
  /// and the shaft speed gives a straight-running speed (the rule `steady_speed_of`).
  void validate(const char* where = "ContainerParams") const;
};

/// ContainerParams' fields (core/fields.hpp): the shaft, the servo's keys at this level, the
/// start.
[[nodiscard]] constexpr auto fields(std::type_identity<ContainerParams>) noexcept {
  return std::tuple{
      number<&ContainerParams::shaft_speed>(
          {.unit = "rpm",
           .range = Range::positive().at_most(container_max_shaft_speed).because_above("the shaft's limit"),
           .doc = "commanded shaft speed n_c, held fixed",
           .source = "MSS SIMcontainer.m (n_c = 70)",
           .extra_rule = " (the upper bound: the shaft's limit)"}),
      embed<&ContainerParams::servo>(),
      number<&ContainerParams::start_speed>({.unit = "m/s",
                                             .range = Range::between(1.0, 15.0).or_zero().because_outside(
                                                 "0 is the shaft's steady speed; the model's forces divide by the "
                                                 "speed, so a crawl is outside its range"),
                                             .doc = "surge speed u at t = 0; 0 = the steady speed of `shaft_speed`",
                                             .source = "library: steady; MSS SIMcontainer.m starts at 7"}),
  };
}

/// The container ship's state: body velocities through the water, pose, roll, the actual
/// rudder and the shaft speed.
struct ContainerState {
  static constexpr std::size_t size = 10;
  double u = 0.0;      ///< surge velocity through the water [m/s]
  double v = 0.0;      ///< sway velocity through the water [m/s], positive to starboard
  double r = 0.0;      ///< yaw rate about the body z axis [rad/s]
  double x = 0.0;      ///< north position [m]
  double y = 0.0;      ///< east position [m]
  double psi = 0.0;    ///< heading [rad], clockwise from north, not wrapped
  double p = 0.0;      ///< roll rate [rad/s]
  double phi = 0.0;    ///< roll angle [rad], positive starboard down
  double delta = 0.0;  ///< actual rudder angle [rad], > 0 turns to starboard
  double n = 0.0;      ///< shaft speed [rpm], > 0 (the propeller model needs it)

  /// The parts RK4 steps (core/rk4.hpp), in declaration order.
  static constexpr std::array<double ContainerState::*, size> components{
      &ContainerState::u,   &ContainerState::v, &ContainerState::r,   &ContainerState::x,     &ContainerState::y,
      &ContainerState::psi, &ContainerState::p, &ContainerState::phi, &ContainerState::delta, &ContainerState::n};

  /// Component i in the order u, v, r, x, y, psi, p, phi, delta, n (tests and tools).
  [[nodiscard]] double& operator[](std::size_t i) noexcept { return state_component(*this, i); }
  [[nodiscard]] double operator[](std::size_t i) const noexcept { return state_component(*this, i); }
};

/// 0 when every field is finite (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const ContainerState& s) noexcept {
  return (s.u * 0.0 + s.v * 0.0 + s.r * 0.0 + s.x * 0.0 + s.y * 0.0) +
         (s.psi * 0.0 + s.p * 0.0 + s.phi * 0.0 + s.delta * 0.0 + s.n * 0.0);
}

/// The container ship (docs/vessels.md, M52). Construct once (validates, precomputes the
/// coefficient combinations and the straight-running speed), then call `pose` and
/// `derivative` freely: noexcept, allocation-free, O(1). The model needs U > 0 and n > 0,
/// as MSS's does (it stops there with an error; here the rates turn non-finite, which the
/// runner reports as a numerical failure).
class Container {
 public:
  using Params = ContainerParams;
  /// The scenario's `vessel.type` (the vessel registry, plant/vessel_type.hpp).
  static constexpr std::string_view name = "container";
  /// Its keys: `vessel.container.*`.
  static constexpr FieldDoc section{.key = "container",
                                    .doc = "the container ship (vessel.type container)",
                                    .source = "docs/vessels.md M52; Son and Nomoto (1981)"};
  /// The key of its servo's angle bound in its Params (a manoeuvre trial is bounded by it).
  static constexpr std::string_view max_rudder_key = "max_rudder";
  /// ns per RK4 step of a run without a controller (output/cost.hpp; docs/reliability.md
  /// section 17: the measured rate times 1.25, rounded up to 50 ns).
  static constexpr double step_cost_ns = 1150.0;
  /// Its yaw input: the rudder angle delta [rad] (core/yaw_input.hpp).
  static constexpr YawInput steered_by = rudder_angle_input;
  /// The start speed, or the steady speed of the shaft when none is given [m/s].
  [[nodiscard]] static double start_speed(const ContainerParams& params) {
    return params.start_speed > 0.0 ? params.start_speed : steady_speed_of(params);
  }
  using State = ContainerState;

  static constexpr double length = 175.0;           ///< L [m]
  static constexpr double max_shaft_speed = container_max_shaft_speed;  ///< shaft limit [rpm] (MSS container.m)

  /// @throws ParameterError if `params` breaks ContainerParams::validate (which refuses a
  /// shaft speed without a straight-running speed).
  explicit Container(const ContainerParams& params)
      : Container(Validated<ContainerParams>(params, "vessel.container")) {}
  /// From parameters already checked (a validated scenario's `vessel.container`): no check.
  explicit Container(const Validated<ContainerParams>& params) noexcept : Container(*params, Unchecked{}) {}

  /// The pose: heading, yaw rate, and the velocity over ground R(psi) (u, v cos phi) + V_c
  /// (M52c; the sway is seen through the roll). Course chi = psi + atan2(v cos phi, u) in
  /// still water.
  [[nodiscard]] Pose pose(const State& s, const EnvironmentSample& environment) const noexcept {
    return pose_through_water(s.x, s.y, s.psi, s.r, s.u, s.v * math::cos(s.phi), environment);
  }
  /// The pose in still water.
  [[nodiscard]] Pose pose(const State& s) const noexcept { return pose(s, EnvironmentSample{}); }
  /// Position, heading and yaw rate only (the rest NaN), without trigonometry.
  [[nodiscard]] Pose position(const State& s) const noexcept { return position_only(s.x, s.y, s.psi, s.r); }

  /// Time derivative of the state for the rudder command `rudder_command` [rad] (the servo
  /// limits it) in `environment` at time t [s], with `pose` = pose(s, environment) (M52).
  [[nodiscard]] State derivative(const State& s, const Pose& pose, double rudder_command,
                                 const EnvironmentSample& environment, double t) const noexcept;

  /// derivative() computing the pose itself.
  [[nodiscard]] State derivative(const State& s, double rudder_command, const EnvironmentSample& environment,
                                 double t) const noexcept {
    return derivative(s, pose(s, environment), rudder_command, environment, t);
  }

  /// The servo (M52f, plant/rudder_servo.hpp): delta' = clamp((clamp(delta_c, ±max_rudder) -
  /// delta)/T_delta, ±max_rudder_rate) [rad/s].
  [[nodiscard]] double rudder_rate(double rudder_command, double delta) const noexcept {
    return servo_.rate(rudder_command, delta);
  }

  /// The shaft (M52e): n' = 60 (n_c - n)/T_m [rpm/s], T_m = 5.65/n [s] with n in rev/s above
  /// 0.3 rev/s, else 18.83 s.
  [[nodiscard]] double shaft_rate(double n) const noexcept {
    const double revolutions = n * (1.0 / 60.0);  // [rev/s]
    const double inverse_time_constant = revolutions > 0.3 ? revolutions * (1.0 / 5.65) : 1.0 / 18.83;
    return (params_.shaft_speed - n) * inverse_time_constant;
  }

  /// The nondimensional forces and moments (scaled by rho/2 L^2 U^2 and rho/2 L^3 U^2) of
  /// M52b at state `s`, without the inertia; for the straight-running root and tests.
  struct Forces {
    double X, Y, K, N;
  };
  [[nodiscard]] Forces forces(const State& s) const noexcept;

  /// Straight running at the commanded shaft speed from the start's position, heading and
  /// yaw rate: u = steady_speed(), v = p = phi = 0, rudder 0, n = shaft_speed.
  [[nodiscard]] State initial_state(const VesselState& start) const noexcept {
    const double u = params_.start_speed > 0.0 ? params_.start_speed : steady_speed_;
    return State{u, 0.0, start.r, start.x, start.y, start.psi, 0.0, 0.0, 0.0, params_.shaft_speed};
  }

  /// The surge speed [m/s] at which X = 0 in straight running at n = shaft_speed (found in
  /// the constructor by bisection on the model's own X).
  [[nodiscard]] double steady_speed() const noexcept { return steady_speed_; }

  /// The servo's angle and rate bounds, as the loop applies them to the command (RudderServo::limits).
  [[nodiscard]] RudderLimits rudder_limits() const noexcept { return servo_.limits(); }

  /// The actual rudder angle [rad].: the yaw input the servo delivers (plant/vessel.hpp, yaw_input_of).
  [[nodiscard]] double yaw_input(const State& s) const noexcept { return s.delta; }

  /// The largest stable RK4 step: the tightest of the servo pole 1/T_delta, the shaft pole
  /// and the surge, sway-yaw and roll modes linearised about straight running at the steady
  /// speed (docs/vessels.md). Needs valid params.
  [[nodiscard]] static StepBound step_bound(const Params& params) noexcept;

  [[nodiscard]] const ContainerParams& params() const noexcept { return params_; }

  /// The steady straight-running speed of `params`' shaft [m/s], NaN when it has none
  /// (ContainerParams::validate refuses that); `params` need only be in their ranges.
  [[nodiscard]] static double steady_speed_of(const Params& params) noexcept {
    return Container(params, Unchecked{}).steady_speed();
  }

  static constexpr std::size_t lateral_terms = 15;

 private:
  struct Unchecked {};
  Container(const ContainerParams& params, Unchecked) noexcept;
  /// X, Y, K, N and the pieces derivative() also needs.
  struct Loads;
  [[nodiscard]] Loads loads(const State& s, double inverse_speed) const noexcept;

  ContainerParams params_;
  RudderServo servo_;
  /// The lateral monomials' coefficients with the rows of M^-1 and the scaling to
  /// dimensional rates folded in: sway [1/m], yaw and roll [1/m^2] (times U^2).
  std::array<double, lateral_terms> sway_rate_;
  std::array<double, lateral_terms> yaw_rate_;
  std::array<double, lateral_terms> roll_rate_;
  std::array<double, lateral_terms> Y_, K_, N_;  ///< the lateral coefficients themselves (forces())
  double steady_speed_ = 0.0;                    ///< [m/s]
};

static_assert(Vessel<Container> && VesselTakesPose<Container>);

}  // namespace trackline
