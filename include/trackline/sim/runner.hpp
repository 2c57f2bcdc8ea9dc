#pragma once
/// @file
/// Fixed-step RK4 simulation of a closed loop (model.md M21), generic over vessel, path and
/// controller: the samples, the result and the loop. Setup may allocate; the loop does not.
/// Building a run from a Scenario is sim/assembly.hpp's.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "trackline/control/sampled.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/status.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/sim/closed_loop.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/sim/stop.hpp"

namespace trackline {

/// One recorded instant: step n at time n h.
struct Sample {
  std::int64_t step;       ///< n
  double time;             ///< n h [s]
  VesselState vessel;      ///< the vessel's pose and yaw rate (x, y, psi, r)
  Measurement measurement; ///< the true path-frame errors (y_e, psi_e, r, kappa)
  Measurement sensed;      ///< what the controller saw (= measurement with exact sensors, M49)
  ControlOutput control;   ///< what it said
  double rudder;           ///< the rudder applied [rad]
  double eta;              ///< eta(t) [rad/s^2]
  PathFrame frame;         ///< the path frame of the pose (model.md M0)
  double scored_we;        ///< w_e scored with the metrics' k_m [rad] (M22)
  std::int64_t segment;    ///< the path's active segment (0 for a path without segments)
  double course;           ///< course over ground chi [rad] (= psi without drift or current)
  double speed;            ///< speed over ground [m/s]
  /// The vessel's actual rudder angle [rad]: its servo's state for a ship model, the applied
  /// rudder for a model without a servo (Nomoto).
  double rudder_angle;
  /// The surge force commanded tau_X [N], the surge speed u [m/s] and the speed PI's integral
  /// z [m] (M77) of a vessel with a surge input (plant/vessel.hpp, VesselTakesSurge); 0 for
  /// another.
  double surge_force = 0.0;
  double surge_speed = 0.0;
  double speed_integral = 0.0;
};

/// The outcome of a run.
struct RunResult {
  RunStatus status = RunStatus::not_converged;
  std::int64_t steps = 0;          ///< steps completed
  std::int64_t failed_step = -1;   ///< first step whose state was non-finite, or -1
  double failed_time = 0.0;        ///< its time [s]
  std::int64_t path_switches = 0;  ///< times a switching path advanced (0 for a line)
  bool stopped = false;            ///< stop_requested() ended the run before its end (sim/stop.hpp)
  Metrics metrics;
  /// The speed controller's tracking (controlled = false when none ran).
  SpeedTracking speed_tracking;
};

/// Sink that records nothing.
struct NoRecorder {
  void operator()(const Sample&) const noexcept {}
};

/// The first step n with n h >= `time` [s] (time >= 0, h > 0): a time that is a whole
/// number of steps up to round-off (100 s at h = 0.01 s) starts at that step, not the next.
[[nodiscard]] inline std::int64_t first_step_at(double time, double h) noexcept {
  const double steps = time / h;
  // Past any run's end (and past what an int64 holds).
  if (!(steps < 0x1p62)) return std::numeric_limits<std::int64_t>::max();
  const double nearest = std::round(steps);
  return static_cast<std::int64_t>(std::abs(steps - nearest) <= 1e-9 * std::max(1.0, nearest) ? nearest
                                                                                              : std::ceil(steps));
}

/// The most switches inside one step of a switching path that does not say how many
/// segments it has; a path that asks for more (a switching function that stays >= 0 after
/// advance) is advanced no further in that step.
inline constexpr int max_path_switches_per_step = 16;

/// The most switches of `path` inside one step: as many as the switching rule asks, bounded
/// by the segments it can still advance through (a route's segment_count() - 1), so that a
/// step longer than many short legs leaves none of them behind (issue 21: a cap of 16 let
/// 1 mm legs fall behind the vessel, which overshot the next corner by 65 m instead of 26 m).
template <class P>
[[nodiscard]] constexpr std::size_t max_switches_per_step(const P& path) noexcept {
  if constexpr (requires { { path.segment_count() } -> std::convertible_to<std::size_t>; })
    return path.segment_count() > 0 ? path.segment_count() - 1 : 0;
  else
    return static_cast<std::size_t>(max_path_switches_per_step);
}

/// Runs `controller` on `plant` from `initial` for `sim.steps()` steps of `sim.step`.
/// `record(const Sample&)` is called at step 0 and then every `record_every` steps and at the
/// last step (record_every = 0 records only the first and last). Stops at the first
/// non-finite state with status non_finite. With the invariant harness on
/// (invariant_checks_enabled()), every step boundary is checked (sim/invariants.hpp) and a
/// violation, or a run ending non_finite, aborts.
///
/// A switching path (guidance/path.hpp) is followed on a copy: when its switching function
/// crosses from < 0 to >= 0 over a step, the crossing is located by bisection on the step
/// fraction (each trial an RK4 sub-step from the step's start, to 2^-40 of the step), the
/// loop integrates to it, the path advances, and the rest of the step is integrated with the
/// new path state. Time stays n h at every step boundary.
namespace detail {

/// The speed PI's integral z [m] of loop state `x` (M77), 0 without one.
template <class X>
[[nodiscard]] double speed_integral_of(const X& x) noexcept {
  if constexpr (X::speed_size > 0)
    return x.speed[0];
  else
    return 0.0;
}

/// Hooks that are given the whole Observation at a sample (ExternalHooks,
/// sim/external_controller.hpp), not only the Measurement (DigitalHooks).
template <class Hooks>
concept observes_pose = requires {
  Hooks::observes_pose;
};

/// The observation of vessel state `v` at time `t` [s] on `path` (ClosedLoop::observe).
template <class Loop, class P, class VS>
[[nodiscard]] Observation observation_at(const Loop& loop, const P& path, const VS& v,
                                         const EnvironmentSample& environment, double t) noexcept {
  Observation o = loop.observe(v, environment);
  o.time = t;
  o.segment = static_cast<std::int64_t>(active_segment_of(path));
  return o;
}

/// The continuous loop's hooks: none (the controller is integrated with the plant).
struct ContinuousHooks {
  template <class Measure>
  void before_step(std::int64_t, Measure&&, double) noexcept {}
  void path_switched(const Measurement&, const Measurement&) noexcept {}
  static constexpr bool continuous = true;
};

/// The closed loop of `controller` on `plant`, following `path` (the copy the runner advances).
template <Vessel V, Path P, ContinuousController C>
[[nodiscard]] ClosedLoop<V, P, C> closed_loop_of(const Plant<V, P>& plant, const P& path, const C& controller) noexcept {
  return ClosedLoop<V, P, C>(plant.vessel, path, controller, plant.rudder, plant.metrics, plant.connection.output,
                             plant.environment.sea().measurement_perturbed(),
                             speed_controller_of(plant.vessel, plant.speed));
}

/// A run whose state after step n (of h [s]) is not finite: it never reached its end, so the
/// end-of-run indices do not exist (0 would read as perfect convergence).
inline void mark_non_finite(RunResult& result, std::int64_t n, double h) noexcept {
  constexpr double missing = std::numeric_limits<double>::quiet_NaN();
  result.metrics.final_abs_y = missing;
  result.metrics.final_abs_we = missing;
  result.metrics.tail_max_abs_y = missing;
  result.metrics.settled_max_abs_y = missing;
  result.status = RunStatus::non_finite;
  result.failed_step = n + 1;
  result.failed_time = static_cast<double>(n + 1) * h;
  result.steps = n;
}

/// The end of a run (the scalar loop's and each lane's of the batch engine): the integrals
/// of the last state (ITAE w_e, IAE y, ITAE y), the sampled indices, the route's end and the
/// corners' overshoot [m] (NaN without a corner), and the status.
inline void finish_run(RunResult& result, const std::array<double, 3>& integrals, const SampledMetrics& sampled,
                       double route_end_time, double corner_overshoot, const MetricsParams& metrics,
                       const SimulationParams& sim) noexcept {
  result.metrics.itae_we = integrals[0];
  result.metrics.iae_y = integrals[1];
  result.metrics.itae_y = integrals[2];
  sampled.result(result.metrics);
  result.metrics.switches = static_cast<double>(result.path_switches);
  result.metrics.route_end_time = route_end_time;
  result.metrics.max_corner_overshoot = corner_overshoot;
  if (result.status != RunStatus::non_finite) {
    // A limit cycle is not convergence, whatever |y_e| does (M81).
    result.status = is_limit_cycle(sampled, metrics)                             ? RunStatus::limit_cycle
                    : result.metrics.tail_max_abs_y <= sim.converged_cross_track ? RunStatus::converged
                                                                                 : RunStatus::not_converged;
  }
}

/// The switches of a switching path inside step [t, t + h] (of h [s]) from state `x`, whose
/// RK4 step gave `next`: each crossing of the switching function from < 0 to >= 0 located by
/// bisection on the step fraction, integrated to, the path advanced (`enter_segment` told),
/// the controller told (on_path_switch, `hooks`), and the rest of the step integrated with
/// the new segment into `next` (model.md M38). Counts the switches and the located |y_e| in
/// `result`. run_loop's, and the batch engine's for a lane whose step switches (sim/batch.hpp),
/// so that both take the same steps.
template <class Loop, Vessel V, SwitchingPath P, ContinuousController C, class Hooks, class EnterSegment>
[[gnu::always_inline]] inline void take_path_switches(const Loop& loop, P& path, const Plant<V, P>& plant,
                                                      const C& controller, const SeaProcess& sea, double t, double h,
                                                      double start_rudder, const typename Loop::State& x,
                                                      typename Loop::State& next, std::size_t switch_bound,
                                                      RunResult& result, Hooks& hooks,
                                                      EnterSegment&& enter_segment) noexcept {
  using State = typename Loop::State;
  // An RK4 sub-step over [t + from, t + from + length] from xs, the environment evaluated
  // directly (the precomputed rotations are for whole steps).
  const auto substep = [&](const State& xs, double from, double length) {
    if (!(length > 0.0)) return xs;
    return rk4_step(
        [&](double fraction, const State& xf) {
          const double offset = from + fraction * length;
          return loop.derivative(t + offset, xf, plant.environment.at(t + offset, sea, offset), start_rudder, offset);
        },
        xs, length);
  };
  State from_state = x;
  double from = 0.0;
  for (std::size_t i = 0; i < switch_bound; ++i) {
    if (!(path.switching_function(switching_pose(plant.vessel, next.vessel)) >= 0.0)) break;
    double inside = from;  // the switching function is < 0 here ...
    double outside = h;    // ... and >= 0 here
    if (!(path.switching_function(switching_pose(plant.vessel, from_state.vessel)) >= 0.0)) {
      for (int k = 0; k < 40; ++k) {
        const double middle = 0.5 * (inside + outside);
        const State trial = substep(from_state, from, middle - from);
        (path.switching_function(switching_pose(plant.vessel, trial.vessel)) >= 0.0 ? outside : inside) = middle;
      }
      from_state = substep(from_state, from, outside - from);
      from = outside;
    }
    const EnvironmentSample at_switch = plant.environment.at(t + from, sea, from);
    // The switch is decided on the true position (the path's bookkeeping, not a sensor's
    // decision); the controller is told what it measures on either side.
    const Measurement before = loop.measurement(from_state.vessel, at_switch);
    [[maybe_unused]] Observation seen_before;
    if constexpr (observes_pose<Hooks>)
      seen_before = observation_at(loop, path, from_state.vessel, at_switch, t + from);
    const double true_before = std::abs(loop.truth(from_state.vessel, at_switch).cross_track);
    path.advance();
    ++result.path_switches;
    enter_segment();
    const Measurement after = loop.measurement(from_state.vessel, at_switch);
    const double true_after = std::abs(loop.truth(from_state.vessel, at_switch).cross_track);
    // y_e jumps at a corner's switch and falls after it: its largest value is at the
    // located instant, which no step boundary samples (M38).
    if (t + from >= plant.metrics.settling_time)
      result.metrics.settled_max_abs_y =
          std::fmax(result.metrics.settled_max_abs_y, std::fmax(true_before, true_after));
    controller.on_path_switch(from_state.controller, before, after);
    if constexpr (observes_pose<Hooks>)
      hooks.path_switched(seen_before, observation_at(loop, path, from_state.vessel, at_switch, t + from));
    else
      hooks.path_switched(before, after);
    next = substep(from_state, from, h - from);
  }
}

/// The RK4 loop of simulate(), with `hooks` told of each step boundary (before its first
/// stage) and of each path switch: what a digital controller needs (DigitalHooks below).
template <Vessel V, Path P, ContinuousController C, class Recorder, class Hooks>
RunResult run_loop(const Plant<V, P>& plant, const C& controller, const typename V::State& initial,
                   const SimulationParams& sim, Recorder&& record, std::int64_t record_every, Hooks& hooks) noexcept {
  using Loop = ClosedLoop<V, P, C>;
  using State = typename Loop::State;
  P path = plant.path;  // a switching path advances this copy
  // Returned by a function, not constructed in place: in place FDO-TLC ran 25 fewer
  // instructions a step (callgrind) but 1.3 % more time, measured while its loop was 66 KB
  // and its time moved by 5 % with the loop's placement alone (docs/performance.md, "Code
  // placement"); TLC the same either way (issue 22).
  const Loop loop = closed_loop_of(plant, path, controller);
  const double h = sim.step;
  const std::int64_t n_steps = sim.steps();
  const std::int64_t tail_start = n_steps - n_steps / 10;
  const std::int64_t settled_start = first_step_at(plant.metrics.settling_time, h);
  RunResult result;
  SampledMetrics sampled(h, n_steps, plant.rudder.max_angle, sim.converged_cross_track, plant.metrics);
  EndClockOf<P> route_end;  // the path's end (M39), guidance/path.hpp
  result.metrics.settled_max_abs_y = std::numeric_limits<double>::quiet_NaN();
  if constexpr (SwitchingPath<P>) {
    // A vessel that starts past a switching point starts on the segment it is on.
    for (std::size_t i = 0; i < max_switches_per_step(path) && path.switching_function(switching_pose(plant.vessel, initial)) >= 0.0; ++i) {
      path.advance();
      ++result.path_switches;
    }
  }
  // The overshoot after the corners (M87): the largest -side y_n over the step boundaries on a
  // corner's span, the side the active segment's; only a path with corners (a waypoint route).
  constexpr bool has_corners = requires(const P& p) {
    { p.corner_side() } -> std::convertible_to<double>;
  };
  [[maybe_unused]] double corner_side = 0.0;
  [[maybe_unused]] double corner_excursion = 0.0;
  [[maybe_unused]] bool corner_reached = false;
  const auto enter_segment = [&]() noexcept {
    if constexpr (has_corners) {
      corner_side = path.corner_side();
      corner_reached = corner_reached || corner_side != 0.0;
    }
  };
  enter_segment();
  // The run's sea: a copy of the plant's, advanced once per step (its draws held over each
  // step, model.md M40), so that the plant stays const and a rerun draws the same sea.
  SeaProcess sea = plant.environment.sea();
  State x = loop.initial(initial, plant.environment.at(0.0, sea, 0.0));
  // delta_n = rate/angle-limited command at t_n, limited relative to delta_{n-1} over one
  // step; within step n, stage c is limited relative to delta_n over c h (model.md M20).
  double rudder = 0.0;
  auto sample_at = [&](std::int64_t n, const typename Loop::Stage& st) {
    return Sample{n,
                  static_cast<double>(n) * h,
                  VesselState{st.pose.x, st.pose.y, st.pose.heading, st.pose.yaw_rate},
                  st.truth,
                  st.measurement,
                  st.control,
                  st.applied_rudder,
                  st.environment.yaw_acceleration,
                  st.frame,
                  st.scored_we,
                  static_cast<std::int64_t>(active_segment_of(path)),
                  st.pose.course,
                  st.pose.speed,
                  yaw_input_of(plant.vessel, x.vessel, st.applied_rudder),
                  st.surge_force,
                  st.surge_speed,
                  speed_integral_of(x)};
  };
  // The speed-tracking indices: a vessel with a surge input under a speed controller only.
  [[maybe_unused]] SpeedTrackingAccumulator speed_tracking;
  [[maybe_unused]] const std::int64_t speed_settled_start = first_step_at(plant.metrics.speed_settling_time, h);
  [[maybe_unused]] const bool tracks_speed = loop.speed_controller().active();
  constexpr double unlimited = std::numeric_limits<double>::infinity();
  // Read once: one predictable branch per step when off.
  const bool check = invariant_checks_enabled();
  // The switches counted before the step just ended: a step that switched is left out of the
  // rudder rate's RMS (M84).
  std::int64_t switches_before_step = result.path_switches;
  [[maybe_unused]] const std::size_t switch_bound = max_switches_per_step(path);
  // The next step to record: counted forward rather than tested as n % record_every, a
  // 64-bit division in every step.
  std::int64_t next_record = 0;
  for (std::int64_t n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;
    // The environment at t, t + h/2 (stages 2 and 3) and t + h, each evaluated once.
    const Environment::StepSamples environment = plant.environment.over_step(t, sea);
    // A digital controller samples here and sets the command held over the step; it is told
    // what the steering delivered of the command held (the allocation's yaw moment for a
    // thrust-steered vessel), as the continuous loop tells its law in every stage.
    if constexpr (observes_pose<Hooks>)
      hooks.before_step(
          n, [&] { return observation_at(loop, path, x.vessel, environment.start, t); },
          delivered_yaw_input_of(plant.vessel, rudder));
    else
      hooks.before_step(
          n, [&] { return loop.measurement(x.vessel, environment.start); },
          delivered_yaw_input_of(plant.vessel, rudder));
    // A controller outside the library can end the run (an exception in it: ExternalHooks).
    if constexpr (requires { hooks.ended(); }) {
      if (hooks.ended()) [[unlikely]] {
        result.stopped = true;
        break;
      }
    }
    // Stage 1 of this step doubles as the step-boundary sample.
    typename Loop::Stage boundary;
    const State k1 = loop.derivative(t, x, environment.start, rudder, n == 0 ? unlimited : h, boundary);
    if (check) {
      // A copy: passed by reference, the stage record itself would have to live in memory.
      const ControlOutput control = boundary.control;
      if (const auto violation = check_step(controller, x.controller, control, plant.rudder, boundary.applied_rudder,
                                            rudder, n == 0 ? unlimited : h))
        invariant_failure(*violation, n, t);
    }
    rudder = boundary.applied_rudder;
    // The actual rudder (a servo's angle, the shafts' yaw moment) beside the command (M84).
    sampled.add(n, boundary.truth.cross_track, yaw_input_of(plant.vessel, x.vessel, rudder), rudder,
                result.path_switches != switches_before_step);
    switches_before_step = result.path_switches;
    const double abs_y = std::abs(boundary.truth.cross_track);
    if constexpr (has_corners) corner_excursion = std::max(corner_excursion, -corner_side * boundary.truth.cross_track);
    if (n >= tail_start) result.metrics.tail_max_abs_y = std::max(result.metrics.tail_max_abs_y, abs_y);
    // std::fmax: the first settled sample replaces the NaN that stands for "none yet".
    if (n >= settled_start) result.metrics.settled_max_abs_y = std::fmax(result.metrics.settled_max_abs_y, abs_y);
    route_end.observe(path, boundary.pose, boundary.frame, t);
    if constexpr (VesselTakesSurge<V>) {
      if (tracks_speed && n >= speed_settled_start)
        speed_tracking.add(boundary.surge_speed - loop.speed_controller().desired());
    }
    const bool last = n == n_steps;
    if (n == next_record || last) [[unlikely]] {
      record(sample_at(n, boundary));
      if (n == next_record)
        next_record = record_every > 0 ? n + record_every : std::numeric_limits<std::int64_t>::max();
    }
    // The end, and a stop asked from outside (sim/stop.hpp), polled every stop_poll_steps
    // steps: one branch per step between them. (A separate test for the poll cost 46 (TLC)
    // to 124 (FDO-TLC) instructions a step, callgrind: docs/reliability.md section 17.)
    if (last || (n & (stop_poll_steps - 1)) == 0) [[unlikely]] {
      if (last) {
        result.metrics.final_abs_y = abs_y;
        result.metrics.final_abs_we = std::abs(boundary.scored_we);
        break;
      }
      if (n > 0 && stop_requested()) {
        result.stopped = true;
        break;
      }
    }
    const double start_rudder = rudder;
    const auto stage = [&](double fraction, const State& xs) __attribute__((always_inline)) {
      const bool middle = fraction < 1.0;
      const double stage_time = middle ? t + 0.5 * h : static_cast<double>(n + 1) * h;
      return loop.derivative(stage_time, xs, middle ? environment.middle : environment.end, start_rudder,
                             fraction * h);
    };
    // Stages 2-4 inlined into the loop, or one called stage function for a controller whose
    // stage code is too large for that (inlines_rk4_stages, control/controller.hpp).
    State next = [&]() __attribute__((always_inline)) {
      if constexpr (inlines_rk4_stages<C>)
        return rk4_step([&](double fraction, const State& xs) __attribute__((always_inline)) { return stage(fraction, xs); },
                        x, k1, h);  // stage 1 is the boundary evaluation above
      else
        return rk4_step([&](double fraction, const State& xs) __attribute__((noinline)) { return stage(fraction, xs); },
                        x, k1, h);
    }();
    if constexpr (SwitchingPath<P>)
      take_path_switches(loop, path, plant, controller, sea, t, h, start_rudder, x, next, switch_bound, result, hooks,
                         enter_segment);
    if (!next.finite()) {
      mark_non_finite(result, n, h);
      if (check) invariant_failure({"run ends finite (status non_finite)", 0.0, 0.0}, n + 1, result.failed_time);
      break;
    }
    controller.constrain(next.controller);
    x = next;
    result.steps = n + 1;
    sea.advance();
  }
  double corner_overshoot = std::numeric_limits<double>::quiet_NaN();
  if constexpr (has_corners) {
    if (corner_reached) corner_overshoot = corner_excursion;
  }
  if constexpr (VesselTakesSurge<V>) {
    if (tracks_speed)
      result.speed_tracking = speed_tracking.result(loop.speed_controller().desired(), plant.metrics.speed_settling_time);
  }
  finish_run(result, x.metrics, sampled, route_end.end_time(), corner_overshoot, plant.metrics, sim);
  return result;
}

/// The continuous-time face of a digital controller inside the RK4 loop: the output its last
/// sample chose, held between samples (zero-order hold, model.md M69). It has no state: the
/// law's states live in the Sampled<C> that DigitalHooks updates at each sample.
class HeldCommand {
 public:
  using State = std::array<double, 0>;
  struct Evaluation {
    ControlOutput output;
  };
  explicit HeldCommand(const ControlOutput& held) noexcept : held_(&held) {}
  [[nodiscard]] State initial_state(const Measurement&) const noexcept { return {}; }
  [[nodiscard]] Evaluation evaluate(const Measurement&, const State&) const noexcept { return {*held_}; }
  [[nodiscard]] State derivative(const Measurement&, const State&, const Evaluation&, double) const noexcept {
    return {};
  }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const Measurement&, const Measurement&) const noexcept {}

 private:
  const ControlOutput* held_;
};

/// A digital controller's connection to the loop (M69-M70), shared by every digital hook: a
/// sample every `period` steps, told the mean rudder applied over the period just past, and
/// its output delayed `delay` samples before the machine receives it, held between samples.
/// The queue is allocated at setup; the loop does not allocate.
class SampleSchedule {
 public:
  SampleSchedule(std::int64_t period, std::int64_t delay)
      : period_(period), queue_(static_cast<std::size_t>(delay) + 1) {}

  /// Step boundary n, told the rudder held over step n - 1 (`applied_rudder`): whether a
  /// sample falls here, and if so the mean rudder over the period just past into `mean_rudder`
  /// (0 at the first sample).
  [[nodiscard]] bool sample_due(std::int64_t n, double applied_rudder, double& mean_rudder) noexcept {
    if (n > 0) rudder_sum_ += applied_rudder;
    if (n % period_ != 0) return false;
    mean_rudder = n == 0 ? 0.0 : rudder_sum_ / static_cast<double>(period_);
    rudder_sum_ = 0.0;
    return true;
  }

  /// A sample's output enters the queue, which holds the last delay + 1 of them; the oldest
  /// is what the machine receives (rudder 0 until the first delayed one arrives).
  void push(const ControlOutput& out) noexcept {
    queue_[next_] = out;
    next_ = (next_ + 1) % queue_.size();
    ++samples_;
    held_ = samples_ >= queue_.size() ? queue_[next_] : ControlOutput{};
  }

  /// A switch inside a step: `out` replaces the newest output (at once without a delay).
  void replace_newest(const ControlOutput& out) noexcept {
    const std::size_t newest = (next_ + queue_.size() - 1) % queue_.size();
    queue_[newest] = out;
    if (queue_.size() == 1) held_ = out;
  }

  [[nodiscard]] const ControlOutput& held() const noexcept { return held_; }

 private:
  std::int64_t period_;
  std::vector<ControlOutput> queue_;
  std::size_t next_ = 0;
  std::size_t samples_ = 0;
  double rudder_sum_ = 0.0;
  ControlOutput held_{};
};

/// Runs Sampled<C> on the schedule above on the controller's measurement at each sample
/// (M69-M70).
template <ContinuousController C>
class DigitalHooks {
 public:
  DigitalHooks(const C& law, std::int64_t period, std::int64_t delay, double sample_time)
      : sampled_(law), schedule_(period, delay), sample_time_(sample_time) {}

  template <class Measure>
  void before_step(std::int64_t n, Measure&& measure, double applied_rudder) noexcept {
    double mean_rudder = 0.0;
    if (schedule_.sample_due(n, applied_rudder, mean_rudder))
      schedule_.push(sampled_.update(measure(), sample_time_, mean_rudder));
  }

  /// A switch inside a step: the law's rule (M31) now, its command replacing the newest one.
  void path_switched(const Measurement& before, const Measurement& after) noexcept {
    schedule_.replace_newest(sampled_.path_switched(before, after));
  }

  [[nodiscard]] const ControlOutput& held() const noexcept { return schedule_.held(); }
  static constexpr bool continuous = false;

 private:
  Sampled<C> sampled_;
  SampleSchedule schedule_;
  double sample_time_;
};

}  // namespace detail

/// Throws ParameterError naming simulation.step unless the environment of the plant was
/// prepared for the run's step `step` [s] (its rotations and its sea's draws are per step).
void require_environment_step(const Environment& environment, double step);

/// The run of `controller` on `plant` (run_loop above). The environment of `plant` must be
/// prepared for sim.step (make_plant builds it so).
/// @throws ParameterError if it is not; the loop itself does not throw.
template <Vessel V, Path P, ContinuousController C, class Recorder = NoRecorder>
RunResult simulate(const Plant<V, P>& plant, const C& controller, const typename V::State& initial,
                   const SimulationParams& sim, Recorder&& record = Recorder{}, std::int64_t record_every = 0) {
  require_environment_step(plant.environment, sim.step);
  if (!plant.connection.sampled()) {
    detail::ContinuousHooks hooks;
    return detail::run_loop(plant, controller, initial, sim, std::forward<Recorder>(record), record_every, hooks);
  }
  // Digital control (M69-M70): the plant integrated by RK4 at sim.step with the command held,
  // the law stepped by Sampled<C> at its own period.
  const ConnectionParams& connection = plant.connection;
  const auto period = std::max<std::int64_t>(1, std::llround(connection.sample_time / sim.step));
  detail::DigitalHooks<C> hooks(controller, period, std::llround(connection.delay),
                                static_cast<double>(period) * sim.step);
  const detail::HeldCommand held(hooks.held());
  return detail::run_loop(plant, held, initial, sim, std::forward<Recorder>(record), record_every, hooks);
}

}  // namespace trackline
