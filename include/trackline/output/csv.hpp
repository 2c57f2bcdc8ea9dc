#pragma once
/// @file
/// CSV output: numbers in their shortest round-trip form, a header row whose names carry
/// the units, and the trajectory of a run as one such table, built whole in memory
/// (`trajectory_csv`) or streamed row by row as the run records it (`TrajectoryCsvWriter`),
/// with the same text from the same row formatter.

#include <array>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/core/yaw_input.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline::io {

/// The header of a CSV table of numbers (comma-separated, "\n" line ends, no quoting:
/// column names are plain identifiers); the rows are written by format_trajectory_row.
class CsvTable {
 public:
  /// @throws std::invalid_argument if `columns` is empty or a name needs quoting.
  explicit CsvTable(std::vector<std::string> columns);
  /// Number of columns.
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }
  /// The header line.
  [[nodiscard]] const std::string& text() const noexcept { return text_; }

 private:
  std::size_t columns_;
  std::string text_;
};

/// Appends `cell` to `out` as one CSV field that reads back as one field (RFC 4180: quoted,
/// quotes doubled, if it holds a comma, a quote or a line break) and that no spreadsheet runs
/// as a formula: a text starting with '=', '+', '-', '@', a tab or a carriage return gets a
/// leading "'" (OWASP's CSV-injection rule), unless it is a number ("-1.5", "-inf" stay).
/// The one writer of a text cell in trackline's CSV files (sweep cases.csv).
void append_csv_cell(std::string& out, std::string_view cell);

/// Collects the samples of a run. Its capacity is reserved up front from the number of
/// steps, so recording inside the simulation loop never allocates.
class TrajectoryRecorder {
 public:
  /// Room for every sample `simulate` records for `steps` steps at `record_every`.
  TrajectoryRecorder(std::int64_t steps, std::int64_t record_every);
  /// Records one sample; never reallocates within the reserved capacity.
  void operator()(const Sample& sample) noexcept { samples_.push_back(sample); }
  /// The samples so far.
  [[nodiscard]] const std::vector<Sample>& samples() const noexcept { return samples_; }
  /// Moves the samples out, leaving the recorder empty.
  [[nodiscard]] std::vector<Sample> take() noexcept { return std::move(samples_); }

 private:
  std::vector<Sample> samples_;
};

/// The trajectory columns, units in the names: t_s, x_m, y_m, psi_rad, r_rad_s,
/// cross_track_m, rudder_rad, rudder_command_rad, we_rad, we_nominal_rad, eta_rad_s2,
/// eta_hat_rad_s2, ..., rudder_angle_rad (docs/cli.md), for a vessel steered by `input`:
/// the three yaw-input columns carry its names and unit (yaw_moment_n_m,
/// yaw_moment_command_n_m, yaw_moment_actual_n_m for the Otter; core/yaw_input.hpp).
[[nodiscard]] std::vector<std::string> trajectory_columns(const YawInput& input = rudder_angle_input);

/// The number in column `column` (an index into `trajectory_columns()`) of `sample`'s
/// trajectory row: what the CSV writes as text and the MAT file (mat.hpp) as a double.
/// @pre column < trajectory_columns().size()
[[nodiscard]] double trajectory_value(const Sample& sample, std::size_t column) noexcept;

/// The header line of the trajectory CSV: `trajectory_columns(input)` joined by commas, "\n".
[[nodiscard]] std::string trajectory_header(const YawInput& input = rudder_angle_input);

/// Room for one trajectory row: 12 numbers of at most 24 characters in the shortest
/// round-trip form ("-2.2250738585072014e-308"), 11 commas and the "\n", with margin.
inline constexpr std::size_t trajectory_row_capacity = 16 * 32;
/// Caller-owned storage for `format_trajectory_row`, reused from row to row.
using TrajectoryRowBuffer = std::array<char, trajectory_row_capacity>;

/// Formats the trajectory CSV row of `sample` ("\n" included) into `buffer` and returns
/// it; valid until `buffer` is reused. The one place the row format lives: `trajectory_csv`
/// and `TrajectoryCsvWriter` both use it. Never allocates.
[[nodiscard]] std::string_view format_trajectory_row(const Sample& sample, TrajectoryRowBuffer& buffer) noexcept;

/// The samples as CSV text with the `trajectory_columns(input)` header.
[[nodiscard]] std::string trajectory_csv(const std::vector<Sample>& samples, const YawInput& input = rudder_angle_input);

/// A recorder for `simulate` that writes each sample as a trajectory CSV row to a stream as
/// it comes, so a run's memory does not grow with its row count. The text is exactly
/// `trajectory_csv` of the same samples. Recording allocates nothing itself (the stream may:
/// an ostringstream grows, OutputBatch::open's stream does not) and never throws: the
/// stream reports write failures through its state (OutputBatch::open's stream to
/// `commit()`).
class TrajectoryCsvWriter {
 public:
  /// Writes the header (`trajectory_header(input)`) to `out`, which must outlive the writer.
  /// @throws std::invalid_argument if `out` has an exception mask set: a throwing write
  /// inside the noexcept simulation loop would terminate the program.
  explicit TrajectoryCsvWriter(std::ostream& out, const YawInput& input = rudder_angle_input);
  /// Writes the row of `sample`.
  void operator()(const Sample& sample) noexcept;
  /// Rows written so far (the header not counted).
  [[nodiscard]] std::int64_t rows() const noexcept { return rows_; }

 private:
  std::ostream* out_;
  TrajectoryRowBuffer buffer_{};
  std::int64_t rows_ = 0;
};

/// The columns of a manoeuvre trial's CSV, units in the names: t_s, x_m, y_m, psi_rad,
/// r_rad_s, speed_m_s, course_rad, rudder_command_rad, rudder_angle_rad (docs/cli.md), the
/// last two named for `input` (yaw_moment_command_n_m, yaw_moment_actual_n_m for the Otter);
/// the heading steps add the autopilot's psi_ref_rad and psi_d_rad.
[[nodiscard]] std::vector<std::string> manoeuvre_columns(const YawInput& input = rudder_angle_input,
                                                         ManoeuvreType type = ManoeuvreType::turning_circle);

/// A trial's samples as CSV text with the `manoeuvre_columns(input, type)` header: step 0,
/// every `every`-th sample (>= 1) and the last, numbers in the trajectory CSV's form.
[[nodiscard]] std::string manoeuvre_csv(const std::vector<ManoeuvreSample>& samples, std::int64_t every,
                                        const YawInput& input = rudder_angle_input,
                                        ManoeuvreType type = ManoeuvreType::turning_circle);

}  // namespace trackline::io
