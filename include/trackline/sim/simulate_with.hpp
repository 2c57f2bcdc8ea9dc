#pragma once
/// @file
/// A scenario run with a continuous-time law that is not registered: any class that models
/// ContinuousController (control/controller.hpp) in place of the one controller.type names
/// (docs/own-controller.md). Header-only: the loop is compiled for the caller's class, for
/// every vessel model and path the scenario may name, in the caller's translation unit.

#include <cstdint>
#include <type_traits>
#include <utility>
#include <variant>

#include "trackline/control/controller.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/path_params.hpp"
#include "trackline/plant/vessel_type.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/sim/stop.hpp"

namespace trackline {

/// The run of `scenario` with `controller` in place of its controller.type: the scenario's
/// vessel, sea, path, rudder limits, connection and metrics, through simulate(plant, ...)
/// (sim/runner.hpp). Continuous (integrated with the plant by RK4) or, with
/// controller.sample_time, sampled by Sampled<C> through the loop's digital hook, as a
/// registered controller runs. The scenario's step bound is that of its controller.type:
/// the bound of `controller`'s own modes (model.md section 5.1) is the caller's to respect.
/// simulation.stop route_end as simulate(const Scenario&) (M85).
/// @throws RunStopped if stop_requested() ended it.
template <ContinuousController C, class Recorder = NoRecorder>
RunResult simulate_with(const Validated<Scenario>& checked, const C& controller, Recorder&& record = Recorder{},
                        std::int64_t record_every = 0) {
  const RunResult result =
      run_until_stop(checked, !std::is_same_v<std::remove_cvref_t<Recorder>, NoRecorder>,
                     [&](const Validated<Scenario>& run, bool recorded) {
                       return run->vessel.visit_type([&]<class V>(std::type_identity<V>) {
                         return with_plant_of<V>(run, [&](const auto& plant, const auto& start) {
                           return recorded ? simulate(plant, controller, start, run->simulation, record, record_every)
                                           : simulate(plant, controller, start, run->simulation, NoRecorder{}, 0);
                         });
                       });
                     });
  if (result.stopped) throw RunStopped();
  return result;
}

/// The same for a scenario not yet validated.
/// @throws ParameterError if it is invalid; RunStopped if stop_requested() ended it.
template <ContinuousController C, class Recorder = NoRecorder>
RunResult simulate_with(const Scenario& scenario, const C& controller, Recorder&& record = Recorder{},
                        std::int64_t record_every = 0) {
  return simulate_with(Validated<Scenario>(scenario), controller, std::forward<Recorder>(record), record_every);
}

}  // namespace trackline
