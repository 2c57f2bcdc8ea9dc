#pragma once
/// @file
/// The closed loop as one ODE: plant (x, y, psi, r), the controller's internal states and the
/// metric integrals, integrated together by RK4 as the paper's continuous-time design
/// implies (model.md M21). The controller is evaluated in every RK4 stage.

#include <array>
#include <cmath>
#include <cstddef>

#include "trackline/control/controller.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"

namespace trackline {

/// The environment a controller acts in: the true vessel, eta(t), the path and the rudder.
struct Plant {
  Nomoto vessel;
  Disturbance disturbance;
  StraightLinePath path;
  RudderLimits rudder;
  OutputRedefinition metric_output;  ///< defines the w_e scored by ITAE (controller's k)
};

/// Layout of the stacked state of a closed loop with controller C.
template <ContinuousController C>
struct ClosedLoop {
  static constexpr std::size_t plant_size = 4;
  static constexpr std::size_t controller_offset = plant_size;
  static constexpr std::size_t metric_offset = plant_size + C::state_size;
  static constexpr std::size_t metric_size = 3;  ///< ITAE w_e, IAE y, ITAE y
  static constexpr std::size_t size = metric_offset + metric_size;
  using State = std::array<double, size>;

  /// Everything a stage computes that a recorder may want.
  struct Stage {
    VesselState vessel;
    Measurement measurement;
    ControlOutput control;
    double applied_rudder;  ///< after the rudder limits [rad]
    double eta;             ///< eta(t) [rad/s^2]
  };

  [[nodiscard]] static VesselState vessel(const State& x) noexcept { return {x[0], x[1], x[2], x[3]}; }
  [[nodiscard]] static typename C::State controller(const State& x) noexcept {
    typename C::State s;
    for (std::size_t i = 0; i < C::state_size; ++i) s[i] = x[controller_offset + i];
    return s;
  }

  /// Stacks the initial state: plant, controller latched on the first measurement, zero
  /// integrals.
  [[nodiscard]] static State initial(const Plant& plant, const C& c, const VesselState& v0) noexcept {
    State x{};
    x[0] = v0.x;
    x[1] = v0.y;
    x[2] = v0.psi;
    x[3] = v0.r;
    const auto s0 = c.initial_state(plant.path.errors(v0.x, v0.y, v0.psi, v0.r));
    for (std::size_t i = 0; i < C::state_size; ++i) x[controller_offset + i] = s0[i];
    return x;
  }

  /// Evaluates the loop at time t [s] and state x; `previous_rudder` [rad] is the rudder at
  /// the start of the step and `elapsed` [s] the time since, for the rate limit. Writes the
  /// stacked derivative to `dx` and returns the stage's signals.
  static Stage evaluate(const Plant& plant, const C& c, double t, const State& x, double previous_rudder,
                        double elapsed, State& dx) noexcept {
    const VesselState v = vessel(x);
    const Measurement m = plant.path.errors(v.x, v.y, v.psi, v.r);
    const typename C::State s = controller(x);
    const typename C::Evaluation e = c.evaluate(m, s);
    const double applied = plant.rudder.apply(e.output.rudder, previous_rudder, elapsed);
    const double eta = plant.disturbance(t);
    const VesselState dv = plant.vessel.derivative(v, applied, eta);
    dx[0] = dv.x;
    dx[1] = dv.y;
    dx[2] = dv.psi;
    dx[3] = dv.r;
    const typename C::State ds = c.derivative(m, s, e, applied);
    for (std::size_t i = 0; i < C::state_size; ++i) dx[controller_offset + i] = ds[i];
    const double we = plant.metric_output.output(m.cross_track, m.heading);
    const double abs_y = std::abs(m.cross_track);
    dx[metric_offset + 0] = t * std::abs(we);  // M22
    dx[metric_offset + 1] = abs_y;             // M23
    dx[metric_offset + 2] = t * abs_y;         // M23
    return Stage{v, m, e.output, applied, eta};
  }
};

}  // namespace trackline
