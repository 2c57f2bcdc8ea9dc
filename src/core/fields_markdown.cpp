// The string side of core/fields_markdown.hpp.
#include "trackline/core/fields_markdown.hpp"

#include <cmath>

#include "trackline/core/error.hpp"

namespace trackline::markdown {

std::string cell(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string row(std::span<const std::string> cells) {
  std::string line = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    line += ' ';
    line += i == 0 ? cells[i] : cell(cells[i]);
    line += " |";
  }
  return line;
}

std::string number_default(double value) {
  if (std::isinf(value) && value > 0.0) return "`.inf`";
  return format_number(value);
}

std::string meaning(std::string_view doc, std::string_view source) {
  std::string text(doc);
  if (!source.empty()) {
    text += " (";
    text += source;
    text += ')';
  }
  return text;
}

std::string one_of(std::span<const std::string_view> names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += code(names[i]);
  }
  return text;
}

std::string code(std::string_view key) { return "`" + std::string(key) + "`"; }

namespace {
std::string point_text(const std::array<double, 2>& point) {
  return "[" + format_number(point[0]) + ", " + format_number(point[1]) + "]";
}
}  // namespace

std::string coordinates(const std::array<double, 2>& point) { return code(point_text(point)); }

std::string coordinates(const std::vector<std::array<double, 2>>& points) {
  std::string text = "[";
  for (std::size_t i = 0; i < points.size(); ++i) text += (i > 0 ? ", " : "") + point_text(points[i]);
  return code(text + "]");
}

}  // namespace trackline::markdown
