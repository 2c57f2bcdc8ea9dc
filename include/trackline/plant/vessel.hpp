#pragma once
/// @file
/// What the closed loop needs of a vessel model (docs/architecture.md, "Concepts"): a state
/// that RK4 can integrate, its time derivative under a rudder angle and an environment, and
/// the pose it reports. The Nomoto vessel (plant/nomoto.hpp) is the first model.

#include <cmath>
#include <concepts>

#include "trackline/core/pose.hpp"
#include "trackline/core/rk4.hpp"

namespace trackline {

/// The environment's action on the vessel at one instant: the lumped yaw-channel
/// acceleration (the paper's uncertainty eta(t) of model.md M4, plus the wave-induced yaw)
/// and the sea current. Every vessel model takes it the same way: the yaw acceleration is
/// added to r', and the current moves the water the hull moves through (model.md M43; docs/vessels.md M51c).
struct EnvironmentSample {
  double yaw_acceleration = 0.0;  ///< eta [rad/s^2] (model.md M3-M4), waves included
  double current_north = 0.0;     ///< the current's velocity, earth frame, north [m/s]
  double current_east = 0.0;      ///< the current's velocity, earth frame, east [m/s]
  /// What the sensors add to the truth at this instant (model.md M48-M49): the vessel never
  /// sees it, only the controller's measurement (sim/closed_loop.hpp).
  struct MeasurementError {
    double north = 0.0;     ///< position noise, north [m]
    double east = 0.0;      ///< position noise, east [m]
    double heading = 0.0;   ///< heading noise plus the wave-frequency heading [rad]
    double yaw_rate = 0.0;  ///< yaw-rate noise [rad/s]
  } measurement_error{};

  /// True when there is a current (either component nonzero).
  [[nodiscard]] constexpr bool has_current() const noexcept { return current_north != 0.0 || current_east != 0.0; }
};

/// Sets `pose`'s velocity, course and speed over ground from the velocity through the water
/// in the earth frame, (`water_north`, `water_east`) [m/s], and the current of `environment`
/// (model.md M43; docs/vessels.md M51c): v_ground = v_water + V_c, chi = psi + beta with the drift angle
/// beta = atan2 of v_ground's components across and along the heading, so that chi is
/// unwrapped like psi. Needs pose.heading, cos_heading and sin_heading.
inline void set_ground_track(Pose& pose, double water_north, double water_east,
                             const EnvironmentSample& environment) noexcept {
  pose.velocity_north = water_north + environment.current_north;
  pose.velocity_east = water_east + environment.current_east;
  const double along = pose.cos_heading * pose.velocity_north + pose.sin_heading * pose.velocity_east;
  const double across = pose.cos_heading * pose.velocity_east - pose.sin_heading * pose.velocity_north;
  pose.course = pose.heading + std::atan2(across, along);
  pose.speed = std::hypot(pose.velocity_north, pose.velocity_east);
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

}  // namespace trackline
