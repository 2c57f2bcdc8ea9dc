#pragma once
/// @file
/// What the closed loop needs of a vessel model (docs/architecture.md, "Concepts"): a state
/// that RK4 can integrate, its time derivative under a rudder angle and an environment, and
/// the pose it reports. The Nomoto vessel (plant/nomoto.hpp) is the first model.

#include <concepts>

#include "trackline/core/pose.hpp"
#include "trackline/core/rk4.hpp"

namespace trackline {

/// The environment's action on the vessel at one instant. Today the lumped yaw-channel
/// uncertainty eta(t) of model.md M4; current and waves join it here, so that vessel models
/// take them without a change of signature.
struct EnvironmentSample {
  double yaw_acceleration = 0.0;  ///< eta [rad/s^2] (model.md M3-M4)
};

/// A vessel model: stateless and const (the simulator owns time and state), with
/// - `State`: what RK4 integrates (std::array<double, N>, or a type with `axpy` and
///   `rk4_combine` overloads found by argument-dependent lookup, core/rk4.hpp);
/// - `pose(state)`: the pose it reports (Pose), with the heading's cosine and sine;
/// - `derivative(state, rudder, environment, t)`: the state's rate for rudder angle
///   delta [rad] under `environment` at time t [s] (model.md M1-M4 for Nomoto).
/// Models may also take the pose already computed for this state,
/// `derivative(state, pose, rudder, environment, t)`, so that one stage computes its
/// trigonometry once; the closed loop uses that overload when it exists.
template <class V>
concept Vessel = requires(const V v, const typename V::State s, const EnvironmentSample env, double h) {
  { v.pose(s) } noexcept -> std::same_as<Pose>;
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
