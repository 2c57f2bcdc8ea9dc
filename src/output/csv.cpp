#include "trackline/output/csv.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "trackline/core/error.hpp"

namespace trackline::io {
namespace {

/// The longest text `write_number` writes: the longest shortest-form double,
/// "-2.2250738585072014e-308".
constexpr std::size_t longest_number = 24;
/// The room `write_number` is given, with margin over `longest_number`.
constexpr std::size_t number_capacity = 32;

/// Writes the CSV text of `value` at `first` (at least `number_capacity` characters of room)
/// and returns one past its end: trackline::format_number's text (the shortest round-trip
/// form, or "nan", "inf", "-inf"; tests/io/test_csv.cpp checks that they agree), written
/// into the caller's buffer because the trajectory row formatter runs inside the
/// simulation loop, where nothing may allocate or throw.
char* write_number(char* first, double value) noexcept {
  const auto copy = [first](std::string_view text) {
    std::memcpy(first, text.data(), text.size());
    return first + text.size();
  };
  if (std::isnan(value)) return copy("nan");
  if (std::isinf(value)) return copy(value > 0 ? "inf" : "-inf");
  const std::to_chars_result r = std::to_chars(first, first + number_capacity, value);
  assert(r.ec == std::errc());
  return r.ptr;
}

}  // namespace

void append_csv_cell(std::string& out, std::string_view cell) {
  std::string neutral;
  if (!cell.empty() && std::string_view("=+-@\t\r").find(cell.front()) != std::string_view::npos) {
    double number = 0.0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), number);
    if (ec != std::errc() || end != cell.data() + cell.size()) {
      neutral = "'" + std::string(cell);
      cell = neutral;
    }
  }
  if (cell.find_first_of(",\"\n\r") == std::string_view::npos) {
    out += cell;
    return;
  }
  out += '"';
  for (const char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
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

TrajectoryRecorder::TrajectoryRecorder(std::int64_t steps, std::int64_t record_every) {
  // simulate() records step 0, every record_every-th step and the last step.
  const std::int64_t rows = (record_every > 0 ? steps / record_every + 1 : 1) + 1;
  // A reservation the machine refuses is the scenario's size, not a bug (core/error.hpp).
  trackline::reserve_rows(samples_, rows);
}

namespace {

/// Which of the vessel's yaw input a column holds, if any: its name is then the input's
/// (YawInput's applied_column, command_column, actual_column), else the column's own.
enum class YawColumn : std::uint8_t { none, applied, command, actual };

/// A column of a CSV of samples S: its name (with unit; a rudder-steered vessel's for a yaw
/// input column) and how to read it from a sample.
template <class S>
struct Column {
  const char* name;
  double (*value)(const S&);
  YawColumn yaw = YawColumn::none;
};

/// The name of column `c` for a vessel steered by `input`.
template <class S>
std::string name_of(const Column<S>& c, const YawInput& input) {
  switch (c.yaw) {
    case YawColumn::none: return c.name;
    case YawColumn::applied: return input.applied_column();
    case YawColumn::command: return input.command_column();
    case YawColumn::actual: return input.actual_column();
  }
  return c.name;
}

/// The names of `list`, in order, for a vessel steered by `input`: what a CSV's header and
/// the tools read. A rudder-steered vessel's are the columns' own names.
template <class S, std::size_t N>
std::vector<std::string> names_of(const std::array<Column<S>, N>& list, const YawInput& input) {
  std::vector<std::string> out;
  for (const Column<S>& c : list) {
    out.push_back(name_of(c, input));
    assert(c.yaw == YawColumn::none || input != rudder_angle_input || out.back() == c.name);
  }
  return out;
}

/// The one list of trajectory columns.
constexpr std::array<Column<Sample>, 19> columns{{
    {"t_s", [](const Sample& s) { return s.time; }},
    {"x_m", [](const Sample& s) { return s.vessel.x; }},
    {"y_m", [](const Sample& s) { return s.vessel.y; }},
    {"psi_rad", [](const Sample& s) { return s.vessel.psi; }},
    {"r_rad_s", [](const Sample& s) { return s.vessel.r; }},
    {"cross_track_m", [](const Sample& s) { return s.measurement.cross_track; }},
    {"rudder_rad", [](const Sample& s) { return s.rudder; }, YawColumn::applied},
    {"rudder_command_rad", [](const Sample& s) { return s.control.rudder; }, YawColumn::command},
    {"we_rad", [](const Sample& s) { return s.control.output_we; }},
    {"we_nominal_rad", [](const Sample& s) { return s.control.nominal_we; }},
    {"eta_rad_s2", [](const Sample& s) { return s.eta; }},
    {"eta_hat_rad_s2", [](const Sample& s) { return s.control.disturbance_estimate; }},
    {"along_track_m", [](const Sample& s) { return s.frame.along_track; }},
    {"path_tangent_rad", [](const Sample& s) { return s.frame.tangent; }},
    {"curvature_1_m", [](const Sample& s) { return s.frame.curvature; }},
    {"segment", [](const Sample& s) { return static_cast<double>(s.segment); }},
    {"course_rad", [](const Sample& s) { return s.course; }},
    {"speed_m_s", [](const Sample& s) { return s.speed; }},
    {"rudder_angle_rad", [](const Sample& s) { return s.rudder_angle; }, YawColumn::actual},
}};

}  // namespace

std::vector<std::string> trajectory_columns(const YawInput& input) { return names_of(columns, input); }

double trajectory_value(const Sample& sample, std::size_t column) noexcept {
  assert(column < columns.size());
  return columns[column].value(sample);
}

std::string trajectory_header(const YawInput& input) {
  // CsvTable checks the names and joins them; its text is the header alone.
  return CsvTable(trajectory_columns(input)).text();
}

// Every number is given number_capacity characters of room; the last one starts after at
// most 15 numbers of longest_number and their commas (15 x 25 + 32 = 407 <= 512), and the
// longest row is 16 x 24 + 16 separators = 400.
static_assert(trajectory_row_capacity >= (columns.size() - 1) * (longest_number + 1) + number_capacity);
static_assert(trajectory_row_capacity >= columns.size() * (longest_number + 1));

std::string_view format_trajectory_row(const Sample& sample, TrajectoryRowBuffer& buffer) noexcept {
  char* end = buffer.data();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) *end++ = ',';
    end = write_number(end, columns[i].value(sample));
  }
  *end++ = '\n';
  return {buffer.data(), static_cast<std::size_t>(end - buffer.data())};
}

std::string trajectory_csv(const std::vector<Sample>& samples, const YawInput& input) {
  std::string text = trajectory_header(input);
  // About 20 characters a number in the shortest round-trip form.
  text.reserve(text.size() + samples.size() * columns.size() * 20);
  TrajectoryRowBuffer buffer;
  for (const Sample& s : samples) text += format_trajectory_row(s, buffer);
  return text;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(std::ostream& out, const YawInput& input) : out_(&out) {
  if (out.exceptions() != std::ios::goodbit)
    throw std::invalid_argument("TrajectoryCsvWriter needs a stream that does not throw (exception mask goodbit)");
  const std::string header = trajectory_header(input);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
}

void TrajectoryCsvWriter::operator()(const Sample& sample) noexcept {
  const std::string_view row = format_trajectory_row(sample, buffer_);
  out_->write(row.data(), static_cast<std::streamsize>(row.size()));
  ++rows_;
}

namespace {

/// The one list of manoeuvre columns, as `columns` is for the trajectory.
/// The last two are the heading-steps trial's only (the autopilot's references).
constexpr std::array<Column<ManoeuvreSample>, 11> manoeuvre_column_list{{
    {"t_s", [](const ManoeuvreSample& s) { return s.time; }},
    {"x_m", [](const ManoeuvreSample& s) { return s.x; }},
    {"y_m", [](const ManoeuvreSample& s) { return s.y; }},
    {"psi_rad", [](const ManoeuvreSample& s) { return s.heading; }},
    {"r_rad_s", [](const ManoeuvreSample& s) { return s.yaw_rate; }},
    {"speed_m_s", [](const ManoeuvreSample& s) { return s.speed; }},
    {"course_rad", [](const ManoeuvreSample& s) { return s.course; }},
    {"rudder_command_rad", [](const ManoeuvreSample& s) { return s.rudder_command; }, YawColumn::command},
    {"rudder_angle_rad", [](const ManoeuvreSample& s) { return s.rudder_angle; }, YawColumn::actual},
    {"psi_ref_rad", [](const ManoeuvreSample& s) { return s.heading_reference; }},
    {"psi_d_rad", [](const ManoeuvreSample& s) { return s.desired_heading; }},
}};

/// How many of the list's columns trial `type` writes.
std::size_t manoeuvre_column_count(ManoeuvreType type) noexcept {
  switch (type) {
    case ManoeuvreType::turning_circle:
    case ManoeuvreType::zigzag:
      return manoeuvre_column_list.size() - 2;
    case ManoeuvreType::heading_steps:
      return manoeuvre_column_list.size();
  }
  return manoeuvre_column_list.size();  // not reached: every value is listed
}

}  // namespace

std::vector<std::string> manoeuvre_columns(const YawInput& input, ManoeuvreType type) {
  std::vector<std::string> names = names_of(manoeuvre_column_list, input);
  names.resize(manoeuvre_column_count(type));
  return names;
}

std::string manoeuvre_csv(const std::vector<ManoeuvreSample>& samples, std::int64_t every, const YawInput& input,
                          ManoeuvreType type) {
  std::string text = CsvTable(manoeuvre_columns(input, type)).text();
  const std::size_t count = manoeuvre_column_count(type);
  const auto stride = static_cast<std::size_t>(std::max<std::int64_t>(every, 1));
  std::array<char, number_capacity> number{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k % stride != 0 && k + 1 != samples.size()) continue;
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) text += ',';
      const char* end = write_number(number.data(), manoeuvre_column_list[i].value(samples[k]));
      text.append(number.data(), static_cast<std::size_t>(end - number.data()));
    }
    text += '\n';
  }
  return text;
}

}  // namespace trackline::io
