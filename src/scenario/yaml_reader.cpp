// The one strict YAML reader of trackline's inputs (yaml_reader.hpp): did-you-mean hints,
// YAML 1.2 numbers, the one-document check, file reading with a size limit, and YamlReader,
// which walks mappings and lists for the scenario parser and the sweep spec parser alike.
// The checks of the raw text before yaml-cpp sees it are in yaml_text.cpp.
#include "trackline/scenario/yaml_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>
#include <tuple>
#include <unordered_map>

#include "trackline/core/error.hpp"
#include "trackline/scenario/reader_error.hpp"

namespace trackline::io::detail {

namespace {

/// Levenshtein distance, ignoring case: a key that differs only in case ("k" for "K") is
/// at distance 0 and so gets a hint.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The candidate nearest to `word` if it is a plausible typo: at most 2 edits, and fewer
/// edits than the longer word has letters (so "x" does not suggest "K").
}  // namespace

std::optional<std::string> closest_name(std::string_view word, std::span<const std::string_view> candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (const auto& candidate : candidates) {
    const std::string_view name(candidate);
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance && d < std::max(word.size(), name.size())) {
      best = std::string(name);
      best_distance = d;
    }
  }
  return best;
}

std::string comma_list(std::span<const std::string_view> names) {
  std::string list;
  for (const std::string_view name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

/// "unknown key (did you mean 'x'?)", or the valid keys when no key is close.
std::string unknown_key_problem(std::string_view key, std::span<const std::string_view> valid) {
  if (const auto hint = closest_name(key, valid)) return "unknown key (did you mean '" + *hint + "'?)";
  return "unknown key (valid keys here: " + comma_list(valid) + ")";
}

/// How a node looks to a user, for "expected X, got Y".
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null (an empty value)";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "the quoted string \"" + node.Scalar() + "\"" : "'" + node.Scalar() + "'";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

namespace {

// YAML 1.2 core-schema tags that a plain number may carry explicitly.
constexpr std::string_view kFloatTag = "tag:yaml.org,2002:float";
constexpr std::string_view kIntTag = "tag:yaml.org,2002:int";

enum class NumberSyntax { ok, not_a_number, out_of_range };

/// YAML 1.2 floats: [-+] digits [. digits] [e [-+] digits], .inf, -.inf, .nan. Hex, octal
/// and C spellings ("inf", "nan") are refused; they are not numbers in YAML's core schema.
NumberSyntax parse_yaml_number(std::string_view text, double& value) {
  bool negative = false;
  const bool signed_text = !text.empty() && (text.front() == '+' || text.front() == '-');
  if (signed_text) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text == ".inf" || text == ".Inf" || text == ".INF") {
    value = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return NumberSyntax::ok;
  }
  if (!signed_text && (text == ".nan" || text == ".NaN" || text == ".NAN")) {
    value = std::numeric_limits<double>::quiet_NaN();
    return NumberSyntax::ok;
  }
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text.front())) || text.front() == '.'))
    return NumberSyntax::not_a_number;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, value);  // correctly rounded
  if (ec == std::errc::result_out_of_range) return NumberSyntax::out_of_range;
  if (ec != std::errc{} || stop != end) return NumberSyntax::not_a_number;
  if (negative) value = -value;
  return NumberSyntax::ok;
}

}  // namespace

std::optional<std::string> number_problem(const YAML::Node& value, double& parsed) {
  if (!value.IsScalar()) return "expected a number, got " + describe(value);
  const std::string& tag = value.Tag();
  if (tag == "!") return "expected a number, got " + describe(value) + " (write numbers without quotes)";
  if (tag != "?" && tag != kFloatTag && tag != kIntTag) return "expected a number, got a value tagged '" + tag + "'";
  switch (parse_yaml_number(value.Scalar(), parsed)) {
    case NumberSyntax::ok:
      return std::nullopt;
    case NumberSyntax::out_of_range:
      return "'" + value.Scalar() + "' is out of range for a double";
    case NumberSyntax::not_a_number:
      break;
  }
  std::string lower = value.Scalar();
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool c_special = lower.find("inf") != std::string::npos || lower.find("nan") != std::string::npos;
  return "expected a number, got " + describe(value) +
         (c_special ? " (YAML writes infinity as .inf or -.inf, not-a-number as .nan)" : "");
}

namespace {

/// One pass over a text's events, without building nodes: where each YAML document starts,
/// and the first thing in the first document outside the dialect trackline reads (the same
/// for every YAML input: scenario files, --set values, sweep specs and their base scenarios).
/// Tags, anchors and aliases, and merge keys are refused: yaml-cpp 0.7 would take a merge
/// key as a key named "<<", an alias can repeat a subtree exponentially often, and a tag
/// either means nothing to trackline (!!binary, !foo) or contradicts the value (!!int 0.707).
class DialectCheck final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  std::optional<std::pair<YAML::Mark, std::string>> problem;  ///< of the first document
  std::size_t values = 0;                                     ///< of the first document
  std::optional<YAML::Mark> too_many;                         ///< the value past the limit

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    check(mark, "?", anchor);
    done();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    check(mark, "?", YAML::NullAnchor);
    note(mark, "anchors and aliases (&name, *name) are not supported; write the value out");
    done();
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    check(mark, tag, anchor);
    if (at_key() && tag == "?" && value == "<<") note(mark, "merge keys (<<) are not supported; write the keys out");
    done();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    check(mark, tag, anchor);
    open.push_back(Open{false, false});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    check(mark, tag, anchor);
    open.push_back(Open{true, true});
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    bool mapping;
    bool key_next;  ///< mapping: the next node is a key
  };
  std::vector<Open> open;

  void note(const YAML::Mark& mark, std::string text) {
    if (!problem && starts.size() == 1) problem.emplace(mark, std::move(text));
  }
  [[nodiscard]] bool at_key() const { return !open.empty() && open.back().mapping && open.back().key_next; }
  void done() {
    if (!open.empty() && open.back().mapping) open.back().key_next = !open.back().key_next;
  }
  void close() {
    if (!open.empty()) open.pop_back();
    done();
  }
  void check(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor) {
    if (starts.size() == 1 && ++values > scenario_max_values && !too_many) too_many = mark;
    if (anchor != YAML::NullAnchor) note(mark, "anchors and aliases (&name, *name) are not supported; write the value out");
    // "?": a plain scalar; "!": a quoted one (or the non-specific tag, which means the same).
    if (!tag.empty() && tag != "?" && tag != "!") {
      constexpr std::string_view core = "tag:yaml.org,2002:";
      const std::string shown = tag.starts_with(core) ? "!!" + tag.substr(core.size()) : tag;
      note(mark, "tags (" + printable_text(shown) + ") are not supported; write the value without one");
    }
  }
};

/// Runs DialectCheck over at most the first two documents of `text`, before any node is
/// built (syntax errors are yaml-cpp's own, as YAML::Load would give them); yaml-cpp may
/// stop making progress on a bad token, so the count of documents is capped.
DialectCheck check_dialect(std::string_view text) {
  DialectCheck check;
  std::istringstream stream{std::string(text)};
  YAML::Parser parser(stream);
  for (int n = 0; n < 2 && parser.HandleNextDocument(check); ++n) {
  }
  return check;
}

std::string too_many_values(std::string_view what) {
  return "more than " + std::to_string(scenario_max_values) + " values (scalars, lists and mappings); a " +
         std::string(what) + " is limited to that many";
}

}  // namespace

YAML::Node load_mapping_document(std::string_view text, const std::string& file, std::string_view what) {
  check_yaml_text(text, file, what);  // size, encoding, nesting: before yaml-cpp
  YAML::Node document;
  DialectCheck documents;
  try {
    // Not YAML::LoadAll: in yaml-cpp 0.7.0 it loops for ever, growing, on a stray ',' at the
    // top level (yaml-cpp issue 1040; finding F1 of docs/reliability.md). Load builds the
    // first document; the counting pass stops after two documents, progress or not.
    documents = check_dialect(text);
    if (documents.too_many) YamlReader::fail(YamlReader(file, true).at(*documents.too_many), "", too_many_values(what));
    document = YAML::Load(std::string(text));
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own guard; check_yaml_text's is lower
    YamlReader::fail(Origin{file, e.mark.line + 1, e.mark.column + 1}, "", "nested too deeply for the YAML parser");
  } catch (const YAML::Exception& e) {  // yaml-cpp marks are 0-based
    YamlReader::fail(Origin{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  if (documents.starts.size() > 1) {
    const YAML::Mark& second = documents.starts[1];
    // A "document" that starts where the first did is yaml-cpp stuck on a token it cannot
    // place (F1: a ',' outside any [...] or {...}), not a second document.
    if (second.pos == documents.starts[0].pos && second.pos >= 0 && static_cast<std::size_t>(second.pos) < text.size())
      YamlReader::fail(YamlReader(file, true).at(second), "",
                       "unexpected '" + printable_text(text.substr(static_cast<std::size_t>(second.pos), 1)) +
                           "' outside a [...] or {...} list; a " + std::string(what) + " is one mapping");
    YamlReader::fail(YamlReader(file, true).at(second), "",
                     "more than one YAML document; a " + std::string(what) + " is one mapping");
  }
  if (documents.problem) YamlReader::fail(YamlReader(file, true).at(documents.problem->first), "", documents.problem->second);
  if (document.IsNull()) YamlReader::fail(Origin{file, 0, 0}, "", "empty " + std::string(what));
  if (!document.IsMap())
    YamlReader::fail(YamlReader(file, true).at(document.Mark()), "",
                     "top level must be a mapping, got " + describe(document));
  return document;
}

YAML::Node load_value_document(std::string_view text, const Origin& origin, const std::string& path) {
  const auto invalid = [&](const std::string& problem) {
    YamlReader::fail(origin, path, "the value is not valid YAML: " + problem);
  };
  if (const auto problem = find_text_problem(text, scenario_max_nesting)) invalid(problem->problem);
  YAML::Node value;
  DialectCheck documents;
  try {
    documents = check_dialect(text);
    if (documents.too_many) YamlReader::fail(origin, path, too_many_values("--set value"));
    value = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    invalid(e.msg);
  }
  if (documents.starts.size() > 1) invalid("more than one YAML document; a --set value is one value");
  if (documents.problem) YamlReader::fail(origin, path, documents.problem->second);
  return value;
}

// ---- ErrorCollector -----------------------------------------------------------------------

void ErrorCollector::add(const ScenarioError& error) {
  for (const ScenarioProblem& problem : error.errors()) add(problem);
  // An error cut to its first scenario_max_errors still counts all it found.
  found_ += error.error_count() - error.errors().size();
}

void ErrorCollector::add(ScenarioProblem problem) {
  errors_.push_back(std::move(problem));
  ++found_;
  if (errors_.size() > 2 * scenario_max_errors) sort_and_cut();
}

void ErrorCollector::sort_and_cut() {
  // A file's errors top to bottom (a position-less one, line 0, first: it names the whole
  // file), then the overrides', which have no position, in the order given (stable).
  const auto rank = [](const ScenarioProblem& e) {
    return std::tuple(e.file.starts_with("--set ") ? 1 : 0, e.line, e.column);
  };
  std::stable_sort(errors_.begin(), errors_.end(),
                   [&](const ScenarioProblem& a, const ScenarioProblem& b) { return rank(a) < rank(b); });
  if (errors_.size() > scenario_max_errors) errors_.resize(scenario_max_errors);
}

void ErrorCollector::throw_if_any() {
  if (errors_.empty()) return;
  sort_and_cut();
  throw ScenarioError(std::move(errors_), found_);
}

// ---- YamlReader ---------------------------------------------------------------------------

Origin YamlReader::at(const YAML::Mark& mark) const {
  if (!positions_ || mark.is_null()) return Origin{source_, 0, 0};
  return Origin{source_, mark.line + 1, mark.column + 1};
}

Origin YamlReader::at_value(const YAML::Node& value, const Origin& key) const {
  if (value.IsNull() || value.Mark().is_null()) return key;
  return at(value.Mark());
}

void YamlReader::fail(const Origin& origin, std::string key_path, std::string problem) {
  throw ScenarioError(origin.file, origin.line, origin.column, std::move(key_path), std::move(problem));
}

void YamlReader::for_each_entry(const YAML::Node& node, const Origin& where, const std::string& path,
                                std::span<const std::string_view> allowed,
                                const std::function<void(const YamlEntry&)>& visit) const {
  if (!node.IsMap()) fail(at_value(node, where), path, "expected a mapping, got " + describe(node));
  // By name: with every entry read (an ErrorCollector), a mapping of 50,000 unknown keys is
  // read to its end, and a list of the keys seen made that quadratic (2.7 s instead of 0.4 s).
  std::unordered_map<std::string, YAML::Mark> seen;
  for (const auto& item : node) {
    // Each entry on its own (attempt): one's mistake says nothing about the next.
    (void)attempt([&] {
      const YAML::Node& key = item.first;
      if (!key.IsScalar()) fail(at(key.Mark()), path, "a key must be a plain name, got " + describe(key));
      const std::string& name = key.Scalar();
      const std::string key_path = path.empty() ? name : path + '.' + name;
      if (const auto previous = seen.find(name); previous != seen.end()) {
        const YAML::Mark& mark = previous->second;
        const std::string first = !positions_ || mark.is_null() ? "the same override"
                                                                : "line " + std::to_string(mark.line + 1) +
                                                                      ", column " + std::to_string(mark.column + 1);
        fail(at(key.Mark()), key_path, "duplicate key (first given at " + first + ")");
      }
      seen.emplace(name, key.Mark());
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(at(key.Mark()), key_path, unknown_key_problem(name, allowed));
      visit(YamlEntry{name, at(key.Mark()), item.second});
    });
  }
}

std::vector<YamlEntry> YamlReader::entries(const YAML::Node& node, const Origin& where, const std::string& path,
                                           std::span<const std::string_view> allowed) const {
  std::vector<YamlEntry> out;
  for_each_entry(node, where, path, allowed, [&](const YamlEntry& e) { out.push_back(e); });
  return out;
}

double YamlReader::number(const YAML::Node& value, const Origin& key, const std::string& path) const {
  double parsed = 0.0;
  if (std::optional<std::string> problem = number_problem(value, parsed)) fail(at_value(value, key), path, *problem);
  return parsed;
}

Quantity YamlReader::quantity(const YAML::Node& value, const Origin& key, const std::string& path,
                              std::string_view unit) const {
  double parsed = 0.0;
  const std::optional<std::string> problem = number_problem(value, parsed);
  if (!problem) return Quantity{parsed, {}, parsed};
  // A plain or quoted scalar that is no YAML number may be one with a unit: quoted too, since
  // a unit makes the text no number YAML could mean (and Python writes its strings quoted).
  if (value.IsScalar() && (value.Tag() == "?" || value.Tag() == "!")) {
    QuantityRead read = parse_quantity(value.Scalar(), unit);
    if (read.quantity) return std::move(*read.quantity);
    if (!read.problem.empty()) fail(at_value(value, key), path, read.problem);
  }
  fail(at_value(value, key), path, *problem);
}

double YamlReader::finite_number(const YAML::Node& value, const Origin& key, const std::string& path, bool nonnegative,
                                 std::string_view unit) const {
  const double parsed = unit.empty() ? number(value, key, path) : quantity(value, key, path, unit).value;
  if (!std::isfinite(parsed) || (nonnegative && parsed < 0.0))
    fail(at_value(value, key), path,
         format_number(parsed) + (nonnegative ? " must be finite and >= 0" : " must be finite"));
  return parsed;
}

std::uint64_t YamlReader::whole(const YAML::Node& value, const Origin& key, const std::string& path, std::uint64_t min,
                                std::uint64_t max) const {
  const Origin where = at_value(value, key);
  const std::string expected = "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (!value.IsScalar() || value.Tag() == "!") fail(where, path, expected + ", got " + describe(value));
  const std::string& digits = value.Scalar();
  std::uint64_t parsed = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (ec != std::errc{} || end != digits.data() + digits.size() || parsed < min || parsed > max)
    fail(where, path, expected + ", got " + describe(value));
  return parsed;
}

std::string YamlReader::text(const YAML::Node& value, const Origin& key, const std::string& path) const {
  if (!value.IsScalar()) fail(at_value(value, key), path, "expected a string, got " + describe(value));
  return value.Scalar();
}

std::vector<YamlEntry> YamlReader::list(const YAML::Node& value, const Origin& key, const std::string& path) const {
  if (!value.IsSequence()) fail(at_value(value, key), path, "expected a list, got " + describe(value));
  std::vector<YamlEntry> items;
  for (std::size_t i = 0; i < value.size(); ++i)
    items.push_back(YamlEntry{path + '[' + std::to_string(i) + ']', at(value[i].Mark()), value[i]});
  return items;
}

// ---- reading files ------------------------------------------------------------------------

namespace {
std::atomic<FileReadObserver> file_read_observer{nullptr};

/// What a file that is not a regular one is, for the message.
std::string file_type_name(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a file";
}

/// Closes the descriptor when the read ends, by return or by throw.
struct Descriptor {
  int fd;
  explicit Descriptor(int opened) : fd(opened) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void set_file_read_observer(FileReadObserver observer) noexcept { file_read_observer = observer; }

std::string read_text_file(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes,
                           FileKinds kinds) {
  if (const FileReadObserver observe = file_read_observer.load()) observe(file);
  const std::string name = file.string();
  const auto fail = [&](const std::string& reason) {
    throw InputError("cannot read " + std::string(what) + " '" + name + "': " + reason);
  };
  const auto cannot_read = [&](int error) { fail(std::make_error_code(static_cast<std::errc>(error)).message()); };
  const auto too_large = [&](const std::string& size) {
    throw ScenarioError(name, 0, 0, "",
                        "file is " + size + " bytes; " + std::string(what) + " files are limited to " +
                            std::to_string(max_bytes) + " bytes");
  };
  const bool regular_only = kinds == FileKinds::regular_only;
  // Non-blocking: opening a FIFO blocks until a writer comes, forever if none does.
  const int flags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY | (regular_only ? O_NOFOLLOW : 0);
  Descriptor in{::open(file.c_str(), flags)};
  if (in.fd < 0) {
    const int error = errno;
    struct stat link {};
    if (regular_only && error == ELOOP && ::lstat(file.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
      fail("a symbolic link, not a regular file");
    cannot_read(error);
  }
  struct stat status {};
  if (::fstat(in.fd, &status) != 0) cannot_read(errno);
  if (S_ISDIR(status.st_mode)) cannot_read(EISDIR);
  std::uintmax_t known_size = 0;
  if (S_ISREG(status.st_mode)) {
    // A regular file's size is known: one too large is refused without reading a byte.
    known_size = static_cast<std::uintmax_t>(status.st_size);
    if (known_size > max_bytes) too_large(std::to_string(known_size));
  } else if (regular_only) {
    fail(file_type_name(status.st_mode) + ", not a regular file");
  } else {
    // A pipe or device the user named is read as it comes, blocking as a read does.
    const int now = ::fcntl(in.fd, F_GETFL);
    if (now < 0 || ::fcntl(in.fd, F_SETFL, now & ~O_NONBLOCK) != 0) cannot_read(errno);
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(known_size));
  // In pieces, so that memory follows what is read, not the limit (a 256 MiB buffer for
  // every small rows.json); a pipe, /dev/zero or a file that grew since is stopped one piece
  // past the limit.
  std::array<char, 1 << 16> piece{};
  for (;;) {
    const ssize_t got = ::read(in.fd, piece.data(), piece.size());
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) cannot_read(errno == EAGAIN ? EIO : errno);
    if (got == 0) break;
    text.append(piece.data(), static_cast<std::size_t>(got));
    if (text.size() > max_bytes) too_large("more than " + std::to_string(max_bytes));
  }
  return text;
}

}  // namespace trackline::io::detail
