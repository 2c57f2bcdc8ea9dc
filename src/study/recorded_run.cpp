#include "trackline/study/recorded_run.hpp"

#include <cstdint>

#include "trackline/output/csv.hpp"

namespace trackline::io {

RecordedRun simulate_recorded(const Validated<Scenario>& scenario) {
  const std::int64_t every = scenario->record_every();
  TrajectoryRecorder recorder(scenario->simulation.steps(), every);
  RecordedRun run;
  run.result = simulate(scenario, recorder, every);
  run.samples = recorder.take();
  run.route = route_statistics(scenario->path, run.samples);
  return run;
}

RecordedRun simulate_recorded(const Validated<Scenario>& scenario, ExternalController& controller) {
  require_sampled_for_external(scenario->controller.connection);  // before the recorder is reserved
  const std::int64_t every = scenario->record_every();
  TrajectoryRecorder recorder(scenario->simulation.steps(), every);
  RecordedRun run;
  run.result = simulate(scenario, controller, recorder, every);
  run.samples = recorder.take();
  run.route = route_statistics(scenario->path, run.samples);
  return run;
}

}  // namespace trackline::io
