#pragma once
/// @file
/// User text made safe for a terminal: the one escape of scenario names, paths and messages
/// before they reach stdout or stderr (output/report.hpp's summaries and tables, the CLI's
/// diagnostics and "wrote" lines, the comments of the figure scripts).

#include <cstddef>
#include <string>
#include <string_view>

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

}  // namespace trackline::io
