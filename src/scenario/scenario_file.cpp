// Strict YAML scenario files (docs/scenario-format.md).
//
// One field table per parameter struct (key, unit, meaning, source of the default, accessor)
// drives the reader, the resolved writer and the commented defaults, so a key cannot be
// known to one of them and missing from another. Leaves are numbers; sections, the sine list
// and the two enumerations are fields whose read/write functions recurse into another table.
#include "trackline/scenario/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

#include "trackline/core/error.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io {

namespace {

// ---- messages ---------------------------------------------------------------------------

/// "file:line:col: key.path: problem"; the position is left out when unknown (line 0) and
/// the key path when empty (a syntax error belongs to no key). Keys and values quoted from
/// the input may hold control characters or bytes that are not UTF-8 (from an escape in a
/// quoted scalar, an override or a file name): they are escaped, so the message stays one
/// readable line.
std::string compose_message(const std::string& file, int line, int column, const std::string& key_path,
                            const std::string& problem) {
  std::string message = file;
  // An override is named by its whole text; one longer than a line (a generated list, a
  // pasted mistake) is cut at a UTF-8 character boundary, with its length.
  if (constexpr std::size_t kShown = 80; file.starts_with("--set ") && file.size() > kShown + 16) {
    std::size_t cut = kShown;
    while (cut > 0 && (static_cast<unsigned char>(file[cut]) & 0xC0) == 0x80) --cut;
    message = file.substr(0, cut) + "... (" + std::to_string(file.size() - 6) + " bytes)";
  }
  if (line > 0) message += ':' + std::to_string(line) + ':' + std::to_string(column);
  message += ": ";
  if (!key_path.empty()) message += key_path + ": ";
  message += problem;
  return detail::printable_text(message);
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem)
    : std::runtime_error(compose_message(file, line, column, key_path, problem)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

namespace {

using detail::describe;
using detail::Origin;
using detail::YamlReader;

/// The one way the parser reports an invalid scenario.
[[noreturn, gnu::cold]] void fail(const Origin& at, std::string key_path, std::string problem) {
  YamlReader::fail(at, std::move(key_path), std::move(problem));
}

/// A list of names, for the messages.
template <class Range>
std::string comma_list(const Range& names) {
  const std::vector<std::string_view> views(std::begin(names), std::end(names));
  return detail::comma_list(views);
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + '.' + std::string(key);
}

/// What the parser learns across the file and the overrides.
struct ParseState {
  std::map<std::string, Origin> origins;        ///< key path -> where it was last given
  std::map<std::string, std::string> warnings;  ///< key path -> warning; a later value replaces it
};

/// Records (or clears) the degrees warning for an angle at `path`, given at origins[path].
void check_angle(ParseState& state, const std::string& path, double value) {
  if (std::isfinite(value) && std::abs(value) > 2.0 * std::numbers::pi) {
    const Origin& o = state.origins[path];
    state.warnings[path] =
        compose_message(o.file, o.line, o.column, path, format_number(value) + " looks like degrees; the unit is rad");
  } else {
    state.warnings.erase(path);
  }
}

/// "a.b[2].c" as segments; `index` of the one segment that carries "[n]", if any.
struct KeyPath {
  std::vector<std::string> segments;
  std::optional<std::size_t> indexed_segment;
  std::size_t index = 0;
};

KeyPath split_key_path(const std::string& path, const Origin& origin) {
  KeyPath parsed;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    std::string segment = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (segment.empty()) fail(origin, path, "empty key in the key path");
    if (const std::size_t open = segment.find('['); open != std::string::npos) {
      const std::string digits = segment.substr(open + 1, segment.size() - open - 2);
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (open == 0 || segment.back() != ']' || digits.empty() || ec != std::errc{} || end != digits.data() + digits.size())
        fail(origin, path, "'" + segment + "' is not key[index] with a non-negative whole index");
      if (parsed.indexed_segment) fail(origin, path, "only one [index] is allowed in a key path");
      parsed.indexed_segment = parsed.segments.size();
      parsed.index = index;
      segment.resize(open);
    }
    parsed.segments.push_back(std::move(segment));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parsed;
}

/// What setting one value needs besides the value: where the setting was given (for
/// messages) and the state it updates.
struct SetContext {
  ParseState& state;
  const Origin& origin;
  const std::string& path;
};

/// How to reach one value of a struct `S` found by its key path (ScenarioTemplate::key).
template <class S>
struct Access {
  bool number = false;
  std::function<void(S&, const ScenarioValue&, SetContext&)> set;
  std::function<ScenarioValue(const S&)> get;
};

/// `inner` (an access within the member that `member`, callable on S& and const S&,
/// selects) as an access of `S`.
template <class S, class T, class Member>
Access<S> within(Access<T> inner, Member member) {
  return Access<S>{inner.number,
                   [set = inner.set, member](S& s, const ScenarioValue& v, SetContext& c) { set(member(s), v, c); },
                   [get = inner.get, member](const S& s) { return get(member(s)); }};
}

// ---- field tables -----------------------------------------------------------------------

class Reader;
class Writer;

/// One key of a struct `S`. Numbers use `ref`/`get`; every kind has `read` and `write`.
template <class S>
struct Field {
  using Struct = S;
  std::string_view key;
  std::string_view unit;    ///< "" for sections and lists
  std::string_view doc;     ///< what it is
  std::string_view source;  ///< where the default comes from; "" when not worth citing
  bool angle = false;       ///< in rad, and plausibly given in degrees by mistake
  double& (*ref)(S&) = nullptr;
  double (*get)(const S&) = nullptr;
  void (*read)(Reader&, const Field&, const YAML::Node& value, const std::string& path, S&) = nullptr;
  /// Writes `value`; `fallback` is the same part of the default Scenario, for the comments.
  void (*write)(Writer&, const Field&, const S& value, const S& fallback, int depth) = nullptr;
  /// The access to the value that segments i... of `key` name below this field (at `path`);
  /// `current` holds the lists whose lengths bound an index.
  Access<S> (*locate)(const Field&, const KeyPath& key, std::size_t i, const std::string& path, const S& current,
                      const Origin& origin) = nullptr;
};

/// The access to the value that segments i... of `key` name in the table `fields`.
template <class S>
Access<S> locate_in(std::span<const Field<std::type_identity_t<S>>> fields, const KeyPath& key, std::size_t i,
                    const std::string& parent, const S& current, const Origin& origin) {
  const std::string& name = key.segments[i];
  const std::string path = join(parent, name);
  const auto field = std::find_if(fields.begin(), fields.end(), [&](const Field<S>& f) { return f.key == name; });
  if (field == fields.end()) {
    std::vector<std::string_view> valid;
    for (const Field<S>& f : fields) valid.push_back(f.key);
    fail(origin, path, detail::unknown_key_problem(name, valid));
  }
  return field->locate(*field, key, i, path, current, origin);
}

/// For a leaf at segment i: refuses an [index] on it and keys below it (as the override
/// "path[0]=..." or "path.x=..." would be refused).
void check_leaf(const KeyPath& key, std::size_t i, const std::string& path, const Origin& origin,
                std::string_view expected) {
  if (key.indexed_segment == i) fail(origin, path, "is not a list, so it takes no [index]");
  if (i + 1 < key.segments.size()) fail(origin, path, "expected " + std::string(expected) + ", got a mapping");
}

/// A value as the text a string or enumeration key would read from YAML.
std::string value_text(const ScenarioValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  return yaml_number(std::get<double>(value));
}

/// A name of an enumerator in the scenario file.
template <class E>
struct Choice {
  std::string_view name;
  E value;
};

// ---- reader -----------------------------------------------------------------------------

/// Converts one YAML document (the file, or one override) onto a Scenario through the
/// strict YamlReader. Every key it accepts is recorded with its origin, for the messages of
/// later checks.
class Reader {
 public:
  /// `positions`: false for an override, whose nodes are reported as the override as a whole.
  Reader(ParseState& state, std::string source, bool positions)
      : state_(state), yaml_(std::move(source), positions) {}

  [[nodiscard]] Origin at(const YAML::Mark& mark) const { return yaml_.at(mark); }

  /// Where to report a bad value: the value itself, or its key when the value is empty.
  [[nodiscard]] Origin at_value(const YAML::Node& value, const std::string& path) const {
    const auto key = state_.origins.find(path);
    return yaml_.at_value(value, key != state_.origins.end() ? key->second : at(value.Mark()));
  }

  /// Reads `node` as a mapping of the keys in `fields` onto `target`; keys absent keep
  /// their current value. Unknown and duplicate keys are errors.
  template <class S>
  void mapping(const YAML::Node& node, const std::string& path, std::span<const Field<std::type_identity_t<S>>> fields,
               S& target) {
    std::vector<std::string_view> valid;
    for (const Field<S>& f : fields) valid.push_back(f.key);
    const auto key = state_.origins.find(path);
    const Origin where = key != state_.origins.end() ? key->second : at(node.Mark());
    yaml_.for_each_entry(node, where, path, valid, [&](const detail::YamlEntry& entry) {
      const std::string key_path = join(path, entry.key);
      const auto field =
          std::find_if(fields.begin(), fields.end(), [&](const Field<S>& f) { return f.key == entry.key; });
      state_.origins[key_path] = entry.origin;
      field->read(*this, *field, entry.value, key_path, target);
    });
  }

  /// A YAML number (plain, or tagged !!float / !!int).
  [[nodiscard]] double number(const YAML::Node& value, const std::string& path) const {
    return yaml_.number(value, at_value(value, path), path);
  }

  /// Any scalar, as its text.
  [[nodiscard]] std::string text(const YAML::Node& value, const std::string& path) const {
    return yaml_.text(value, at_value(value, path), path);
  }

  /// Records (or clears) the degrees warning for an angle at `path`.
  void check_angle(const std::string& path, double value) { io::check_angle(state_, path, value); }

  /// A list replaces the whole list: forget what was known about its old items.
  void forget_items(const std::string& list_path) {
    const std::string prefix = list_path + '[';
    const auto erase_prefixed = [&](auto& map) {
      for (auto it = map.lower_bound(prefix); it != map.end() && it->first.starts_with(prefix);) it = map.erase(it);
    };
    erase_prefixed(state_.origins);
    erase_prefixed(state_.warnings);
  }

  void remember(const std::string& path, const YAML::Mark& mark) { state_.origins[path] = at(mark); }

 private:
  ParseState& state_;
  YamlReader yaml_;
};

// ---- writer -----------------------------------------------------------------------------

/// Emits block YAML with optional trailing comments aligned in one column.
class Writer {
 public:
  Writer(bool comments, bool model_from_vessel) : comments_(comments), model_from_vessel_(model_from_vessel) {}

  [[nodiscard]] bool comments() const noexcept { return comments_; }
  [[nodiscard]] bool model_from_vessel() const noexcept { return model_from_vessel_; }

  /// One "key: value" line at `depth`; `comment` is dropped unless comments are on.
  void line(int depth, std::string_view key, std::string_view value, std::string_view comment) {
    std::string text = indentation(depth);
    if (item_pending_) {  // first key of a list item: "- " takes the last two columns
      text.replace(text.size() - 2, 2, "- ");
      item_pending_ = false;
    }
    if (commented_from_ >= 0) text.insert(static_cast<std::size_t>(2 * commented_from_), "# ");
    text.append(key).append(":");
    if (!value.empty()) text.append(" ").append(value);
    if (comments_ && !comment.empty()) {
      text.resize(std::max(text.size() + 1, kCommentColumn), ' ');
      text.append("# ").append(comment);
    }
    out_ += text + '\n';
  }

  void raw(std::string_view text) { out_.append(text); }

  /// Writes every field of `fields`; top-level sections are separated by a blank line.
  template <class S>
  void mapping(std::span<const Field<std::type_identity_t<S>>> fields, const S& value, const S& fallback, int depth) {
    for (const Field<S>& field : fields) {
      if (depth == 0 && comments_ && &field != &fields.front()) out_ += '\n';
      field.write(*this, field, value, fallback, depth);
    }
  }

  template <class T, class S>
  void section(const Field<S>& field, std::span<const Field<std::type_identity_t<T>>> fields, const T& value,
               const T& fallback, int depth) {
    line(depth, field.key, "", field.doc);
    mapping(fields, value, fallback, depth + 1);
  }

  /// The next line starts a list item.
  void begin_item() noexcept { item_pending_ = true; }

  /// Lines from now on are comments from `depth` on (-1 ends that).
  void comment_out_from(int depth) noexcept { commented_from_ = depth; }

  [[nodiscard]] std::string str() && { return std::move(out_); }

 private:
  static constexpr std::size_t kCommentColumn = 36;
  static std::string indentation(int depth) { return std::string(static_cast<std::size_t>(2 * depth), ' '); }

  bool comments_;
  bool model_from_vessel_;
  bool item_pending_ = false;
  int commented_from_ = -1;
  std::string out_;
};

/// "[unit] meaning (source)"; for a value that is not the default, the default is named,
/// since the source describes the default and not this value.
template <class S>
std::string value_comment(const Field<S>& field, std::string_view kind, std::string_view value,
                          std::string_view fallback) {
  std::string comment = "[" + std::string(kind) + "] " + std::string(field.doc);
  if (field.source.empty()) return comment;
  if (value == fallback) return comment + " (" + std::string(field.source) + ")";
  return comment + " (default " + std::string(fallback) + ": " + std::string(field.source) + ")";
}

/// Double-quoted YAML string: every string reads back as itself.
std::string quote(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (c == '\n') {
      quoted += "\\n";
    } else if (c == '\t') {
      quoted += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      quoted += "\\x";
      quoted += hex[byte >> 4];
      quoted += hex[byte & 0xf];
    } else {
      quoted += c;
    }
  }
  return quoted + '"';
}

// ---- field kinds ------------------------------------------------------------------------

template <class S>
void read_number(Reader& r, const Field<S>& f, const YAML::Node& value, const std::string& path, S& s) {
  const double parsed = r.number(value, path);
  f.ref(s) = parsed;
  if (f.angle) r.check_angle(path, parsed);
}

template <class S>
void write_number(Writer& w, const Field<S>& f, const S& s, const S& fallback, int depth) {
  const std::string value = yaml_number(f.get(s));
  w.line(depth, f.key, value, value_comment(f, f.unit, value, yaml_number(f.get(fallback))));
}

template <class S>
Access<S> locate_number(const Field<S>& f, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                        const Origin& origin) {
  check_leaf(key, i, path, origin, "a number");
  const Field<S>* field = &f;  // the tables are static: the pointer outlives every key
  return Access<S>{true,
                   [field](S& s, const ScenarioValue& v, SetContext& c) {
                     const auto* x = std::get_if<double>(&v);
                     if (!x)
                       fail(c.origin, c.path,
                            "expected a number, got the quoted string \"" + std::get<std::string>(v) +
                                "\" (write numbers without quotes)");
                     field->ref(s) = *x;
                     if (field->angle) check_angle(c.state, c.path, *x);
                   },
                   [field](const S& s) { return ScenarioValue(field->get(s)); }};
}

/// A double reached from `S` through the member pointers `M...` (nested structs allowed).
template <class S, auto... M>
constexpr Field<S> number(std::string_view key, std::string_view unit, std::string_view doc, std::string_view source,
                          bool angle = false) {
  Field<S> f{key, unit, doc, source, angle};
  f.ref = [](S& s) -> double& { return (s .* ... .* M); };
  f.get = [](const S& s) -> double { return (s .* ... .* M); };
  f.read = &read_number<S>;
  f.write = &write_number<S>;
  f.locate = &locate_number<S>;
  return f;
}

/// A nested struct read and written with its own table `Table`.
template <class S, const auto& Table, auto... M>
constexpr Field<S> section(std::string_view key, std::string_view doc) {
  Field<S> f{key, {}, doc, {}};
  f.read = [](Reader& r, const Field<S>&, const YAML::Node& value, const std::string& path, S& s) {
    r.mapping(value, path, std::span(Table), (s .* ... .* M));
  };
  f.write = [](Writer& w, const Field<S>& self, const S& s, const S& fallback, int depth) {
    w.section(self, std::span(Table), (s .* ... .* M), (fallback .* ... .* M), depth);
  };
  f.locate = [](const Field<S>&, const KeyPath& parts, std::size_t i, const std::string& path, const S& current,
                const Origin& origin) {
    if (parts.indexed_segment == i) fail(origin, path, "is not a list, so it takes no [index]");
    if (i + 1 == parts.segments.size())
      fail(origin, path,
           "is a section, not a value: vary one of its keys (e.g. " + path + "." + std::string(Table[0].key) + ")");
    const auto member = [](auto& s) -> auto& { return (s .* ... .* M); };
    return within<S>(locate_in(std::span(Table), parts, i + 1, path, member(current), origin), member);
  };
  return f;
}

/// A std::vector of structs, each item read and written with `Table`. A list in the file
/// replaces the whole list.
template <class S, const auto& Table, auto... M>
constexpr Field<S> list(std::string_view key, std::string_view doc, std::string_view source) {
  using Item = typename std::remove_cvref_t<decltype(Table[0])>::Struct;
  Field<S> f{key, {}, doc, source};
  f.read = [](Reader& r, const Field<S>&, const YAML::Node& value, const std::string& path, S& s) {
    if (!value.IsSequence()) fail(r.at_value(value, path), path, "expected a list, got " + describe(value));
    r.forget_items(path);
    std::vector<Item> items(value.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item_path = path + '[' + std::to_string(i) + ']';
      r.remember(item_path, value[i].Mark());
      r.mapping(value[i], item_path, std::span(Table), items[i]);
    }
    (s .* ... .* M) = std::move(items);
  };
  f.write = [](Writer& w, const Field<S>& self, const S& s, const S& fallback, int depth) {
    const std::vector<Item>& items = (s .* ... .* M);
    const std::string value = items.empty() ? "[]" : "";
    const std::string default_value = (fallback .* ... .* M).empty() ? "[]" : "a list";
    w.line(depth, self.key, value, value_comment(self, "list", value.empty() ? "a list" : value, default_value));
    const Item no_default{};  // an item has no default worth citing (its table has no sources)
    for (const Item& item : items) {
      w.begin_item();
      w.mapping(std::span(Table), item, no_default, depth + 2);
    }
  };
  f.locate = [](const Field<S>&, const KeyPath& parts, std::size_t i, const std::string& path, const S& current,
                const Origin& origin) {
    const std::vector<Item>& items = (current .* ... .* M);
    const std::string first_key = items.empty() ? "key" : std::string(Table[0].key);
    if (parts.indexed_segment != i) {
      if (i + 1 < parts.segments.size()) fail(origin, path, "expected a list, got a mapping");
      fail(origin, path, "is a list, not a value: vary a key of one item (e.g. " + path + "[0]." + first_key + ")");
    }
    const std::size_t index = parts.index;
    const std::string item_path = path + '[' + std::to_string(index) + ']';
    if (index >= items.size())
      fail(origin, item_path, "index out of range: the list has " + std::to_string(items.size()) + " item(s)");
    if (i + 1 == parts.segments.size())
      fail(origin, item_path,
           "is a section, not a value: vary one of its keys (e.g. " + item_path + "." + std::string(Table[0].key) +
               ")");
    // Lists keep their length from the text on (set() changes values only), so the index
    // stays valid in every copy.
    const auto member = [index](auto& s) -> auto& { return (s .* ... .* M)[index]; };
    return within<S>(locate_in(std::span(Table), parts, i + 1, item_path, member(current), origin), member);
  };
  return f;
}

/// The name of `value` in `Names` ("?" if it has none).
template <const auto& Names, class E>
std::string_view name_of(E value) {
  const auto c = std::find_if(Names.begin(), Names.end(), [&](const auto& n) { return n.value == value; });
  return c == Names.end() ? std::string_view("?") : c->name;
}

/// The enumerator named `name` in `Names`, else "'name' is not one of ..." at `origin`.
template <const auto& Names>
auto choose(const std::string& name, const Origin& origin, const std::string& path) {
  for (const auto& c : Names)
    if (c.name == name) return c.value;
  std::vector<std::string_view> valid;
  for (const auto& c : Names) valid.push_back(c.name);
  const auto hint = detail::closest_name(name, valid);
  fail(origin, path,
       "'" + name + "' is not one of " + comma_list(valid) + (hint ? " (did you mean '" + *hint + "'?)" : ""));
}

/// An enumeration spelled by the names in `Names` (an array of Choice<E>).
template <class S, const auto& Names, auto... M>
constexpr Field<S> choice(std::string_view key, std::string_view doc, std::string_view source) {
  Field<S> f{key, {}, doc, source};
  f.read = [](Reader& r, const Field<S>&, const YAML::Node& value, const std::string& path, S& s) {
    (s .* ... .* M) = choose<Names>(r.text(value, path), r.at_value(value, path), path);
  };
  f.write = [](Writer& w, const Field<S>& self, const S& s, const S& fallback, int depth) {
    std::string options;
    for (const auto& c : Names) options += (options.empty() ? "" : " | ") + std::string(c.name);
    const std::string_view value = name_of<Names>((s .* ... .* M));
    w.line(depth, self.key, value, value_comment(self, options, value, name_of<Names>((fallback .* ... .* M))));
  };
  f.locate = [](const Field<S>&, const KeyPath& parts, std::size_t i, const std::string& path, const S&,
                const Origin& origin) {
    check_leaf(parts, i, path, origin, "a string");
    return Access<S>{false,
                     [](S& s, const ScenarioValue& v, SetContext& c) {
                       (s .* ... .* M) = choose<Names>(value_text(v), c.origin, c.path);
                     },
                     [](const S& s) { return ScenarioValue(std::string(name_of<Names>((s .* ... .* M)))); }};
  };
  return f;
}

/// A free-text string.
template <class S, auto... M>
constexpr Field<S> text(std::string_view key, std::string_view doc) {
  Field<S> f{key, {}, doc, {}};
  f.read = [](Reader& r, const Field<S>&, const YAML::Node& value, const std::string& path, S& s) {
    (s .* ... .* M) = r.text(value, path);
  };
  f.write = [](Writer& w, const Field<S>& self, const S& s, const S& /*fallback*/, int depth) {
    w.line(depth, self.key, quote((s .* ... .* M)), self.doc);
  };
  f.locate = [](const Field<S>&, const KeyPath& parts, std::size_t i, const std::string& path, const S&,
                const Origin& origin) {
    check_leaf(parts, i, path, origin, "a string");
    return Access<S>{false, [](S& s, const ScenarioValue& v, SetContext&) { (s .* ... .* M) = value_text(v); },
                     [](const S& s) { return ScenarioValue((s .* ... .* M)); }};
  };
  return f;
}

// ---- the tables (units in brackets, sources as in the structs' /// docs) ---------------

constexpr std::string_view kPaper5 = "paper section 5";
constexpr std::string_view kTable1 = "paper Table 1";
constexpr std::string_view kCalibrated = "calibrated to Table 2, see docs/reproduction.md";
constexpr std::string_view kLibrary = "library default, not in the paper";

constexpr std::array kNomotoFields{
    number<NomotoParams, &NomotoParams::K>("K", "1/s", "rudder gain K", kPaper5),
    number<NomotoParams, &NomotoParams::T>("T", "s", "yaw time constant T", kPaper5),
    number<NomotoParams, &NomotoParams::alpha>("alpha", "s^2", "cubic (Norrbin) coefficient alpha", kPaper5),
    number<NomotoParams, &NomotoParams::speed>("speed", "m/s", "resultant speed U_n", kTable1),
};

constexpr std::array kInitialFields{
    number<VesselState, &VesselState::x>("x", "m", "along-track (north) position", kTable1),
    number<VesselState, &VesselState::y>("y", "m", "across-track (east) position", kTable1),
    number<VesselState, &VesselState::psi>("psi", "rad", "heading psi", kTable1, true),
    number<VesselState, &VesselState::r>("r", "rad/s", "yaw rate r", kTable1),
};

constexpr std::array kSineFields{
    number<SineComponent, &SineComponent::amplitude>("amplitude", "rad/s^2", "amplitude A", {}),
    number<SineComponent, &SineComponent::frequency>("frequency", "rad/s", "angular frequency omega", {}),
    number<SineComponent, &SineComponent::phase>("phase", "rad", "phase phi", {}, true),
};

constexpr std::array kDisturbanceFields{
    number<DisturbanceParams, &DisturbanceParams::constant>("constant", "rad/s^2", "constant part c",
                                                            "paper case 1: no disturbance"),
    list<DisturbanceParams, kSineFields, &DisturbanceParams::sines>(
        "sine", "components A sin(omega t + phi); [] for none", "paper case 1; cases 2, 3 are paper eq. 65, 66"),
};

constexpr std::array kPathFields{
    number<StraightLinePath, &StraightLinePath::x0>("x0", "m", "a point of the line, north", "paper Figure 1: the x axis"),
    number<StraightLinePath, &StraightLinePath::y0>("y0", "m", "a point of the line, east", "paper Figure 1: the x axis"),
    number<StraightLinePath, &StraightLinePath::course>("course", "rad", "course chi of the line",
                                                        "paper Figure 1: the x axis", true),
};

constexpr std::array kRudderFields{
    number<RudderLimits, &RudderLimits::max_angle>("max_angle", "rad", "bound on |delta|; .inf = no limit",
                                                   "no limit, as in the paper", true),
    number<RudderLimits, &RudderLimits::max_rate>("max_rate", "rad/s", "bound on |delta'|; .inf = no limit",
                                                  "no limit, as in the paper"),
};

constexpr std::array kNdoFields{
    number<NdoParams, &NdoParams::gain>("gain", "1/s", "observer gain c of p(r) = c (r + r^3/3), model.md M16", kPaper5),
};

constexpr std::array kFdoFields{
    number<FdoParams, &FdoParams::epsilon>("epsilon", "1/s", "observer gain epsilon, paper eq. 40",
                                           "calibrated to Table 2, the paper prints 4; see docs/reproduction.md"),
    number<FdoParams, &FdoParams::beta>("beta", "-", "learning rate beta of the adaptive law, paper eq. 54", kPaper5),
    number<FdoParams, &FdoParams::theta_bound>("theta_bound", "rad/s^2", "projection radius M_theta on ||theta||",
                                               "not in the paper; never acts in the paper's cases"),
    number<FdoParams, &FdoParams::lyapunov_weight>("lyapunov_weight", "-", "q of Q = q I for P, model.md M19",
                                                   "paper section 5: Q = I"),
    number<FdoParams, &FdoParams::fuzzy, &FuzzyParams::membership_width>(
        "membership_width", "rad, rad/s", "Gaussian membership width", "paper eq. 63"),
    number<FdoParams, &FdoParams::fuzzy, &FuzzyParams::membership_spacing>(
        "membership_spacing", "rad, rad/s", "distance between membership centres", "paper eq. 63"),
};

constexpr std::array kControllerTypes{
    Choice<ControllerType>{to_string(ControllerType::tlc), ControllerType::tlc},
    Choice<ControllerType>{to_string(ControllerType::ndo_tlc), ControllerType::ndo_tlc},
    Choice<ControllerType>{to_string(ControllerType::fdo_tlc), ControllerType::fdo_tlc},
};

constexpr std::array kSoldStarts{
    Choice<SoldStart>{"output", SoldStart::output},
    Choice<SoldStart>{"command", SoldStart::command},
};

/// controller.model: written out when the scenario gave it, else (with comments) shown
/// commented out, so that parsing the output again still takes it from the vessel.
void write_design_model(Writer& w, const Field<ControllerParams>& f, const ControllerParams& c,
                        const ControllerParams& fallback, int depth) {
  if (!w.model_from_vessel()) {
    w.section(f, std::span(kNomotoFields), c.tlc.model, fallback.tlc.model, depth);
    return;
  }
  if (!w.comments()) return;
  w.comment_out_from(depth);
  w.line(depth, f.key, "", "omitted, so equal to the vessel; uncomment to fix the design model");
  w.mapping(std::span(kNomotoFields), c.tlc.model, fallback.tlc.model, depth + 1);
  w.comment_out_from(-1);
}

constexpr Field<ControllerParams> design_model_field() {
  auto f = section<ControllerParams, kNomotoFields, &ControllerParams::tlc, &TlcParams::model>(
      "model", "design model of the controller; keys omitted are the vessel's");
  f.write = &write_design_model;
  return f;
}

constexpr std::array kControllerFields{
    choice<ControllerParams, kControllerTypes, &ControllerParams::type>("type", "the controller",
                                                                        "the paper's proposed controller"),
    number<ControllerParams, &ControllerParams::tlc, &TlcParams::guidance_gain>(
        "k", "1/m", "guidance gain k of w_e = psi + atan(k y), model.md M5", kPaper5),
    number<ControllerParams, &ControllerParams::tlc, &TlcParams::damping>("zeta", "-",
                                                                          "damping zeta of the PD-eigenvalues", kPaper5),
    number<ControllerParams, &ControllerParams::tlc, &TlcParams::natural_frequency>(
        "omega_n", "rad/s", "natural frequency omega_n of the PD-eigenvalues",
        "paper section 5; for ndo-tlc calibrated to Table 2, the paper prints 2; see docs/reproduction.md"),
    number<ControllerParams, &ControllerParams::tlc, &TlcParams::sold, &SoldParams::time_constant>(
        "sold_time_constant", "s", "SOLD time constant T_s, model.md M9", kCalibrated),
    choice<ControllerParams, kSoldStarts, &ControllerParams::tlc, &TlcParams::sold_start>(
        "sold_start", "SOLD initial state: s1(0) = w_e(0) or w_e*, s2(0) = 0",
        "the reading that gives Table 2 case 1, see docs/reproduction.md"),
    number<ControllerParams, &ControllerParams::tlc, &TlcParams::command_we>(
        "command_we", "rad", "command w_e*; 0 is path following", "paper section 3.2", true),
    design_model_field(),
    section<ControllerParams, kNdoFields, &ControllerParams::ndo>("ndo", "nonlinear disturbance observer (ndo-tlc)"),
    section<ControllerParams, kFdoFields, &ControllerParams::fdo>("fdo", "fuzzy disturbance observer (fdo-tlc)"),
};

constexpr std::array kSimulationFields{
    number<SimulationParams, &SimulationParams::duration>("duration", "s", "simulated time T_f", kCalibrated),
    number<SimulationParams, &SimulationParams::step>("step", "s", "RK4 step h",
                                                      "library default; 0.001 s changes no printed digit"),
    number<SimulationParams, &SimulationParams::converged_cross_track>(
        "converged_cross_track", "m", "convergence band on max |y| over the last 10 % of the run", kLibrary),
};

constexpr std::array kOutputFields{
    number<OutputParams, &OutputParams::interval>("interval", "s", "time between trajectory rows; 0 = every step",
                                                  kLibrary),
};

constexpr std::array kMetricsFields{
    number<MetricsParams, &MetricsParams::k>("k", "1/m", "k_m of the scored w_e = psi_e + atan(k_m y), model.md M22",
                                             "paper section 5: the paper's k"),
};

constexpr std::array kScenarioFields{
    text<Scenario, &Scenario::name>("name", "free text, used in reports"),
    section<Scenario, kNomotoFields, &Scenario::vessel>("vessel", "the true vessel, r' = -(r + alpha r^3)/T + K/T delta + eta"),
    section<Scenario, kInitialFields, &Scenario::initial>("initial", "initial state"),
    section<Scenario, kDisturbanceFields, &Scenario::disturbance>(
        "disturbance", "yaw-channel uncertainty eta(t) = c + sum A sin(omega t + phi) [rad/s^2] (model.md M4)"),
    section<Scenario, kPathFields, &Scenario::path>("path", "the straight track line"),
    section<Scenario, kRudderFields, &Scenario::rudder>("rudder", "steering machine limits (model.md M20)"),
    section<Scenario, kControllerFields, &Scenario::controller>("controller", "path-following controller"),
    section<Scenario, kSimulationFields, &Scenario::simulation>("simulation", "fixed-step RK4 simulation (model.md M21)"),
    section<Scenario, kOutputFields, &Scenario::output>("output", "trajectory output"),
    section<Scenario, kMetricsFields, &Scenario::metrics>(
        "metrics", "how the run is scored, the same for every controller (model.md M22)"),
};

constexpr std::string_view kDesignModelPath = "controller.model";

// ---- parsing ----------------------------------------------------------------------------

/// `segments` as nested single-key mappings around `value`.
YAML::Node nest(std::span<const std::string> segments, const YAML::Node& value) {
  if (segments.empty()) return value;
  YAML::Node mapping(YAML::NodeType::Map);
  mapping[segments.front()] = nest(segments.subspan(1), value);
  return mapping;
}

/// Puts `value` at `segments` below `node`, keeping the siblings along the way.
void assign(YAML::Node node, std::span<const std::string> segments, const YAML::Node& value) {
  YAML::Node child = node[segments.front()];
  if (segments.size() == 1 || !child.IsMap()) {
    node[segments.front()] = nest(segments.subspan(1), value);
    return;
  }
  assign(child, segments.subspan(1), value);
}

std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel);

/// For "list[i].rest=value": the current list (written out and read back, so every key is
/// present) with item i patched; the override then replaces the whole list.
YAML::Node patched_list(const Scenario& current, const KeyPath& key, const YAML::Node& value, const Origin& origin) {
  YAML::Node node = YAML::Load(to_yaml_text(current, false, false));
  std::string path;
  const std::size_t list_segment = *key.indexed_segment;
  for (std::size_t i = 0; i <= list_segment; ++i) {
    const std::string& name = key.segments[i];
    const std::string parent = path;
    path = join(path, name);
    if (!node.IsMap()) fail(origin, parent, "is not a mapping, so it has no key '" + name + "'");
    const YAML::Node child = std::as_const(node)[name];
    if (!child) {
      std::vector<std::string> keys;
      for (const auto& entry : node) keys.push_back(entry.first.Scalar());
      const std::vector<std::string_view> valid(keys.begin(), keys.end());
      fail(origin, path, detail::unknown_key_problem(name, valid));
    }
    node.reset(child);
  }
  if (!node.IsSequence()) fail(origin, path, "is not a list, so it takes no [index]");
  if (key.index >= node.size())
    fail(origin, path + '[' + std::to_string(key.index) + ']',
         "index out of range: the list has " + std::to_string(node.size()) + " item(s)");
  YAML::Node items = YAML::Clone(node);
  const std::span<const std::string> rest = std::span(key.segments).subspan(list_segment + 1);
  if (rest.empty())
    items[key.index] = value;
  else
    assign(items[key.index], rest, value);
  return items;
}

/// Applies one "key.path=value" override, through the same Reader as the file.
void apply_override(ParseState& state, Scenario& scenario, const std::string& text) {
  const Origin origin{"--set " + text, 0, 0};
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) fail(origin, "", "expected key.path=value");
  std::string path = text.substr(0, equals);
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  path.erase(std::find_if_not(path.rbegin(), path.rend(), space).base(), path.end());
  path.erase(path.begin(), std::find_if_not(path.begin(), path.end(), space));
  if (path.empty()) fail(origin, "", "expected key.path=value, got no key path");
  const KeyPath key = split_key_path(path, origin);

  YAML::Node value;
  try {
    const std::string value_text = text.substr(equals + 1);
    if (const auto problem = detail::find_text_problem(value_text, scenario_max_nesting))
      fail(origin, path, "the value is not valid YAML: " + problem->problem);
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    fail(origin, path, "the value is not valid YAML: " + e.msg);
  }

  YAML::Node document;
  if (key.indexed_segment) {
    const auto list_path = std::span(key.segments).first(*key.indexed_segment + 1);
    document = nest(list_path, patched_list(scenario, key, value, origin));
  } else {
    document = nest(key.segments, value);
  }
  Reader(state, origin.file, false).mapping(document, "", std::span(kScenarioFields), scenario);
}

/// controller.model keys not given are the vessel's, after all overrides (so --set vessel.K
/// moves an omitted design model too).
void resolve_design_model(const ParseState& state, Scenario& scenario, std::vector<std::string>& notes) {
  std::vector<std::string> taken;
  std::string values;
  for (const auto& field : kNomotoFields) {
    const std::string path = join(std::string(kDesignModelPath), field.key);
    if (state.origins.contains(path)) continue;
    field.ref(scenario.controller.tlc.model) = field.get(scenario.vessel);
    taken.push_back(path);
    values += (values.empty() ? "" : ", ") + std::string(field.key) + '=' + format_number(field.get(scenario.vessel));
  }
  scenario.controller_model_from_vessel = taken.size() == kNomotoFields.size();
  if (scenario.controller_model_from_vessel)
    notes.push_back(std::string(kDesignModelPath) + " omitted: the design model equals the vessel (" + values + ")");
  else if (!taken.empty())
    notes.push_back(comma_list(taken) + " omitted: taken from the vessel (" + values + ")");
}

/// A sine item that leaves out its amplitude or frequency is valid (the key is 0) but
/// almost certainly a mistake: without an amplitude it adds nothing, without a frequency it
/// is the constant A sin(phi). The item's position is the file's or the override's that
/// gave it last. A left-out phase is the usual phi = 0 and draws no warning.
void warn_about_incomplete_sines(const ParseState& state, std::map<std::string, std::string>& warnings,
                                 const Scenario& scenario) {
  const std::string list_path = "disturbance.sine";
  for (std::size_t i = 0; i < scenario.disturbance.sines.size(); ++i) {
    const std::string item_path = list_path + '[' + std::to_string(i) + ']';
    const auto item = state.origins.find(item_path);
    if (item == state.origins.end()) continue;  // not from this parse
    const Origin& o = item->second;
    const auto warn_unless_given = [&](std::string_view key, std::string_view consequence) {
      const std::string path = join(item_path, key);
      if (!state.origins.contains(path))
        warnings[path] = compose_message(o.file, o.line, o.column, path, "missing, so 0: " + std::string(consequence));
    };
    warn_unless_given("amplitude", "the item adds nothing");
    warn_unless_given("frequency", "the item is the constant amplitude * sin(phase), not a sine wave");
  }
}

/// The nearest key path (itself, else an ancestor) that was given, for positions.
Origin origin_of(const ParseState& state, std::string path, const std::string& file) {
  while (!path.empty()) {
    if (const auto it = state.origins.find(path); it != state.origins.end()) return it->second;
    const std::size_t cut = path.find_last_of(".[");
    path.resize(cut == std::string::npos ? 0 : cut);
  }
  return Origin{file, 0, 0};
}

/// Scenario::validate. It checks the parameters of every controller type, not only those
/// `controller.type` uses (ControllerParams::validate), so the file stays valid under
/// --set controller.type=...
void validate(const ParseState& state, const Scenario& scenario, const std::string& file) {
  try {
    scenario.validate();
  } catch (const ParameterError& e) {
    // ParameterError says "where = value rule"; the key path is already in our prefix.
    std::string problem = e.what();
    if (const std::string prefix = e.where() + " = "; problem.starts_with(prefix)) problem.erase(0, prefix.size());
    fail(origin_of(state, e.where(), file), e.where(), problem);
  }
}

std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel) {
  Writer writer(comments, model_from_vessel);
  writer.mapping(std::span(kScenarioFields), scenario, Scenario{}, 0);
  return std::move(writer).str();
}

}  // namespace

std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return format_number(value);
}

std::string yaml_scalar(const ScenarioValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return quote(*text);
  return yaml_number(std::get<double>(value));
}

// ---- ScenarioTemplate ---------------------------------------------------------------------

struct ScenarioTemplate::State {
  std::string file;
  Scenario scenario;  ///< as read: the design model not yet resolved, not validated
  ParseState parse;
};

struct ScenarioTemplate::Key::Access {
  io::Access<Scenario> access;
};

ScenarioValue ScenarioTemplate::Key::value_in(const Scenario& scenario) const {
  if (!access_) throw std::invalid_argument("ScenarioTemplate::Key::value_in: an empty key");
  return access_->access.get(scenario);
}

ScenarioTemplate::ScenarioTemplate() : state_(std::make_unique<State>()) {}

ScenarioTemplate::ScenarioTemplate(std::string_view text, const std::string& file_name,
                                   const std::vector<std::string>& overrides)
    : state_(std::make_unique<State>()) {
  state_->file = file_name;
  Reader(state_->parse, file_name, true)
      .mapping(detail::load_mapping_document(text, file_name, "scenario"), "", std::span(kScenarioFields),
               state_->scenario);
  for (const std::string& override_text : overrides) apply_override(state_->parse, state_->scenario, override_text);
}

ScenarioTemplate::ScenarioTemplate(const ScenarioTemplate& other) : state_(std::make_unique<State>(*other.state_)) {}

ScenarioTemplate& ScenarioTemplate::operator=(const ScenarioTemplate& other) {
  if (this != &other) state_ = std::make_unique<State>(*other.state_);
  return *this;
}

ScenarioTemplate::ScenarioTemplate(ScenarioTemplate&&) noexcept = default;
ScenarioTemplate& ScenarioTemplate::operator=(ScenarioTemplate&&) noexcept = default;
ScenarioTemplate::~ScenarioTemplate() = default;

ScenarioTemplate::Key ScenarioTemplate::key(const std::string& path) const {
  const Origin origin{"--set " + path, 0, 0};
  const KeyPath parsed = split_key_path(path, origin);
  Access<Scenario> access = locate_in(std::span(kScenarioFields), parsed, 0, "", state_->scenario, origin);
  Key key;
  key.path_ = path;
  key.number_ = access.number;
  key.access_ = std::make_shared<const Key::Access>(Key::Access{std::move(access)});
  return key;
}

ScenarioTemplate& ScenarioTemplate::set(const Key& key, const ScenarioValue& value) {
  if (!key.access_) throw std::invalid_argument("ScenarioTemplate::set: an empty key");
  // Given as the override "path=value" would be: messages name it so.
  Origin& origin = state_->parse.origins[key.path_];
  origin = Origin{"--set " + key.path_ + "=" + yaml_scalar(value), 0, 0};
  SetContext context{state_->parse, origin, key.path_};
  key.access_->access.set(state_->scenario, value, context);
  return *this;
}

ScenarioTemplate& ScenarioTemplate::set_controller(ControllerType type) {
  state_->scenario.controller.type = type;
  state_->parse.origins["controller.type"] = Origin{"--set controller.type=" + std::string(to_string(type)), 0, 0};
  return *this;
}

LoadedScenario ScenarioTemplate::resolve() const {
  LoadedScenario loaded;
  loaded.scenario = state_->scenario;
  resolve_design_model(state_->parse, loaded.scenario, loaded.notes);
  validate(state_->parse, loaded.scenario, state_->file);
  std::map<std::string, std::string> warnings = state_->parse.warnings;
  warn_about_incomplete_sines(state_->parse, warnings, loaded.scenario);
  for (auto& [path, warning] : warnings) loaded.warnings.push_back(std::move(warning));
  return loaded;
}

LoadedScenario parse_scenario(std::string_view text, const std::string& file_name,
                              const std::vector<std::string>& overrides) {
  return ScenarioTemplate(text, file_name, overrides).resolve();
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return parse_scenario(detail::read_text_file(file, "scenario", scenario_max_bytes), file.string(), overrides);
}

std::string to_yaml(const Scenario& scenario, bool comments) {
  std::string header;
  if (comments)
    header = "# trackline scenario, every key resolved; format: docs/scenario-format.md\n"
             "# Comments: [unit] meaning (source of the default value).\n\n";
  return header + to_yaml_text(scenario, comments, scenario.controller_model_from_vessel);
}

std::string defaults_yaml(ControllerType type) {
  Scenario scenario;
  scenario.controller.type = type;
  return "# trackline scenario with every key at its default, controller " + std::string(to_string(type)) +
         ".\n"
         "# The defaults are the paper's case 1 (Qiu et al. 2018, section 5 and Table 1: the LanXin USV,\n"
         "# 300 m off the track line, no disturbance) with the readings that reproduce Table 2 where\n"
         "# the paper prints no value or a value that does not reproduce it (docs/reproduction.md).\n"
         "# Every key is optional: delete a key to keep its default, or change it here or with\n"
         "# --set key.path=value. Angles are in rad. Format: docs/scenario-format.md.\n"
         "# Comments: [unit] meaning (source of the default value).\n\n" +
         to_yaml_text(scenario, true, scenario.controller_model_from_vessel);
}

}  // namespace trackline::io
