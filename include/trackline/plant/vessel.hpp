#pragma once
/// @file
/// What the closed loop needs of a vessel model (docs/architecture.md, "Concepts"): a state
/// that RK4 can integrate, its time derivative under a rudder angle and an environment, and
/// the pose it reports. The Nomoto vessel (plant/nomoto.hpp) is the first model.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>

#include "trackline/core/lanes.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/pose.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/surge.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

template <class T>
struct BasicVesselState;  // plant/nomoto.hpp: the pose and yaw rate a scenario starts from
using VesselState = BasicVesselState<double>;

/// The environment's action on the vessel at one instant: the lumped yaw-channel
/// acceleration (the paper's uncertainty eta(t) of model.md M4, plus the wave-induced yaw)
/// and the sea current. Every vessel model takes it the same way: the yaw acceleration is
/// added to r', and the current moves the water the hull moves through (model.md M43; docs/vessels.md M51c).
template <class T>
struct BasicEnvironmentSample {
  T yaw_acceleration = 0.0;  ///< eta [rad/s^2] (model.md M3-M4), waves included
  T current_north = 0.0;     ///< the current's velocity, earth frame, north [m/s]
  T current_east = 0.0;      ///< the current's velocity, earth frame, east [m/s]
  /// What the sensors add to the truth at this instant (model.md M48-M49): the vessel never
  /// sees it, only the controller's measurement (sim/closed_loop.hpp).
  struct MeasurementError {
    T north = 0.0;     ///< position noise, north [m]
    T east = 0.0;      ///< position noise, east [m]
    T heading = 0.0;   ///< heading noise plus the wave-frequency heading [rad]
    T yaw_rate = 0.0;  ///< yaw-rate noise [rad/s]
  } measurement_error{};

  /// True when there is a current (either component nonzero); lane by lane for lanes.
  [[nodiscard]] constexpr MaskOf<T> has_current() const noexcept { return current_north != 0.0 || current_east != 0.0; }
};
using EnvironmentSample = BasicEnvironmentSample<double>;

/// Sets `pose`'s velocity, course and speed over ground from the velocity through the water
/// in the earth frame, (`water_north`, `water_east`) [m/s], and the current of `environment`
/// (model.md M43; docs/vessels.md M51c): v_ground = v_water + V_c, chi = psi + beta with the drift angle
/// beta = atan2 of v_ground's components across and along the heading, so that chi is
/// unwrapped like psi. Needs pose.heading, cos_heading and sin_heading.
template <class T>
inline void set_ground_track(BasicPose<T>& pose, T water_north, T water_east,
                             const BasicEnvironmentSample<T>& environment) noexcept {
  pose.velocity_north = water_north + environment.current_north;
  pose.velocity_east = water_east + environment.current_east;
  const T along = pose.cos_heading * pose.velocity_north + pose.sin_heading * pose.velocity_east;
  const T across = pose.cos_heading * pose.velocity_east - pose.sin_heading * pose.velocity_north;
  pose.course = pose.heading + math::atan2(across, along);
  pose.speed = math::hypot(pose.velocity_north, pose.velocity_east);
}

/// The pose of a vessel at (x, y) [m] with heading psi [rad] and yaw rate r [rad/s] that
/// moves with surge `surge` and sway `sway` [m/s] through the water (body frame), in
/// `environment`: velocity over ground R(psi) (surge, sway) + V_c (docs/vessels.md M51c,
/// M52c). In still water the course is psi + atan2(sway, surge) and the speed
/// sqrt(surge² + sway²). The surface ships' pose(); a model with roll passes its sway as
/// seen in the horizontal plane.
/// Generic over the scalar: lanes with and without a current each get the double's pose.
template <class T>
[[nodiscard, gnu::always_inline]] inline BasicPose<T> pose_through_water(
    T x, T y, T psi, T r, T surge, T sway, const BasicEnvironmentSample<T>& environment) noexcept {
  const auto [sn, c] = math::sincos(psi);
  const T water_north = c * surge - sn * sway;
  const T water_east = sn * surge + c * sway;
  BasicPose<T> p{x, y, psi, r, 0.0, 0.0, c, sn, water_north, water_east};
  const auto current = environment.has_current();
  if (all(current)) {
    set_ground_track(p, water_north, water_east, environment);
    return p;
  }
  using std::sqrt;  // and trackline's for lanes, by argument-dependent lookup
  BasicPose<T> still = p;
  still.course = psi + math::atan2(sway, surge);
  still.speed = sqrt(surge * surge + sway * sway);
  if (!any(current)) return still;
  set_ground_track(p, water_north, water_east, environment);
  return select_pose(current, p, still);
}

/// Position (x, y) [m], heading psi [rad] and yaw rate r [rad/s] only, the rest NaN: what a
/// switching function needs, without trigonometry (a vessel's position()).
[[nodiscard]] inline Pose position_only(double x, double y, double psi, double r) noexcept {
  constexpr double unset = std::numeric_limits<double>::quiet_NaN();
  return Pose{x, y, psi, r, unset, unset, unset, unset, unset, unset};
}

/// A vessel model: stateless and const (the simulator owns time and state), with
/// - `State`: what RK4 integrates (std::array<double, N>, or a type with `axpy` and
///   `rk4_combine` overloads found by argument-dependent lookup, core/rk4.hpp);
/// - `pose(state, environment)`: the pose it reports (Pose), with the heading's cosine and
///   sine and the velocity, course and speed over ground in that environment's current;
/// - `derivative(state, rudder, environment, t)`: the state's rate for rudder angle
///   delta [rad] under `environment` at time t [s] (model.md M1-M4 for Nomoto).
/// Models may also take the pose already computed for this state,
/// `derivative(state, pose, rudder, environment, t)`, so that one stage computes its
/// trigonometry once; the closed loop uses that overload when it exists.
template <class V>
concept Vessel = requires(const V v, const typename V::State s, const EnvironmentSample env, double h) {
  { v.pose(s, env) } noexcept -> std::same_as<Pose>;
  { v.derivative(s, h, env, h) } noexcept -> std::same_as<typename V::State>;
  { axpy(s, h, s) } -> std::same_as<typename V::State>;
  { rk4_combine(s, h, s, s, s, s) } -> std::same_as<typename V::State>;
};

/// A vessel whose derivative can take the pose computed for the same state.
template <class V>
concept VesselTakesPose = Vessel<V> && requires(const V v, const typename V::State s, const Pose p,
                                                const EnvironmentSample env, double h) {
  { v.derivative(s, p, h, env, h) } noexcept -> std::same_as<typename V::State>;
};

// ---- a vessel's optional hooks ---------------------------------------------------------
// What a vessel model may offer beyond the concept, and what the closed loop assumes of a
// model that does not (each hook's default below). The registry's contract, RegisteredVessel
// (plant/vessel_type.hpp), adds the static members every registered model declares.

/// What a switching function is evaluated on: the vessel's `position(state)` (a pose without
/// its direction cosines: the Nomoto model's, no sincos) when it offers one, else its pose.
template <Vessel V>
[[nodiscard]] Pose switching_pose(const V& vessel, const typename V::State& state) noexcept {
  if constexpr (requires { { vessel.position(state) } noexcept -> std::same_as<Pose>; })
    return vessel.position(state);
  else
    return vessel.pose(state, EnvironmentSample{});
}

/// A vessel whose actuators have a state of their own (a rudder servo, propeller shafts), so
/// that the yaw input it has, `yaw_input(state)`, lags the command applied.
template <class V>
concept VesselWithActuatorState = Vessel<V> && requires(const V v, const typename V::State s) {
  { v.yaw_input(s) }
  noexcept->std::same_as<double>;
};

/// The yaw input the vessel's actuators deliver at vessel state `state`: the model's
/// yaw_input(state) (a rudder servo's angle [rad], the propellers' yaw moment [N m] at their
/// shaft speeds), or `applied` for a model whose input acts at once (Nomoto).
template <class V, class T>
[[nodiscard]] T yaw_input_of(const V& vessel, const typename V::State& state, T applied) noexcept {
  if constexpr (requires {
                  { vessel.yaw_input(state) }
                  noexcept->std::same_as<T>;
                })
    return vessel.yaw_input(state);
  else
    return applied;
}

/// What the vessel's steering can deliver of the yaw command `command` (after the loop's
/// limits): the model's delivered_yaw_input(command), or `command` itself. A thrust-steered
/// vessel's allocation clips shaft speeds, so the yaw moment it achieves can fall short of the
/// command (docs/vessels.md M53); that achieved value is what the controllers are told was
/// applied (their anti-windup and observers), as a ship's rudder limits are (model.md M20).
template <class V, class T>
[[nodiscard]] T delivered_yaw_input_of(const V& vessel, T command) noexcept {
  if constexpr (requires {
                  { vessel.delivered_yaw_input(command) }
                  noexcept->std::same_as<T>;
                })
    return vessel.delivered_yaw_input(command);
  else
    return command;
}

/// A vessel with a surge input a speed controller can command (model.md section 12;
/// docs/vessels.md, "Speed control"): its derivative under a surge force tau_X [N] beside
/// the yaw input, `derivative(state, yaw_input, surge_force, environment, t)`; its own surge
/// command when no speed controller runs (`surge_command()`, the Otter's
/// vessel.otter.surge_force); the surge speed the controller holds (`surge_speed(state)`,
/// over ground [m/s]); the surge model it designs with (`surge_model()`, M77-M78); the forces
/// its propulsion can reach (`surge_force_limits()`); and the surge force its allocation
/// delivers of a command beside a yaw moment (`delivered_surge_force(surge, yaw)`, M79).
/// A vessel without these hooks has no surge command from the loop (the ships' own surge
/// dynamics, the Nomoto model's constant speed).
template <class V>
concept VesselTakesSurge = Vessel<V> && requires(const V v, const typename V::State s, const EnvironmentSample env,
                                                 double h) {
  { v.derivative(s, h, h, env, h) } noexcept -> std::same_as<typename V::State>;
  { v.surge_command() } noexcept -> std::same_as<double>;
  { v.surge_speed(s) } noexcept -> std::same_as<double>;
  { v.surge_model() } noexcept -> std::same_as<SurgeModel>;
  { v.surge_force_limits() } noexcept -> std::same_as<SurgeForceLimits>;
  { v.delivered_surge_force(h, h) } noexcept -> std::same_as<double>;
  { v.delivered_yaw_input(h, h) } noexcept -> std::same_as<double>;
};

/// The vessel state a run of `vessel` starts from, given the scenario's `initial` pose and
/// yaw rate: the model's own initial_state(start) (a ship at its nominal speed, its rudder
/// amidships), or `start` itself for a model whose state it is (Nomoto).
template <Vessel V>
[[nodiscard]] typename V::State initial_state_of(const V& vessel, const VesselState& start) noexcept {
  if constexpr (requires { { vessel.initial_state(start) } noexcept -> std::same_as<typename V::State>; })
    return vessel.initial_state(start);
  else
    return start;
}

/// The rudder limits of a run on `vessel`: the scenario's `rudder` and, for a model with a
/// steering machine of its own (rudder_limits()), the tighter of the angle bounds, so that the
/// applied rudder the controller is told never exceeds what the servo can reach: without it
/// a controller's integrator or observer winds up against a saturated servo (model.md M20).
/// The servo's rate bound stays the servo's (docs/vessels.md M51d): the command it receives is
/// the controller's, as MSS's models receive theirs, and the lag it adds is a model error the
/// controllers do not know of.
template <Vessel V>
[[nodiscard]] RudderLimits rudder_limits_of(const V& vessel, const RudderLimits& scenario) noexcept {
  if constexpr (requires { { vessel.rudder_limits() } noexcept -> std::same_as<RudderLimits>; }) {
    const RudderLimits own = vessel.rudder_limits();
    return {std::min(own.max_angle, scenario.max_angle), scenario.max_rate};
  } else {
    return scenario;
  }
}

/// A vessel model that is a Nomoto model itself: `V::design_model(params)` is the design
/// model the controllers use when the scenario gives no controller.model. A model without it
/// needs a controller.model (fitted with `trackline identify`, docs/vessels.md).
template <class V>
concept VesselWithDesignModel = requires(const typename V::Params params) {
  { V::design_model(params) } noexcept -> std::same_as<NomotoParams>;
};

}  // namespace trackline
