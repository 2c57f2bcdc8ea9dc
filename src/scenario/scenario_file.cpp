// Strict YAML scenario files (docs/scenario-format.md).
//
// The core's field tables (core/fields.hpp: key, unit, doc, source and accessor of every
// parameter, beside each params struct) are the only description of the keys: the reader,
// the resolved writer, the commented defaults, the --set overrides and the sweep's key paths
// (ScenarioTemplate::key) all walk them, so a key cannot be known to one of them and missing
// from another. This file adds only the YAML: positions, did-you-mean, the sine list's
// replace/patch semantics, the omitted design model and the degrees warnings.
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

/// The largest magnitude [deg] that the degrees warning reads as degrees: beyond a full
/// turn a value is no more plausible in degrees than in radians, and the warning would
/// mislead (1e6 is a mistake, not 1e6 degrees).
constexpr double kMaxPlausibleDegrees = 360.0;

/// Records (or clears) the degrees warning for an angle at `path`, given at origins[path]:
/// only where degrees are plausible, 2 pi < |value| <= 360 (a radian reading above a full
/// turn is implausible for every angle field, a degree reading above 360 too).
void check_angle(ParseState& state, const std::string& path, double value) {
  if (std::isfinite(value) && std::abs(value) > 2.0 * std::numbers::pi && std::abs(value) <= kMaxPlausibleDegrees) {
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

/// `text` without the spaces and tabs around it.
std::string trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return std::string(text);
}

/// Splits a key path into segments. Spaces around the dots and brackets and leading zeros of
/// the index are not part of the key: "sine [00] . amplitude" is "sine[0].amplitude", so
/// that every spelling of one key is one key (canonical_key_path).
KeyPath split_key_path(const std::string& path, const Origin& origin) {
  KeyPath parsed;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    std::string segment =
        trimmed(std::string_view(path).substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (segment.empty()) fail(origin, path, "empty key in the key path");
    if (const std::size_t open = segment.find('['); open != std::string::npos) {
      const std::string digits = segment.back() == ']' && segment.size() >= open + 2
                                     ? trimmed(std::string_view(segment).substr(open + 1, segment.size() - open - 2))
                                     : std::string();
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      const std::string name = trimmed(std::string_view(segment).substr(0, open));
      if (name.empty() || segment.back() != ']' || digits.empty() || ec != std::errc{} ||
          end != digits.data() + digits.size())
        fail(origin, path, "'" + segment + "' is not key[index] with a non-negative whole index");
      if (parsed.indexed_segment) fail(origin, path, "only one [index] is allowed in a key path");
      parsed.indexed_segment = parsed.segments.size();
      parsed.index = index;
      segment = name;
    }
    parsed.segments.push_back(std::move(segment));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parsed;
}

/// The one spelling of a split key path: "a.b[2].c".
std::string joined_key_path(const KeyPath& key) {
  std::string out;
  for (std::size_t i = 0; i < key.segments.size(); ++i) {
    out = join(out, key.segments[i]);
    if (key.indexed_segment == i) out += '[' + std::to_string(key.index) + ']';
  }
  return out;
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

// ---- walking the core's field tables -------------------------------------------------------
//
// The keys, units, docs and sources are the core's (core/fields.hpp, the tables beside each
// params struct); io adds only the YAML: how each kind of field is read, written and reached
// by a key path.

namespace field_kinds = ::trackline::detail;  // is_a, member

template <class F>
using field_t = std::remove_cvref_t<F>;

/// The keys of `object`'s table (embedded structs' keys spliced in), in file order.
template <class S>
std::vector<std::string_view> keys_of(const S& object) {
  std::vector<std::string_view> keys;
  for_each_field(object, [&](const auto& field, const auto&) { keys.push_back(field.key); });
  return keys;
}

/// Calls `f(field, value_owner, fallback_owner)` for every keyed field of S's table, walking
/// `value` and `fallback` side by side (embedded structs spliced in, as for_each_field does).
template <class S, class F>
void for_each_field_of_both(const S& value, const S& fallback, F&& f) {
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& one) {
              if constexpr (field_kinds::is_a<field_t<decltype(one)>, EmbeddedFields>)
                for_each_field_of_both(one.get(value), one.get(fallback), f);
              else
                f(one, value, fallback);
            }(field),
            ...);
      },
      fields_of<S>());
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

/// The scenario spelling of a choice's value ("?" if it is not one of the field's values).
template <class S, class E>
std::string_view name_of(const ChoiceField<S, E>& field, E value) {
  return field.contains(value) ? field.name(value) : std::string_view("?");
}

/// The value of `field` named `name`, else "'name' is not one of ..." at `origin`.
template <class S, class E>
E choose(const ChoiceField<S, E>& field, const std::string& name, const Origin& origin, const std::string& path) {
  std::vector<std::string_view> valid;
  for (const E& value : field.values) {
    if (field.name(value) == name) return value;
    valid.push_back(field.name(value));
  }
  const auto hint = detail::closest_name(name, valid);
  fail(origin, path,
       "'" + name + "' is not one of " + comma_list(valid) + (hint ? " (did you mean '" + *hint + "'?)" : ""));
}

// ---- reader -----------------------------------------------------------------------------

/// Converts one YAML document (the file, or one override) onto a Scenario through the
/// strict YamlReader. Every key it accepts is recorded with its origin, for the messages of
/// later checks.
class Reader {
 public:
  /// `positions`: false for an override, whose nodes are reported as the override as a whole.
  Reader(ParseState& state, detail::SourceName source, bool positions)
      : state_(state), yaml_(std::move(source), positions) {}

  /// Reads `node` as a mapping of the keys of S's table onto `target`; keys absent keep
  /// their current value. Unknown and duplicate keys are errors.
  template <class S>
  void mapping(const YAML::Node& node, const std::string& path, S& target) {
    const std::vector<std::string_view> valid = keys_of(target);
    const auto key = state_.origins.find(path);
    const Origin where = key != state_.origins.end() ? key->second : at(node.Mark());
    yaml_.for_each_entry(node, where, path, valid, [&](const detail::YamlEntry& entry) {
      const std::string key_path = join(path, entry.key);
      state_.origins[key_path] = entry.origin;
      with_field(target, entry.key,
                 [&](const auto& field, auto& owner) { read(field, entry.value, key_path, owner); });
    });
  }

 private:
  [[nodiscard]] Origin at(const YAML::Mark& mark) const { return yaml_.at(mark); }

  /// Where to report a bad value: the value itself, or its key when the value is empty.
  [[nodiscard]] Origin at_value(const YAML::Node& value, const std::string& path) const {
    const auto key = state_.origins.find(path);
    return yaml_.at_value(value, key != state_.origins.end() ? key->second : at(value.Mark()));
  }

  /// Any scalar, as its text.
  [[nodiscard]] std::string text(const YAML::Node& value, const std::string& path) const {
    return yaml_.text(value, at_value(value, path), path);
  }

  template <class S>
  void read(const NumberField<S>& field, const YAML::Node& value, const std::string& path, S& owner) {
    const double parsed = yaml_.number(value, at_value(value, path), path);
    field.set(owner, parsed);
    if (field.angle) check_angle(state_, path, parsed);
  }

  template <class S, class E>
  void read(const ChoiceField<S, E>& field, const YAML::Node& value, const std::string& path, S& owner) {
    field.set(owner, choose(field, text(value, path), at_value(value, path), path));
  }

  template <class S>
  void read(const TextField<S>& field, const YAML::Node& value, const std::string& path, S& owner) {
    field.ref(owner) = text(value, path);
  }

  template <class S, class T>
  void read(const SectionField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
    mapping(value, path, field.ref(owner));
  }

  /// `[x, y]`: a sequence of two finite numbers.
  std::array<double, 2> point(const YAML::Node& value, const std::string& path) {
    if (!value.IsSequence() || value.size() != 2)
      fail(at_value(value, path), path, "expected a point [x, y], got " + describe(value));
    return {yaml_.finite_number(value[0], at(value[0].Mark()), path + "[0]", false),
            yaml_.finite_number(value[1], at(value[1].Mark()), path + "[1]", false)};
  }

  /// A point `[x, y]`, or a list of them `[[x, y], ...]` that replaces the whole list.
  template <class S, class T>
  void read(const CoordinatesField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
    if constexpr (CoordinatesField<S, T>::is_list) {
      if (!value.IsSequence()) fail(at_value(value, path), path, "expected a list of points [x, y], got " + describe(value));
      T points(value.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string item_path = path + '[' + std::to_string(i) + ']';
        state_.origins[item_path] = at(value[i].Mark());
        points[i] = point(value[i], item_path);
      }
      field.ref(owner) = std::move(points);
    } else {
      field.ref(owner) = point(value, path);
    }
  }

  /// A list in the file replaces the whole list.
  template <class S, class T>
  void read(const ListField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
    if (!value.IsSequence()) fail(at_value(value, path), path, "expected a list, got " + describe(value));
    forget_items(path);
    std::vector<T> items(value.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item_path = path + '[' + std::to_string(i) + ']';
      state_.origins[item_path] = at(value[i].Mark());
      mapping(value[i], item_path, items[i]);
    }
    field.ref(owner) = std::move(items);
  }

  /// A list replaces the whole list: forget what was known about its old items.
  void forget_items(const std::string& list_path) {
    const std::string prefix = list_path + '[';
    const auto erase_prefixed = [&](auto& map) {
      for (auto it = map.lower_bound(prefix); it != map.end() && it->first.starts_with(prefix);) it = map.erase(it);
    };
    erase_prefixed(state_.origins);
    erase_prefixed(state_.warnings);
  }

  ParseState& state_;
  YamlReader yaml_;
};

// ---- writer -----------------------------------------------------------------------------

constexpr std::string_view kDesignModelPath = "controller.model";

/// Double-quoted YAML string: every string reads back as itself, and none holds a raw
/// control character (check prints it on a terminal): C1 controls (U+0080..U+009F, among
/// them NEL, which YAML takes as a line break) as \xHH and U+2028, U+2029 (YAML line breaks
/// too) as \uHHHH.
std::string quote(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string quoted = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    const auto next = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
    if (byte == 0xC2 && next(1) >= 0x80 && next(1) <= 0x9F) {
      quoted += "\\x";
      quoted += hex[next(1) >> 4];
      quoted += hex[next(1) & 0xf];
      ++i;
    } else if (byte == 0xE2 && next(1) == 0x80 && (next(2) == 0xA8 || next(2) == 0xA9)) {
      quoted += next(2) == 0xA8 ? "\\u2028" : "\\u2029";
      i += 2;
    } else if ((byte == 0xE2 && next(1) == 0x80 &&
                (next(2) == 0x8E || next(2) == 0x8F || (next(2) >= 0xAA && next(2) <= 0xAE))) ||
               (byte == 0xE2 && next(1) == 0x81 && next(2) >= 0xA6 && next(2) <= 0xA9) ||
               (byte == 0xD8 && next(1) == 0x9C)) {
      // A bidirectional formatting character (U+200E-200F, U+202A-202E, U+2066-2069, U+061C):
      // a terminal showing `check` would reorder what follows it. YAML reads \uHHHH back.
      const unsigned code = byte == 0xD8 ? 0x061Cu : 0x2000u | (next(1) & 0x3Fu) << 6 | (next(2) & 0x3Fu);
      quoted += "\\u";
      for (int shift = 12; shift >= 0; shift -= 4) quoted += hex[(code >> shift) & 0xf];
      i += byte == 0xD8 ? 1 : 2;
    } else if (c == '"' || c == '\\') {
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

/// "[kind] doc (source)"; for a value that is not the default, the default is named, since
/// the source describes the default and not this value.
std::string value_comment(std::string_view kind, std::string_view doc, std::string_view source,
                          std::string_view value, std::string_view fallback) {
  std::string comment = "[" + std::string(kind) + "] " + std::string(doc);
  if (source.empty()) return comment;
  if (value == fallback) return comment + " (" + std::string(source) + ")";
  return comment + " (default " + std::string(fallback) + ": " + std::string(source) + ")";
}

/// Emits block YAML, the keys of the core's tables in their order, with optional trailing
/// comments ("[unit] doc (source)", from the same tables) aligned in one column.
class Writer {
 public:
  /// `inherited`: Scenario::controller_model_inherited (used when not model_from_vessel).
  Writer(bool comments, bool model_from_vessel, std::uint8_t inherited = 0)
      : comments_(comments), model_from_vessel_(model_from_vessel), inherited_(inherited) {}

  /// Writes every field of S's table for `value` at `path`; `fallback` is the same part of the
  /// default Scenario, for the comments. Top-level sections are separated by a blank line.
  template <class S>
  void mapping(const S& value, const S& fallback, int depth, const std::string& path) {
    bool first = true;
    for_each_field_of_both(value, fallback, [&](const auto& field, const auto& owner, const auto& fallback_owner) {
      if (depth == 0 && comments_ && !first) out_ += '\n';
      first = false;
      write(field, owner, fallback_owner, depth, join(path, field.key));
    });
  }

  [[nodiscard]] std::string str() && { return std::move(out_); }

 private:
  static constexpr std::size_t kCommentColumn = 36;
  static std::string indentation(int depth) { return std::string(static_cast<std::size_t>(2 * depth), ' '); }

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

  template <class S>
  void write(const NumberField<S>& field, const S& value, const S& fallback, int depth, const std::string&) {
    const std::string text = yaml_number(field.get(value));
    std::string doc(field.doc);
    if (field.range.kind == Range::Kind::positive_or_infinite) doc += "; .inf = no limit";  // YAML's spelling
    if (design_model_index_ >= 0 && (inherited_ >> design_model_index_++ & 1u) != 0) {
      // A design-model key taken from the vessel: written as a comment (or left out), so
      // that reading the output back takes it from the vessel again (--set vessel.T moves it).
      if (!comments_) return;
      const int commented = commented_from_;
      commented_from_ = depth;
      line(depth, field.key, text, "inherited from vessel." + std::string(field.key) + "; uncomment to fix it");
      commented_from_ = commented;
      return;
    }
    line(depth, field.key, text, value_comment(field.unit, doc, field.source, text, yaml_number(field.get(fallback))));
  }

  template <class S, class E>
  void write(const ChoiceField<S, E>& field, const S& value, const S& fallback, int depth, const std::string&) {
    std::string options;
    for (const E& v : field.values) options += (options.empty() ? "" : " | ") + std::string(field.name(v));
    const std::string_view text = name_of(field, field.get(value));
    line(depth, field.key, text,
         value_comment(options, field.doc, field.source, text, name_of(field, field.get(fallback))));
  }

  template <class S>
  void write(const TextField<S>& field, const S& value, const S&, int depth, const std::string&) {
    line(depth, field.key, quote(field.get(value)), field.doc);
  }

  template <class S, class T>
  void write(const SectionField<S, T>& field, const S& value, const S& fallback, int depth, const std::string& path) {
    if (path == kDesignModelPath && model_from_vessel_) {
      // Omitted, so taken from the vessel on reading: with comments shown commented out, so
      // that parsing the output again still takes it from the vessel.
      if (!comments_) return;
      commented_from_ = depth;
      line(depth, field.key, "", "omitted, so equal to the vessel; uncomment to fix the design model");
      mapping(field.get(value), field.get(fallback), depth + 1, path);
      commented_from_ = -1;
      return;
    }
    std::string comment(field.doc);
    if (!field.source.empty()) comment += " (" + std::string(field.source) + ")";
    line(depth, field.key, "", comment);
    if (path == kDesignModelPath) design_model_index_ = 0;
    mapping(field.get(value), field.get(fallback), depth + 1, path);
    if (path == kDesignModelPath) design_model_index_ = -1;
  }

  template <class S, class T>
  void write(const CoordinatesField<S, T>& field, const S& value, const S& fallback, int depth, const std::string&) {
    const auto point_text = [](const std::array<double, 2>& p) {
      return "[" + yaml_number(p[0]) + ", " + yaml_number(p[1]) + "]";
    };
    const auto text_of = [&](const T& v) {
      if constexpr (CoordinatesField<S, T>::is_list) {
        std::string text = "[";
        for (std::size_t i = 0; i < v.size(); ++i) text += (i > 0 ? ", " : "") + point_text(v[i]);
        return text + "]";
      } else {
        return point_text(v);
      }
    };
    const std::string text = text_of(field.get(value));
    line(depth, field.key, text, value_comment(field.unit, field.doc, field.source, text, text_of(field.get(fallback))));
  }

  template <class S, class T>
  void write(const ListField<S, T>& field, const S& value, const S& fallback, int depth, const std::string& path) {
    const std::vector<T>& items = field.get(value);
    const std::string text = items.empty() ? "[]" : "";
    const std::string default_text = field.get(fallback).empty() ? "[]" : "a list";
    line(depth, field.key, text,
         value_comment("list", field.doc, field.source, text.empty() ? "a list" : text, default_text));
    const T no_default{};  // an item has no default worth citing (its table has no sources)
    for (std::size_t i = 0; i < items.size(); ++i) {
      item_pending_ = true;
      mapping(items[i], no_default, depth + 2, path + '[' + std::to_string(i) + ']');
    }
  }

  bool comments_;
  bool model_from_vessel_;
  std::uint8_t inherited_;
  int design_model_index_ = -1;  ///< the next design-model number's index in its table; -1 outside it
  bool item_pending_ = false;
  int commented_from_ = -1;  ///< lines are comments from this depth on; -1 for none
  std::string out_;
};

// ---- key paths (ScenarioTemplate::key) ---------------------------------------------------

template <class S>
Access<S> locate_in(const S& current, const KeyPath& key, std::size_t i, const std::string& parent,
                    const Origin& origin);

/// `field`'s member of an S (const if the S is), for within().
template <class Field>
auto member_of(const Field& field) {
  return [field](auto& s) -> auto& { return field_kinds::member(field, s); };
}

template <class S>
Access<S> locate(const NumberField<S>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a number");
  return Access<S>{true,
                   [field](S& s, const ScenarioValue& v, SetContext& c) {
                     const auto* x = std::get_if<double>(&v);
                     if (!x)
                       fail(c.origin, c.path,
                            "expected a number, got the quoted string \"" + std::get<std::string>(v) +
                                "\" (write numbers without quotes)");
                     field.set(s, *x);
                     if (field.angle) check_angle(c.state, c.path, *x);
                   },
                   [field](const S& s) { return ScenarioValue(field.get(s)); }};
}

template <class S, class E>
Access<S> locate(const ChoiceField<S, E>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a string");
  return Access<S>{false,
                   [field](S& s, const ScenarioValue& v, SetContext& c) {
                     field.set(s, choose(field, value_text(v), c.origin, c.path));
                   },
                   [field](const S& s) { return ScenarioValue(std::string(name_of(field, field.get(s)))); }};
}

template <class S>
Access<S> locate(const TextField<S>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a string");
  return Access<S>{false, [field](S& s, const ScenarioValue& v, SetContext&) { field.ref(s) = value_text(v); },
                   [field](const S& s) { return ScenarioValue(field.get(s)); }};
}

template <class S, class T>
Access<S> locate(const SectionField<S, T>& field, const KeyPath& key, std::size_t i, const std::string& path,
                 const S& current, const Origin& origin) {
  if (key.indexed_segment == i) fail(origin, path, "is not a list, so it takes no [index]");
  if (i + 1 == key.segments.size())
    fail(origin, path,
         "is a section, not a value: vary one of its keys (e.g. " + path + "." + std::string(keys_of(T{}).front()) +
             ")");
  return within<S>(locate_in(field.get(current), key, i + 1, path, origin), member_of(field));
}

template <class S, class T>
Access<S> locate(const CoordinatesField<S, T>&, const KeyPath&, std::size_t, const std::string& path, const S&,
                 const Origin& origin) {
  // --set and a sweep's `set` replace the whole value (or one point, path.points[1]); only a
  // grid or draws, which vary one number, cannot reach a coordinate.
  fail(origin, path,
       "is a point or a list of points, which a sweep's grid and draws do not vary: give it whole in the sweep's "
       "set (or with --set)");
}

template <class S, class T>
Access<S> locate(const ListField<S, T>& field, const KeyPath& key, std::size_t i, const std::string& path,
                 const S& current, const Origin& origin) {
  const std::vector<T>& items = field.get(current);
  const std::string first_key = items.empty() ? "key" : std::string(keys_of(T{}).front());
  if (key.indexed_segment != i) {
    if (i + 1 < key.segments.size()) fail(origin, path, "expected a list, got a mapping");
    fail(origin, path, "is a list, not a value: vary a key of one item (e.g. " + path + "[0]." + first_key + ")");
  }
  const std::size_t index = key.index;
  const std::string item_path = path + '[' + std::to_string(index) + ']';
  if (index >= items.size())
    fail(origin, item_path, "index out of range: the list has " + std::to_string(items.size()) + " item(s)");
  if (i + 1 == key.segments.size())
    fail(origin, item_path, "is a section, not a value: vary one of its keys (e.g. " + item_path + "." + first_key + ")");
  // Lists keep their length from the text on (set() changes values only), so the index
  // stays valid in every copy.
  const auto item = [field, index](auto& s) -> auto& { return field_kinds::member(field, s)[index]; };
  return within<S>(locate_in(items[index], key, i + 1, item_path, origin), item);
}

/// The access to the value that segments i... of `key` name below `current`, an S; nullopt
/// if segment i is no key of S's table.
template <class S>
std::optional<Access<S>> try_locate(const S& current, const KeyPath& key, std::size_t i, const std::string& parent,
                                    const Origin& origin) {
  std::optional<Access<S>> found;
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& one) {
              if (found) return;
              if constexpr (field_kinds::is_a<field_t<decltype(one)>, EmbeddedFields>) {
                if (auto inner = try_locate(one.get(current), key, i, parent, origin))
                  found = within<S>(std::move(*inner), member_of(one));
              } else if (one.key == key.segments[i]) {
                found = locate(one, key, i, join(parent, one.key), current, origin);
              }
            }(field),
            ...);
      },
      fields_of<S>());
  return found;
}

/// The access to the value that segments i... of `key` name below `current`; an unknown key
/// is an error with "did you mean".
template <class S>
Access<S> locate_in(const S& current, const KeyPath& key, std::size_t i, const std::string& parent,
                    const Origin& origin) {
  if (std::optional<Access<S>> access = try_locate(current, key, i, parent, origin)) return std::move(*access);
  const std::string& name = key.segments[i];
  fail(origin, join(parent, name), detail::unknown_key_problem(name, keys_of(current)));
}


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

std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel, std::uint8_t inherited = 0);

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
  path = joined_key_path(key);  // messages name the key by its one spelling

  // The same checks and dialect as a file (yaml_reader.hpp), and one document only.
  const YAML::Node value = detail::load_value_document(std::string_view(text).substr(equals + 1), origin, path);

  YAML::Node document;
  if (key.indexed_segment) {
    const auto list_path = std::span(key.segments).first(*key.indexed_segment + 1);
    document = nest(list_path, patched_list(scenario, key, value, origin));
  } else {
    document = nest(key.segments, value);
  }
  Reader(state, origin.file, false).mapping(document, "", scenario);
}

/// controller.model keys not given are the Nomoto vessel's, after all overrides (so --set
/// vessel.K moves an omitted design model too). Another vessel type has no Nomoto parameters
/// to give: a design model given in part is refused, one not given at all is refused by
/// Scenario::validate with the advice to identify one.
void resolve_design_model(const ParseState& state, Scenario& scenario, std::vector<std::string>& notes) {
  std::vector<std::string> taken;
  std::string values;
  std::size_t keys = 0;
  // The vessel's own Nomoto parameters, for a model that is one (VesselWithDesignModel).
  const std::optional<NomotoParams> own_model = scenario.vessel.design_model();
  const bool nomoto_vessel = own_model.has_value();
  scenario.controller_model_inherited = 0;
  for_each_field(scenario.controller.tlc.model, [&](const auto& field, NomotoParams& model) {
    if constexpr (field_kinds::is_a<field_t<decltype(field)>, NumberField>) {
      const std::size_t index = keys++;
      const std::string path = join(std::string(kDesignModelPath), field.key);
      if (state.origins.contains(path)) return;
      taken.push_back(path);
      scenario.controller_model_inherited |= static_cast<std::uint8_t>(1u << index);
      if (!nomoto_vessel) return;
      field.set(model, field.get(*own_model));
      values += (values.empty() ? "" : ", ") + std::string(field.key) + '=' + format_number(field.get(*own_model));
    }
  });
  scenario.controller_model_from_vessel = taken.size() == keys;
  if (!nomoto_vessel && scenario.controller_model_from_vessel) {
    notes.push_back(std::string(kDesignModelPath) + " omitted: the " + std::string(to_string(scenario.vessel.type)) +
                    " vessel has no Nomoto parameters to take it from");
    return;
  }
  if (!nomoto_vessel && !taken.empty() && !scenario.controller_model_from_vessel)
    throw ParameterError(taken.front(), "is required when vessel.type is " + std::string(to_string(scenario.vessel.type)) +
                                            " and controller.model is given: the design model has no vessel to take "
                                            "it from (" + comma_list(taken) + " missing)");
  if (scenario.controller_model_from_vessel)
    notes.push_back(std::string(kDesignModelPath) + " omitted: the design model equals the vessel (" + values + ")");
  else if (!taken.empty())
    notes.push_back(comma_list(taken) + " omitted: taken from the vessel (" + values + ")");
}

/// A sine item that leaves out its amplitude or frequency is refused: without an amplitude
/// it adds nothing, without a frequency it is the constant A sin(phi), so the item is a
/// mistake either way (it was a warning, which a sweep's log buries). The item's position
/// is the file's or the override's that gave it last. A left-out phase is the usual phi = 0.
void require_complete_sines(const ParseState& state, const Scenario& scenario) {
  const std::string list_path = "disturbance.sine";
  for (std::size_t i = 0; i < scenario.disturbance.sines.size(); ++i) {
    const std::string item_path = list_path + '[' + std::to_string(i) + ']';
    const auto item = state.origins.find(item_path);
    if (item == state.origins.end()) continue;  // not from this parse
    const auto require = [&](std::string_view key, std::string_view consequence) {
      const std::string path = join(item_path, key);
      if (!state.origins.contains(path))
        fail(item->second, path, "is missing: without it " + std::string(consequence) + " (give it, or remove the item)");
    };
    require("amplitude", "the item adds nothing");
    require("frequency", "the item is the constant amplitude * sin(phase), not a sine wave");
  }
}

/// An initial heading beyond +-pi [rad] is wrapped into [-pi, pi] with a warning: the
/// controllers regulate the heading error without wrapping it, so psi = 6 rad steered a full
/// turn back to 6 - 2 pi's direction. +-pi themselves are kept: the same heading, and the
/// sign the user chose picks the turn.
void wrap_initial_heading(const ParseState& state, const std::string& file, Scenario& scenario,
                          std::map<std::string, std::string>& warnings) {
  double& psi = scenario.initial.psi;
  if (!(std::isfinite(psi) && std::abs(psi) > std::numbers::pi)) return;
  const double given = psi;
  psi = std::remainder(given, 2.0 * std::numbers::pi);  // in [-pi, pi]
  const std::string path = "initial.psi";
  const auto given_at = state.origins.find(path);
  const Origin o = given_at != state.origins.end() ? given_at->second : Origin{file, 0, 0};
  const std::string wrapped = format_number(given) + " rad is outside [-pi, pi]: wrapped to " + format_number(psi) +
                              " rad, the same heading (otherwise the vessel turns a full circle)";
  const auto degrees = warnings.find(path);
  if (degrees != warnings.end())
    degrees->second += "; " + wrapped;
  else
    warnings[path] = compose_message(o.file, o.line, o.column, path, wrapped);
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

/// How recently a key was given: 0 not at all (its default), 1 in the file, 2 by an override.
int given_rank(const ParseState& state, const std::string& path) {
  const auto it = state.origins.find(path);
  if (it == state.origins.end()) return 0;
  return it->second.file.str().starts_with("--set ") ? 2 : 1;
}

/// The key paths a step bound's mode names ("the path mode k U_n (controller.k and
/// controller.model.speed)"): every word that starts with a section's name and a dot.
std::vector<std::string> keys_named_in(std::string_view mode) {
  std::vector<std::string> keys;
  const auto key_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.'; };
  for (std::size_t i = 0; i < mode.size();) {
    if (!key_char(mode[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < mode.size() && key_char(mode[end])) ++end;
    std::string word(mode.substr(i, end - i));
    while (!word.empty() && word.back() == '.') word.pop_back();
    for (std::string_view section : {"vessel.", "controller.", "rudder.", "simulation."})
      if (word.starts_with(section) && word.size() > section.size()) keys.push_back(word);
    i = end;
  }
  return keys;
}

/// The key a step bound's refusal blames: simulation.step, unless a key of the limiting mode
/// was given more recently (an override of controller.zeta over a file's step, a file's
/// controller.k over the default step). Then that key is what made the step too large.
std::string step_bound_culprit(const ParseState& state, const Scenario& scenario, ScenarioUse use) {
  const std::string step_path = "simulation.step";
  const ControllerParams resolved = scenario.resolved_controller();
  const StepBound bound = use == ScenarioUse::closed_loop
                              ? SimulationParams::stability_bound(scenario.vessel, resolved)
                              : scenario.vessel.step_bound();
  std::string culprit = step_path;
  int rank = given_rank(state, step_path);
  for (const std::string& key : keys_named_in(bound.mode)) {
    // A design-model key left out is the vessel's: vessel.speed moved controller.model.speed.
    std::string given = key;
    if (key.starts_with("controller.model.") && !state.origins.contains(key))
      given = "vessel." + key.substr(std::string_view("controller.model.").size());
    if (const int r = given_rank(state, given); r > rank) {
      culprit = given;
      rank = r;
    }
  }
  return culprit;
}

/// Scenario::validate. It checks the parameters of every controller type, not only those
/// `controller.type` uses (ControllerParams::validate), so the file stays valid under
/// --set controller.type=...
void validate(const ParseState& state, const Scenario& scenario, const std::string& file, ScenarioUse use) {
  try {
    scenario.validate(use);
  } catch (const ParameterError& e) {
    // ParameterError says "where = value rule"; the key path is already in our prefix.
    std::string problem = e.what();
    if (const std::string prefix = e.where() + " = "; problem.starts_with(prefix)) problem.erase(0, prefix.size());
    if (e.where() == "simulation.step" && problem.find("RK4 stability bound") != std::string::npos) {
      if (const std::string culprit = step_bound_culprit(state, scenario, use); culprit != e.where())
        fail(origin_of(state, culprit, file), culprit,
             "gives an RK4 step bound below simulation.step = " + format_number(scenario.simulation.step) +
                 " s: the step " + problem + "; change this value or lower simulation.step");
    }
    fail(origin_of(state, e.where(), file), e.where(), problem);
  }
}

std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel, std::uint8_t inherited) {
  Writer writer(comments, model_from_vessel, inherited);
  writer.mapping(scenario, Scenario{}, 0, "");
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
      .mapping(detail::load_mapping_document(text, file_name, "scenario"), "", state_->scenario);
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
  Access<Scenario> access = locate_in(state_->scenario, parsed, 0, "", origin);
  Key key;
  key.path_ = joined_key_path(parsed);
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

LoadedScenario ScenarioTemplate::resolve(ScenarioUse use) const {
  LoadedScenario loaded;
  loaded.scenario = state_->scenario;
  resolve_design_model(state_->parse, loaded.scenario, loaded.notes);
  require_complete_sines(state_->parse, loaded.scenario);
  std::map<std::string, std::string> warnings = state_->parse.warnings;
  wrap_initial_heading(state_->parse, state_->file, loaded.scenario, warnings);
  validate(state_->parse, loaded.scenario, state_->file, use);
  for (auto& [path, warning] : warnings) {
    loaded.warnings.push_back(std::move(warning));
    loaded.warning_keys.push_back(path);
  }
  return loaded;
}

std::string canonical_key_path(const std::string& path) {
  return joined_key_path(split_key_path(path, Origin{"--set " + path, 0, 0}));
}

LoadedScenario parse_scenario(std::string_view text, const std::string& file_name,
                              const std::vector<std::string>& overrides, ScenarioUse use) {
  return ScenarioTemplate(text, file_name, overrides).resolve(use);
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                             ScenarioUse use) {
  return parse_scenario(detail::read_text_file(file, "scenario", scenario_max_bytes), file.string(), overrides, use);
}

std::string to_yaml(const Scenario& scenario, bool comments) {
  std::string header;
  if (comments)
    header = "# trackline scenario, every key resolved; format: docs/scenario-format.md\n"
             "# Comments: [unit] meaning (source of the default value).\n\n";
  return header + to_yaml_text(scenario, comments, scenario.controller_model_from_vessel,
                               scenario.controller_model_inherited);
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
