#pragma once
/// @file
/// Running a scenario with its trajectory recorded: the run that `trackline reproduce`, the
/// Python module and the MAT tests write out. In study/, not sim/, because the recorder it
/// fills (output/csv.hpp's TrajectoryRecorder) is the io layer's.

#include <vector>

#include "trackline/sim/assembly.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/study/route_statistics.hpp"

namespace trackline::io {

/// A run and the trajectory recorded at output.interval.
struct RecordedRun {
  RunResult result;
  std::vector<Sample> samples;
  RouteStatistics route;  ///< per piece of the route and corner, from `samples` (M86-M87)
};

/// Simulates `scenario` (validated once, where it was read or built: nothing is checked
/// again) recording every `scenario->record_every()` steps (each output.interval), into a
/// recorder reserved up front.
/// @throws RunStopped if stop_requested() ended it.
[[nodiscard]] RecordedRun simulate_recorded(const Validated<Scenario>& scenario);
/// The same with `controller` in place of the scenario's (sim/external_controller.hpp).
/// @throws ParameterError for a continuous scenario; what the controller threw; RunStopped.
[[nodiscard]] RecordedRun simulate_recorded(const Validated<Scenario>& scenario, ExternalController& controller);

}  // namespace trackline::io
