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
/// frame, and the actual rudder angle; T the scalar (double, or lanes: core/lanes.hpp).
template <class T>
struct BasicMarinerState {
  static constexpr std::size_t size = 7;
  T u = 0.0;      ///< surge velocity through the water [m/s], total (not u - U0)
  T v = 0.0;      ///< sway velocity through the water [m/s], positive to starboard
  T r = 0.0;      ///< yaw rate [rad/s], positive clockwise seen from above
  T x = 0.0;      ///< north position [m]
  T y = 0.0;      ///< east position [m]
  T psi = 0.0;    ///< heading [rad], clockwise from north, not wrapped
  T delta = 0.0;  ///< actual rudder angle [rad], trackline's sign (> 0 turns to starboard)

  /// The parts RK4 steps (core/rk4.hpp), in declaration order.
  static constexpr std::array<T BasicMarinerState::*, size> components{
      &BasicMarinerState::u, &BasicMarinerState::v,   &BasicMarinerState::r,    &BasicMarinerState::x,
      &BasicMarinerState::y, &BasicMarinerState::psi, &BasicMarinerState::delta};

  /// Component i in the order u, v, r, x, y, psi, delta (tests and tools, not the loop).
  [[nodiscard]] T& operator[](std::size_t i) noexcept { return state_component(*this, i); }
  [[nodiscard]] T operator[](std::size_t i) const noexcept { return state_component(*this, i); }
};
using MarinerState = BasicMarinerState<double>;

/// 0 when every field is finite (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const MarinerState& s) noexcept {
  return (s.u * 0.0 + s.v * 0.0 + s.r * 0.0 + s.x * 0.0) + (s.y * 0.0 + s.psi * 0.0 + s.delta * 0.0);
}

/// The Mariner's per-stage arithmetic (pose, derivative and servo, M51), generic over the
/// scalar: Mariner is its double form; the lane form is packed from N Mariners
/// (core/lanes.hpp), each lane the double computation of its ship.
template <class T>
class MarinerKernel {
 public:
  using State = BasicMarinerState<T>;
  using Scalar = T;
  static constexpr double length = 160.93;  ///< L [m], length between perpendiculars
  static constexpr std::size_t surge_terms = 10;
  static constexpr std::size_t lateral_terms = 15;

  /// The pose: heading, yaw rate, and the velocity over ground = R(psi) (u, v) + V_c (M51c).
  /// The course includes the drift angle (chi = psi + atan2(v, u) in still water).
  [[nodiscard, gnu::always_inline]] BasicPose<T> pose(const State& s,
                                                      const BasicEnvironmentSample<T>& environment) const noexcept {
    // Its sqrt of the speed through the water is derivative()'s, which then reuses it.
    return pose_through_water(s.x, s.y, s.psi, s.r, s.u, s.v, environment);
  }

  /// Time derivative of the state for the rudder command `rudder_command` [rad] (the servo's
  /// input; the servo limits it) in `environment` at time t [s], with `pose` = pose(s,
  /// environment) already computed (M51). Always inlined: the batch engine's instruction-set
  /// entries must inline every function that takes lanes (sim/batch.hpp), and GCC 12 left this
  /// one out of line there once (an IPA-SRA clone of baseline code, called from AVX2 code with
  /// the vectors in the wrong registers: tests/unit/test_batch.cpp caught it).
  [[nodiscard, gnu::always_inline]] State derivative(const State& s, const BasicPose<T>& pose, T rudder_command,
                                                     const BasicEnvironmentSample<T>& environment,
                                                     T /*t*/) const noexcept {
    using std::sqrt;  // and trackline's for lanes, by argument-dependent lookup
    const T speed_squared = s.u * s.u + s.v * s.v;
    // U through the water [m/s]: pose() computed the same sqrt when there is no current.
    const auto current = environment.has_current();
    const T speed = !any(current) ? pose.speed : select(current, sqrt(speed_squared), pose.speed);
    const T inverse_speed = 1.0 / speed;
    // Nondimensional (prime-system) states: u' = (u - U0)/U, v' = v/U, r' = r L/U.
    const T du = (s.u - speed_) * inverse_speed;
    const T v = s.v * inverse_speed;
    const T r = s.r * length * inverse_speed;
    // THE rudder sign mapping (one place): the published derivatives use the hydrodynamic
    // sign, in which a positive rudder gives a negative yaw moment (N_delta < 0); trackline's
    // positive rudder turns to starboard. MSS does the same with delta_c = -ui.
    const T d = -s.delta;

    const T du2 = du * du, v2 = v * v, d2 = d * d;
    const std::array<T, surge_terms> surge{du, du2, du2 * du, v2, r * r, r * v, d2, du * d2, v * d, du * v * d};
    const std::array<T, lateral_terms> lateral{v,      r,       v2 * v, v2 * r, v * du, r * du, d,  d2 * d,
                                               du * d, du2 * d, v * d2, v2 * d, 1.0,    du,     du2};
    const T u_rate = dot<surge_terms>(surge_rate_.data(), surge.data()) * speed_squared;
    const T v_rate = dot<lateral_terms>(sway_rate_.data(), lateral.data()) * speed_squared;
    const T r_rate =
        dot<lateral_terms>(yaw_rate_.data(), lateral.data()) * speed_squared + environment.yaw_acceleration;
    return State{
        u_rate, v_rate, r_rate, pose.velocity_north, pose.velocity_east, s.r, rudder_rate(rudder_command, s.delta)};
  }

  /// The servo (M51d, plant/rudder_servo.hpp): delta' = clamp((clamp(delta_c, ±max_rudder) -
  /// delta)/T_delta, ±max_rudder_rate) [rad/s].
  [[nodiscard, gnu::always_inline]] T rudder_rate(T rudder_command, T delta) const noexcept {
    return servo_.rate(rudder_command, delta);
  }

  /// The actual rudder angle [rad] (trackline's sign): the yaw input the servo delivers
  /// (plant/vessel.hpp, yaw_input_of).
  [[nodiscard]] T yaw_input(const State& s) const noexcept { return s.delta; }

 protected:
  T speed_ = 0.0;  ///< U0 [m/s]
  RudderServoKernel<T> servo_;
  /// X'-coefficients times 1/(m11' L) [1/m]: u_rate = U^2 sum_k surge_rate_k monomial_k.
  std::array<T, surge_terms> surge_rate_{};
  /// (m33' Y'_k - m23' N'_k)/(det' L) [1/m] and (-m32' Y'_k + m22' N'_k)/(det' L^2) [1/m^2]:
  /// the sway and yaw rows of M'^-1 folded into the coefficients of the lateral monomials.
  std::array<T, lateral_terms> sway_rate_{};
  std::array<T, lateral_terms> yaw_rate_{};

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&MarinerKernel::speed_, &MarinerKernel::servo_, &MarinerKernel::surge_rate_,
                                         &MarinerKernel::sway_rate_, &MarinerKernel::yaw_rate_};
};

/// The Mariner-class cargo ship (docs/vessels.md, M51). Construct once (validates and
/// precomputes every state-independent combination of coefficients), then call `pose` and
/// `derivative` freely: both are noexcept, allocation-free and O(1).
class Mariner : public MarinerKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = MarinerKernel<S>;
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

  /// @throws ParameterError if `params` breaks MarinerParams::validate.
  explicit Mariner(const MarinerParams& params) : Mariner(Validated<MarinerParams>(params, "vessel.mariner")) {}
  /// From parameters already checked (a validated scenario's `vessel.mariner`): no check.
  explicit Mariner(const Validated<MarinerParams>& params) noexcept;

  using MarinerKernel::pose;
  /// The pose in still water.
  [[nodiscard]] Pose pose(const State& s) const noexcept { return pose(s, EnvironmentSample{}); }
  /// Position, heading and yaw rate only (course, speed, direction cosines and velocities
  /// NaN): what a switching function needs, without trigonometry (like Nomoto::position).
  [[nodiscard]] Pose position(const State& s) const noexcept { return position_only(s.x, s.y, s.psi, s.r); }

  using MarinerKernel::derivative;
  /// derivative() computing the pose itself.
  [[nodiscard]] State derivative(const State& s, double rudder_command, const EnvironmentSample& environment,
                                 double t) const noexcept {
    return derivative(s, pose(s, environment), rudder_command, environment, t);
  }

  /// Straight running at U0 from the start's position, heading and yaw rate: u = U0, v = 0,
  /// rudder 0.
  [[nodiscard]] State initial_state(const VesselState& start) const noexcept {
    return State{params_.speed, 0.0, start.r, start.x, start.y, start.psi, 0.0};
  }

  /// The servo's angle and rate bounds, as the loop applies them to the command (RudderServo::limits).
  [[nodiscard]] RudderLimits rudder_limits() const noexcept { return servo_.limits(); }

  /// The largest stable RK4 step: the tightest of the servo pole 1/T_delta and the surge and
  /// sway-yaw modes linearised about straight running at U0 (docs/vessels.md).
  [[nodiscard]] static StepBound step_bound(const Params& params) noexcept;

  [[nodiscard]] const MarinerParams& params() const noexcept { return params_; }

 private:
  MarinerParams params_;
};

static_assert(Vessel<Mariner> && VesselTakesPose<Mariner>);

}  // namespace trackline
