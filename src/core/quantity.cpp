// Numbers written with a unit (core/quantity.hpp): the scanner of "35 deg" and its writer.
#include "trackline/core/quantity.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include "trackline/core/error.hpp"

namespace trackline {

namespace {

bool blank(char c) noexcept { return c == ' ' || c == '\t'; }
bool digit(char c) noexcept { return c >= '0' && c <= '9'; }

/// `text` without the spaces and tabs around it.
std::string_view trimmed(std::string_view text) noexcept {
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

/// The length of the decimal number at the start of `text` (sign, digits with an optional
/// point, an optional exponent), 0 if there is none.
std::size_t number_length(std::string_view text) noexcept {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < text.size() && digit(text[i])) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && digit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    const std::size_t exponent_start = j;
    while (j < text.size() && digit(text[j])) ++j;
    if (j > exponent_start) i = j;  // "1e" followed by a unit "e..." is no exponent
  }
  return i;
}

/// True when `text` starts with a word of infinity or not-a-number (".inf", "-inf", "nan",
/// "Infinity"), as YAML and C spell them.
bool starts_with_special(std::string_view text) noexcept {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (!text.empty() && text.front() == '.') text.remove_prefix(1);
  if (text.size() < 3) return false;
  std::string head(text.substr(0, 3));
  for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return head == "inf" || head == "nan";
}

/// The units a field in `si` takes, for the messages: "deg, ° or rad"; empty for none.
std::string units_taken(std::string_view si) {
  std::vector<std::string_view> names;
  for (const UnitSpelling& u : unit_spellings)
    if (u.si == si && u.factor != 1.0) names.push_back(u.text);
  if (names.empty()) return {};
  names.push_back(si);  // the SI spelling last
  std::string listed;
  for (std::size_t i = 0; i < names.size(); ++i)
    listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return listed;
}

}  // namespace

QuantityRead parse_quantity(std::string_view text, std::string_view si) {
  text = trimmed(text);
  const std::size_t length = number_length(text);
  if (length == 0) {
    // "nan deg", ".inf rad": a word where the number goes, then a unit.
    if (starts_with_special(text)) {
      std::size_t word = 0;
      while (word < text.size() && !blank(text[word]) &&
             (std::isalnum(static_cast<unsigned char>(text[word])) != 0 || text[word] == '.' || text[word] == '+' ||
              text[word] == '-'))
        ++word;
      if (!trimmed(text.substr(word)).empty())
        return {std::nullopt, "'" + std::string(text) + "': a number with a unit must be finite"};
    }
    return {};
  }
  const std::string_view unit = trimmed(text.substr(length));
  if (unit.empty()) return {};  // a bare number: no quantity
  // A unit is a known spelling, or a word after a space ("35 m"); "0x10", "1e", "1.2.3" and
  // "1_000" are no number with a unit but malformed numbers, for the caller's own message.
  const bool known =
      std::any_of(unit_spellings.begin(), unit_spellings.end(), [&](const UnitSpelling& u) { return u.text == unit; });
  const bool word_after_space = blank(text[length]) && (std::isalpha(static_cast<unsigned char>(unit.front())) != 0 ||
                                                        unit.starts_with("\u00b0"));
  if (!known && !word_after_space) return {};
  std::string_view number_text = text.substr(0, length);
  if (number_text.front() == '+') number_text.remove_prefix(1);  // from_chars takes no '+'
  double number = 0.0;
  const auto [end, ec] = std::from_chars(number_text.data(), number_text.data() + number_text.size(), number);
  if (ec == std::errc::result_out_of_range)
    return {std::nullopt, "'" + std::string(text.substr(0, length)) + "' is out of range for a double"};
  if (ec != std::errc{} || end != number_text.data() + number_text.size() || !std::isfinite(number)) return {};
  for (const UnitSpelling& u : unit_spellings)
    if (u.text == unit && u.si == si) return {Quantity{number, std::string(unit), number * u.factor}, {}};
  const std::string taken = units_taken(si);
  std::string problem = "'" + std::string(text) + "': the unit " + std::string(unit) + " does not fit this key, ";
  if (si.empty() || si == "\u2013")
    problem += "which has no unit (write a bare number)";
  else if (taken.empty())
    problem += "whose unit is " + std::string(si) + " (write a bare number in " + std::string(si) + ")";
  else
    problem +=
        "whose unit is " + std::string(si) + " (write " + taken + ", or a bare number in " + std::string(si) + ")";
  return {std::nullopt, std::move(problem)};
}

std::string quantity_text(double number, std::string_view unit) {
  // "35°" as the symbol is written; a unit in letters after a space, "35 deg".
  const bool symbol = unit.starts_with("\u00b0");
  return format_number(number) + (symbol ? "" : " ") + std::string(unit);
}

}  // namespace trackline
