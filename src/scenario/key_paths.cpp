// Key paths ("disturbance.sine[0].amplitude"): their one spelling, and the access to the
// value a key path names, found through the core's field tables (ScenarioTemplate::key,
// --set, a sweep's grid and draws).
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"

namespace trackline::io {

namespace scenario_parts {

namespace {

/// `text` without the spaces and tabs around it.
std::string trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return std::string(text);
}

}  // namespace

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

std::string joined_key_path(const KeyPath& key) {
  std::string out;
  for (std::size_t i = 0; i < key.segments.size(); ++i) {
    out = join(out, key.segments[i]);
    if (key.indexed_segment == i) out += '[' + std::to_string(key.index) + ']';
  }
  return out;
}

namespace {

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

/// `field`'s member of an S (const if the S is), for within().
template <class Field>
auto member_of(const Field& field) {
  return [field](auto& s) -> auto& { return field_kinds::member(field, s); };
}

template <class S>
Access<S> locate(const NumberField<S>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a number");
  return Access<S>{true, field.unit,
                   [field](S& s, const ScenarioValue& v, SetContext& c) {
                     if (const auto* x = std::get_if<double>(&v)) {
                       field.set(s, *x);
                       note_unit(c.state, c.path, Quantity{*x, {}, *x});
                       return;
                     }
                     // A text is a number with a unit ("35 deg"), as a file may give it.
                     const std::string& text = std::get<std::string>(v);
                     QuantityRead read = parse_quantity(text, field.unit);
                     if (!read.quantity)
                       fail(c.origin, c.path,
                            !read.problem.empty() ? read.problem
                                                  : "expected a number, got the quoted string \"" + text +
                                                        "\" (write numbers without quotes)");
                     field.set(s, read.quantity->value);
                     note_unit(c.state, c.path, std::move(*read.quantity));
                   },
                   [field](const S& s) { return ScenarioValue(field.get(s)); }};
}

template <class S, class E>
Access<S> locate(const ChoiceField<S, E>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a string");
  return Access<S>{false,
                   {},
                   [field](S& s, const ScenarioValue& v, SetContext& c) {
                     field.set(s, choose(field, value_text(v), c.origin, c.path));
                   },
                   [field](const S& s) { return ScenarioValue(std::string(name_of(field, field.get(s)))); }};
}

template <class S>
Access<S> locate(const TextField<S>& field, const KeyPath& key, std::size_t i, const std::string& path, const S&,
                 const Origin& origin) {
  check_leaf(key, i, path, origin, "a string");
  return Access<S>{false,
                   {},
                   [field](S& s, const ScenarioValue& v, SetContext&) { field.ref(s) = value_text(v); },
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

}  // namespace

template <class S>
Access<S> locate_in(const S& current, const KeyPath& key, std::size_t i, const std::string& parent,
                    const Origin& origin) {
  if (std::optional<Access<S>> access = try_locate(current, key, i, parent, origin)) return std::move(*access);
  const std::string& name = key.segments[i];
  fail(origin, join(parent, name), detail::unknown_key_problem(name, keys_of(current)));
}

template Access<Scenario> locate_in<Scenario>(const Scenario& current, const KeyPath& key, std::size_t i,
                                              const std::string& parent, const Origin& origin);

}  // namespace scenario_parts

std::string canonical_key_path(const std::string& path) {
  return scenario_parts::joined_key_path(scenario_parts::split_key_path(path, scenario_parts::Origin{"--set " + path, 0, 0}));
}

}  // namespace trackline::io
