#pragma once
/// @file
/// The strict-YAML helpers of the scenario parser (src/scenario/scenario_file.cpp) that the
/// other readers (sweep specs, in trackline_study) share, so that every file trackline reads
/// reports its problems the same way. In namespace `detail`: for trackline's own readers,
/// not a stable API.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "trackline/core/quantity.hpp"
#include "trackline/scenario/reader_error.hpp"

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
/// documents, a tag, an anchor or alias, a merge key (<<), an empty text or a top level that
/// is not a mapping.
[[nodiscard]] YAML::Node load_mapping_document(std::string_view text, const std::string& file, std::string_view what);

/// `names` joined by ", ".
[[nodiscard]] std::string comma_list(std::span<const std::string_view> names);

/// The name of an input as messages give it, shared by every Origin of that input: an
/// override's name is the whole "--set key.path=value" text (up to a file's size), and a
/// copy per parsed key made a 140 KB `set` list take 3.4 GB (docs/reliability.md, section 11).
/// Copying one copies a pointer.
class SourceName {
 public:
  SourceName() : text_(std::make_shared<const std::string>()) {}
  SourceName(std::string text) : text_(std::make_shared<const std::string>(std::move(text))) {}  // NOLINT: implicit
  SourceName(const char* text) : SourceName(std::string(text)) {}                                // NOLINT: implicit
  operator const std::string&() const noexcept { return *text_; }                              // NOLINT: implicit
  [[nodiscard]] const std::string& str() const noexcept { return *text_; }

 private:
  std::shared_ptr<const std::string> text_;
};

/// Where a key or a value came from: a 1-based line and byte column of `file` (0, 0 when
/// unknown), or a whole override (file "--set key.path=value", line 0).
struct Origin {
  SourceName file;
  int line = 0;
  int column = 0;
};

/// One key of a mapping as read: its name, where the key is, and its value.
struct YamlEntry {
  std::string key;
  Origin origin;
  YAML::Node value;
};

/// The independent errors of one input, gathered so that a reader reports them all at once
/// (reader_error.hpp, ScenarioError::errors()). Memory is bounded: past twice
/// scenario_max_errors the list is sorted and cut to scenario_max_errors, the count kept.
class ErrorCollector {
 public:
  /// Runs `step`; a ScenarioError it throws is recorded (every error it carries) and false
  /// returned, so that the caller skips what depended on the step and goes on.
  template <class F>
  bool attempt(F&& step) {
    try {
      std::forward<F>(step)();
      return true;
    } catch (const ScenarioError& e) {
      add(e);
      return false;
    }
  }
  void add(const ScenarioError& error);
  void add(ScenarioProblem problem);
  [[nodiscard]] bool empty() const noexcept { return found_ == 0; }
  [[nodiscard]] std::size_t found() const noexcept { return found_; }
  /// @throws ScenarioError with every error recorded, in position order: a file's by line and
  /// column, then the overrides' in the order given. Nothing if none was recorded.
  void throw_if_any();

 private:
  void sort_and_cut();
  std::vector<ScenarioProblem> errors_;
  std::size_t found_ = 0;
};

/// The one YAML document of an override's value (`text`, after the '='), checked as a file
/// is: text problems, syntax, one document only, and the dialect (no tags, anchors, aliases
/// or merge keys), each reported at `origin` (the whole override) as `path`.
/// @throws ScenarioError
[[nodiscard]] YAML::Node load_value_document(std::string_view text, const Origin& origin, const std::string& path);

/// The one strict reader of trackline's YAML inputs (scenario files, --set overrides and
/// sweep specs): walks a loaded document and reports every problem as a ScenarioError
/// "file:line:col: key.path: problem", in the same words for every kind of file.
class YamlReader {
 public:
  /// `source` names the input in messages; `positions` false for an override, whose nodes
  /// are all reported as the override as a whole (no line and column).
  /// With `errors`, each entry of a mapping (for_each_entry) is read on its own: its error is
  /// recorded there and the next entry read; without, the first error is thrown.
  YamlReader(SourceName source, bool positions, ErrorCollector* errors = nullptr)
      : source_(std::move(source)), positions_(positions), errors_(errors) {}

  /// Runs `step`: with an ErrorCollector, its ScenarioError is recorded and false returned;
  /// without, the error propagates.
  template <class F>
  bool attempt(F&& step) const {
    if (errors_ == nullptr) {
      std::forward<F>(step)();
      return true;
    }
    return errors_->attempt(std::forward<F>(step));
  }
  [[nodiscard]] bool collecting() const noexcept { return errors_ != nullptr; }

  [[nodiscard]] const std::string& source() const noexcept { return source_.str(); }

  /// The 1-based position of a yaml-cpp mark (0-based, or null) in this input.
  [[nodiscard]] Origin at(const YAML::Mark& mark) const;

  /// Where to report a bad value: the value itself, or its key's `key` when the value is
  /// empty (yaml-cpp puts an empty value's mark at the start of the next line).
  [[nodiscard]] Origin at_value(const YAML::Node& value, const Origin& key) const;

  /// @throws ScenarioError at `origin`.
  [[noreturn]] static void fail(const Origin& origin, std::string key_path, std::string problem);

  /// Calls `visit` for every entry of the mapping `node` at `path`, in document order.
  /// Before each: a key that is not a scalar, a duplicate key and, unless `allowed` is
  /// empty (a mapping of key paths), a key outside `allowed` ("did you mean") are errors.
  /// With an ErrorCollector, an entry's error (its key's or one `visit` throws) is recorded
  /// and the next entry visited.
  /// `where` is reported when `node` is not a mapping.
  /// @throws ScenarioError
  void for_each_entry(const YAML::Node& node, const Origin& where, const std::string& path,
                      std::span<const std::string_view> allowed,
                      const std::function<void(const YamlEntry&)>& visit) const;

  /// All entries of a mapping, checked as by for_each_entry before any is returned.
  [[nodiscard]] std::vector<YamlEntry> entries(const YAML::Node& node, const Origin& where, const std::string& path,
                                               std::span<const std::string_view> allowed) const;

  /// A YAML number (plain, or tagged !!float / !!int; .inf, -.inf, .nan).
  [[nodiscard]] double number(const YAML::Node& value, const Origin& key, const std::string& path) const;

  /// A number for a field whose SI unit is `unit`: bare (a YAML number, in `unit`; the
  /// Quantity's unit is then empty), or plain or quoted with a unit that fits the field
  /// ("35 deg" for one in rad, core/quantity.hpp). A unit that does not fit, and a quoted
  /// bare number, are errors.
  [[nodiscard]] Quantity quantity(const YAML::Node& value, const Origin& key, const std::string& path,
                                  std::string_view unit) const;

  /// A finite number (>= 0 if `nonnegative`), else "<value> must be finite[ and >= 0]";
  /// with a `unit`, read as quantity() does (in that SI unit, or with a unit that fits it).
  [[nodiscard]] double finite_number(const YAML::Node& value, const Origin& key, const std::string& path,
                                     bool nonnegative, std::string_view unit = {}) const;

  /// A whole number from `min` to `max` written as plain decimal digits.
  [[nodiscard]] std::uint64_t whole(const YAML::Node& value, const Origin& key, const std::string& path,
                                    std::uint64_t min, std::uint64_t max) const;

  /// Any scalar, as its text.
  [[nodiscard]] std::string text(const YAML::Node& value, const Origin& key, const std::string& path) const;

  /// The items of a list, each named "path[i]" in `key` and placed at its own position.
  [[nodiscard]] std::vector<YamlEntry> list(const YAML::Node& value, const Origin& key, const std::string& path) const;

 private:
  SourceName source_;
  bool positions_;
  ErrorCollector* errors_;
};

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

/// What read_text_file accepts besides a regular file.
enum class FileKinds {
  /// Also a pipe or device the user names (`trackline run <(sed ... s.yaml)`): read until its
  /// end or the limit. A symlink is followed.
  any,
  /// Only a regular file, not through a symlink: for files in a directory someone else may
  /// have made (`trackline report DIR`), where a FIFO would hang the reader and a link
  /// would read whatever it points to.
  regular_only,
};

/// The whole content of `file`, which may be at most `max_bytes` long: every reader is
/// bounded (each kind of file has its limit, defined once: scenario_max_bytes,
/// json_reader.hpp's JsonLimits). A larger regular file is refused before it is read, a pipe
/// or device (/dev/zero) as soon as more than that has been read; memory follows the bytes
/// read, not the limit. The file is opened without blocking and its type taken from the open
/// descriptor (fstat), so a FIFO with no writer cannot hang the open and nothing is swapped
/// in between the check and the read.
/// @throws InputError "cannot read <what> '<file>': <reason>" if it is missing, a directory,
/// unreadable or (`regular_only`) not a regular file, naming what it is ("a FIFO, not a
/// regular file", "a symbolic link, not a regular file"); ScenarioError "<file>: file is N
/// bytes; <what> files are limited to M bytes" if it is larger than `max_bytes`.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& file, std::string_view what,
                                         std::uintmax_t max_bytes, FileKinds kinds = FileKinds::any);

/// Called with every file read_text_file opens, before it reads it: the CLI registers them
/// as the command's inputs (output/atomic_file.hpp, register_input), so that no output is
/// written over one. The scenario library does not depend on the output library, hence a
/// hook; none by default. Set it once, before any file is read.
using FileReadObserver = void (*)(const std::filesystem::path& file) noexcept;
void set_file_read_observer(FileReadObserver observer) noexcept;

}  // namespace trackline::io::detail
