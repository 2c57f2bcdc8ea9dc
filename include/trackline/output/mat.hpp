#pragma once
/// @file
/// MATLAB/Octave output: the tables and metrics of a command as a MAT file (level 5, no
/// compression), written through libmatio into an OutputBatch so that it appears with the
/// other files or not at all. A MAT file is built from a small tree of values (`MatValue`):
/// column vectors of doubles, text, columns of text (cell arrays) and structs, whose field
/// and variable names are made valid MATLAB identifiers (`mat_name`). The file's 116-byte
/// header text is fixed (`mat_header`), so the same values give the same bytes on every run.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/output/atomic_file.hpp"
#include "trackline/output/json.hpp"
#include "trackline/core/yaw_input.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline::io {

/// Which files hold a command's tables (`--format`): the CSV files of today, the MAT file,
/// or both. The JSON files are written whatever the choice.
struct DataFormats {
  bool csv = true;
  bool mat = false;
  friend bool operator==(const DataFormats&, const DataFormats&) = default;
};

/// The words of `--format`, in the order --help lists them.
inline constexpr std::string_view data_format_words[] = {"csv", "mat", "both"};

/// "csv", "mat" or "both" as DataFormats; nullopt for any other text.
[[nodiscard]] std::optional<DataFormats> parse_data_formats(std::string_view word);

struct MatField;

/// One value of a MAT file.
struct MatValue {
  /// What the value is in MATLAB.
  enum class Kind {
    numbers,  ///< an n-by-1 double column (a scalar is 1-by-1)
    logical,  ///< a 1-by-1 logical
    text,     ///< a 1-by-n char row
    texts,    ///< an n-by-1 cell column of char rows
    record,   ///< a 1-by-1 struct whose fields are `fields`, in order
  };
  Kind kind = Kind::numbers;
  std::vector<double> numbers;          ///< numbers: the column; logical: one 0 or 1
  std::string text;                     ///< text
  std::vector<std::string> texts;       ///< texts
  std::vector<MatField> fields;         ///< record

  /// A 1-by-1 double.
  [[nodiscard]] static MatValue scalar(double value);
  /// An n-by-1 double column.
  [[nodiscard]] static MatValue column(std::vector<double> values);
  /// A char row: `value` is UTF-8 and the file holds it as MATLAB's char, UTF-16 code units
  /// (`mat_char_units`), so any text reads back the same in MATLAB, Octave and libmatio.
  [[nodiscard]] static MatValue string(std::string value);
  /// An n-by-1 cell column of char rows.
  [[nodiscard]] static MatValue strings(std::vector<std::string> values);
  /// A 1-by-1 logical.
  [[nodiscard]] static MatValue boolean(bool value);
  /// A struct with `fields` in order; their names are passed through `mat_name` and made
  /// unique when the file is written.
  [[nodiscard]] static MatValue record(std::vector<MatField> fields);
};

/// A named value: a field of a struct, or a top-level variable of a file.
struct MatField {
  std::string name;
  MatValue value;
};

/// `name` as a MATLAB identifier: every character other than an ASCII letter, digit or '_'
/// becomes '_' ("fdo-tlc" -> "fdo_tlc", "vessel.T" -> "vessel_T",
/// "disturbance.sine[0].amplitude" -> "disturbance_sine_0__amplitude"), an "x" is put in
/// front of a name that does not start with a letter, it is cut to 63 characters (MATLAB's
/// namelengthmax), and a MATLAB or Octave keyword gets a trailing '_' ("case" -> "case_").
[[nodiscard]] std::string mat_name(std::string_view name);

/// The UTF-16 code units of UTF-8 `text`, as a MAT file's char row holds them (MATLAB's
/// char is a UTF-16 code unit: "😀" is a 1-by-2 char of a surrogate pair). Each byte that is
/// not part of valid UTF-8 becomes U+FFFD, the replacement character.
[[nodiscard]] std::u16string mat_char_units(std::string_view text);

/// The header text of every MAT file trackline writes: no date, so the bytes are
/// reproducible (MATLAB shows it as the file's description).
[[nodiscard]] std::string mat_header();

/// JSON as a MAT value: an object becomes a struct (keys through `mat_name`), a number a
/// scalar double, null NaN (MATLAB's missing value), a boolean a logical, a string text; an
/// array of numbers and nulls a double column, an array of strings a cell column, an empty
/// array an empty double column.
/// @throws std::invalid_argument for any other array (trackline's summaries have none).
[[nodiscard]] MatValue mat_from_json(const Json& value);

/// The trajectory of a run as a struct with one n-by-1 double field per trajectory CSV
/// column, named and ordered as `trajectory_columns(input)`, holding the same numbers.
[[nodiscard]] MatValue trajectory_mat(const std::vector<Sample>& samples, const YawInput& input = rudder_angle_input);

/// Writes `variables` as the top-level variables of a MAT file (level 5, uncompressed, the
/// header `mat_header()`) at `file`; `final_name` names it in messages. Variable names are
/// passed through `mat_name` and made unique by a suffix "_2", "_3", ... as are the field
/// names of each struct.
/// @throws OutputError (write) naming `final_name` and matio's reason if it cannot be written.
void write_mat_file(const std::filesystem::path& file, const std::filesystem::path& final_name,
                    const std::vector<MatField>& variables);

/// Reserves `file` in `batch` and writes the MAT file of `variables` to its temporary
/// (write_mat_file), so that it becomes visible at the batch's commit with the other files.
/// @throws OutputError (write) as write_mat_file.
void add_mat_file(OutputBatch& batch, const std::filesystem::path& file, const std::vector<MatField>& variables);

}  // namespace trackline::io
