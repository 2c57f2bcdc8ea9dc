// Reading a scenario's YAML onto a Scenario: each kind of field of the core's tables read
// from its node through the strict YamlReader (yaml_reader.hpp), every key recorded with its
// origin for the later rules' messages, the degrees warning noted on the way.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "scenario_parts.hpp"

namespace trackline::io::scenario_parts {

Reader::Reader(ParseState& state, detail::SourceName source, bool positions)
    : state_(state), yaml_(std::move(source), positions) {}

template <class S>
void Reader::mapping(const YAML::Node& node, const std::string& path, S& target) {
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
  const double parsed = yaml_.number(value, at_value(value, path), path);
  field.set(owner, parsed);
  if (field.angle) check_angle(state_, path, parsed);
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
      points[i] = point(value[i], item_path);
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
    mapping(value[i], item_path, items[i]);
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
}

template void Reader::mapping<Scenario>(const YAML::Node& node, const std::string& path, Scenario& target);

}  // namespace trackline::io::scenario_parts
