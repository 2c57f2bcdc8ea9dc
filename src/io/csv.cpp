#include "trackline/io/csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace trackline::io {

void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
    return;
  }
  // 24 characters hold the longest shortest-form double ("-2.2250738585072014e-308").
  std::array<char, 32> buffer;
  const std::to_chars_result r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), r.ptr);
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(columns.size()) {
  if (columns.empty()) throw std::invalid_argument("CsvTable needs at least one column");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].empty() || columns[i].find_first_of(",\"\n\r") != std::string::npos)
      throw std::invalid_argument("CsvTable column name '" + columns[i] + "' would need quoting");
    if (i > 0) text_ += ',';
    text_ += columns[i];
  }
  text_ += '\n';
}

void CsvTable::reserve_rows(std::size_t rows) {
  // About 20 characters per number in the shortest round-trip form.
  text_.reserve(text_.size() + rows * columns_ * 20);
}

void CsvTable::add_row(std::span<const double> values) {
  if (values.size() != columns_)
    throw std::invalid_argument("CsvTable row has " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_) + " columns");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text_ += ',';
    append_number(text_, values[i]);
  }
  text_ += '\n';
}

TrajectoryRecorder::TrajectoryRecorder(std::int64_t steps, std::int64_t record_every) {
  // simulate() records step 0, every record_every-th step and the last step.
  const std::int64_t rows = (record_every > 0 ? steps / record_every + 1 : 1) + 1;
  samples_.reserve(static_cast<std::size_t>(rows));
}

namespace {

/// The one list of trajectory columns: name (with unit) and how to read it from a sample.
struct Column {
  const char* name;
  double (*value)(const Sample&);
};

constexpr std::array<Column, 12> columns{{
    {"t_s", [](const Sample& s) { return s.time; }},
    {"x_m", [](const Sample& s) { return s.vessel.x; }},
    {"y_m", [](const Sample& s) { return s.vessel.y; }},
    {"psi_rad", [](const Sample& s) { return s.vessel.psi; }},
    {"r_rad_s", [](const Sample& s) { return s.vessel.r; }},
    {"cross_track_m", [](const Sample& s) { return s.measurement.cross_track; }},
    {"rudder_rad", [](const Sample& s) { return s.rudder; }},
    {"rudder_command_rad", [](const Sample& s) { return s.control.rudder; }},
    {"we_rad", [](const Sample& s) { return s.control.output_we; }},
    {"we_nominal_rad", [](const Sample& s) { return s.control.nominal_we; }},
    {"eta_rad_s2", [](const Sample& s) { return s.eta; }},
    {"eta_hat_rad_s2", [](const Sample& s) { return s.control.disturbance_estimate; }},
}};

}  // namespace

const std::vector<std::string>& trajectory_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Column& c : columns) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

std::string trajectory_csv(const std::vector<Sample>& samples) {
  CsvTable table(trajectory_columns());
  table.reserve_rows(samples.size());
  std::array<double, columns.size()> row;
  for (const Sample& s : samples) {
    for (std::size_t i = 0; i < columns.size(); ++i) row[i] = columns[i].value(s);
    table.add_row(row);
  }
  return table.text();
}

}  // namespace trackline::io
