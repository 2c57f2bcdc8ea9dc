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
  return run;
}

}  // namespace trackline::io
