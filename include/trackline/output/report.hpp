#pragma once
/// @file
/// Reporting results to people: an aligned summary and markdown tables that also read well as
/// plain text. (Running a scenario with its trajectory recorded: study/recorded_run.hpp.)

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// The escape the summaries and tables apply to their cells; its callers print user text beside them.
#include "trackline/output/terminal_text.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// How a value in `unit` is shown to people (issue 25: angles in degrees where people read
/// them, SI in the data files): an angle (rad) or an angular rate (rad/s) in deg or deg/s,
/// scaled by 180/pi; anything else as it is. An integral of an angle (ITAE of w_e, rad s^2,
/// the paper's Table 2 unit) keeps its SI unit, so that it compares with the paper.
struct ShownUnit {
  double scale = 1.0;  ///< shown value = value * scale
  std::string unit;    ///< "deg", "deg/s" or `unit` as given
  bool angle = false;  ///< whether it was converted from rad or rad/s
};
[[nodiscard]] ShownUnit shown_unit(std::string_view unit);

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
