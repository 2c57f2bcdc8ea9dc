#pragma once
/// @file
/// The true vessel: planar kinematics and the nonlinear Nomoto yaw model with the
/// yaw-channel uncertainty eta (paper eq. 2-4, model.md M1-M4). Stateless: the simulator
/// owns time and state. The first model of the Vessel concept (plant/vessel.hpp).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/finite.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/core/yaw_input.hpp"
#include "trackline/plant/vessel.hpp"

namespace trackline {

/// The Nomoto vessel's state: pose and yaw rate in the earth-fixed frame of paper Figure 1;
/// generic over the scalar (core/lanes.hpp: one case per lane).
template <class T>
struct BasicVesselState {
  static constexpr std::size_t size = 4;
  T x = 0.0;    ///< along-track (north) position [m]
  T y = 0.0;    ///< across-track (east) position [m]
  T psi = 0.0;  ///< heading = course (drift angle neglected, paper eq. 2) [rad]
  T r = 0.0;    ///< yaw rate [rad/s]

  /// The parts RK4 steps (core/rk4.hpp), in declaration order.
  static constexpr std::array<T BasicVesselState::*, size> components{&BasicVesselState::x, &BasicVesselState::y,
                                                                      &BasicVesselState::psi, &BasicVesselState::r};

  /// Component i in the order x, y, psi, r (for tests and tools, not the loop).
  [[nodiscard]] T& operator[](std::size_t i) noexcept { return state_component(*this, i); }
  [[nodiscard]] T operator[](std::size_t i) const noexcept { return state_component(*this, i); }
};

/// VesselState's fields (core/fields.hpp): the scenario's `initial` section, each finite.
[[nodiscard]] constexpr auto fields(std::type_identity<VesselState>) noexcept {
  return std::tuple{
      number<&VesselState::x>({.unit = "m", .doc = "along-track (north) position", .source = "paper Table 1"}),
      number<&VesselState::y>({.unit = "m", .doc = "across-track (east) position", .source = "paper Table 1"}),
      number<&VesselState::psi>({.unit = "rad",
                                 .range = signed_angle_range,
                                 .doc = "heading ψ",
                                 .source = "paper Table 1",
                                 .extra_rule = "; wrapped into [−π, π] with a warning if |ψ| > π"}),
      number<&VesselState::r>(
          {.unit = "rad/s", .range = Range::finite(), .doc = "yaw rate r", .source = "paper Table 1"}),
  };
}

/// 0 when every field is finite (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const VesselState& s) noexcept {
  return s.x * 0.0 + s.y * 0.0 + s.psi * 0.0 + s.r * 0.0;
}

/// The Nomoto vessel's per-stage arithmetic (pose and derivative, model.md M1-M4), generic
/// over the scalar: Nomoto is its double form; its lane form is packed from N Nomotos
/// (core/lanes.hpp, pack_lane), each lane the double computation of its case.
template <class T>
class NomotoKernel {
 public:
  using State = BasicVesselState<T>;
  using Scalar = T;

  /// The pose: the hull moves through the water at U_n along its heading (no drift, paper
  /// eq. 2), and the current adds to that over ground (model.md M43; docs/vessels.md M51c).
  /// Without current the course is the heading and the speed U_n exactly.
  [[nodiscard]] BasicPose<T> pose(const State& s, const BasicEnvironmentSample<T>& environment) const noexcept {
    const auto [sn, c] = math::sincos(s.psi);
    BasicPose<T> p{s.x, s.y, s.psi, s.r, s.psi, speed_, c, sn, speed_ * c, speed_ * sn};
    const auto current = environment.has_current();
    if (any(current)) {
      BasicPose<T> drifted = p;
      set_ground_track(drifted, p.velocity_north, p.velocity_east, environment);
      p = select_pose(current, drifted, p);
    }
    return p;
  }

  /// The same with the pose of `s` in `environment` already computed (its velocity over
  /// ground).
  [[nodiscard]] State derivative(const State& s, const BasicPose<T>& pose, T rudder,
                                 const BasicEnvironmentSample<T>& environment, T /*t*/) const noexcept {
    return State{pose.velocity_north, pose.velocity_east, s.r,
                 yaw_acceleration(s.r, rudder, environment.yaw_acceleration)};
  }

  /// Time derivative of the state for rudder delta [rad] in `environment` at time t [s]
  /// (model.md M1-M4, paper eq. 4; the current drifts the kinematics, model.md M43).
  [[nodiscard]] State derivative(const State& s, T rudder, const BasicEnvironmentSample<T>& environment,
                                 T t) const noexcept {
    return derivative(s, pose(s, environment), rudder, environment, t);
  }

  /// r' = f2(r) + b delta + eta [rad/s^2] (model.md M3), with 1/T and b = K/T computed
  /// once: two divisions fewer per stage, which sit on the step's critical path.
  [[nodiscard]] T yaw_acceleration(T r, T rudder, T eta) const noexcept {
    return -(r + alpha_ * r * r * r) * inverse_T_ + rudder_effectiveness_ * rudder + eta;
  }

 protected:
  T speed_ = 0.0;                 ///< U_n [m/s]
  T alpha_ = 0.0;                 ///< alpha [s^2/rad^2]
  T inverse_T_ = 0.0;             ///< 1/T [1/s]
  T rudder_effectiveness_ = 0.0;  ///< b = K/T [1/s^2]

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&NomotoKernel::speed_, &NomotoKernel::alpha_, &NomotoKernel::inverse_T_,
                                         &NomotoKernel::rudder_effectiveness_};
};

/// The nonlinear Nomoto plant. Construct once (validates), then call `derivative` freely.
class Nomoto : public NomotoKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = NomotoKernel<S>;
  using Params = NomotoParams;
  /// The scenario's `vessel.type` (the vessel registry, plant/vessel_type.hpp).
  static constexpr std::string_view name = "nomoto";
  /// Its keys sit at the `vessel` section's top level (`vessel.K`).
  static constexpr FieldDoc section{.doc = "the paper's nonlinear first-order Nomoto model (vessel.type nomoto)",
                                    .source = "model.md M3, paper eq. 3-4"};
  /// ns per RK4 step of a run without a controller (output/cost.hpp; docs/reliability.md
  /// section 17: the measured rate times 1.25, rounded up to 50 ns).
  static constexpr double step_cost_ns = 250.0;
  /// Its yaw input: the rudder angle delta [rad] (core/yaw_input.hpp).
  static constexpr YawInput steered_by = rudder_angle_input;
  /// U_n [m/s].
  [[nodiscard]] static double start_speed(const NomotoParams& params) noexcept { return params.speed; }
  /// The vessel is its own design model (plant/vessel.hpp, VesselWithDesignModel).
  [[nodiscard]] static NomotoParams design_model(const NomotoParams& params) noexcept { return params; }
  using State = VesselState;

  /// @throws ParameterError if `params` breaks NomotoParams::validate.
  explicit Nomoto(const NomotoParams& params) : Nomoto(Validated<NomotoParams>(params, "vessel")) {}
  /// From parameters already checked (a validated scenario's `vessel`): no check.
  explicit Nomoto(const Validated<NomotoParams>& params) noexcept;

  using NomotoKernel::derivative;
  using NomotoKernel::pose;
  /// The pose in still water.
  [[nodiscard]] Pose pose(const State& s) const noexcept { return pose(s, EnvironmentSample{}); }
  /// The pose without its direction cosines (NaN): what a switching function needs (position
  /// and heading), without the sincos call of pose() (plant/vessel.hpp, SwitchingPath).
  [[nodiscard]] Pose position(const State& s) const noexcept {
    constexpr double unset = std::numeric_limits<double>::quiet_NaN();
    return Pose{s.x, s.y, s.psi, s.r, s.psi, params_.speed, unset, unset, unset, unset};
  }

  /// derivative() with the uncertainty eta [rad/s^2] given directly.
  [[nodiscard]] State derivative(const State& s, double rudder, double eta) const noexcept {
    return derivative(s, rudder, EnvironmentSample{eta}, 0.0);
  }

  [[nodiscard]] const NomotoParams& params() const noexcept { return params_; }

  /// The RK4 step bound of the open-loop yaw pole 1/T (model.md section 5.1): 2.7853 T [s].
  /// It acts whenever the rudder saturates or the design model differs from the vessel.
  [[nodiscard]] static StepBound step_bound(const NomotoParams& params) noexcept;

 private:
  NomotoParams params_;
};

static_assert(Vessel<Nomoto> && VesselTakesPose<Nomoto>);

}  // namespace trackline
