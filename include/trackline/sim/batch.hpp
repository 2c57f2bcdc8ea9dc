#pragma once
/// @file
/// The batch engine (issue 26): cases of one structure (vessel, path and controller types)
/// advance together through the same RK4 step, one case per SIMD lane (core/lanes.hpp).
///
/// The loop's right-hand side is the runner's ClosedLoop over the parts' kernels (each
/// model's per-stage arithmetic written once over the scalar, its lane form packed from N
/// validated double models), so every lane computes, operation for operation, what
/// simulate() computes for its case: the same IEEE operations and the same SLEEF functions
/// (core/math.hpp), hence the same bits (tests/unit/test_batch.cpp). What happens once per
/// step boundary (the sampled indices, the end, a stop, a fault) is kept per lane in
/// scalar, with the runner's functions; a lane whose case ends (its duration, a non-finite
/// state, a stop) is refilled with the next case, each lane at its own step count n and
/// step h (time n h per lane, as in the runner).
///
/// A switching path (a waypoint route) is followed per lane: each lane's case has its own
/// copy of the path, its active segment packed into the lanes; a lane whose step crosses its
/// switching function is taken on in double from its RK4 step (the same bits) by run_loop's
/// take_path_switches (sim/runner.hpp: the crossing located by bisection, the rest of the step
/// on the new segment) and packed back, while the other lanes go on. The route's end and the
/// overshoot after the corners are kept per lane with the runner's functions.
///
/// What runs in lanes today (runs_in_lanes): a vessel, path and controller that name their
/// kernels (`Kernel`: the Nomoto and Mariner models, the line and the waypoint route, the TLC
/// and LOS families), continuous control, exact sensors with the heading as the controller's
/// heading, no surge input. Every other case runs through simulate() (simulate_batch below),
/// with the same results. The invariant harness (sim/invariants.hpp) checks every lane's step
/// boundaries as the runner's.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "trackline/core/lanes.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/sim/closed_loop.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/stop.hpp"

namespace trackline {

/// One case of a batch: what simulate() takes (the plant and controller must outlive the
/// batch).
template <Vessel V, Path P, ContinuousController C>
struct BatchCase {
  const Plant<V, P>* plant = nullptr;
  const C* controller = nullptr;
  typename V::State initial{};
  SimulationParams sim{};
};

/// A part with a lane form: its kernel over Lanes<N> (core/lanes.hpp).
template <class X>
concept HasLaneKernel = requires {
  typename X::template Kernel<Lanes<4>>;
};

/// Whether the structure (V, P, C) has lane forms the engine can run: kernels for all three
/// (a switching path's, of its active segment), a vessel without a surge input.
template <Vessel V, Path P, ContinuousController C>
inline constexpr bool lane_structure = HasLaneKernel<V>&& HasLaneKernel<P>&& HasLaneKernel<C> && !VesselTakesSurge<V>;

/// Whether one case of a lane structure runs in lanes: continuous control and the truth
/// measured (no sensor noise or wave heading, the heading as the controller's heading).
template <Vessel V, Path P, ContinuousController C>
[[nodiscard]] bool runs_in_lanes(const Plant<V, P>& plant) noexcept {
  if constexpr (!lane_structure<V, P, C>) {
    return false;
  } else {
    return !plant.connection.sampled() && plant.connection.output == HeadingSource::heading &&
           !plant.environment.sea().measurement_perturbed();
  }
}

namespace detail {

/// Adds x * 0 for every scalar of the lane state `x` (its parts by `components`) into four
/// independent partial sums, `i` counting the scalars: core/finite.hpp's probe, lane by lane,
/// without one chain through the 60 scalars of FDO-TLC's state (which took a seventh of a
/// step). An empty part (a std::array of no lanes) adds nothing.
template <class L, class X>
[[gnu::always_inline]] inline void add_finite_probe(L (&partial)[4], std::size_t& i, const X& x) noexcept {
  if constexpr (std::is_same_v<X, L>) {
    partial[i % 4] += x * 0.0;
    ++i;
  } else if constexpr (lanes_detail::is_array<X>) {
    for (const auto& e : x) add_finite_probe(partial, i, e);
  } else {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (add_finite_probe(partial, i, x.*std::get<I>(X::components)), ...);
    }
    (std::make_index_sequence<lanes_detail::component_count<X>>{});
  }
}

/// 0 in the lanes whose every scalar of `x` is finite, NaN in the others.
template <class L, class X>
[[nodiscard, gnu::always_inline]] inline L finite_probe_lanes(const X& x) noexcept {
  L partial[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  add_finite_probe(partial, i, x);
  return (partial[0] + partial[1]) + (partial[2] + partial[3]);
}

/// The environment samples of one step of the lanes L, packed from each lane's.
template <class L>
struct LaneStepSamples {
  BasicEnvironmentSample<L> start, middle, end;
};

/// What a path's lane form is packed from: a switching path's active segment (its
/// `active_kernel()`), else the path itself.
template <Path P>
[[nodiscard]] decltype(auto) path_lane_source(const P& path) noexcept {
  if constexpr (requires { path.active_kernel(); })
    return path.active_kernel();
  else
    return (path);
}

/// Lane k of a lane pose or frame as a double one.
template <class L>
[[nodiscard]] Pose pose_of_lane(const BasicPose<L>& p, std::size_t k) noexcept {
  return Pose{lane(p.x, k),
              lane(p.y, k),
              lane(p.heading, k),
              lane(p.yaw_rate, k),
              lane(p.course, k),
              lane(p.speed, k),
              lane(p.cos_heading, k),
              lane(p.sin_heading, k),
              lane(p.velocity_north, k),
              lane(p.velocity_east, k)};
}
template <class L>
[[nodiscard]] PathFrame frame_of_lane(const BasicPathFrame<L>& f, std::size_t k) noexcept {
  return PathFrame{lane(f.cross_track, k), lane(f.along_track, k), lane(f.tangent, k),
                   lane(f.curvature, k),   lane(f.cos_tangent, k), lane(f.sin_tangent, k)};
}

template <class L>
void pack_environment(BasicEnvironmentSample<L>& out, std::size_t k, const EnvironmentSample& in) noexcept {
  out.yaw_acceleration.set(k, in.yaw_acceleration);
  out.current_north.set(k, in.current_north);
  out.current_east.set(k, in.current_east);
  out.measurement_error.north.set(k, in.measurement_error.north);
  out.measurement_error.east.set(k, in.measurement_error.east);
  out.measurement_error.heading.set(k, in.measurement_error.heading);
  out.measurement_error.yaw_rate.set(k, in.measurement_error.yaw_rate);
}

/// The engine over N lanes whose math is called as M says (core/lanes.hpp: in place in an
/// instruction set's entry below, dispatched elsewhere). Setup allocates (the per-lane
/// books); step() does not.
template <std::size_t N, Vessel V, Path P, ContinuousController C, LaneMath M = LaneMath::dispatched>
class LaneBatch {
 public:
  using L = Lanes<N, M>;
  using VesselKernel = typename V::template Kernel<L>;
  using PathKernel = typename P::template Kernel<L>;
  using ControllerKernel = typename C::template Kernel<L>;
  using Loop = ClosedLoop<VesselKernel, PathKernel, ControllerKernel>;
  using State = typename Loop::State;
  using ScalarLoop = ClosedLoop<V, P, C>;
  using ScalarState = typename ScalarLoop::State;
  using Case = BatchCase<V, P, C>;

  LaneBatch() noexcept = default;

  /// Runs `cases` (each runs_in_lanes), writing results[i] for cases[i]: the first N into
  /// the lanes, each next one into the first lane that ends. A switching path's lane follows
  /// paths[i], a copy of case i's path (made in setup: the loop allocates nothing), which it
  /// advances as run_loop advances its own; `paths` is unused for a path without switches.
  void run(std::span<const Case> cases, std::span<RunResult> results, std::span<P> paths = {}) noexcept {
    paths_ = paths;
    check_ = invariant_checks_enabled();
    std::size_t next_case = 0;
    std::size_t running = 0;
    // Lane k takes the next case, or idles when none is left.
    const auto fill = [&](std::size_t k) noexcept {
      if (next_case < cases.size()) {
        start(k, next_case, cases[next_case]);
        ++next_case;
        ++running;
      } else {
        idle(k);
      }
    };
    for (std::size_t k = 0; k < N; ++k) fill(k);
    while (running > 0) {
      step();
      for (std::size_t k = 0; k < N; ++k) {
        if (!books_[k].ended) continue;
        results[books_[k].index] = books_[k].result;
        --running;
        fill(k);
      }
    }
  }

 private:
  /// One lane's run: what run_loop keeps in scalar.
  struct Book {
    std::size_t index = 0;  ///< the case
    bool active = false;    ///< a case runs in this lane
    bool ended = false;     ///< its run ended at the last step boundary
    const Plant<V, P>* plant = nullptr;
    const C* controller = nullptr;
    const SimulationParams* sim = nullptr;
    double h = 0.0;
    std::int64_t n = 0;
    std::int64_t n_steps = 0;
    std::int64_t tail_start = 0;
    std::int64_t settled_start = 0;
    double rudder = 0.0;
    RunResult result;
    std::optional<SampledMetrics> sampled;
    std::optional<SeaProcess> sea;
    Environment::StepSamples environment;
    /// The environment in lanes: eta(t) from the lanes' sines plus the steady sea's constants
    /// (a calm sea, or a steady current alone), not over_step.
    bool eta_in_lanes = false;
    /// A switching path: the case's copy, advanced as run_loop advances its own.
    P* path = nullptr;
    EndClockOf<P> route_end;                ///< the path's end (M39)
    std::int64_t switches_before_step = 0;  ///< the switches before the step just ended (M84)
    double corner_side = 0.0;               ///< the active segment's (M87)
    double corner_excursion = 0.0;          ///< the largest -side y_n so far [m] (M87)
    bool corner_reached = false;
  };

  /// The path's corners (M87): a waypoint route's.
  static constexpr bool has_corners = requires(const P& p) {
    { p.corner_side() } -> std::convertible_to<double>;
  };
  /// A lane's path enters its active segment (run_loop's enter_segment).
  static void enter_segment(Book& b) noexcept {
    if constexpr (has_corners) {
      b.corner_side = b.path->corner_side();
      b.corner_reached = b.corner_reached || b.corner_side != 0.0;
    }
  }
  /// The path lane k follows: its copy for a switching path, else the plant's.
  [[nodiscard]] const P& path_of(const Book& b) const noexcept {
    if constexpr (SwitchingPath<P>)
      return *b.path;
    else
      return b.plant->path;
  }

  /// Case `index` into lane k: its models packed, its initial loop state as run_loop makes it.
  void start(std::size_t k, std::size_t index, const Case& c) noexcept {
    const Plant<V, P>& plant = *c.plant;
    Book& b = books_[k];
    b.index = index;
    b.active = true;
    b.ended = false;
    b.plant = &plant;
    b.controller = c.controller;
    b.sim = &c.sim;
    b.h = c.sim.step;
    b.n = 0;
    b.n_steps = c.sim.steps();
    b.tail_start = b.n_steps - b.n_steps / 10;
    b.settled_start = first_step_at(plant.metrics.settling_time, b.h);
    b.rudder = 0.0;
    steps_done_.set(k, 0.0);
    step_.set(k, b.h);
    rudder_.set(k, 0.0);
    b.result = RunResult{};
    b.result.metrics.settled_max_abs_y = std::numeric_limits<double>::quiet_NaN();
    b.sampled.emplace(b.h, b.n_steps, plant.rudder.max_angle, c.sim.converged_cross_track, plant.metrics);
    b.sea.emplace(plant.environment.sea());
    b.route_end = EndClockOf<P>{};
    b.corner_side = 0.0;
    b.corner_excursion = 0.0;
    b.corner_reached = false;
    if constexpr (SwitchingPath<P>) {
      b.path = &paths_[index];
      // A vessel that starts past a switching point starts on the segment it is on (run_loop).
      for (std::size_t i = 0; i < max_switches_per_step(*b.path) &&
                              b.path->switching_function(switching_pose(plant.vessel, c.initial)) >= 0.0;
           ++i) {
        b.path->advance();
        ++b.result.path_switches;
      }
    }
    enter_segment(b);
    b.switches_before_step = b.result.path_switches;
    // The environment in lanes when the sea is steady (its samples the same at all times: calm,
    // or a current without variations) and eta's sines fit: eta(t) in lanes plus the sea's
    // first sample, added as Environment's combine adds it.
    const Disturbance& eta = plant.environment.yaw_disturbance();
    const std::size_t sines = eta.params().sine.size();
    b.eta_in_lanes = b.sea->steady() && sines <= max_lane_sines;
    {
      const EnvironmentSample first =
          b.eta_in_lanes ? plant.environment.over_step(0.0, *b.sea).start : EnvironmentSample{};
      // A calm sea's sample is eta alone (over_step adds nothing): eta + -0 is eta bit for bit,
      // -0 included; any other sea adds its wave yaw, +0 without waves (steady).
      sea_yaw_.set(k, b.sea->calm() || !b.eta_in_lanes ? -0.0 : b.sea->over_step().start.wave_yaw_acceleration);
      current_north_.set(k, first.current_north);
      current_east_.set(k, first.current_east);
      error_north_.set(k, first.measurement_error.north);
      error_east_.set(k, first.measurement_error.east);
      error_heading_.set(k, first.measurement_error.heading);
      error_yaw_rate_.set(k, first.measurement_error.yaw_rate);
    }
    eta_constant_.set(k, eta.params().constant);
    eta_sines_.set(k, static_cast<double>(b.eta_in_lanes ? sines : 0));
    for (std::size_t i = 0; i < max_lane_sines; ++i) {
      const bool given = b.eta_in_lanes && i < sines;
      const SineComponent none{};
      const SineComponent& sine = given ? eta.params().sine[i] : none;
      const Disturbance::Rotation rotation = given ? eta.rotations()[i] : Disturbance::Rotation{1.0, 0.0, 1.0, 0.0};
      eta_[i].amplitude.set(k, sine.amplitude);
      eta_[i].frequency.set(k, sine.frequency);
      eta_[i].phase.set(k, sine.phase);
      eta_[i].cos_half.set(k, rotation.cos_half);
      eta_[i].sin_half.set(k, rotation.sin_half);
      eta_[i].cos_full.set(k, rotation.cos_full);
      eta_[i].sin_full.set(k, rotation.sin_full);
    }
    pack_lane(vessel_, k, plant.vessel);
    pack_lane(path_, k, path_lane_source(path_of(b)));
    pack_lane(controller_, k, *c.controller);
    pack_lane(rudder_limits_, k, plant.rudder);
    metric_gain_.set(k, plant.metrics.k);
    const ScalarLoop scalar = closed_loop_of(plant, path_of(b), *c.controller);
    const ScalarState x0 = scalar.initial(c.initial, plant.environment.at(0.0, *b.sea, 0.0));
    pack_lane(x_, k, x0);
  }

  /// Lane k without a case: it repeats lane 0's models and state (any finite values would
  /// do) and its results are never read.
  void idle(std::size_t k) noexcept {
    Book& b = books_[k];
    b.active = false;
    b.ended = false;
    if (k == 0) return;
    copy_lane(vessel_, k);
    copy_lane(path_, k);
    copy_lane(controller_, k);
    copy_lane(rudder_limits_, k);
    metric_gain_.set(k, metric_gain_[0]);
    eta_constant_.set(k, eta_constant_[0]);
    eta_sines_.set(k, 0.0);
    for (L* constant :
         {&sea_yaw_, &current_north_, &current_east_, &error_north_, &error_east_, &error_heading_, &error_yaw_rate_})
      constant->set(k, (*constant)[0]);
    copy_lane(x_, k);
    steps_done_.set(k, steps_done_[0]);
    step_.set(k, step_[0]);
    rudder_.set(k, rudder_[0]);
  }
  /// Lane k of `x` set from its lane 0.
  template <class X>
  static void copy_lane(X& x, std::size_t k) noexcept {
    for_each_lane_value(x, x, [k](L& into, const L& from) noexcept { into.set(k, from[0]); });
  }

  /// One RK4 step of every lane, with run_loop's step-boundary bookkeeping lane by lane.
  void step() noexcept {
    constexpr double unlimited = std::numeric_limits<double>::infinity();
    // Time n h as the runner's: n < 2^53 converts exactly, so each lane's t is the double
    // product the scalar run forms. Kept in lanes (set lane by lane, each vector read back
    // would wait on its four stores).
    const L h = step_;
    const L t = steps_done_ * h;
    const L t_end = (steps_done_ + 1.0) * h;
    const L elapsed = select(steps_done_ == 0.0, L(unlimited), h);
    const L rudder = rudder_;
    bool evaluated_alone = false;  // some lane's environment is evaluated alone (not eta in lanes)
    for (std::size_t k = 0; k < N; ++k) {
      Book& b = books_[k];
      if (b.active && !b.eta_in_lanes) {
        evaluated_alone = true;
        b.environment = b.plant->environment.over_step(lane(t, k), *b.sea);
      }
    }
    // eta(t) of the lanes with a steady sea (Environment::over_step's, term by term; the rest of
    // their environment is the sea's constants).
    L eta_start = eta_constant_, eta_middle = eta_constant_, eta_end = eta_constant_;
    for (std::size_t i = 0; i < max_lane_sines; ++i) {
      const auto present = eta_sines_ > static_cast<double>(i);
      if (!any(present)) break;
      const SineStepTerms<L> terms =
          sine_step_terms(eta_[i].amplitude, eta_[i].frequency, eta_[i].phase, eta_[i].cos_half, eta_[i].sin_half,
                          eta_[i].cos_full, eta_[i].sin_full, t);
      eta_start = select(present, eta_start + terms.start, eta_start);
      eta_middle = select(present, eta_middle + terms.middle, eta_middle);
      eta_end = select(present, eta_end + terms.end, eta_end);
    }
    // Built whole when every lane's environment is in lanes (a default-built sample set and
    // then written lane by lane was a 700-byte clear and 84 stores a step).
    const typename BasicEnvironmentSample<L>::MeasurementError error{error_north_, error_east_, error_heading_,
                                                                     error_yaw_rate_};
    LaneStepSamples<L> environment{{eta_start + sea_yaw_, current_north_, current_east_, error},
                                   {eta_middle + sea_yaw_, current_north_, current_east_, error},
                                   {eta_end + sea_yaw_, current_north_, current_east_, error}};
    if (evaluated_alone) {
      for (std::size_t k = 0; k < N; ++k) {
        const Book& b = books_[k];
        if (!b.active || b.eta_in_lanes) continue;
        pack_environment(environment.start, k, b.environment.start);
        pack_environment(environment.middle, k, b.environment.middle);
        pack_environment(environment.end, k, b.environment.end);
      }
    }
    // The loop over the lanes' parts as packed now (a view, as the runner's).
    const Loop loop(vessel_, path_, controller_, rudder_limits_, metric_gain_);
    // Stage 1 doubles as the step-boundary sample.
    typename Loop::Stage boundary;
    const State k1 = loop.derivative(t, x_, environment.start, rudder, elapsed, boundary);
    bool integrate = false;
    // The actual rudder (a servo's angle) beside the command (M84), as the runner's.
    const L actual_rudder = yaw_input_of(vessel_, x_.vessel, boundary.applied_rudder);
    for (std::size_t k = 0; k < N; ++k) {
      Book& b = books_[k];
      if (!b.active) continue;
      const std::int64_t n = b.n;
      const double applied = lane(boundary.applied_rudder, k);
      const double cross_track = lane(boundary.truth.cross_track, k);
      if (check_) check_boundary(k, boundary);
      b.rudder = applied;
      // A step that switched is left out of the rudder rate's RMS (M84).
      b.sampled->add(n, cross_track, lane(actual_rudder, k), applied, b.result.path_switches != b.switches_before_step);
      b.switches_before_step = b.result.path_switches;
      const double abs_y = std::abs(cross_track);
      if constexpr (has_corners) b.corner_excursion = std::max(b.corner_excursion, -b.corner_side * cross_track);
      if (n >= b.tail_start) b.result.metrics.tail_max_abs_y = std::max(b.result.metrics.tail_max_abs_y, abs_y);
      if (n >= b.settled_start)
        b.result.metrics.settled_max_abs_y = std::fmax(b.result.metrics.settled_max_abs_y, abs_y);
      if constexpr (!std::is_same_v<EndClockOf<P>, NeverEnds<P>>)
        b.route_end.observe(path_of(b), pose_of_lane(boundary.pose, k), frame_of_lane(boundary.frame, k), lane(t, k));
      if (n == b.n_steps) {
        b.result.metrics.final_abs_y = abs_y;
        b.result.metrics.final_abs_we = std::abs(lane(boundary.scored_we, k));
        end(k);
        continue;
      }
      if ((n & (stop_poll_steps - 1)) == 0 && n > 0 && stop_requested()) {
        b.result.stopped = true;
        end(k);
        continue;
      }
      integrate = true;
    }
    rudder_ = select(active_lanes(), boundary.applied_rudder, rudder_);
    if (!integrate) return;
    // delta_n: the boundary's rudder, from which the stages are rate-limited (M20).
    const L start_rudder = boundary.applied_rudder;
    const L t_middle = t + 0.5 * h;
    const auto stage = [&](double fraction, const State& xs) __attribute__((always_inline)) {
      const bool middle = fraction < 1.0;
      return loop.derivative(middle ? t_middle : t_end, xs, middle ? environment.middle : environment.end, start_rudder,
                             fraction * h);
    };
    // Stages 2-4 inlined: the instruction-set entries below compile the whole step for their
    // set (a called stage would be an out-of-line copy of the baseline's).
    State next = rk4_step(stage, x_, k1, h);
    if constexpr (SwitchingPath<P>) take_switches(next, t, start_rudder);
    const auto finite = finite_probe_lanes<L>(next) == 0.0;
    controller_.constrain(next.controller);
    for (std::size_t k = 0; k < N; ++k) {
      Book& b = books_[k];
      if (!b.active || b.ended) continue;
      if (!lane(finite, k)) {
        // The lane's state stays the last finite one, as run_loop's.
        mark_non_finite(b.result, b.n, b.h);
        if (check_) invariant_failure({"run ends finite (status non_finite)", 0.0, 0.0}, b.n + 1, b.result.failed_time);
        end(k);
        continue;
      }
      b.result.steps = b.n + 1;
      // A steady sea's samples stay its first (its channels off or without variation).
      if (!b.eta_in_lanes) b.sea->advance();
      ++b.n;
    }
    // The lanes that stepped take the new state (whole vectors: lane by lane, each vector read
    // back would wait on its stores).
    const LaneMask<N> stepped = active_lanes();
    for_each_lane_value(x_, next, [stepped](L& into, const L& from) noexcept { into = select(stepped, from, into); });
    steps_done_ = select(stepped, steps_done_ + 1.0, steps_done_);
  }

  /// The lanes whose step crosses a switch of their path: each lane's step redone in double
  /// from its RK4 step (the bits the scalar step has) by run_loop's take_path_switches, its
  /// new state and active segment packed back.
  void take_switches(State& next, const L& t, const L& start_rudder) noexcept {
    // First in lanes, on the position (what a switching function reads of the pose): most
    // steps switch in no lane, and then no lane's state is unpacked.
    if constexpr (requires {
                    path_.switching_function(BasicPose<L>{});
                    next.vessel.x;
                    next.vessel.y;
                  }) {
      BasicPose<L> position;
      position.x = next.vessel.x;
      position.y = next.vessel.y;
      if (!any(path_.switching_function(position) >= 0.0)) return;
    }
    for (std::size_t k = 0; k < N; ++k) {
      Book& b = books_[k];
      if (!b.active) continue;
      typename V::State vessel_next;
      unpack_lane(vessel_next, next.vessel, k);
      if (!(b.path->switching_function(switching_pose(b.plant->vessel, vessel_next)) >= 0.0)) continue;
      ScalarState x;
      ScalarState scalar_next;
      unpack_lane(x, x_, k);
      unpack_lane(scalar_next, next, k);
      const ScalarLoop loop = closed_loop_of(*b.plant, *b.path, *b.controller);
      ContinuousHooks hooks;
      take_path_switches(loop, *b.path, *b.plant, *b.controller, *b.sea, lane(t, k), b.h, lane(start_rudder, k), x,
                         scalar_next, max_switches_per_step(*b.path), b.result, hooks,
                         [&b]() noexcept { enter_segment(b); });
      pack_lane(next, k, scalar_next);
      pack_lane(path_, k, path_lane_source(*b.path));
    }
  }

  /// The lanes running a case that has not ended.
  [[nodiscard]] LaneMask<N> active_lanes() const noexcept {
    L running = 0.0;
    for (std::size_t k = 0; k < N; ++k) running.set(k, books_[k].active ? 1.0 : 0.0);
    return running != 0.0;
  }

  /// The invariant harness's checks of lane k's step boundary (sim/invariants.hpp), on the
  /// lane's values as doubles: what run_loop checks.
  void check_boundary(std::size_t k, const typename Loop::Stage& boundary) const noexcept {
    const Book& b = books_[k];
    typename C::State state;
    unpack_lane(state, x_.controller, k);
    const ControlOutput control{lane(boundary.control.rudder, k), lane(boundary.control.output_we, k),
                                lane(boundary.control.nominal_we, k), lane(boundary.control.disturbance_estimate, k)};
    constexpr double unlimited = std::numeric_limits<double>::infinity();
    if (const auto violation = check_step(*b.controller, state, control, b.plant->rudder,
                                          lane(boundary.applied_rudder, k), b.rudder, b.n == 0 ? unlimited : b.h))
      invariant_failure(*violation, b.n, static_cast<double>(b.n) * b.h);
  }

  /// Lane k's run ends at its current state (run_loop's end of the run).
  void end(std::size_t k) noexcept {
    Book& b = books_[k];
    std::array<double, 3> integrals{};
    for (std::size_t i = 0; i < 3; ++i) integrals[i] = lane(x_.metrics[i], k);
    const double corner_overshoot = b.corner_reached ? b.corner_excursion : std::numeric_limits<double>::quiet_NaN();
    finish_run(b.result, integrals, *b.sampled, b.route_end.end_time(), corner_overshoot, b.plant->metrics, *b.sim);
    b.active = false;
    b.ended = true;
  }

  VesselKernel vessel_;
  PathKernel path_;
  ControllerKernel controller_;
  BasicRudderLimits<L> rudder_limits_;
  L metric_gain_ = 0.0;
  State x_{};
  L steps_done_ = 0.0;  ///< each lane's step count n (exact: n < 2^53)
  L step_ = 0.0;        ///< each lane's step h [s]
  L rudder_ = 0.0;      ///< each lane's rudder at its last step boundary [rad]
  std::array<Book, N> books_{};
  std::span<P> paths_;  ///< a switching path's copy per case (run)
  /// eta(t)'s sines in lanes (Disturbance::over_step): at most max_lane_sines a case (the
  /// paper's case 3 has two; a case with more is evaluated alone).
  static constexpr std::size_t max_lane_sines = 4;
  struct LaneSine {
    L amplitude = 0.0, frequency = 0.0, phase = 0.0, cos_half = 1.0, sin_half = 0.0, cos_full = 1.0, sin_full = 0.0;
  };
  std::array<LaneSine, max_lane_sines> eta_{};
  L eta_constant_ = 0.0;
  L eta_sines_ = 0.0;   ///< the sines of each lane's case (0 for a lane evaluated alone)
  /// A steady sea's constants (Environment's combine of its first sample): the wave yaw added
  /// to eta (-0 for a calm sea, which adds nothing), the current [m/s] and the measurement's
  /// error (+0: a steady sea has no noise or wave heading).
  L sea_yaw_ = -0.0, current_north_ = 0.0, current_east_ = 0.0;
  L error_north_ = 0.0, error_east_ = 0.0, error_heading_ = 0.0, error_yaw_rate_ = 0.0;
  bool check_ = false;  ///< the invariant harness is on (read once per run)
};

/// The engine's run of N lanes compiled for the baseline (SSE2), and for AVX2 and AVX-512F:
/// `flatten` inlines the whole engine (the loop, the kernels, the lane arithmetic) into the
/// entry, compiled for its set, while every out-of-line copy of those functions stays
/// baseline code, so that the linker can pick no copy of the wrong set (core/lanes.hpp). The
/// lane math is SLEEF's form for the set, called in place (the lane types LaneMath::sse2, avx
/// and avx512f). No FMA in any: the arithmetic is the scalar's, operation for operation.
template <Vessel V, Path P, ContinuousController C>
void run_lanes_baseline(std::span<const BatchCase<V, P, C>> cases, std::span<RunResult> results,
                        std::span<P> paths) noexcept {
  auto engine = std::make_unique<LaneBatch<2, V, P, C, LaneMath::sse2>>();
  engine->run(cases, results, paths);
}
template <Vessel V, Path P, ContinuousController C>
[[gnu::target("avx2"), gnu::flatten]] void run_lanes_avx2(std::span<const BatchCase<V, P, C>> cases,
                                                          std::span<RunResult> results, std::span<P> paths) noexcept {
  LaneBatch<4, V, P, C, LaneMath::avx> engine;
  engine.run(cases, results, paths);
}
template <Vessel V, Path P, ContinuousController C>
[[gnu::target("avx512f"), gnu::flatten]] void run_lanes_avx512(std::span<const BatchCase<V, P, C>> cases,
                                                               std::span<RunResult> results,
                                                               std::span<P> paths) noexcept {
  LaneBatch<8, V, P, C, LaneMath::avx512f> engine;
  engine.run(cases, results, paths);
}

}  // namespace detail

/// The lane width the batch engine uses on this machine: 8 with AVX-512, 4 with AVX2, 2
/// with SSE2 (core/lanes.hpp, lane_instruction_set()).
[[nodiscard]] inline std::size_t batch_lane_width() noexcept {
  switch (lane_instruction_set()) {
    case LaneInstructionSet::sse2:
      return 2;
    case LaneInstructionSet::avx2:
      return 4;
    case LaneInstructionSet::avx512:
      return 8;
  }
  return 2;
}

/// The lane count a user writes, "auto" (0: batch_lane_width()), "off" (1: one case at a time),
/// "2", "4" or "8"; nullopt for anything else. The one reading of `--lanes` and of Python's
/// `lanes=`.
[[nodiscard]] inline std::optional<std::size_t> parse_lanes(std::string_view text) noexcept {
  if (text == "auto") return 0;
  if (text == "off") return 1;
  if (text == "2") return 2;
  if (text == "4") return 4;
  if (text == "8") return 8;
  return std::nullopt;
}

/// Runs `cases` into `results` (the same size): the cases that runs_in_lanes in lanes of
/// width `lanes` at most (2, 4 or 8, as the machine's instruction set allows; 0 for
/// batch_lane_width()), the others through simulate(), each
/// result the bytes simulate() gives for that case. Allocates the engine once (setup); the
/// loop does not allocate.
template <Vessel V, Path P, ContinuousController C>
void simulate_batch(std::span<const BatchCase<V, P, C>> cases, std::span<RunResult> results, std::size_t lanes = 0) {
  if (lanes == 0) lanes = batch_lane_width();
  std::vector<BatchCase<V, P, C>> laned;
  std::vector<std::size_t> laned_index;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BatchCase<V, P, C>& c = cases[i];
    if (runs_in_lanes<V, P, C>(*c.plant)) {
      require_environment_step(c.plant->environment, c.sim.step);
      laned.push_back(c);
      laned_index.push_back(i);
    } else {
      results[i] = simulate(*c.plant, *c.controller, c.initial, c.sim);
    }
  }
  if (laned.empty()) return;
  if constexpr (lane_structure<V, P, C>) {
    std::vector<RunResult> laned_results(laned.size());
    // A switching path's copy per case, which its lane advances (the loop allocates nothing).
    std::vector<P> paths;
    if constexpr (SwitchingPath<P>) {
      paths.reserve(laned.size());
      for (const BatchCase<V, P, C>& c : laned) paths.push_back(c.plant->path);
    }
    // One entry per instruction set at its register width: 8 lanes on AVX2 (two registers a
    // value) measured slower than 4 (FDO-TLC 0.52 against 0.36 s for 100 cases,
    // docs/performance.md), and wider lanes than the registers gain nothing on SSE2; every
    // width gives the same bytes.
    const LaneInstructionSet set = lane_instruction_set();
    if (lanes >= 8 && set == LaneInstructionSet::avx512)
      detail::run_lanes_avx512<V, P, C>(laned, laned_results, paths);
    else if (lanes >= 4 && set != LaneInstructionSet::sse2)
      detail::run_lanes_avx2<V, P, C>(laned, laned_results, paths);
    else
      detail::run_lanes_baseline<V, P, C>(laned, laned_results, paths);
    for (std::size_t j = 0; j < laned.size(); ++j) results[laned_index[j]] = laned_results[j];
  }
}

}  // namespace trackline
