#pragma once
/// @file
/// A run assembled from a Scenario: its environment, its plant, and simulate(const Scenario&)
/// dispatching once on the vessel, path and controller it names. The loop itself, generic
/// over vessel, path and controller, is sim/runner.hpp's.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "trackline/core/validated.hpp"
#include "trackline/guidance/path_params.hpp"
#include "trackline/plant/environment.hpp"
#include "trackline/plant/vessel_type.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline {

/// A non-owning reference to what records a scenario's samples: any callable taking
/// `const Sample&` (a lambda, a writer object, std::ref of one). It refers to the callable it
/// was made from, which must outlive it: pass it straight to simulate(). Default: records
/// nothing. simulate(const Scenario&) takes this rather than a template parameter so that
/// its many instantiations (vessel x path x controller) are compiled once, in the library.
class SampleSink {
 public:
  SampleSink() noexcept = default;
  template <class F>
    requires(!std::same_as<std::remove_cvref_t<F>, SampleSink> && std::invocable<std::remove_reference_t<F>&, const Sample&>)
  SampleSink(F&& sink) noexcept  // NOLINT: implicit, any recorder is a sink
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(sink)))),
        call_([](void* object, const Sample& sample) { (*static_cast<std::remove_reference_t<F>*>(object))(sample); }) {}

  void operator()(const Sample& sample) const {
    if (call_ != nullptr) call_(object_, sample);
  }
  /// Whether it records anything (a default-constructed sink does not).
  [[nodiscard]] explicit operator bool() const noexcept { return call_ != nullptr; }

 private:
  void* object_ = nullptr;
  void (*call_)(void*, const Sample&) = nullptr;
};

/// The environment of `scenario`: eta(t) and its sea, both for steps of simulation.step, the
/// one place the run's step enters the plant (the runner takes the same value).
[[nodiscard]] inline Environment make_environment(const Scenario& scenario) {
  return Environment(scenario.disturbance, scenario.environment, scenario.sensors, scenario.simulation.step);
}

/// The same for a validated scenario: its disturbance and sea built from their sections
/// unchecked (Scenario::validate checked them), only the step's sign checked.
[[nodiscard]] inline Environment make_environment(const Validated<Scenario>& checked) {
  const Scenario& scenario = *checked;
  return Environment(part_of(checked, scenario.disturbance), part_of(checked, scenario.environment),
                     part_of(checked, scenario.sensors), scenario.simulation.step);
}

/// The plant of `scenario` with vessel model `vessel` and path `path`. The rudder limits and
/// the metrics' parameters are held as given (no part checks them).
/// @throws ParameterError if the scenario's disturbance, environment or sensors are invalid.
template <Vessel V, Path P>
[[nodiscard]] Plant<V, P> make_plant(const Scenario& scenario, V vessel, P path) {
  const RudderLimits rudder = rudder_limits_of(vessel, scenario.rudder);
  return Plant<V, P>{std::move(vessel), make_environment(scenario), std::move(path), rudder, scenario.metrics,
                     scenario.controller.connection, scenario.controller.speed};
}

/// The same for a validated scenario: nothing is checked again (its vessel and path are
/// built from it unchecked too: make_vessel_of, make_path).
template <Vessel V, Path P>
[[nodiscard]] Plant<V, P> make_plant(const Validated<Scenario>& checked, V vessel, P path) {
  const Scenario& scenario = *checked;
  const RudderLimits rudder = rudder_limits_of(vessel, scenario.rudder);
  return Plant<V, P>{std::move(vessel), make_environment(checked), std::move(path), rudder, scenario.metrics,
                     scenario.controller.connection, scenario.controller.speed};
}

/// Calls `run(plant, start)` with the plant of the validated scenario on vessel model V (its
/// Params, path and sea built from the Validated unchecked: Scenario::validate checked every
/// part) and the vessel state it starts from, and returns what `run` returns: the one place
/// a run is assembled, whichever controller then runs on it (registered, external, or a
/// caller's own class).
template <Vessel V, class Run>
decltype(auto) with_plant_of(const Validated<Scenario>& checked, Run&& run) {
  const Scenario& scenario = *checked;
  const V vessel = make_vessel_of<V>(part_of(checked, scenario.vessel));
  const typename V::State start = initial_state_of(vessel, scenario.initial);
  return std::visit(
      [&](auto path) {
        const auto plant = make_plant(checked, vessel, std::move(path));
        return run(plant, start);
      },
      make_path(part_of(checked, scenario.path)));
}

/// The smallest step n with n h >= `time` [s], in the runner's own arithmetic (t_n = n h), so
/// that the step at which a run observes an instant is never cut off by round-off.
[[nodiscard]] inline std::int64_t step_reaching(double time, double h) noexcept {
  auto n = static_cast<std::int64_t>(std::ceil(time / h));
  while (static_cast<double>(n) * h < time) ++n;
  return n;
}

/// A run of `scenario` ended as its simulation.stop says (M85), `run(checked, recorded)` the
/// run of a validated scenario, recording (the caller's recorder) when `recorded`. With
/// route_end, a first run without recording finds the route's end t_e over the whole
/// duration; the run returned is the same scenario again over ceil((t_e + t_m) / h) steps (at
/// most the duration's), the same trajectory cut there, so that every index, the last-10 %
/// and oscillation windows among them, is of the run up to the end and its margin. A route
/// that has not ended by the duration gives the whole run. Up to twice a run's cost: the end
/// is known only once reached, and the windows are shares of the run's length. `records`:
/// whether the caller records (without, a whole-duration probe is itself the run).
template <class Run>
RunResult run_until_stop(const Validated<Scenario>& scenario, bool records, Run&& run) {
  const SimulationParams& sim = scenario->simulation;
  if (sim.stop == RunEnd::duration) return run(scenario, true);
  RunResult probe = run(scenario, false);
  const double end = probe.metrics.route_end_time;
  if (probe.stopped || !std::isfinite(end)) return records ? run(scenario, true) : probe;
  const std::int64_t steps =
      std::min(sim.steps(), std::max(step_reaching(end, sim.step), step_reaching(end + sim.stop_margin, sim.step)));
  Scenario cut = *scenario;
  cut.simulation.duration = static_cast<double>(steps) * sim.step;
  return run(Validated<Scenario>(std::move(cut)), true);
}

/// Runs a whole scenario with the vessel, path and controller it names (dispatch once, then
/// a static loop; src/sim/simulate*.cpp), recording through `record` as the template above.
/// Validates the scenario once; the parts are then built from it unchecked.
/// @throws ParameterError if the scenario is invalid; RunStopped if stop_requested() ended it.
RunResult simulate(const Scenario& scenario, SampleSink record = {}, std::int64_t record_every = 0);
/// The same for a scenario already validated (ScenarioUse::closed_loop): nothing is checked again.
/// @throws RunStopped if stop_requested() ended it.
RunResult simulate(const Validated<Scenario>& scenario, SampleSink record = {}, std::int64_t record_every = 0);

/// Runs each scenario (validated, ScenarioUse::closed_loop) as simulate(scenario) does:
/// results[i] is scenarios[i]'s, with the same bytes. Those of one structure (vessel, path
/// and controller types) that the batch engine runs (sim/batch.hpp, runs_in_lanes) run
/// together, one per SIMD lane, `lanes` wide (2, 4 or 8; 0: the machine's widest,
/// batch_lane_width(); 1: every case through simulate()). src/sim/batch.cpp.
/// @throws RunStopped if stop_requested() ended a run.
std::vector<RunResult> simulate_batch(std::span<const Validated<Scenario>* const> scenarios, std::size_t lanes = 0);

}  // namespace trackline
