#include "trackline/output/json.hpp"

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
  j["itae_we"] = m.itae_we;
  j["iae_y"] = m.iae_y;
  j["itae_y"] = m.itae_y;
  j["final_abs_y"] = unless_stopped(m.final_abs_y);
  j["final_abs_we"] = unless_stopped(m.final_abs_we);
  j["max_abs_rudder"] = m.max_abs_rudder;
  j["total_rudder_variation"] = m.total_rudder_variation;
  j["tail_max_abs_y"] = unless_stopped(m.tail_max_abs_y);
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
