// Reading a scenario's YAML onto a Scenario: each kind of field of the core's tables read
// from its node through the strict YamlReader (yaml_reader.hpp), every key recorded with its
// origin for the later rules' messages, a number's unit noted on the way (core/quantity.hpp).
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenario_parts.hpp"

namespace trackline::io::scenario_parts {

Reader::Reader(ParseState& state, detail::SourceName source, bool positions, detail::ErrorCollector* errors)
    : state_(state), yaml_(std::move(source), positions, errors) {}

template <class S>
void Reader::mapping(const YAML::Node& node, const std::string& path, S& target) {
  const std::vector<std::string_view> valid = keys_of(target);
  const auto key = state_.origins.find(path);
  const Origin where = key != state_.origins.end() ? key->second : at(node.Mark());
  // A section's `type` decides what its other keys mean (a part's keys, a part's ranges):
  // reading on after a bad one would report their mistakes against the wrong part. So,
  // when gathering every error, the type is read first, and a bad one is the section's only
  // error. (Read again in order below: the same value, the duplicate check unchanged.)
  if (yaml_.collecting() && node.IsMap() && std::find(valid.begin(), valid.end(), "type") != valid.end()) {
    for (const auto& entry : node) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != "type") continue;
      const std::string key_path = join(path, "type");
      const bool read_type = yaml_.attempt([&] {
        state_.origins[key_path] = at(entry.first.Mark());
        with_field(target, "type", [&](const auto& field, auto& owner) { read(field, entry.second, key_path, owner); });
      });
      if (!read_type) return;
      break;
    }
  }
  yaml_.for_each_entry(node, where, path, valid, [&](const detail::YamlEntry& entry) {
    const std::string key_path = join(path, entry.key);
    state_.origins[key_path] = entry.origin;
    with_field(target, entry.key,
               [&](const auto& field, auto& owner) { read(field, entry.value, key_path, owner); });
  });
}

/// Segment i of `key` is a key of S's table: a section is walked into while the [index] is
/// further on; the segment with the [index] must be a list (of items or of points) or a
/// point. Each segment's origin is recorded as the nested mapping of a plain override would.
template <class S>
void Reader::indexed(const KeyPath& key, std::size_t i, const std::string& parent, const YAML::Node& value,
                     S& target) {
  const std::string& name = key.segments[i];
  const std::string path = join(parent, name);
  const Origin origin = at(value.Mark());
  const bool found = with_field(target, name, [&](const auto& field, auto& owner) {
    using Field = field_t<decltype(field)>;
    state_.origins[path] = origin;
    if (i < *key.indexed_segment) {
      if constexpr (field_kinds::is_a<Field, SectionField>)
        indexed(key, i + 1, path, value, field.ref(owner));
      else
        fail(origin, path, "is not a mapping, so it has no key '" + key.segments[i + 1] + "'");
    } else if constexpr (field_kinds::is_a<Field, ListField> || field_kinds::is_a<Field, CoordinatesField>) {
      item(field, key, path, value, owner);
    } else {
      fail(origin, path, "is not a list, so it takes no [index]");
    }
  });
  if (!found) fail(origin, path, detail::unknown_key_problem(name, keys_of(target)));
}

/// The item path "list[i]" of `key`'s index, or the error that the list has no item i.
std::string Reader::item_path_of(const KeyPath& key, const std::string& list_path, std::size_t size,
                                 const YAML::Node& value) {
  std::string item_path = list_path + '[' + std::to_string(key.index) + ']';
  if (key.index >= size)
    fail(at(value.Mark()), item_path, "index out of range: the list has " + std::to_string(size) + " item(s)");
  return item_path;
}

/// Item key.index of a list of mappings: with keys after the index, the value is read below
/// them as a mapping onto the item, which keeps its other keys (and their origins); with
/// none, the value replaces the item as an item of a list in the file does: the keys it does
/// not give are the defaults, and what was known of the old item is forgotten.
template <class S, class T>
void Reader::item(const ListField<S, T>& field, const KeyPath& key, const std::string& path, const YAML::Node& value,
                  S& owner) {
  std::vector<T>& items = field.ref(owner);
  const std::string item_path = item_path_of(key, path, items.size(), value);
  const std::span<const std::string> rest = std::span(key.segments).subspan(*key.indexed_segment + 1);
  if (rest.empty()) {
    forget_item(item_path);
    state_.origins[item_path] = at(value.Mark());
    items[key.index] = T{};
    mapping(value, item_path, items[key.index]);
  } else {
    mapping(nest(rest, value), item_path, items[key.index]);
  }
}

/// Point key.index of a list of points (the value is the point [x, y]), or coordinate
/// key.index of one point (the value is the number, as a file's [x, y] reads it).
template <class S, class T>
void Reader::item(const CoordinatesField<S, T>& field, const KeyPath& key, const std::string& path,
                  const YAML::Node& value, S& owner) {
  const std::span<const std::string> rest = std::span(key.segments).subspan(*key.indexed_segment + 1);
  // Keys after the index: a point has none, so the value read is the mapping they make.
  const YAML::Node given = nest(rest, value);
  T& points = field.ref(owner);
  const std::string item_path = item_path_of(key, path, points.size(), value);
  state_.origins[item_path] = at(value.Mark());
  if constexpr (CoordinatesField<S, T>::is_list)
    points[key.index] = point(given, item_path);
  else
    points[key.index] = yaml_.finite_number(given, at(given.Mark()), item_path, false);
}

Origin Reader::at(const YAML::Mark& mark) const { return yaml_.at(mark); }

/// Where to report a bad value: the value itself, or its key when the value is empty.
Origin Reader::at_value(const YAML::Node& value, const std::string& path) const {
  const auto key = state_.origins.find(path);
  return yaml_.at_value(value, key != state_.origins.end() ? key->second : at(value.Mark()));
}

/// Any scalar, as its text.
std::string Reader::text(const YAML::Node& value, const std::string& path) const {
  return yaml_.text(value, at_value(value, path), path);
}

template <class S>
void Reader::read(const NumberField<S>& field, const YAML::Node& value, const std::string& path, S& owner) {
  Quantity given = yaml_.quantity(value, at_value(value, path), path, field.unit);
  field.set(owner, given.value);
  note_unit(state_, path, std::move(given));
}

template <class S, class E>
void Reader::read(const ChoiceField<S, E>& field, const YAML::Node& value, const std::string& path, S& owner) {
  field.set(owner, choose(field, text(value, path), at_value(value, path), path));
}

template <class S>
void Reader::read(const TextField<S>& field, const YAML::Node& value, const std::string& path, S& owner) {
  field.ref(owner) = text(value, path);
}

template <class S, class T>
void Reader::read(const SectionField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
  mapping(value, path, field.ref(owner));
}

/// `[x, y]`: a sequence of two finite numbers.
std::array<double, 2> Reader::point(const YAML::Node& value, const std::string& path) {
  if (!value.IsSequence() || value.size() != 2)
    fail(at_value(value, path), path, "expected a point [x, y], got " + describe(value));
  return {yaml_.finite_number(value[0], at(value[0].Mark()), path + "[0]", false),
          yaml_.finite_number(value[1], at(value[1].Mark()), path + "[1]", false)};
}

/// A point `[x, y]`, or a list of them `[[x, y], ...]` that replaces the whole list.
template <class S, class T>
void Reader::read(const CoordinatesField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
  if constexpr (CoordinatesField<S, T>::is_list) {
    if (!value.IsSequence()) fail(at_value(value, path), path, "expected a list of points [x, y], got " + describe(value));
    T points(value.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string item_path = path + '[' + std::to_string(i) + ']';
      state_.origins[item_path] = at(value[i].Mark());
      (void)yaml_.attempt([&] { points[i] = point(value[i], item_path); });  // each point on its own
    }
    field.ref(owner) = std::move(points);
  } else {
    field.ref(owner) = point(value, path);
  }
}

/// A list in the file replaces the whole list.
template <class S, class T>
void Reader::read(const ListField<S, T>& field, const YAML::Node& value, const std::string& path, S& owner) {
  if (!value.IsSequence()) fail(at_value(value, path), path, "expected a list, got " + describe(value));
  forget_items(path);
  std::vector<T> items(value.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item_path = path + '[' + std::to_string(i) + ']';
    state_.origins[item_path] = at(value[i].Mark());
    (void)yaml_.attempt([&] { mapping(value[i], item_path, items[i]); });  // each item on its own
  }
  field.ref(owner) = std::move(items);
}

/// A list replaces the whole list: forget what was known about its old items.
void Reader::forget_items(const std::string& list_path) {
  const std::string prefix = list_path + '[';
  const auto erase_prefixed = [&](auto& map) {
    for (auto it = map.lower_bound(prefix); it != map.end() && it->first.starts_with(prefix);) it = map.erase(it);
  };
  erase_prefixed(state_.origins);
  erase_prefixed(state_.warnings);
  erase_prefixed(state_.units);
}

/// A replaced list item: forget what was known of the old one (its keys' origins, warnings
/// and units), not of its neighbours ("sine[1]" is not "sine[10]").
void Reader::forget_item(const std::string& item_path) {
  const auto erase_below = [&](auto& map) {
    for (auto it = map.lower_bound(item_path); it != map.end() && it->first.starts_with(item_path);) {
      const std::string_view tail = std::string_view(it->first).substr(item_path.size());
      if (tail.empty() || tail.front() == '.' || tail.front() == '[')
        it = map.erase(it);
      else
        ++it;
    }
  };
  erase_below(state_.origins);
  erase_below(state_.warnings);
  erase_below(state_.units);
}

YAML::Node nest(std::span<const std::string> segments, const YAML::Node& value) {
  if (segments.empty()) return value;
  YAML::Node mapping(YAML::NodeType::Map);
  mapping[segments.front()] = nest(segments.subspan(1), value);
  return mapping;
}

template void Reader::mapping<Scenario>(const YAML::Node& node, const std::string& path, Scenario& target);
template void Reader::indexed<Scenario>(const KeyPath& key, std::size_t i, const std::string& parent,
                                        const YAML::Node& value, Scenario& target);

}  // namespace trackline::io::scenario_parts
