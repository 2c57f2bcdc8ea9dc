#pragma once
/// @file
/// The closed loop as one ODE: plant (x, y, psi, r), the controller's internal states and the
/// metric integrals, integrated together by RK4 as the paper's continuous-time design
/// implies (model.md M21). The controller is evaluated in every RK4 stage.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include "trackline/control/controller.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

/// The environment a controller acts in: the true vessel, eta(t), the path and the rudder.
/// The ITAE scores the output w_e that the controller reports (ControlOutput::output_we).
struct Plant {
  Nomoto vessel;
  Disturbance disturbance;
  StraightLine path;
  RudderLimits rudder;
};

/// Controllers that can take sin(heading) from the caller, so the plant's trigonometry
/// serves both (each shared sub-expression computed once per stage).
template <class C>
concept TakesHeadingSine = requires(const C c, const Measurement m, const typename C::State s) {
  { c.evaluate(m, 0.0, s) } noexcept -> std::same_as<typename C::Evaluation>;
};

/// The stacked state of a closed loop with controller C: plant, controller, metric integrals.
/// A struct rather than one flat array, so the controller reads and writes its own part in
/// place (no copies per stage); RK4 works on it member by member (axpy / rk4_combine below).
template <class C>
struct LoopState {
  static constexpr std::size_t plant_size = 4;  ///< x, y, psi, r
  static constexpr std::size_t metric_size = 3;  ///< ITAE w_e, IAE y, ITAE y
  static constexpr std::size_t size = plant_size + C::state_size + metric_size;

  std::array<double, plant_size> vessel;
  typename C::State controller;
  std::array<double, metric_size> metrics;

  /// Flat access in the order vessel, controller, metrics (for tests and tools, not the loop).
  [[nodiscard]] double& operator[](std::size_t i) noexcept {
    if (i < plant_size) return vessel[i];
    if (i < plant_size + C::state_size) return controller[i - plant_size];
    return metrics[i - plant_size - C::state_size];
  }
  [[nodiscard]] double operator[](std::size_t i) const noexcept { return const_cast<LoopState&>(*this)[i]; }

  /// True when every component is finite: x * 0 is 0 for finite x and NaN for inf or NaN, so
  /// the sum is 0 exactly when all are finite.
  [[nodiscard]] bool finite() const noexcept {
    double probe = 0.0;
    for (double v : vessel) probe += v * 0.0;
    for (double v : controller) probe += v * 0.0;
    for (double v : metrics) probe += v * 0.0;
    return probe == 0.0;
  }
};

/// x + h d, member by member (the RK4 stage argument, model.md M21).
template <class C>
[[nodiscard]] LoopState<C> axpy(const LoopState<C>& x, double h, const LoopState<C>& d) noexcept {
  return LoopState<C>{axpy(x.vessel, h, d.vessel), axpy(x.controller, h, d.controller), axpy(x.metrics, h, d.metrics)};
}

/// x + h/6 (k1 + 2 k2 + 2 k3 + k4), member by member.
template <class C>
[[nodiscard]] LoopState<C> rk4_combine(const LoopState<C>& x, double h, const LoopState<C>& k1,
                                       const LoopState<C>& k2, const LoopState<C>& k3,
                                       const LoopState<C>& k4) noexcept {
  return LoopState<C>{rk4_combine(x.vessel, h, k1.vessel, k2.vessel, k3.vessel, k4.vessel),
                      rk4_combine(x.controller, h, k1.controller, k2.controller, k3.controller, k4.controller),
                      rk4_combine(x.metrics, h, k1.metrics, k2.metrics, k3.metrics, k4.metrics)};
}

/// The closed loop's right-hand side for controller C.
template <ContinuousController C>
struct ClosedLoop {
  using State = LoopState<C>;
  static constexpr std::size_t plant_size = State::plant_size;
  static constexpr std::size_t controller_offset = plant_size;
  static constexpr std::size_t metric_offset = plant_size + C::state_size;
  static constexpr std::size_t size = State::size;

  /// Everything a stage computes that a recorder may want.
  struct Stage {
    VesselState vessel;
    Measurement measurement;
    ControlOutput control;
    double applied_rudder;  ///< after the rudder limits [rad]
    double eta;             ///< eta(t) [rad/s^2]
  };

  [[nodiscard]] static VesselState vessel(const State& x) noexcept {
    return {x.vessel[0], x.vessel[1], x.vessel[2], x.vessel[3]};
  }

  /// Stacks the initial state: plant, controller latched on the first measurement, zero
  /// integrals.
  [[nodiscard]] static State initial(const Plant& plant, const C& c, const VesselState& v0) noexcept {
    return State{{v0.x, v0.y, v0.psi, v0.r}, c.initial_state(plant.path.errors(v0.x, v0.y, v0.psi, v0.r)), {}};
  }

  /// Evaluates the loop at time t [s] and state x with uncertainty eta [rad/s^2] (the caller
  /// evaluates eta, once per distinct stage time); `previous_rudder` [rad] is the rudder at
  /// the start of the step and `elapsed` [s] the time since, for the rate limit. Returns the
  /// stacked derivative (built in place, no copies) and writes the stage's signals to `stage`.
  [[nodiscard]] static State derivative(const Plant& plant, const C& c, double t, const State& x, double eta,
                                        double previous_rudder, double elapsed, Stage& stage) noexcept {
    const VesselState v = vessel(x);
    const Measurement m = plant.path.errors(v.x, v.y, v.psi, v.r);
    const double sin_psi = std::sin(v.psi);
    const double cos_psi = std::cos(v.psi);
    const typename C::Evaluation e = [&] {
      if constexpr (TakesHeadingSine<C>)
        return c.evaluate(m, plant.path.relative_heading_sine(sin_psi, cos_psi), x.controller);
      else
        return c.evaluate(m, x.controller);
    }();
    const double applied = plant.rudder.apply(e.output.rudder, previous_rudder, elapsed);
    const VesselState dv = plant.vessel.derivative(v, sin_psi, cos_psi, applied, eta);
    const double abs_y = std::abs(m.cross_track);
    stage = Stage{v, m, e.output, applied, eta};
    return State{{dv.x, dv.y, dv.psi, dv.r},
                 c.derivative(m, x.controller, e, applied),
                 {t * std::abs(e.output.output_we), abs_y, t * abs_y}};  // M22, M23
  }

  /// derivative() for callers that do not need the stage's signals.
  [[nodiscard]] static State derivative(const Plant& plant, const C& c, double t, const State& x, double eta,
                                        double previous_rudder, double elapsed) noexcept {
    Stage unused;
    return derivative(plant, c, t, x, eta, previous_rudder, elapsed, unused);
  }
};

}  // namespace trackline
