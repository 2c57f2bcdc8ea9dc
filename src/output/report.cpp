// Run summaries and markdown tables (output/report.hpp); the escape of their cells is
// terminal_text.cpp.
#include "trackline/output/report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "trackline/core/error.hpp"

namespace trackline::io {

ShownUnit shown_unit(std::string_view unit) {
  if (unit == "rad") return {180.0 / std::numbers::pi, "deg", true};
  if (unit == "rad/s") return {180.0 / std::numbers::pi, "deg/s", true};
  return {1.0, std::string(unit), false};
}

std::string summary_text(const Scenario& scenario, const RunResult& result) {
  const Metrics& m = result.metrics;
  std::vector<std::pair<std::string, std::string>> lines{
      {"scenario", terminal_text(scenario.name)},
      {"controller", std::string(display_name(scenario.controller.type))},
      {"status", std::string(to_string(result.status))},
      {"steps", std::to_string(result.steps) + " of h = " + format_short(scenario.simulation.step, 6) + " s (" +
                    format_short(static_cast<double>(result.steps) * scenario.simulation.step, 6) + " s of " +
                    format_short(scenario.simulation.duration, 6) + " s)"},
  };
  const bool stopped = result.status == RunStatus::non_finite;
  auto unless_stopped = [&](double v, const std::string& unit) {
    return stopped ? std::string("- (the run stopped early)") : format_short(v, 6) + unit;
  };
  if (stopped)
    lines.emplace_back("failed at", "step " + std::to_string(result.failed_step) + ", t = " +
                                        format_short(result.failed_time, 6) + " s (state became non-finite)");
  const YawInput& input = scenario.vessel.yaw_input();
  for (const MetricField& field : metric_fields) {
    const MetricName named = metric_name(field, input);
    // An angle or an angular rate in degrees, as every figure and table for people has it
    // (docs/cli.md, "Figures: orientation, units, layout"; shown_unit).
    const ShownUnit shown = shown_unit(named.unit);
    const double v = field.get(m) * shown.scale;
    const std::string unit = " " + shown.unit;
    std::string value = field.span == MetricSpan::whole_run ? format_short(v, 6) + unit
                        : field.span == MetricSpan::may_be_missing
                            ? (std::isnan(v) ? std::string("- (not reached)") : format_short(v, 6) + unit)
                            : unless_stopped(v, unit);
    lines.emplace_back(named.label, std::move(value));
  }
  std::size_t width = 0;
  for (const auto& [label, value] : lines) width = std::max(width, label.size());
  std::string out;
  for (const auto& [label, value] : lines) out += label + std::string(width + 2 - label.size(), ' ') + value + '\n';
  return out;
}

namespace {

/// Display width in terminal columns: counts UTF-8 code points, not bytes, so that "ω" or
/// "ε" in a header does not skew the padding.
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string markdown_table(const std::vector<std::string>& given_header,
                           const std::vector<std::vector<std::string>>& given_rows, const std::vector<Align>& align) {
  // A cell is one cell on one line whatever it holds: control bytes escaped as on a
  // terminal, a '|' as markdown's "\|" and a backslash as "\\" (else a text ending in a
  // backslash would escape the escape: "\\|" splits the cell).
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : terminal_text(text))
      out += c == '|' ? std::string("\\|") : c == '\\' ? std::string("\\\\") : std::string(1, c);
    return out;
  };
  std::vector<std::string> header;
  for (const std::string& h : given_header) header.push_back(cell(h));
  std::vector<std::vector<std::string>> rows;
  rows.reserve(given_rows.size());
  for (const auto& given : given_rows) {
    rows.emplace_back();
    for (const std::string& c : given) rows.back().push_back(cell(c));
  }
  std::vector<std::size_t> width(header.size(), 3);  // markdown needs at least "---"
  for (std::size_t c = 0; c < header.size(); ++c) width[c] = std::max(width[c], display_width(header[c]));
  for (const auto& row : rows) {
    if (row.size() != header.size())
      throw std::invalid_argument("markdown_table: a row has " + std::to_string(row.size()) + " cells for " +
                                  std::to_string(header.size()) + " columns");
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
  }
  auto alignment = [&](std::size_t c) { return c < align.size() ? align[c] : Align::left; };
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string pad(width[c] - display_width(cells[c]), ' ');
      out += ' ' + (alignment(c) == Align::right ? pad + cells[c] : cells[c] + pad) + " |";
    }
    return out + '\n';
  };
  std::string out = line(header);
  out += '|';
  for (std::size_t c = 0; c < header.size(); ++c)
    out += (alignment(c) == Align::right ? ' ' + std::string(width[c] - 1, '-') + ':'
                                         : ' ' + std::string(width[c], '-')) + " |";
  out += '\n';
  for (const auto& row : rows) out += line(row);
  return out;
}

}  // namespace trackline::io
