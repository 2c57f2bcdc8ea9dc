#pragma once
/// @file
/// Fixed-step RK4 simulation of a closed loop (model.md M21). Setup may allocate; the loop
/// does not.

#include <cmath>
#include <cstdint>
#include <limits>
#include <variant>

#include "trackline/core/rk4.hpp"
#include "trackline/core/status.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/sim/closed_loop.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline {

/// One recorded instant: step n at time n h.
struct Sample {
  std::int64_t step;       ///< n
  double time;             ///< n h [s]
  VesselState vessel;      ///< true state
  Measurement measurement; ///< what the controller saw
  ControlOutput control;   ///< what it said
  double rudder;           ///< the rudder applied [rad]
  double eta;              ///< eta(t) [rad/s^2]
};

/// The outcome of a run.
struct RunResult {
  RunStatus status = RunStatus::not_converged;
  std::int64_t steps = 0;          ///< steps completed
  std::int64_t failed_step = -1;   ///< first step whose state was non-finite, or -1
  double failed_time = 0.0;        ///< its time [s]
  Metrics metrics;
};

/// Builds the plant of a scenario (validates).
[[nodiscard]] Plant make_plant(const Scenario& scenario);

/// Sink that records nothing.
struct NoRecorder {
  void operator()(const Sample&) const noexcept {}
};

/// Runs `controller` on `plant` from `initial` for `sim.steps()` steps of `sim.step`.
/// `record(const Sample&)` is called at step 0 and then every `record_every` steps and at the
/// last step (record_every = 0 records only the first and last). Stops at the first
/// non-finite state with status non_finite. With the invariant harness on
/// (invariant_checks_enabled()), every step boundary is checked (sim/invariants.hpp) and a
/// violation, or a run ending non_finite, aborts.
template <ContinuousController C, class Recorder = NoRecorder>
RunResult simulate(const Plant& plant, const C& controller, const VesselState& initial, const SimulationParams& sim,
                   Recorder&& record = Recorder{}, std::int64_t record_every = 0) noexcept {
  using Loop = ClosedLoop<C>;
  typename Loop::State x = Loop::initial(plant, controller, initial);
  const double h = sim.step;
  const std::int64_t n_steps = sim.steps();
  const std::int64_t tail_start = n_steps - n_steps / 10;
  RunResult result;
  SampledMetrics sampled;
  // delta_n = rate/angle-limited command at t_n, limited relative to delta_{n-1} over one
  // step; within step n, stage c is limited relative to delta_n over c h (model.md M20).
  double rudder = 0.0;
  auto sample_at = [&](std::int64_t n, const typename Loop::Stage& st) {
    return Sample{n, static_cast<double>(n) * h, st.vessel, st.measurement, st.control, st.applied_rudder, st.eta};
  };
  constexpr double unlimited = std::numeric_limits<double>::infinity();
  // Read once: one predictable branch per step when off.
  const bool check = invariant_checks_enabled();
  for (std::int64_t n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;
    // eta at t, t + h/2 (stages 2 and 3) and t + h, each evaluated once.
    const Disturbance::StepValues eta = plant.disturbance.over_step(t);
    // Stage 1 of this step doubles as the step-boundary sample.
    typename Loop::Stage boundary;
    const typename Loop::State k1 =
        Loop::derivative(plant, controller, t, x, eta.start, rudder, n == 0 ? unlimited : h, boundary);
    if (check) {
      if (const auto violation = check_step(controller, x.controller, boundary.control, plant.rudder,
                                            boundary.applied_rudder, rudder, n == 0 ? unlimited : h))
        invariant_failure(*violation, n, t);
    }
    rudder = boundary.applied_rudder;
    sampled.add_rudder(rudder);
    const double abs_y = std::abs(boundary.measurement.cross_track);
    if (n >= tail_start) result.metrics.tail_max_abs_y = std::max(result.metrics.tail_max_abs_y, abs_y);
    const bool last = n == n_steps;
    if (n == 0 || last || (record_every > 0 && n % record_every == 0)) record(sample_at(n, boundary));
    if (last) {
      result.metrics.final_abs_y = abs_y;
      result.metrics.final_abs_we = std::abs(boundary.control.output_we);
      break;
    }
    const double start_rudder = rudder;
    typename Loop::State next = rk4_step(
        [&](double fraction, const typename Loop::State& xs) {
          const bool middle = fraction < 1.0;
          const double stage_time = middle ? t + 0.5 * h : static_cast<double>(n + 1) * h;
          return Loop::derivative(plant, controller, stage_time, xs, middle ? eta.middle : eta.end, start_rudder,
                                  fraction * h);
        },
        x, k1, h);  // stage 1 is the boundary evaluation above
    if (!next.finite()) {
      // The run never reached its end: the end-of-run indices do not exist, and 0 would
      // read as perfect convergence.
      constexpr double missing = std::numeric_limits<double>::quiet_NaN();
      result.metrics.final_abs_y = missing;
      result.metrics.final_abs_we = missing;
      result.metrics.tail_max_abs_y = missing;
      result.status = RunStatus::non_finite;
      result.failed_step = n + 1;
      result.failed_time = static_cast<double>(n + 1) * h;
      result.steps = n;
      if (check) invariant_failure({"run ends finite (status non_finite)", 0.0, 0.0}, n + 1, result.failed_time);
      break;
    }
    controller.constrain(next.controller);
    x = next;
    result.steps = n + 1;
  }
  result.metrics.itae_we = x.metrics[0];
  result.metrics.iae_y = x.metrics[1];
  result.metrics.itae_y = x.metrics[2];
  result.metrics.max_abs_rudder = sampled.max_abs_rudder();
  result.metrics.total_rudder_variation = sampled.total_variation();
  if (result.status != RunStatus::non_finite) {
    result.status = result.metrics.tail_max_abs_y <= sim.converged_cross_track ? RunStatus::converged
                                                                                : RunStatus::not_converged;
  }
  return result;
}

/// Runs a whole scenario with the controller it names (dispatch once, then a static loop).
/// @throws ParameterError if the scenario is invalid.
template <class Recorder = NoRecorder>
RunResult simulate(const Scenario& scenario, Recorder&& record = Recorder{}, std::int64_t record_every = 0) {
  scenario.validate();
  const Plant plant = make_plant(scenario);
  const Controller controller = make_controller(scenario.resolved_controller());
  return std::visit(
      [&](const auto& c) { return simulate(plant, c, scenario.initial, scenario.simulation, record, record_every); },
      controller);
}

}  // namespace trackline
