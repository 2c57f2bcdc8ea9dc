#pragma once
/// @file
/// The strict-YAML helpers of the scenario parser (src/scenario/scenario_file.cpp) that the
/// other readers (sweep specs, in trackline_study) share, so that every file trackline reads
/// reports its problems the same way. In namespace `detail`: for trackline's own readers,
/// not a stable API.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace trackline::io::detail {

/// "unknown key (did you mean 'x'?)" when a key of `valid` is at most two edits from `key`
/// (ignoring case), else "unknown key (valid keys here: a, b, c)".
[[nodiscard]] std::string unknown_key_problem(std::string_view key, std::span<const std::string_view> valid);

/// The candidate nearest to `word` if it is a plausible typo: at most two edits (ignoring
/// case) and fewer edits than the longer word has letters.
[[nodiscard]] std::optional<std::string> closest_name(std::string_view word,
                                                      std::span<const std::string_view> candidates);

/// How a node looks to a user, for "expected X, got Y": "a mapping", "a list", "'abc'",
/// "the quoted string \"0.7\"", "null (an empty value)".
[[nodiscard]] std::string describe(const YAML::Node& node);

/// Why `value` is not a YAML 1.2 number (quoted, a list, "inf", ...); nullopt, with the
/// number in `parsed`, if it is one.
[[nodiscard]] std::optional<std::string> number_problem(const YAML::Node& value, double& parsed);

/// The one YAML document of `text`, which must be a mapping. `what` names the kind of file in
/// the messages, e.g. "empty sweep spec". The text is first checked by check_yaml_text.
/// @throws ScenarioError on a text check_yaml_text refuses, a syntax error, several
/// documents, an empty text or a top level that is not a mapping.
[[nodiscard]] YAML::Node load_mapping_document(std::string_view text, const std::string& file, std::string_view what);

/// The first thing in `text` that is not YAML a person wrote (scenario_text.cpp).
struct TextProblem {
  enum class Kind { invalid_utf8, control_character, too_deep };
  Kind kind;
  std::size_t offset;   ///< of the offending byte in the text
  std::string problem;  ///< e.g. "invalid UTF-8 (byte 0xe9)", "not a text file (control character 0x00)"
};

/// Malformed UTF-8 (overlong forms and surrogates included), a character YAML 1.2 does not
/// allow (C0 and C1 controls other than tab, line feed, carriage return and NEL; DEL;
/// U+FFFE, U+FFFF), a carriage return not followed by a line feed (yaml-cpp would not end
/// the line there), or collections nested deeper than `max_nesting`, whichever comes first;
/// nullopt if there is none. Linear in the text and without recursion.
[[nodiscard]] std::optional<TextProblem> find_text_problem(std::string_view text, int max_nesting);

/// Refuses, before yaml-cpp parses it, a text longer than scenario_max_bytes, in UTF-16 or
/// UTF-32, or with a problem of find_text_problem (nesting limit scenario_max_nesting). A
/// UTF-8 byte order mark is accepted, and line ends may be LF or CR LF. Positions are 1-based
/// lines and byte columns, the byte order mark not counted, as yaml-cpp's are. `what` names
/// the kind of file, e.g. "scenario".
/// @throws ScenarioError
void check_yaml_text(std::string_view text, const std::string& file, std::string_view what);

/// `text` with what would garble a one-line message escaped: line breaks and tabs as \n,
/// \r, \t, other control characters and bytes that are not UTF-8 as \xNN, C1 controls as
/// \u00NN. Valid printable UTF-8 is kept.
[[nodiscard]] std::string printable_text(std::string_view text);

/// The whole content of `file`. With `max_bytes`, a larger file is refused before it is read
/// (or, for a pipe, as soon as more than that has been read).
/// @throws InputError "cannot read <what> '<file>': <reason>" if it is missing, a directory
/// or unreadable; ScenarioError "<file>: file is N bytes; <what> files are limited to M
/// bytes" if it is larger than `max_bytes`.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& file, std::string_view what,
                                         std::optional<std::uintmax_t> max_bytes = std::nullopt);

}  // namespace trackline::io::detail
