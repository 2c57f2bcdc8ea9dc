#pragma once
/// @file
/// The scenario spellings of an enumeration, written once as a table: an enumeration E with
/// spellings declares, beside it,
///   [[nodiscard]] constexpr auto spellings(std::type_identity<E>) noexcept {
///     return std::array{Spelling{E::a, "a"}, Spelling{E::b, "b"}};
///   }
/// in the docs' order, and to_string, parse_spelling and all_values follow. A value missing
/// from the table prints as "unknown" and no name parses to it, rather than being taken for
/// another value (as a two-way ternary would). Standard library only.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

namespace trackline {

/// One value of an enumeration E and its scenario spelling.
template <class E>
struct Spelling {
  E value;
  std::string_view name;
};

/// An enumeration whose spellings table is found by argument-dependent lookup.
template <class E>
concept Spelled = std::is_enum_v<E> && requires { spellings(std::type_identity<E>{}); };

/// Every value of E, in the table's (the docs') order: the choices of a field table.
template <Spelled E>
inline constexpr auto all_values = [] {
  constexpr auto table = spellings(std::type_identity<E>{});
  std::array<E, table.size()> values{};
  for (std::size_t i = 0; i < table.size(); ++i) values[i] = table[i].value;
  return values;
}();

/// The scenario spelling of `value`; "unknown" for a value the table does not list.
template <Spelled E>
[[nodiscard]] constexpr std::string_view to_string(E value) noexcept {
  for (const Spelling<E>& spelling : spellings(std::type_identity<E>{}))
    if (spelling.value == value) return spelling.name;
  return "unknown";
}

/// The value spelled `name`; nullopt if the table has no such spelling.
template <Spelled E>
[[nodiscard]] constexpr std::optional<E> parse_spelling(std::string_view name) noexcept {
  for (const Spelling<E>& spelling : spellings(std::type_identity<E>{}))
    if (spelling.name == name) return spelling.value;
  return std::nullopt;
}

}  // namespace trackline
