#pragma once
/// @file
/// The docs form of the field tables (core/fields.hpp): the rows of the key tables of
/// docs/scenario-format.md, rendered from the tables and a default-constructed root, so that
/// tests/unit/test_fields.cpp can require the document and the tables to agree byte for byte.
/// Cold code: it builds strings.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/core/fields.hpp"

namespace trackline {

namespace markdown {
/// `text` with '|' escaped as "\|", so that it stays inside its table cell.
[[nodiscard]] std::string cell(std::string_view text);
/// "| c1 | c2 | ... |", every cell escaped except the first (a key in backticks).
[[nodiscard]] std::string row(std::span<const std::string> cells);
/// A number's default as the docs write it: the shortest round-trip text, "`.inf`" for +inf.
[[nodiscard]] std::string number_default(double value);
/// "doc (source)", or "doc" without a source.
[[nodiscard]] std::string meaning(std::string_view doc, std::string_view source);
/// The names in backticks: "`a`, `b` or `c`".
[[nodiscard]] std::string one_of(std::span<const std::string_view> names);
/// "`key`".
[[nodiscard]] std::string code(std::string_view key);
/// A point as the docs write it, "`[0, 0]`".
[[nodiscard]] std::string coordinates(const std::array<double, 2>& point);
/// A list of points, "`[]`" or "`[[0, 0], [100, 0]]`".
[[nodiscard]] std::string coordinates(const std::vector<std::array<double, 2>>& points);
}  // namespace markdown

/// Appends the docs rows `| key | unit | default | rule | meaning (source) |` of every field
/// below `defaults` (keys prefixed by `prefix`), in file order: numbers and choices one row
/// each, a section its fields' rows (or one "mapping" row when it has a summary), a list one
/// "list" row followed by its item's fields as `prefix.key[i].item_key`.
template <class S>
void append_key_rows(std::vector<std::string>& rows, const S& defaults, const std::string& prefix) {
  const auto path_of = [&](std::string_view key) { return prefix.empty() ? std::string(key) : prefix + '.' + std::string(key); };
  for_each_field(defaults, [&](const auto& field, const auto& owner) {
    using Field = std::remove_cvref_t<decltype(field)>;
    const std::string path = path_of(field.key);
    if constexpr (detail::is_a<Field, NumberField>) {
      const std::string cells[] = {markdown::code(path), std::string(field.unit), markdown::number_default(field.get(owner)),
                                   field.docs_rule(),
                                   markdown::meaning(field.doc, field.source)};
      rows.push_back(markdown::row(cells));
    } else if constexpr (detail::is_a<Field, ChoiceField>) {
      std::vector<std::string_view> names;
      for (const auto& v : field.values) names.push_back(field.name(v));
      const std::string cells[] = {markdown::code(path), "string", markdown::code(field.name(field.get(owner))),
                                   markdown::one_of(names), markdown::meaning(field.doc, field.source)};
      rows.push_back(markdown::row(cells));
    } else if constexpr (detail::is_a<Field, SectionField>) {
      if (field.summary_rule.empty()) {
        append_key_rows(rows, field.get(owner), path);
      } else {
        const std::string cells[] = {markdown::code(path), "mapping", std::string(field.summary_default),
                                     std::string(field.summary_rule), markdown::meaning(field.doc, field.source)};
        rows.push_back(markdown::row(cells));
      }
    } else if constexpr (detail::is_a<Field, ListField>) {
      const std::string cells[] = {markdown::code(path), "list", field.get(owner).empty() ? "`[]`" : "a list",
                                   "list of mappings", markdown::meaning(field.doc, field.source)};
      rows.push_back(markdown::row(cells));
      append_key_rows(rows, typename Field::Item{}, path + "[i]");
    } else if constexpr (detail::is_a<Field, CoordinatesField>) {
      const std::string cells[] = {markdown::code(path), std::string(field.unit), markdown::coordinates(field.get(owner)),
                                   Field::is_list ? "list of `[x, y]`, each finite" : "`[x, y]`, each finite",
                                   markdown::meaning(field.doc, field.source)};
      rows.push_back(markdown::row(cells));
    } else {  // text
      const std::string cells[] = {markdown::code(path), "string", markdown::code(field.get(owner)), "",
                                   markdown::meaning(field.doc, field.source)};
      rows.push_back(markdown::row(cells));
    }
  });
}

/// The rows of the key tables of every section of `root` (a scenario: one table per section).
template <class S>
[[nodiscard]] std::vector<std::string> key_rows(const S& root) {
  std::vector<std::string> rows;
  for_each_field(root, [&](const auto& field, const auto& owner) {
    if constexpr (detail::is_a<std::remove_cvref_t<decltype(field)>, SectionField>)
      append_key_rows(rows, field.get(owner), std::string(field.key));
  });
  return rows;
}

/// The rows `| key | type | meaning |` of the top-level table of `root`: a text field with its
/// default ("free text, used in reports; default `scenario`"), sections as mappings.
template <class S>
[[nodiscard]] std::vector<std::string> top_level_rows(const S& root) {
  std::vector<std::string> rows;
  for_each_field(root, [&](const auto& field, const auto& owner) {
    using Field = std::remove_cvref_t<decltype(field)>;
    std::string kind = "number";
    std::string meaning(field.doc);
    if constexpr (detail::is_a<Field, SectionField>) kind = "mapping";
    if constexpr (detail::is_a<Field, ListField>) kind = "list";
    if constexpr (detail::is_a<Field, ChoiceField>) kind = "string";
    if constexpr (detail::is_a<Field, CoordinatesField>) kind = "list";
    if constexpr (std::is_same_v<Field, TextField<S>>) {
      kind = "string";
      meaning += "; default " + markdown::code(field.get(owner));
    }
    const std::string cells[] = {markdown::code(field.key), kind, meaning};
    rows.push_back(markdown::row(cells));
  });
  return rows;
}

}  // namespace trackline
