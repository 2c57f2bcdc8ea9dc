#pragma once
/// @file
/// Reporting results to people: an aligned summary and markdown tables that also read well as
/// plain text. (Running a scenario with its trajectory recorded: study/recorded_run.hpp.)

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {


/// The length of the valid UTF-8 sequence at the start of `text` (1 to 4), or 0 if it does
/// not start with one (a stray continuation byte, an overlong form, a surrogate, > U+10FFFF,
/// a truncated sequence); `text` is not empty.
[[nodiscard]] std::size_t utf8_sequence(std::string_view text) noexcept;

/// `text` as it may be shown on a terminal: nothing in it can move the cursor, change
/// colours or forge a line. Each control byte (C0, DEL) is written as \n, \r, \t or \xHH,
/// a C1 control (U+0080..U+009F) as \u00HH, a bidirectional formatting character (U+061C,
/// U+200E-200F, U+202A-202E, U+2066-2069, which make a terminal reorder what follows) as
/// \uHHHH, and each byte of invalid UTF-8 as \xHH; with
/// `keep_newlines` a "\n" stays a line break followed by two spaces (for multi-line
/// diagnostics: a continuation line is indented, so no text, a user's newline included, can
/// start a line that reads as another "trackline: ..." message). Printable text,
/// valid UTF-8 included, is unchanged. The one escape of user text for stdout and stderr
/// (summaries, tables, diagnostics, the paths of the "wrote" lines).
[[nodiscard]] std::string terminal_text(std::string_view text, bool keep_newlines = false);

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
