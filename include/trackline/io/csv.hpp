#pragma once
/// @file
/// CSV output: numbers in their shortest round-trip form, a header row whose names carry
/// the units, and the trajectory of a run as one such table.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/sim/runner.hpp"

namespace trackline::io {

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars);
/// non-finite values as "nan", "inf", "-inf". The same text as trackline::format_number,
/// without a string per number (a trajectory has about a million).
void append_number(std::string& out, double value);

/// A table of numbers rendered as CSV text (comma-separated, "\n" line ends, no quoting:
/// column names are plain identifiers).
class CsvTable {
 public:
  /// @throws std::invalid_argument if `columns` is empty or a name needs quoting.
  explicit CsvTable(std::vector<std::string> columns);
  /// Reserves room for `rows` rows (an estimate, to avoid regrowing the text).
  void reserve_rows(std::size_t rows);
  /// Appends one row.
  /// @throws std::invalid_argument unless `values` has one value per column.
  void add_row(std::span<const double> values);
  /// Number of columns.
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }
  /// The header and every row so far.
  [[nodiscard]] const std::string& text() const noexcept { return text_; }

 private:
  std::size_t columns_;
  std::string text_;
};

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
/// eta_hat_rad_s2 (docs/cli.md).
[[nodiscard]] const std::vector<std::string>& trajectory_columns();

/// The samples as CSV text with the `trajectory_columns()` header.
[[nodiscard]] std::string trajectory_csv(const std::vector<Sample>& samples);

}  // namespace trackline::io
