#pragma once
/// @file
/// A controller that is not in the registry, run in trackline's loop (issue 24 requirement 1;
/// docs/own-controller.md): a sampled law behind the type-erased interface ExternalController,
/// given at each sample the measurement the built-in controllers see (noise included) and
/// returning the rudder command. It runs through the runner's digital hook as a registered
/// controller run sampled does (DigitalHooks, sim/runner.hpp): the same sample period
/// (controller.sample_time), delay queue (controller.delay), rudder limits, metrics, status and
/// samples. One loop per vessel model and path (src/sim/simulate_vessel.hpp), whatever the
/// controller: its law is called through a virtual function once a sample, not inlined.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trackline/control/sampled.hpp"
#include "trackline/core/error.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline {

/// What an external controller is given at a sample: the same sensed errors as the built-in
/// controllers (Stage::measurement of sim/closed_loop.hpp: the sensors' noise, M49, and
/// `controller.output: course`, M68, included), with the pose and path frame they come from.
struct ControllerInput {
  double time = 0.0;           ///< t [s] of the sample
  double cross_track = 0.0;    ///< y_e [m], positive to starboard of the path's direction
  double heading_error = 0.0;  ///< psi_e = ssa(psi - chi_p) [rad] (the course's with controller.output: course)
  double yaw_rate = 0.0;       ///< r [rad/s], sensed
  double along_track = 0.0;    ///< s [m]: distance along the path (the active segment's for a route)
  double path_tangent = 0.0;   ///< chi_p [rad], clockwise from north
  double curvature = 0.0;      ///< kappa [1/m], positive turning to starboard; 0 on a line
  double course = 0.0;         ///< course over ground chi [rad]
  double speed = 0.0;          ///< speed over ground U [m/s]
  double x = 0.0;              ///< north position [m], sensed
  double y = 0.0;              ///< east position [m], sensed
  double heading = 0.0;        ///< psi [rad], sensed, not wrapped
  /// The rudder the steering machine applied over the sample period just past, its mean [rad]
  /// (after the angle and rate limits; 0 at the first sample). For a thrust-steered vessel
  /// (the Otter) the yaw moment delivered [N m].
  double applied_rudder = 0.0;
  double sample_time = 0.0;  ///< T_s [s]: the time since the previous sample (controller.sample_time)
  std::int64_t segment = 0;  ///< the path's active segment (0 for a path without segments)

  /// The Measurement a registered controller is given at the same sample.
  [[nodiscard]] Measurement measurement() const noexcept {
    return Measurement{cross_track, heading_error, yaw_rate, curvature, speed};
  }
};

/// A controller outside the registry, sampled: implement update() (and, if it keeps state,
/// reset(); if it has a rule for a route's corner, on_path_switch()). Called on the thread
/// that runs the run, once a sample; any of them may throw, which ends the run and is
/// rethrown by simulate() after it. An object runs one run at a time.
class ExternalController {
 public:
  virtual ~ExternalController() = default;
  /// The rudder command [rad] (the yaw moment [N m] for a thrust-steered vessel) to hold
  /// until the next sample, before the loop's delay and rudder limits. A non-finite value is
  /// refused: the last command is held and the sample's status is numerical_fault (as
  /// Sampled<C> refuses a step that would give one).
  virtual double update(const ControllerInput& input) = 0;
  /// Called once before a run's first sample: forget any state of a previous run.
  virtual void reset() {}
  /// A switching path (a route) advanced to its next segment between two samples: `before`
  /// is that instant in the old segment's frame, `after` in the new one's (model.md M31).
  /// Returns a command that replaces the one last returned (nullopt keeps it).
  virtual std::optional<double> on_path_switch(const ControllerInput& before, const ControllerInput& after) {
    (void)before, (void)after;
    return std::nullopt;
  }
  /// The name in results, tables and figures: a short spelling ("my-smc") ...
  [[nodiscard]] virtual std::string name() const { return "external"; }
  /// ... and the display name (default: name()).
  [[nodiscard]] virtual std::string display_name() const { return name(); }
};

/// Any continuous-time law C (one that models ContinuousController, registered or not) as an
/// ExternalController: Sampled<C> (control/sampled.hpp) stepped at each sample, as the
/// runner's DigitalHooks step a registered controller. Sampled<C>'s own refusals (a faulty
/// measurement, a numerical fault) hold its last command.
template <ContinuousController C>
class SampledLaw final : public ExternalController {
 public:
  SampledLaw(C law, std::string name, std::string display_name = {})
      : sampled_(std::move(law)),
        name_(std::move(name)),
        display_name_(display_name.empty() ? name_ : std::move(display_name)) {}

  double update(const ControllerInput& input) override {
    return sampled_.update(input.measurement(), input.sample_time, input.applied_rudder).rudder;
  }
  void reset() override { sampled_.reset(); }
  std::optional<double> on_path_switch(const ControllerInput& before, const ControllerInput& after) override {
    return sampled_.path_switched(before.measurement(), after.measurement()).rudder;
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::string display_name() const override { return display_name_; }
  [[nodiscard]] const Sampled<C>& sampled() const noexcept { return sampled_; }

 private:
  Sampled<C> sampled_;
  std::string name_;
  std::string display_name_;
};

namespace detail {

/// The runner's digital hook for an ExternalController (DigitalHooks' for Sampled<C>, with the
/// whole Observation): calls it every `period` steps with the mean rudder applied over the
/// period past, queues its command `delay` samples, holds it between samples. An exception
/// from the controller is kept (error()) and ends the run at that step (ended()). The queue
/// is allocated at setup; a step allocates nothing on the controller's behalf (what the
/// controller does in its call is its own).
class ExternalHooks {
 public:
  ExternalHooks(ExternalController& controller, std::int64_t period, std::int64_t delay, double step)
      : controller_(&controller), schedule_(period, delay), sample_time_(static_cast<double>(period) * step) {}

  template <class Observe>
  void before_step(std::int64_t n, Observe&& observe, double applied_rudder) noexcept {
    double mean_rudder = 0.0;
    if (!schedule_.sample_due(n, applied_rudder, mean_rudder)) return;
    const ControllerInput input = input_of(observe(), mean_rudder);
    double command = 0.0;
    try {
      command = controller_->update(input);
    } catch (...) {
      fail();
      return;
    }
    schedule_.push(output_of(command));
  }

  /// A switch inside a step: the controller's rule now, its command (if any) replacing the newest.
  void path_switched(const Observation& before, const Observation& after) noexcept {
    if (ended_) return;
    std::optional<double> command;
    try {
      command = controller_->on_path_switch(input_of(before, last_mean_rudder_), input_of(after, last_mean_rudder_));
    } catch (...) {
      fail();
      return;
    }
    if (!command) return;
    schedule_.replace_newest(output_of(*command));
  }

  [[nodiscard]] const ControlOutput& held() const noexcept { return schedule_.held(); }
  /// Whether the controller threw: the runner ends the run.
  [[nodiscard]] bool ended() const noexcept { return ended_; }
  /// What it threw (null when it did not).
  [[nodiscard]] const std::exception_ptr& error() const noexcept { return error_; }
  static constexpr bool continuous = false;
  static constexpr bool observes_pose = true;

 private:
  [[nodiscard]] ControllerInput input_of(const Observation& o, double mean_rudder) noexcept {
    last_mean_rudder_ = mean_rudder;
    ControllerInput in;
    in.time = o.time;
    in.cross_track = o.measurement.cross_track;
    in.heading_error = o.measurement.heading;
    in.yaw_rate = o.measurement.yaw_rate;
    in.along_track = o.frame.along_track;
    in.path_tangent = o.frame.tangent;
    in.curvature = o.measurement.curvature;
    in.course = o.pose.course;
    in.speed = o.pose.speed;
    in.x = o.pose.x;
    in.y = o.pose.y;
    in.heading = o.pose.heading;
    in.applied_rudder = mean_rudder;
    in.sample_time = sample_time_;
    in.segment = o.segment;
    return in;
  }

  /// The command as the sample's output: refused (last one held, numerical_fault) unless finite.
  [[nodiscard]] ControlOutput output_of(double command) noexcept {
    ControlOutput out;
    if (std::isfinite(command)) {
      last_command_ = command;
      out.rudder = command;
    } else {
      out.rudder = last_command_;
      out.status = UpdateStatus::numerical_fault;
    }
    return out;
  }

  void fail() noexcept {
    error_ = std::current_exception();
    ended_ = true;
  }

  ExternalController* controller_;
  SampleSchedule schedule_;
  double sample_time_;
  double last_mean_rudder_ = 0.0;
  double last_command_ = 0.0;
  bool ended_ = false;
  std::exception_ptr error_;
};

}  // namespace detail

/// Throws ParameterError naming controller.sample_time unless `connection` is sampled.
inline void require_sampled_for_external(const ConnectionParams& connection) {
  if (!connection.sampled())
    throw ParameterError("controller.sample_time",
                         "is " + format_number(connection.sample_time) +
                             " (continuous), and an external controller runs sampled: it is called once a sample "
                             "through the loop's digital hook. Set controller.sample_time to its period [s], a whole "
                             "number of simulation.step (docs/own-controller.md)");
}

/// The run of `controller` on `plant` (sim/runner.hpp's loop with ExternalHooks): reset(),
/// then a sample every plant.connection.sample_time, its commands delayed and limited as a
/// registered controller's. Recorded as simulate() for a registered one records.
/// @throws ParameterError if the connection is continuous or the environment is not
/// prepared for sim.step; what the controller threw, after the run it ended; RunStopped if
/// stop_requested() ended it.
template <Vessel V, Path P, class Recorder = NoRecorder>
RunResult simulate(const Plant<V, P>& plant, ExternalController& controller, const typename V::State& initial,
                   const SimulationParams& sim, Recorder&& record = Recorder{}, std::int64_t record_every = 0) {
  require_environment_step(plant.environment, sim.step);
  require_sampled_for_external(plant.connection);
  const auto period = std::max<std::int64_t>(1, std::llround(plant.connection.sample_time / sim.step));
  controller.reset();
  detail::ExternalHooks hooks(controller, period, std::llround(plant.connection.delay), sim.step);
  const detail::HeldCommand held(hooks.held());
  RunResult result = detail::run_loop(plant, held, initial, sim, std::forward<Recorder>(record), record_every, hooks);
  if (hooks.error()) std::rethrow_exception(hooks.error());
  return result;
}

/// The scenario's run with `controller` in place of the one controller.type names: its
/// vessel, sea, path, rudder limits, connection (sample time and delay) and metrics. The
/// scenario must be sampled (controller.sample_time > 0). One compiled loop per vessel model
/// and path, shared by every external controller (src/sim/simulate_vessel.hpp).
/// @throws ParameterError for an invalid or continuous scenario; what the controller threw,
/// after the run it ended; RunStopped if stop_requested() ended it.
RunResult simulate(const Validated<Scenario>& scenario, ExternalController& controller, SampleSink record = {},
                   std::int64_t record_every = 0);
RunResult simulate(const Scenario& scenario, ExternalController& controller, SampleSink record = {},
                   std::int64_t record_every = 0);

}  // namespace trackline
