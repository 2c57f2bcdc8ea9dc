#pragma once
/// @file
/// The closed loop as one ODE over a vessel, a path and a controller (docs/architecture.md):
/// the vessel's state, the controller's internal states and the metric integrals, integrated
/// together by RK4 as the paper's continuous-time design implies (model.md M21). The
/// controller is evaluated in every RK4 stage.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "trackline/control/controller.hpp"
#include "trackline/control/speed.hpp"
#include "trackline/core/finite.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/plant/environment.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/vessel.hpp"

namespace trackline {

/// Everything outside the controller, held fixed during a run: the true vessel, its
/// environment, the path, the steering machine and how the run is scored.
template <Vessel V, Path P>
struct Plant {
  using VesselModel = V;
  using PathModel = P;
  V vessel;
  Environment environment;
  P path;
  RudderLimits rudder;
  MetricsParams metrics;
  /// How the controller is connected: the direction it is told as its heading, and its
  /// sample period and delay (control/connection.hpp; the runner reads them).
  ConnectionParams connection{};
  /// The speed controller of a vessel with a surge input (control/speed.hpp); ignored for a
  /// vessel without one (Scenario::validate refuses `type: pi` there).
  SpeedControlParams speed{};
};

/// The speed controller of vessel `vessel` under `params`: the PI designed on its surge model
/// (M78), or inactive for a vessel without a surge input.
template <Vessel V>
[[nodiscard]] SpeedController speed_controller_of(const V& vessel, const SpeedControlParams& params) noexcept {
  if constexpr (VesselTakesSurge<V>)
    return SpeedController(params, vessel.surge_model(), vessel.surge_force_limits());
  else
    return SpeedController();
}

/// Controllers that reuse the loop's shared terms (core/signals.hpp) instead of calling
/// libm again for them; T is the loop's scalar (double, or lanes: core/lanes.hpp).
template <class C, class T = double>
concept TakesSharedTerms = requires(const C c, const BasicMeasurement<T> m, const BasicSharedTerms<T> t,
                                    const typename C::State s) {
  { c.evaluate(m, t, s) } noexcept -> std::same_as<typename C::Evaluation>;
};

/// The scalar of a loop's parts: a kernel's `Scalar` (core/lanes.hpp: lanes for the batch
/// engine, double for a model that derives from its kernel), else double.
template <class V>
struct scalar_of {
  using type = double;
};
template <class V>
requires requires { typename V::Scalar; }
struct scalar_of<V> {
  using type = typename V::Scalar;
};
template <class V>
using ScalarOf = typename scalar_of<V>::type;

/// The speed controller's state in the loop (model.md M77): its integral z [m] for a vessel
/// with a surge input (plant/vessel.hpp, VesselTakesSurge), nothing for another, whose loop
/// state and arithmetic stay what they were.
template <class V>
using SpeedStateOf = std::conditional_t<VesselTakesSurge<V>, std::array<double, 1>, std::array<ScalarOf<V>, 0>>;

/// The number of scalars in a state: N for std::array<S, N>, else T::size.
template <class T>
inline constexpr std::size_t state_size_v = T::size;
template <class S, std::size_t N>
inline constexpr std::size_t state_size_v<std::array<S, N>> = N;

/// The stacked state of a closed loop: vessel, controller, metric integrals. A struct rather
/// than one flat array, so that each part is read and written in place (no copies per
/// stage); RK4 works on it member by member (`components`).
/// The speed controller's part (SpeedStateT, std::array<double, 0 or 1>) comes last, so that
/// the flat indices of the others are what they were.
template <class VesselStateT, class ControllerStateT, class SpeedStateT = std::array<double, 0>, class T = double>
struct LoopState {
  static constexpr std::size_t vessel_size = state_size_v<VesselStateT>;
  static constexpr std::size_t controller_size = state_size_v<ControllerStateT>;
  static constexpr std::size_t metric_size = 3;  ///< ITAE w_e, IAE y, ITAE y (M22, M23)
  static constexpr std::size_t speed_size = state_size_v<SpeedStateT>;  ///< the speed PI's z (M77)
  static constexpr std::size_t size = vessel_size + controller_size + metric_size + speed_size;

  VesselStateT vessel;
  ControllerStateT controller;
  std::array<T, metric_size> metrics;
  SpeedStateT speed{};

  /// The parts RK4 steps member by member (core/rk4.hpp's axpy and rk4_combine).
  static constexpr std::tuple components{&LoopState::vessel, &LoopState::controller, &LoopState::metrics,
                                         &LoopState::speed};

  /// Flat access in the order vessel, controller, metrics, speed (for tests and tools, not the loop).
  [[nodiscard]] double& operator[](std::size_t i) noexcept {
    if (i < vessel_size) return vessel[i];
    if (i < vessel_size + controller_size) return controller[i - vessel_size];
    if constexpr (speed_size > 0)
      if (i >= vessel_size + controller_size + metric_size) return speed[i - vessel_size - controller_size - metric_size];
    return metrics[i - vessel_size - controller_size];
  }
  [[nodiscard]] double operator[](std::size_t i) const noexcept {
    if (i < vessel_size) return vessel[i];
    if (i < vessel_size + controller_size) return controller[i - vessel_size];
    if constexpr (speed_size > 0)
      if (i >= vessel_size + controller_size + metric_size) return speed[i - vessel_size - controller_size - metric_size];
    return metrics[i - vessel_size - controller_size];
  }

  /// True when every component is finite (core/finite.hpp).
  [[nodiscard]] bool finite() const noexcept { return all_finite(vessel, controller, metrics, speed); }
};

/// The pose the sensors report: the truth `pose` plus the measurement error `error` on the
/// position, heading and yaw rate (model.md M48-M49). The course and speed over ground are
/// the truth's (a satellite receiver's velocity, not derived from the noisy fixes).
[[nodiscard]] inline Pose sensed(Pose pose, const EnvironmentSample::MeasurementError& error) noexcept {
  pose.x += error.north;
  pose.y += error.east;
  pose.heading += error.heading;
  pose.yaw_rate += error.yaw_rate;
  const math::SineCosine heading = math::sincos(pose.heading);
  pose.cos_heading = heading.cos;
  pose.sin_heading = heading.sin;
  return pose;
}

/// What a controller outside the registry is given at a sample (sim/external_controller.hpp):
/// the sensed pose, the path frame of its position and the errors the built-in controllers
/// see (the same Measurement, noise and `controller.output` included), with the time and the
/// path's active segment the runner adds.
struct Observation {
  double time = 0.0;         ///< t [s]
  Pose pose;                 ///< the sensed pose (M49): position, heading and yaw rate with their noise
  PathFrame frame;           ///< the path frame of the sensed position
  Measurement measurement;   ///< what the built-in controllers are given
  std::int64_t segment = 0;  ///< the path's active segment (0 for a path without segments)
};

/// The closed loop's right-hand side: vessel V on path P under controller C. A view: it
/// refers to the parts it is built from, which must outlive it (the runner's path copy, so
/// that a switching path's `advance` is seen at once). Written once over the scalar T of
/// its parts: double for the runner's models, lanes for the batch engine's kernels
/// (sim/batch.hpp), each lane the double loop of its case.
template <class V, class P, class C>
class ClosedLoop {
 public:
  using T = ScalarOf<V>;
  using State = LoopState<typename V::State, typename C::State, SpeedStateOf<V>, T>;
  static constexpr std::size_t metric_offset = State::vessel_size + State::controller_size;
  static constexpr std::size_t size = State::size;

  /// Everything a stage computes that a recorder or the invariant checks may want.
  struct Stage {
    BasicPose<T> pose;                ///< the truth
    BasicPathFrame<T> frame;          ///< the path frame of the true pose
    BasicMeasurement<T> truth;        ///< the true path-frame errors (what the metrics score)
    BasicMeasurement<T> measurement;  ///< what the controller saw (= truth with exact sensors)
    BasicControlOutput<T> control;
    T applied_rudder;  ///< after the rudder limits [rad]
    BasicEnvironmentSample<T> environment;
    T scored_we;  ///< w_e = psi_e + atan(k_m y) with the metrics' own gain [rad] (M22)
    /// The surge force commanded tau_X [N] and the surge speed u [m/s] (a vessel with a surge
    /// input; 0 for another).
    T surge_force = 0.0;
    T surge_speed = 0.0;
  };

  /// `heading_source`: what the controller is told as its heading (M68); `perturbed`: whether
  /// the environment's measurement error can be nonzero (SeaProcess::measurement_perturbed),
  /// read once per run so that an exact measurement costs one predictable branch per stage.
  ClosedLoop(const V& vessel, const P& path, const C& controller, const BasicRudderLimits<T>& rudder,
             const MetricsParams& metrics, HeadingSource heading_source = HeadingSource::heading,
             bool perturbed = false, const SpeedController& speed = SpeedController()) noexcept
      : vessel_(vessel),
        path_(path),
        controller_(controller),
        rudder_(rudder),
        speed_(speed),
        metric_gain_(metrics.k),
        heading_source_(heading_source),
        perturbed_(perturbed),
        measures_truth_(!perturbed && heading_source == HeadingSource::heading) {}
  /// The lane loop (sim/batch.hpp): exact sensors and the heading as the controller's
  /// heading, which is what the batch engine runs in lanes; k_m per lane.
  ClosedLoop(const V& vessel, const P& path, const C& controller, const BasicRudderLimits<T>& rudder,
             T metric_gain) noexcept requires is_lanes<T> : vessel_(vessel),
                                                            path_(path),
                                                            controller_(controller),
                                                            rudder_(rudder),
                                                            metric_gain_(metric_gain),
                                                            heading_source_(HeadingSource::heading),
                                                            perturbed_(false),
                                                            measures_truth_(true) {}

  /// What the controller measures of vessel state `v` in `environment` on the path (model.md
  /// M0, with the measurement error of M48-M49 and the course of M68).
  [[nodiscard]] Measurement measurement(const typename V::State& v, const EnvironmentSample& environment) const noexcept {
    const Pose pose = vessel_.pose(v, environment);
    if (measures_truth_) return measure(pose, path_.frame(pose));
    const Pose seen = controller_view(pose, environment);
    return measure(seen, path_.frame(seen));
  }

  /// The observation of vessel state `v` in `environment` (Observation above; its time and
  /// segment left 0 for the runner): measurement() with the pose and frame it came from.
  [[nodiscard]] Observation observe(const typename V::State& v, const EnvironmentSample& environment) const noexcept {
    const Pose truth = vessel_.pose(v, environment);
    const Pose seen = controller_view(truth, environment);
    const PathFrame frame = path_.frame(seen);
    Observation o;
    o.pose = perturbed_ ? sensed(truth, environment.measurement_error) : truth;
    o.frame = frame;
    o.measurement = measure(seen, frame);
    return o;
  }

  /// The true path-frame errors of vessel state `v` in `environment` (what the metrics score).
  [[nodiscard]] Measurement truth(const typename V::State& v, const EnvironmentSample& environment) const noexcept {
    const Pose pose = vessel_.pose(v, environment);
    return measure(pose, path_.frame(pose));
  }

  /// Stacks the initial state: the vessel's, the controller latched on the first
  /// measurement (in the environment at the start), zero integrals.
  [[nodiscard]] State initial(const typename V::State& v0, const EnvironmentSample& environment) const noexcept {
    return State{v0, controller_.initial_state(measurement(v0, environment)), {}};
  }

  /// The loop at time t [s] and state x in environment `environment` (the caller evaluates
  /// it, once per distinct stage time); `previous_rudder` [rad] is the rudder at the start
  /// of the step and `elapsed` [s] the time since, for the rate limit. Returns the stacked
  /// derivative (built in place) and writes the stage's signals to `stage`. Always inlined:
  /// each of the runner's four stages then keeps only the signals it uses (the boundary
  /// stage's are recorded, the others' discarded), which GCC does not see across a call.
  [[nodiscard, gnu::always_inline]] State derivative(T t, const State& x, const BasicEnvironmentSample<T>& environment,
                                                     T previous_rudder, T elapsed, Stage& stage) const noexcept {
    return derivative_into(t, x, environment, previous_rudder, elapsed, &stage);
  }

  /// derivative() for callers that do not need the stage's signals: no Stage is built (a
  /// discarded one was zeroed and copied, about 700 bytes a stage in four lanes, and GCC
  /// kept both).
  [[nodiscard, gnu::always_inline]] State derivative(T t, const State& x, const BasicEnvironmentSample<T>& environment,
                                                     T previous_rudder, T elapsed) const noexcept {
    return derivative_into(t, x, environment, previous_rudder, elapsed, nullptr);
  }

  [[nodiscard]] const V& vessel() const noexcept { return vessel_; }
  [[nodiscard]] const P& path() const noexcept { return path_; }
  [[nodiscard]] const C& controller() const noexcept { return controller_; }
  [[nodiscard]] const BasicRudderLimits<T>& rudder() const noexcept { return rudder_; }
  [[nodiscard]] HeadingSource heading_source() const noexcept { return heading_source_; }
  [[nodiscard]] const SpeedController& speed_controller() const noexcept { return speed_; }

 private:
  /// derivative(), writing the stage's signals to `*stage` unless it is null (a constant in
  /// each always-inlined caller, so the branch folds away).
  [[nodiscard, gnu::always_inline]] State derivative_into(T t, const State& x,
                                                          const BasicEnvironmentSample<T>& environment,
                                                          T previous_rudder, T elapsed, Stage* stage) const noexcept {
    using std::abs;  // and trackline's for lanes, by argument-dependent lookup
    const BasicPose<T> pose = vessel_.pose(x.vessel, environment);
    const BasicPathFrame<T> frame = path_.frame(pose);
    const BasicMeasurement<T> truth = measure(pose, frame);
    // The metrics' atan(k_m y), computed once and offered to the controller (exact reuse).
    const T metric_argument = metric_gain_ * truth.cross_track;
    const T metric_atan = math::atan(metric_argument);
    // What the controller is given: the truth's terms, or (cold, out of line) the sensed ones.
    const SeenTerms seen =
        measures_truth_
            ? SeenTerms{truth, BasicSharedTerms<T>{relative_heading_sine(pose, frame),
                                                   relative_heading_cosine(pose, frame), metric_argument, metric_atan}}
            : seen_by_controller(pose, frame, environment);
    const BasicMeasurement<T>& m = seen.measurement;
    const BasicSharedTerms<T>& shared = seen.shared;
    const typename C::Evaluation e = evaluate_controller(m, shared, x.controller);
    const T applied = rudder_.apply(e.output.rudder, previous_rudder, elapsed);
    const T scored_we = truth.heading + metric_atan;  // M22
    const T abs_y = abs(truth.cross_track);
    if (stage != nullptr) *stage = Stage{pose, frame, truth, m, e.output, applied, environment, scored_we};
    if constexpr (VesselTakesSurge<V>) {
      // The surge command: the vessel's own, or the speed PI's (M77-M79), its integral held
      // while the propulsion cannot deliver it. The yaw moment delivered depends on it.
      const SurgeStage surge = surge_stage(x.vessel, x.speed[0], applied);
      if (stage != nullptr) {
        stage->surge_force = surge.force;
        stage->surge_speed = vessel_.surge_speed(x.vessel);
      }
      return State{vessel_.derivative(x.vessel, applied, surge.force, environment, t),
                   controller_.derivative(m, x.controller, e, vessel_.delivered_yaw_input(applied, surge.force)),
                   {t * abs(scored_we), abs_y, t * abs_y},  // M22, M23
                   {surge.integral_rate}};
    } else {
      // The vessel is given the command; the controller is told what the steering delivers of
      // it (the same value for every vessel without an allocation that can fall short).
      return State{vessel_derivative(x.vessel, pose, applied, environment, t),
                   controller_.derivative(m, x.controller, e, delivered_yaw_input_of(vessel_, applied)),
                   {t * abs(scored_we), abs_y, t * abs_y}};  // M22, M23
    }
  }

  /// A stage's surge command and the speed PI's integral rate (M77, M79).
  struct SurgeStage {
    double force;          ///< tau_X [N]
    double integral_rate;  ///< z' [m/s]
  };
  [[nodiscard, gnu::always_inline]] SurgeStage surge_stage(const typename V::State& v, double integral,
                                                           double yaw_input) const noexcept {
    if (!speed_.active()) return {vessel_.surge_command(), 0.0};
    const SpeedController::Command command = speed_.command(vessel_.surge_speed(v), integral);
    return {command.force,
            speed_.integral_rate(command, vessel_.delivered_surge_force(command.force, yaw_input))};
  }

  /// The measurement and shared terms the controller is given when they are not the truth's:
  /// the sensed pose on the frame of the sensed position, or the course; the vessel and the
  /// metrics keep the true heading (model.md M49, M68). Out of line and cold: inlined, it
  /// would make derivative() too large for GCC to keep inlining the controller into it.
  struct SeenTerms {
    BasicMeasurement<T> measurement;
    BasicSharedTerms<T> shared;
  };
  [[gnu::noinline, gnu::cold]] SeenTerms seen_by_controller(
      const BasicPose<T>& pose, const BasicPathFrame<T>& frame,
      const BasicEnvironmentSample<T>& environment) const noexcept {
    if constexpr (is_lanes<T>) {
      // The lane loop measures the truth (its constructor), so derivative() never comes here.
      __builtin_trap();
    } else {
      const Pose seen = controller_view(pose, environment);
      const PathFrame seen_frame = perturbed_ ? path_.frame(seen) : frame;
      const Measurement m = measure(seen, seen_frame);
      const double argument = metric_gain_ * m.cross_track;
      return {m, SharedTerms{relative_heading_sine(seen, seen_frame), relative_heading_cosine(seen, seen_frame),
                             argument, math::atan(argument)}};
    }
  }

  /// The pose the controller is given: the sensed one (M49), and with `controller.output:
  /// course` the course over ground in place of the heading (M68). Its direction cosines come
  /// from the velocity over ground, which the pose already holds (no libm call).
  [[nodiscard]] Pose controller_view(const Pose& truth, const EnvironmentSample& environment) const noexcept {
    Pose seen = perturbed_ ? sensed(truth, environment.measurement_error) : truth;
    if (heading_source_ == HeadingSource::course) {
      // The course comes from the receiver's velocity: the heading's noise does not reach it.
      seen.heading = truth.course;
      if (truth.course == truth.heading) {
        // Without drift or current: the heading's cosines, bit for bit.
        seen.cos_heading = truth.cos_heading;
        seen.sin_heading = truth.sin_heading;
      } else if (truth.speed > 0.0) {
        seen.cos_heading = truth.velocity_north / truth.speed;
        seen.sin_heading = truth.velocity_east / truth.speed;
      } else {
        const math::SineCosine course = math::sincos(truth.course);
        seen.cos_heading = course.cos;
        seen.sin_heading = course.sin;
      }
    }
    return seen;
  }

  /// The controller's evaluation, with the shared terms when it takes them. Always inlined
  /// like derivative() (a call would return the evaluation through memory).
  [[nodiscard, gnu::always_inline]] typename C::Evaluation evaluate_controller(
      const BasicMeasurement<T>& m, const BasicSharedTerms<T>& shared, const typename C::State& s) const noexcept {
    if constexpr (TakesSharedTerms<C, T>)
      return controller_.evaluate(m, shared, s);
    else
      return controller_.evaluate(m, s);
  }

  /// Always inlined: a lane form's call left out of line in an instruction-set entry of the
  /// batch engine would pass its vectors in baseline code's registers (sim/batch.hpp).
  [[nodiscard, gnu::always_inline]] typename V::State vessel_derivative(const typename V::State& v,
                                                                        const BasicPose<T>& pose, T rudder,
                                                                        const BasicEnvironmentSample<T>& environment,
                                                                        T t) const noexcept {
    if constexpr (requires { vessel_.derivative(v, pose, rudder, environment, t); })
      return vessel_.derivative(v, pose, rudder, environment, t);
    else
      return vessel_.derivative(v, rudder, environment, t);
  }

  const V& vessel_;
  const P& path_;
  const C& controller_;
  const BasicRudderLimits<T>& rudder_;
  SpeedController speed_;
  T metric_gain_;
  HeadingSource heading_source_;
  bool perturbed_;       ///< the sea can perturb the measurement (noise, wave heading)
  bool measures_truth_;  ///< the controller is given the truth: exact sensors, heading
};

}  // namespace trackline
