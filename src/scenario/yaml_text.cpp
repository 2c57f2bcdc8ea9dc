// Checks on the raw text of a YAML input before yaml-cpp sees it (docs/scenario-format.md,
// "Errors and limits"): size, encoding, control characters and nesting depth. Each problem
// is one ScenarioError at the 1-based line and byte column yaml-cpp would use (a UTF-8 byte
// order mark is not counted), so a bad byte is reported like any other error.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/scenario/reader_error.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io::detail {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string hex_byte(unsigned char byte) {
  static constexpr std::array<char, 16> digits{'0', '1', '2', '3', '4', '5', '6', '7',
                                               '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  return std::string("0x") + digits[byte >> 4] + digits[byte & 0xf];
}

std::string code_point_name(char32_t code_point) {
  static constexpr std::array<char, 16> digits{'0', '1', '2', '3', '4', '5', '6', '7',
                                               '8', '9', 'A', 'B', 'C', 'D', 'E', 'F'};
  std::string name = "U+";
  for (int shift = 12; shift >= 0; shift -= 4) name += digits[(code_point >> shift) & 0xf];
  return name;
}

/// The length of the well-formed UTF-8 sequence at `text[at]` (RFC 3629: no overlong forms,
/// no surrogates, nothing above U+10FFFF) with its code point in `code_point`; 0 if there is
/// none.
std::size_t decode_utf8(std::string_view text, std::size_t at, char32_t& code_point) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) {
    code_point = lead;
    return 1;
  }
  std::size_t length = 0;
  char32_t minimum = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    minimum = 0x80;
    code_point = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    minimum = 0x800;
    code_point = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    minimum = 0x10000;
    code_point = lead & 0x07u;
  } else {
    return 0;  // a continuation byte, an overlong lead (0xC0, 0xC1) or beyond U+10FFFF
  }
  if (text.size() - at < length) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
    code_point = (code_point << 6) | (byte(at + i) & 0x3Fu);
  }
  if (code_point < minimum || code_point > 0x10FFFF || (code_point >= 0xD800 && code_point <= 0xDFFF)) return 0;
  return length;
}

/// YAML 1.2 (5.1) allows tab, line feed, carriage return and the printable characters; of
/// the others, control characters are what a binary file is made of.
bool printable(char32_t c) {
  if (c < 0x20) return c == '\t' || c == '\n' || c == '\r';
  if (c < 0x7F) return true;
  if (c <= 0x9F) return c == 0x85;  // DEL and the C1 controls, except NEL
  return c != 0xFFFE && c != 0xFFFF;
}

/// Where the nesting of collections first gets deeper than `limit`, or nullopt.
///
/// An estimate from the characters alone, without building nodes: block collections are
/// counted by indentation and by compact indicators ("- - x", "? - x", "- key: v"), flow
/// collections by their brackets; brackets inside quoted scalars, comments, block scalars
/// and plain scalars ("name: a[1]") are not counted. It is exact for the layouts scenario
/// files use and is off by a level or two only for exotic ones (a wrapped plain scalar, a
/// sequence at its parent key's indentation), which does not matter against a limit far
/// above the 4 levels a scenario needs. It only has to be cheap and never recurse: it stops
/// yaml-cpp from ever seeing input nested deep enough to exhaust its stack.
std::optional<std::size_t> find_excess_nesting(std::string_view text, int limit) {
  enum class Mode { block, flow, single_quoted, double_quoted };
  const std::size_t n = text.size();
  const auto is_break = [&](std::size_t i) { return text[i] == '\n' || text[i] == '\r'; };
  const auto is_blank = [&](std::size_t i) { return text[i] == ' ' || text[i] == '\t'; };
  const auto blank_or_end = [&](std::size_t i) { return i >= n || is_blank(i) || is_break(i); };
  const auto is_indicator = [&](std::size_t i) {
    return (text[i] == '-' || text[i] == '?' || text[i] == ':') && blank_or_end(i + 1);
  };
  const auto is_flow_indicator = [](char c) { return c == '[' || c == ']' || c == '{' || c == '}' || c == ','; };

  Mode mode = Mode::block;
  int flow_depth = 0;
  std::vector<std::size_t> block_columns;  // 0-based columns of the open block collections, increasing
  bool in_block_scalar = false;
  long block_scalar_parent = -1;  // a block scalar's lines are indented more than this column
  bool token_start = true;        // the next non-blank character starts a node
  const auto too_deep = [&] { return static_cast<long>(block_columns.size()) + flow_depth > limit; };

  std::size_t i = 0;
  while (i < n) {
    const std::size_t line_start = i;
    std::size_t k = i;
    while (k < n && text[k] == ' ') ++k;
    const std::size_t indent = k - line_start;
    const bool empty_line = k >= n || is_break(k);
    const auto skip_line = [&] {
      while (k < n && !is_break(k)) ++k;
    };

    bool scan = true;
    std::optional<std::size_t> opened_at;  // where this line opened a block level for its first node
    if (in_block_scalar) {
      if (empty_line || static_cast<long>(indent) > block_scalar_parent) {
        skip_line();
        scan = false;
      } else {
        in_block_scalar = false;
      }
    }
    if (scan && mode == Mode::block) {
      if (empty_line || text[k] == '#' || (indent == 0 && text[k] == '%')) {
        skip_line();  // blank, comment or directive
        scan = false;
      } else if (indent == 0 && (text.substr(k, 3) == "---" || text.substr(k, 3) == "...") && blank_or_end(k + 3)) {
        block_columns.clear();  // a document marker
        k += 3;
        token_start = true;
      } else {
        while (!block_columns.empty() && block_columns.back() > indent) block_columns.pop_back();
        if (block_columns.empty() || block_columns.back() < indent) {
          block_columns.push_back(indent);
          opened_at = k;
          if (too_deep()) return k;
        }
        while (is_indicator(k)) {  // each indicator after the first opens a collection inside it
          ++k;
          while (k < n && is_blank(k)) ++k;
          if (k >= n || is_break(k) || text[k] == '#' || !is_indicator(k)) break;
          block_columns.push_back(k - line_start);
          if (too_deep()) return k;
        }
        token_start = true;
      }
    }

    bool after_blank = true;  // '#' starts a comment at the start of a line or after a blank
    while (scan && k < n && !is_break(k)) {
      const char c = text[k];
      if (mode == Mode::single_quoted) {
        if (c == '\'') {
          if (k + 1 < n && text[k + 1] == '\'') {
            ++k;  // '' is a quote inside the scalar
          } else {
            mode = flow_depth > 0 ? Mode::flow : Mode::block;
            token_start = false;
          }
        }
        ++k;
        continue;
      }
      if (mode == Mode::double_quoted) {
        if (c == '\\' && k + 1 < n && !is_break(k + 1)) {
          ++k;  // an escaped character; an escaped line break is still a line break
        } else if (c == '"') {
          mode = flow_depth > 0 ? Mode::flow : Mode::block;
          token_start = false;
        }
        ++k;
        continue;
      }
      if (is_blank(k)) {
        after_blank = true;
        ++k;
        continue;
      }
      if (c == '#' && after_blank) {
        skip_line();
        break;
      }
      after_blank = false;
      if (mode == Mode::flow && (c == '[' || c == '{')) {
        ++flow_depth;  // in a flow collection a bracket always opens one (YAML 1.2, 7.3.3)
        if (too_deep()) return k;
        token_start = true;
      } else if (mode == Mode::flow && (c == ']' || c == '}')) {
        if (--flow_depth <= 0) {
          flow_depth = 0;
          mode = Mode::block;
        }
        token_start = false;
      } else if (mode == Mode::flow && c == ',') {
        token_start = true;
      } else if (c == ':' && (blank_or_end(k + 1) || (mode == Mode::flow && is_flow_indicator(text[k + 1])))) {
        token_start = true;  // a mapping value follows
      } else if (token_start) {
        token_start = false;
        if (c == '[' || c == '{') {
          // A flow collection that starts a more indented line is that line's node, not a
          // block collection holding it.
          if (opened_at == k) block_columns.pop_back();
          mode = Mode::flow;
          ++flow_depth;
          if (too_deep()) return k;
          token_start = true;
        } else if (c == '\'') {
          mode = Mode::single_quoted;
        } else if (c == '"') {
          mode = Mode::double_quoted;
        } else if (mode == Mode::block && (c == '|' || c == '>')) {
          in_block_scalar = true;
          block_scalar_parent = block_columns.empty() ? -1 : static_cast<long>(block_columns.back());
          skip_line();
          break;
        } else if (c == '&' || c == '!') {  // an anchor or a tag: the node comes after it
          while (k < n && !blank_or_end(k) && !(mode == Mode::flow && is_flow_indicator(text[k]))) ++k;
          token_start = true;
          continue;
        } else if (mode == Mode::block && is_indicator(k)) {
          token_start = true;
        }
      }
      ++k;
    }
    // the line break, "\r\n" or "\n" (a lone "\r" was refused before)
    if (k < n && text[k] == '\r' && k + 1 < n && text[k + 1] == '\n') ++k;
    if (k < n) ++k;
    i = k;
  }
  return std::nullopt;
}

/// The 1-based line and byte column of `offset` in `text`. Only a line feed ends a line, as
/// for yaml-cpp (a lone carriage return is refused before positions matter).
std::pair<int, int> position_of(std::string_view text, std::size_t offset) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, static_cast<int>(offset - line_start) + 1};
}

}  // namespace

std::optional<TextProblem> find_text_problem(std::string_view text, int max_nesting) {
  for (std::size_t i = 0; i < text.size();) {
    char32_t code_point = 0;
    const std::size_t length = decode_utf8(text, i, code_point);
    if (length == 0)
      return TextProblem{TextProblem::Kind::invalid_utf8, i,
                         "invalid UTF-8 (byte " + hex_byte(static_cast<unsigned char>(text[i])) + ")"};
    if (code_point == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))
      return TextProblem{TextProblem::Kind::control_character, i,
                         "a carriage return without a line feed (old Mac line ends); use LF or CR LF"};
    if (!printable(code_point))
      return TextProblem{TextProblem::Kind::control_character, i,
                         "not a text file (control character " +
                             (code_point < 0x80 ? hex_byte(static_cast<unsigned char>(code_point))
                                                : code_point_name(code_point)) +
                             ")"};
    i += length;
  }
  if (const auto at = find_excess_nesting(text, max_nesting))
    return TextProblem{TextProblem::Kind::too_deep, *at,
                       "nested deeper than the limit of " + std::to_string(max_nesting) + " levels"};
  return std::nullopt;
}

void check_yaml_text(std::string_view text, const std::string& file, std::string_view what) {
  const std::string kind(what);
  if (text.size() > scenario_max_bytes)
    throw ScenarioError(file, 0, 0, "",
                        "file is " + std::to_string(text.size()) + " bytes; " + kind + " files are limited to " +
                            std::to_string(scenario_max_bytes) + " bytes");
  // yaml-cpp would decode UTF-16 and UTF-32 by their byte order marks; trackline's files are
  // UTF-8 only, so that a byte offset is a column in every message.
  const auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  if (starts(std::string_view("\x00\x00\xFE\xFF", 4)) || starts(std::string_view("\xFF\xFE\x00\x00", 4)))
    throw ScenarioError(file, 1, 1, "", "UTF-32 text; " + kind + " files must be UTF-8");
  if (starts("\xFE\xFF") || starts("\xFF\xFE"))
    throw ScenarioError(file, 1, 1, "", "UTF-16 text; " + kind + " files must be UTF-8");
  // yaml-cpp skips a UTF-8 byte order mark and does not count it in columns.
  const std::string_view body = starts(kUtf8Bom) ? text.substr(kUtf8Bom.size()) : text;
  if (const auto problem = find_text_problem(body, scenario_max_nesting)) {
    const auto [line, column] = position_of(body, problem->offset);
    const bool encoding = problem->kind == TextProblem::Kind::invalid_utf8;
    throw ScenarioError(file, line, column, "", problem->problem + (encoding ? "; save the file as UTF-8" : ""));
  }
}

std::string printable_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    char32_t code_point = 0;
    const std::size_t length = decode_utf8(text, i, code_point);
    if (length == 1 && code_point == '\n') {
      out += "\\n";
    } else if (length == 1 && code_point == '\r') {
      out += "\\r";
    } else if (length == 1 && code_point == '\t') {
      out += "\\t";
    } else if (length == 0 || (code_point < 0x80 && !printable(code_point))) {
      out += "\\x" + hex_byte(static_cast<unsigned char>(text[i])).substr(2);
      i += 1;
      continue;
    } else if (!printable(code_point)) {
      out += "\\u" + code_point_name(code_point).substr(2);
    } else {
      out.append(text.substr(i, length));
    }
    i += length;
  }
  return out;
}

}  // namespace trackline::io::detail
