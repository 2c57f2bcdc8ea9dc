#pragma once
/// @file
/// JSON output. One writer for every JSON file: keys in insertion order, doubles in the
/// shortest form that reads back exactly, non-finite doubles as null (JSON has no NaN).

#include <string>

#include <nlohmann/json.hpp>

#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// The JSON value type of trackline's files: an object keeps its keys in insertion order.
using Json = nlohmann::ordered_json;

/// `value` as text, indented by 2, with a final newline.
[[nodiscard]] std::string json_text(const Json& value);

/// The summary of one run: controller, scenario, the metrics, steps, step, duration, status
/// and, for a non_finite run, failed_step and failed_time, with final_abs_y, final_abs_we
/// and tail_max_abs_y null because the run never got there (docs/cli.md, summary.json).
[[nodiscard]] Json summary_json(const Scenario& scenario, const RunResult& result);

}  // namespace trackline::io
