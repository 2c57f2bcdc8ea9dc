#pragma once
/// @file
/// The one strict, bounded reader of trackline's JSON inputs (shard.json and rows.json for
/// `merge`, manifests for `--from`, summary.json and results.json for `report`): the JSON
/// counterpart of yaml_reader.hpp. Every JSON text trackline reads goes through it, so each
/// is refused in the same words: too large (before it is read), nested too deeply (before
/// nlohmann's parser sees it), not JSON (with line and column) or holding a key twice in one
/// object (nlohmann would keep the last one silently). docs/cli.md, "Limits of the input
/// files". In namespace `detail`: for trackline's own readers, not a stable API.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace trackline::io {

using Json = nlohmann::ordered_json;

namespace detail {

/// What one kind of JSON file may hold.
struct JsonLimits {
  std::uintmax_t max_bytes;  ///< larger files are refused before they are read [bytes]
  int max_nesting;           ///< deepest nesting of objects and arrays, the top level counting as one
  /// Most elements (array items and object members, counted by their brackets and commas
  /// before nlohmann builds a value of some 16-50 bytes each): a dense `[1,1,...]` of 8 MiB
  /// would take 200 MB as a DOM.
  std::size_t max_elements;
};

/// The limits of each kind of JSON file trackline reads, defined here once (docs/cli.md,
/// "Limits of the input files"). Nesting: trackline writes at most 4 levels.
/// shard.json: a few hundred bytes plus the varied key paths (a spec of at most 1 MiB).
inline constexpr JsonLimits shard_json_limits{std::uintmax_t{2} << 20, 16, 200'000};
/// rows.json: ~700 bytes and ~25 elements a row; read a row at a time, so memory is the text
/// and the rows kept, not a DOM; the rows are bounded by its shard.json.
inline constexpr JsonLimits rows_json_limits{std::uintmax_t{256} << 20, 16, std::size_t{20} << 20};
/// manifest.json: the scenario and spec texts (at most 1 MiB each, one string each), the
/// overrides, seeds and the file list: a few hundred elements.
inline constexpr JsonLimits manifest_json_limits{std::uintmax_t{8} << 20, 16, 200'000};
/// summary.json and results.json (report): a few kB a controller.
inline constexpr JsonLimits summary_json_limits{std::uintmax_t{4} << 20, 16, 200'000};

/// Called for each element of the top-level object's "rows" array as soon as it is parsed;
/// the element is then dropped, so that a large array never exists as a whole DOM.
using JsonRowSink = std::function<void(std::size_t index, const Json& element)>;

/// The 1-based line and byte column of byte `offset` of `text`.
[[nodiscard]] std::pair<int, int> line_and_column(std::string_view text, std::size_t offset);

/// `text` (named `file` in messages) parsed as JSON within `limits`. With `rows`, the
/// elements of the top-level "rows" array go to it and are not kept in the result.
/// @throws ScenarioError "file:line:col: key.path: problem": larger than max_bytes, nested
/// deeper than max_nesting, more than max_elements, not JSON, or a duplicate key ("duplicate key (first given at
/// line L, column C)", the words of the YAML reader).
[[nodiscard]] Json parse_json_text(std::string_view text, const std::string& file, const JsonLimits& limits,
                                   const JsonRowSink& rows = nullptr);

/// What read_text_file accepts besides a regular file (yaml_reader.hpp).
enum class FileKinds;

/// The file's text (read_text_file with limits.max_bytes) parsed by parse_json_text.
/// @throws InputError if it cannot be read; ScenarioError as parse_json_text.
[[nodiscard]] Json read_json_file(const std::filesystem::path& file, std::string_view what, const JsonLimits& limits,
                                  const JsonRowSink& rows = nullptr);
/// The same, reading only the `kinds` of file (FileKinds::regular_only: not a FIFO, device or link).
[[nodiscard]] Json read_json_file(const std::filesystem::path& file, std::string_view what, const JsonLimits& limits,
                                  const JsonRowSink& rows, FileKinds kinds);

}  // namespace detail
}  // namespace trackline::io
