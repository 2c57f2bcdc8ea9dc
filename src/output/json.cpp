#include "trackline/output/json.hpp"

#include <cmath>

namespace trackline::io {

std::string json_text(const Json& value) {
  // error_handler::replace: a stray invalid UTF-8 byte in a scenario name must not abort a
  // finished run's output.
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Json summary_json(const Scenario& scenario, const RunResult& result) {
  const Metrics& m = result.metrics;
  // A run that stopped early never reached its final step or its last 10 %: those values
  // do not exist, and 0 would read as perfect convergence.
  const bool stopped = result.status == RunStatus::non_finite;
  auto unless_stopped = [&](double v) { return stopped ? Json(nullptr) : Json(v); };
  Json j;
  j["controller"] = std::string(to_string(scenario.controller.type));
  j["scenario"] = scenario.name;
  j["status"] = std::string(to_string(result.status));
  // In metric_fields' order, except that summary.json, older than that list, gives the
  // last-10 % index last; kept so that the file stays the same.
  const YawInput& input = scenario.vessel.yaw_input();
  for (const bool last_tenth : {false, true})
    for (const MetricField& field : metric_fields)
      if ((field.span == MetricSpan::last_tenth) == last_tenth)
        j[metric_name(field, input).key] = field.span == MetricSpan::whole_run ? Json(field.get(m))
                                    : field.span == MetricSpan::may_be_missing
                                        ? (std::isnan(field.get(m)) ? Json(nullptr) : Json(field.get(m)))
                                        : unless_stopped(field.get(m));
  j["steps"] = result.steps;
  j["step"] = scenario.simulation.step;
  j["duration"] = scenario.simulation.duration;
  if (result.status == RunStatus::non_finite) {
    j["failed_step"] = result.failed_step;
    j["failed_time"] = result.failed_time;
  }
  return j;
}

}  // namespace trackline::io
