// The strict, bounded JSON reader (json_reader.hpp). Three passes over the text, each linear
// and without recursion: the nesting depth (before nlohmann's parser, whose DOM a deep text
// exhausts), nlohmann's parse (its syntax errors placed at line and column), and a scan of
// the now valid text for a key given twice in one object.
#include "trackline/scenario/json_reader.hpp"

#include <unordered_map>
#include <vector>

#include "trackline/scenario/reader_error.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io::detail {

namespace {

/// The index of the quote that closes the string opened at `open`, or text.size().
std::size_t string_end(std::string_view text, std::size_t open) {
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;
    } else if (text[i] == '"') {
      return i;
    }
  }
  return text.size();
}

[[noreturn]] void fail_at(std::string_view text, const std::string& file, std::size_t offset, std::string key_path,
                          std::string problem) {
  const auto [line, column] = line_and_column(text, offset);
  throw ScenarioError(file, line, column, std::move(key_path), std::move(problem));
}

/// Refuses nesting deeper than limits.max_nesting and more than limits.max_elements elements,
/// counting brackets and commas outside strings (on a text that may not be JSON at all: an
/// unclosed string just ends the count). Each '[' or '{' and each ',' starts at most one
/// element, so the count bounds the values nlohmann would build.
void check_nesting_and_count(std::string_view text, const std::string& file, const JsonLimits& limits) {
  int depth = 0;
  std::size_t elements = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      i = string_end(text, i);
    } else if (c == '{' || c == '[' || c == ',') {
      if (c != ',' && ++depth > limits.max_nesting)
        fail_at(text, file, i, "", "nested deeper than " + std::to_string(limits.max_nesting) + " levels");
      if (++elements > limits.max_elements)
        fail_at(text, file, i, "",
                "more than " + std::to_string(limits.max_elements) + " elements (array items and object members)");
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
}

/// One open object or array of the duplicate scan.
struct Level {
  bool object = false;
  bool expect_key = false;                              ///< object: the next string is a key
  std::string key;                                      ///< object: the current key
  std::size_t index = 0;                                ///< array: the current element
  std::unordered_map<std::string, std::size_t> keys;    ///< object: each key and its offset
};

std::string path_of(const std::vector<Level>& levels) {
  std::string path;
  for (const Level& level : levels) {
    if (level.object) {
      if (!level.key.empty() || !path.empty()) path += (path.empty() ? "" : ".") + level.key;
    } else {
      path += "[" + std::to_string(level.index) + "]";
    }
  }
  return path;
}

/// Refuses a key given twice in one object of the valid JSON `text`.
void check_duplicate_keys(std::string_view text, const std::string& file) {
  std::vector<Level> levels;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t end = string_end(text, i);
      if (!levels.empty() && levels.back().object && levels.back().expect_key) {
        Level& level = levels.back();
        const std::string_view raw = text.substr(i + 1, end - i - 1);
        // An escaped key is compared decoded ("\u0061" is "a"); the text is valid JSON here.
        std::string key = raw.find('\\') == std::string_view::npos
                              ? std::string(raw)
                              : Json::parse(text.substr(i, end - i + 1)).get<std::string>();
        level.expect_key = false;
        level.key = key;
        if (const auto [first, inserted] = level.keys.emplace(std::move(key), i); !inserted) {
          const auto [line, column] = line_and_column(text, first->second);
          fail_at(text, file, i, path_of(levels),
                  "duplicate key (first given at line " + std::to_string(line) + ", column " +
                      std::to_string(column) + ")");
        }
      }
      i = end;
    } else if (c == '{' || c == '[') {
      Level level;
      level.object = c == '{';
      level.expect_key = level.object;
      levels.push_back(std::move(level));
    } else if (c == '}' || c == ']') {
      if (!levels.empty()) levels.pop_back();
    } else if (c == ',' && !levels.empty()) {
      if (levels.back().object)
        levels.back().expect_key = true;
      else
        ++levels.back().index;
    }
  }
}

}  // namespace

std::pair<int, int> line_and_column(std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

Json parse_json_text(std::string_view text, const std::string& file, const JsonLimits& limits,
                     const JsonRowSink& rows) {
  if (text.size() > limits.max_bytes)
    throw ScenarioError(file, 0, 0, "",
                        "file is " + std::to_string(text.size()) + " bytes; the limit is " +
                            std::to_string(limits.max_bytes) + " bytes");
  // nlohmann's lexer takes a NUL byte for the end of the input and never reads past it
  // (finding F4: the duplicate scan then met bytes nobody had checked); JSON has none.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    fail_at(text, file, nul, "", "not a text file (control character 0x00)");
  check_nesting_and_count(text, file, limits);
  Json parsed;
  try {
    if (rows) {
      std::string top_key;
      bool in_rows = false;
      std::size_t index = 0;
      using Event = Json::parse_event_t;
      const Json::parser_callback_t callback = [&](int depth, Event event, Json& value) {
        if (depth == 1 && event == Event::key) top_key = value.get<std::string>();
        if (depth == 1 && event == Event::array_start) in_rows = top_key == "rows";
        if (depth == 1 && event == Event::array_end) in_rows = false;
        if (in_rows && depth == 2 &&
            (event == Event::object_end || event == Event::array_end || event == Event::value)) {
          rows(index++, value);
          return false;  // handed over: not kept in the DOM
        }
        return true;
      };
      parsed = Json::parse(text, callback);
    } else {
      parsed = Json::parse(text);
    }
  } catch (const Json::parse_error& e) {
    // nlohmann counts bytes from 1 and says where it stopped; people count lines and columns.
    std::string reason = e.what();
    if (const std::size_t colon = reason.rfind(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
    fail_at(text, file, e.byte > 0 ? e.byte - 1 : 0, "", "not valid JSON: " + printable_text(reason));
  } catch (const Json::out_of_range& e) {
    // A number beyond a double ("1e400"; finding F3 of docs/reliability.md, section 11: it was
    // exit 70). nlohmann names the token but not its place: the first occurrence is it or a
    // copy of it.
    const std::string reason = e.what();
    const std::size_t open = reason.find('\''), close = reason.rfind('\'');
    const std::string token = open < close ? reason.substr(open + 1, close - open - 1) : std::string();
    const std::size_t at = token.empty() ? std::string_view::npos : text.find(token);
    const std::string problem = "not valid JSON: the number " + printable_text(token) + " is out of range for a double";
    if (at == std::string_view::npos) throw ScenarioError(file, 0, 0, "", problem);
    fail_at(text, file, at, "", problem);
  }
  check_duplicate_keys(text, file);
  return parsed;
}

Json read_json_file(const std::filesystem::path& file, std::string_view what, const JsonLimits& limits,
                    const JsonRowSink& rows) {
  return read_json_file(file, what, limits, rows, FileKinds::any);
}

Json read_json_file(const std::filesystem::path& file, std::string_view what, const JsonLimits& limits,
                    const JsonRowSink& rows, FileKinds kinds) {
  return parse_json_text(read_text_file(file, what, limits.max_bytes, kinds), file.string(), limits, rows);
}

}  // namespace trackline::io::detail
