#pragma once
/// @file
/// Running a scenario with its trajectory recorded, and reporting the result to people:
/// an aligned summary and markdown tables that also read well as plain text.

#include <cstdint>
#include <string>
#include <vector>

#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// A run and the trajectory recorded at output.interval.
struct RecordedRun {
  RunResult result;
  std::vector<Sample> samples;
};

/// Validates `scenario`, then simulates it recording every `scenario.record_every()` steps
/// (each output.interval), into a recorder reserved up front.
/// @throws ParameterError if the scenario is invalid.
[[nodiscard]] RecordedRun simulate_recorded(const Scenario& scenario);

/// `value` with `digits` significant digits (printf %g), for people; files use the
/// round-trip forms (trackline::format_number, csv.hpp, json.hpp).
[[nodiscard]] std::string format_short(double value, int digits = 6);

/// The result of a run as aligned "label  value unit" lines, one per metric.
[[nodiscard]] std::string summary_text(const Scenario& scenario, const RunResult& result);

/// Cell alignment of a `markdown_table` column.
enum class Align { left, right };

/// A markdown table whose columns are padded to equal width, so the same text serves a
/// terminal and a .md file. Missing alignments are `Align::left`.
/// @throws std::invalid_argument if a row's size differs from the header's.
[[nodiscard]] std::string markdown_table(const std::vector<std::string>& header,
                                         const std::vector<std::vector<std::string>>& rows,
                                         const std::vector<Align>& align = {});

}  // namespace trackline::io
