// Nothing a user typed reaches an interpreter or a terminal raw (docs/reliability.md, section
// 13): property tests that feed arbitrary bytes through every string trackline writes into a
// generated gnuplot script, onto stdout or stderr, into a markdown table and into a CSV cell,
// and check that the result means exactly the text and nothing else.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/output/csv.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/scenario/scenario_file.hpp"

namespace trackline::io {
namespace test_injection {

namespace fs = std::filesystem;

/// Random byte strings, deterministic (fixed seed), up to 40 bytes. Half the bytes are drawn
/// from the ones that matter to an interpreter or a terminal (quotes, backslash, newline, CR,
/// ESC, NUL, '#', '`', '@', '$', ';', '|', '=', '+', '-', C1 and stray UTF-8 bytes), the
/// rest from all 256.
std::vector<std::string> random_texts(std::size_t count, std::uint64_t seed, bool allow_nul = true) {
  // No NUL inside: the view's length is the literal's (a hand-counted length read past it).
  static constexpr std::string_view special("'\"\\\n\r\x1b#`@$;|=+-\t\x7f\xc2\x85\x9b\xe2\x80\xff{}^_");
  std::mt19937_64 random(seed);
  std::vector<std::string> texts{"", "plain", "it's", "a\nsystem('touch pwned')", "\x1b[2J", "=cmd|' /C calc'!A0"};
  if (allow_nul) texts.push_back(std::string("nul\0byte", 8));
  while (texts.size() < count) {
    std::string text(random() % 41, ' ');
    for (char& c : text) {
      c = random() % 2 == 0 ? special[random() % special.size()] : static_cast<char>(random() % 256);
      if (!allow_nul && c == '\0') c = 'x';
    }
    texts.push_back(std::move(text));
  }
  return texts;
}

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

// ---- gnuplot strings -------------------------------------------------------------------------

/// The value of the gnuplot string expression `expression` as gnuplot_string writes one:
/// single-quoted runs ('' a quote) and double-quoted octal escapes, joined by " . ". Fails the
/// test on anything else.
std::string decoded(std::string_view expression) {
  std::string value;
  std::size_t i = 0;
  while (true) {
    if (i >= expression.size()) {
      ADD_FAILURE() << "truncated expression";
      return value;
    }
    if (expression[i] == '\'') {
      for (++i;; ++i) {
        if (i >= expression.size()) {
          ADD_FAILURE() << "unterminated single-quoted string";
          return value;
        }
        if (expression[i] == '\'') {
          if (i + 1 < expression.size() && expression[i + 1] == '\'') {
            value += '\'';
            ++i;
            continue;
          }
          ++i;
          break;
        }
        value += expression[i];
      }
    } else if (expression.substr(i, 2) == "\"\\" && i + 6 <= expression.size() && expression[i + 5] == '"') {
      value +=
          static_cast<char>((expression[i + 2] - '0') * 64 + (expression[i + 3] - '0') * 8 + (expression[i + 4] - '0'));
      i += 6;
    } else {
      ADD_FAILURE() << "unexpected '" << expression[i] << "' at " << i << " in " << expression;
      return value;
    }
    if (i == expression.size()) return value;
    if (expression.substr(i, 3) != " . ") {
      ADD_FAILURE() << "expected ' . ' at " << i << " in " << expression;
      return value;
    }
    i += 3;
  }
}

/// `text` with each NUL as the two characters \0, as gnuplot_string documents.
std::string without_nul(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '\0' ? std::string("\\0") : std::string(1, c);
  return out;
}

TEST(GnuplotString, HoldsNoControlByteAndDecodesToTheText) {
  for (const std::string& text : random_texts(3000, 1)) {
    const std::string expression = gnuplot_string(text);
    for (const char c : expression) ASSERT_FALSE(is_control(static_cast<unsigned char>(c))) << expression;
    // No quote within a single-quoted run (gnuplot 5.4 misreads a leading doubled one), and
    // nothing gnuplot expands in a double-quoted part: those are octal escapes only.
    if (expression != "''") EXPECT_EQ(expression.find("''"), std::string::npos) << expression;
    EXPECT_EQ(decoded(expression), without_nul(text)) << expression;
  }
  EXPECT_EQ(gnuplot_string("a\nb's"), "'a' . \"\\012\" . 'b' . \"\\047\" . 's'");
  EXPECT_EQ(gnuplot_string("'"), "\"\\047\"");  // gnuplot 5.4 cannot read '''', a lone quote
  EXPECT_EQ(gnuplot_string("ship"), "'ship'");
  EXPECT_EQ(gnuplot_string(""), "''");
}

TEST(GnuplotString, GnuplotItselfReadsBackEveryByte) {
  const std::optional<fs::path> gnuplot = find_program("gnuplot");
  if (!gnuplot) GTEST_SKIP() << "gnuplot is not on PATH";
  const fs::path dir = fs::temp_directory_path() / ("trackline-gnuplot-string-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::string> texts = random_texts(300, 2, false);
  std::string script = "set print " + gnuplot_string((dir / "printed").string()) + "\n";
  std::string expected;
  for (const std::string& text : texts) {
    script += "print " + gnuplot_string(text) + "\n";
    expected += text + "\n";
  }
  // A command that a broken quoting would run: it must never create this file.
  const fs::path witness = dir / "pwned";
  script += "print " + gnuplot_string("'\nsystem('touch " + witness.string() + "')\n#") + "\n";
  expected += "'\nsystem('touch " + witness.string() + "')\n#\n";
  std::ofstream(dir / "strings.gp", std::ios::binary) << script;
  const std::string command = gnuplot->string() + " " + shell_word((dir / "strings.gp").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  std::ifstream in(dir / "printed", std::ios::binary);
  const std::string printed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(printed, expected);
  EXPECT_FALSE(fs::exists(witness));
  fs::remove_all(dir);
}

TEST(ShellWord, IsOneWordForAnyText) {
  for (const std::string& text : random_texts(500, 3, false)) {
    const std::string word = shell_word(text);
    // A single-quoted shell word ends only where '\'' splices in a quote.
    std::string value;
    ASSERT_EQ(word.front(), '\'');
    ASSERT_EQ(word.back(), '\'');
    const std::string_view inner = std::string_view(word).substr(1, word.size() - 2);
    for (std::size_t i = 0; i < inner.size(); ++i) {
      if (inner[i] == '\'') {
        ASSERT_EQ(inner.substr(i, 4), "'\\''") << word;
        value += '\'';
        i += 3;
      } else {
        value += inner[i];
      }
    }
    EXPECT_EQ(value, text);
  }
}

/// What gnuplot runs of `script`: the script with comments dropped and each string expression
/// (string literals joined by " . ") replaced by S. Fails the test on a string that a raw
/// newline ends or that never ends.
std::string commands_of(const std::string& script) {
  std::string out;
  std::size_t i = 0;
  while (i < script.size()) {
    const char c = script[i];
    if (c == '#') {  // to the end of the line; a backslash before the newline continues it
      while (i < script.size() && script[i] != '\n') i += script[i] == '\\' && i + 1 < script.size() ? 2 : 1;
      continue;
    }
    if (c == '\'' || c == '"') {
      for (++i;; ++i) {
        if (i >= script.size() || script[i] == '\n') {
          ADD_FAILURE() << "a string that a newline or the end of the script ends, at " << i;
          return out;
        }
        if (c == '"' && script[i] == '\\') {
          ++i;
        } else if (script[i] == c) {
          if (c == '\'' && i + 1 < script.size() && script[i + 1] == '\'') {
            ++i;
            continue;
          }
          ++i;
          break;
        }
      }
      out += "S";
      continue;
    }
    out += c;
    ++i;
  }
  for (std::size_t at; (at = out.find("S . S")) != std::string::npos;) out.replace(at, 5, "S");
  return out;
}

/// Every script generator, with `text` as its title, its curves' names, its labels and in the
/// paths of its data and output.
std::vector<std::string> scripts_with(const std::string& text) {
  const fs::path dir = fs::path("out") / text;
  const fs::path data = dir / (text + ".csv");
  std::vector<std::string> scripts;
  scripts.push_back(
      gnuplot_script(PaperFigure{"figure4", text, {{text, data}, {"b", data}}, 100.0, 50.0, 50.0, 1}, dir));
  PathParams path;
  path.type = trackline::path_type_of<trackline::WaypointRoute>;
  path.of<trackline::WaypointRoute>().points = {{0, 0}, {600, 0}, {600, 150}};
  path.of<trackline::WaypointRoute>().switch_radius = 20.0;
  scripts.push_back(gnuplot_route_script(RouteFigure{"route", text, {{text, data}}, path, {}, 1}, dir));
  scripts.push_back(gnuplot_signals_script(SignalsFigure{"signals", text, {{text, data}}, 100.0, 1}, dir));
  TurningCircleFigure circle;
  circle.name = "track";
  circle.title = text;
  circle.data = data;
  circle.extent.add(0.0, 0.0);
  circle.extent.add(500.0, 500.0);
  scripts.push_back(gnuplot_turning_circle_script(circle, dir));
  TurningCircleSignalsFigure circle_signals;
  circle_signals.name = "signals";
  circle_signals.title = text;
  circle_signals.data = data;
  circle_signals.duration = 100.0;
  scripts.push_back(gnuplot_turning_circle_signals_script(circle_signals, dir));
  ZigzagFigure zigzag;
  zigzag.name = "zigzag";
  zigzag.title = text;
  zigzag.data = data;
  zigzag.heading_change = 0.17;
  zigzag.duration = 100.0;
  scripts.push_back(gnuplot_zigzag_script(zigzag, dir));
  DistributionFigure distribution;
  distribution.name = "itae";
  distribution.title = text;
  distribution.y_label = text;
  distribution.data = data;
  distribution.group_column = text;
  distribution.value_column = text;
  distribution.filter_column = text;
  distribution.accepted = {text, "converged"};
  distribution.boxes = {DistributionBox{text, text, {1, 2, 3, 4, 5}}, DistributionBox{"b", "b", {1, 2, 3, 4, 5}}};
  scripts.push_back(gnuplot_distribution_script(distribution, dir));
  return scripts;
}

/// `commands` with the numbers of the layout's lines (the canvas size, margins and the places
/// of the key and the title) as N: a plan view's canvas fits its title's and legend's length
/// (plan_layout, docs/cli.md "Figures"), which the text sets, not the commands.
std::string layout_masked(const std::string& commands) {
  std::istringstream lines(commands);
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("at screen") != std::string::npos || line.find("set terminal") != std::string::npos) {
      std::string masked;
      for (std::size_t i = 0; i < line.size(); ++i) {
        const bool digit =
            std::isdigit(static_cast<unsigned char>(line[i])) != 0 ||
            (line[i] == '.' && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1])));
        if (!digit) {
          masked += line[i];
        } else if (masked.empty() || masked.back() != 'N') {
          masked += 'N';
        }
      }
      line = masked;
    }
    out += line + "\n";
  }
  return out;
}

TEST(GnuplotScripts, RunTheSameCommandsWhateverTheTextAndPaths) {
  const std::vector<std::string> plain = scripts_with("plain");
  std::vector<std::string> expected;
  for (const std::string& script : plain) expected.push_back(layout_masked(commands_of(script)));
  for (const std::string& text : random_texts(400, 4)) {
    const std::vector<std::string> scripts = scripts_with(text);
    ASSERT_EQ(scripts.size(), expected.size());
    for (std::size_t s = 0; s < scripts.size(); ++s) {
      // No byte that could end a line or a string early, other than the script's own newlines.
      for (const char c : scripts[s])
        ASSERT_TRUE(c == '\n' || !is_control(static_cast<unsigned char>(c))) << "script " << s;
      EXPECT_EQ(layout_masked(commands_of(scripts[s])), expected[s])
          << "script " << s << " with " << testing::PrintToString(text);
    }
  }
}

// ---- terminal text ---------------------------------------------------------------------------

/// True if `text` is valid UTF-8 without a C1 control (U+0080..U+009F).
bool valid_utf8_without_c1(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = b(i);
    std::size_t length = lead < 0x80                    ? 1
                         : lead >= 0xC2 && lead <= 0xDF ? 2
                         : lead >= 0xE0 && lead <= 0xEF ? 3
                         : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                        : 0;
    if (length == 0 || i + length > text.size()) return false;
    std::uint32_t code = length == 1 ? lead : lead & (0x7F >> length);
    for (std::size_t k = 1; k < length; ++k) {
      if ((b(i + k) & 0xC0) != 0x80) return false;
      code = code << 6 | (b(i + k) & 0x3F);
    }
    static constexpr std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    if (code >= 0x80 && code <= 0x9F) return false;
    i += length;
  }
  return true;
}

TEST(TerminalText, LeavesNoControlByteAndKeepsPrintableText) {
  for (const std::string& text : random_texts(3000, 5)) {
    const std::string shown = terminal_text(text);
    for (const char c : shown) ASSERT_FALSE(is_control(static_cast<unsigned char>(c))) << shown;
    EXPECT_TRUE(valid_utf8_without_c1(shown)) << testing::PrintToString(shown);
    const std::string lines = terminal_text(text, true);
    for (const char c : lines) ASSERT_TRUE(c == '\n' || !is_control(static_cast<unsigned char>(c)));
    // Every line after the first is indented: a newline in user text cannot forge a message.
    for (std::size_t at = lines.find('\n'); at != std::string::npos; at = lines.find('\n', at + 1))
      ASSERT_EQ(lines.compare(at + 1, 2, "  "), 0) << testing::PrintToString(lines);
  }
  EXPECT_EQ(terminal_text("a\x1b[2Jb\r\n\t\x7f"), "a\\x1b[2Jb\\r\\n\\t\\x7f");
  EXPECT_EQ(terminal_text("\xc2\x9b"
                          "31m"),
            "\\u009b31m");                             // C1 CSI
  EXPECT_EQ(terminal_text("\xff\xc3"), "\\xff\\xc3");  // invalid UTF-8, byte by byte
  EXPECT_EQ(terminal_text("Kiel Förde ≥ 1 km, ship's \"name\""), "Kiel Förde ≥ 1 km, ship's \"name\"");
  EXPECT_EQ(terminal_text("one\ntwo", true), "one\n  two");
}

TEST(TerminalText, TheRunSummaryShowsAScenarioNameOnOneLine) {
  Scenario scenario;
  scenario.name = "plain";
  const std::string plain = summary_text(scenario, RunResult{});
  for (const std::string& name : random_texts(300, 6)) {
    scenario.name = name;
    const std::string text = summary_text(scenario, RunResult{});
    for (const char c : text) ASSERT_TRUE(c == '\n' || !is_control(static_cast<unsigned char>(c)));
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), std::count(plain.begin(), plain.end(), '\n'));
    EXPECT_NE(text.find(terminal_text(name)), std::string::npos);
  }
}

TEST(TerminalText, TheScenarioCheckPrintsReadsBackAsTheSameName) {
  // `trackline check` prints io::to_yaml: double-quoted, every control escaped (also the C1
  // NEL and U+2028/9, which YAML would read as line breaks), and read back the same.
  std::vector<std::string> names{
      "a\xc2\x85"
      "b",
      "l\xe2\x80\xa8s\xe2\x80\xa9", "\x1b[2J\n\r\t", "Förde \"q\" \\"};
  std::mt19937_64 random(9);
  while (names.size() < 200) {
    std::string name(random() % 30, ' ');
    for (char& c : name) c = static_cast<char>(1 + random() % 127);  // every ASCII byte but NUL
    names.push_back(std::move(name));
  }
  Scenario scenario = parse_scenario("name: x\n", "s.yaml").scenario;
  for (const std::string& name : names) {
    scenario.name = name;
    const std::string yaml = to_yaml(scenario, true);
    for (const char c : yaml) ASSERT_TRUE(c == '\n' || !is_control(static_cast<unsigned char>(c)));
    EXPECT_TRUE(valid_utf8_without_c1(yaml)) << testing::PrintToString(name);
    EXPECT_EQ(parse_scenario(yaml, "printed.yaml").scenario.name, name) << yaml;
  }
}

TEST(TerminalText, BidiControlsAreEscapedAsControlsAre) {
  // Issue 21 item 6: a right-to-left override in a scenario name reordered what the terminal
  // showed after it. Each bidirectional formatting character is a \uHHHH escape, on the
  // terminal and in `check`'s YAML (which reads it back as the same name).
  const std::vector<std::pair<std::string, std::string>> bidi{
      {"\u061C", "\\u061c"}, {"\u200E", "\\u200e"}, {"\u200F", "\\u200f"}, {"\u202A", "\\u202a"},
      {"\u202B", "\\u202b"}, {"\u202C", "\\u202c"}, {"\u202D", "\\u202d"}, {"\u202E", "\\u202e"},
      {"\u2066", "\\u2066"}, {"\u2067", "\\u2067"}, {"\u2068", "\\u2068"}, {"\u2069", "\\u2069"}};
  Scenario scenario = parse_scenario("name: x\n", "s.yaml").scenario;
  for (const auto& [character, escape] : bidi) {
    const std::string name = "route " + character + "gpj.exe";
    EXPECT_EQ(terminal_text(name), "route " + escape + "gpj.exe");
    EXPECT_EQ(terminal_text(name, true), "route " + escape + "gpj.exe");
    scenario.name = name;
    EXPECT_EQ(summary_text(scenario, RunResult{}).find(character), std::string::npos);
    const std::string yaml = to_yaml(scenario, true);
    EXPECT_EQ(yaml.find(character), std::string::npos) << yaml;
    EXPECT_EQ(parse_scenario(yaml, "printed.yaml").scenario.name, name) << yaml;
  }
  // Their neighbours are printable and stay as they are.
  for (const std::string kept : {"\u200D", "\u2010", "\u2065", "\u206A", "\u061B", "\u202F"})
    EXPECT_EQ(terminal_text(kept), kept);
}

// ---- markdown tables -------------------------------------------------------------------------

/// The cells of one markdown table line: split at each '|' that no backslash escapes.
std::size_t cell_count(std::string_view line) {
  std::size_t bars = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\')
      ++i;
    else if (line[i] == '|')
      ++bars;
  }
  return bars - 1;
}

TEST(MarkdownTable, KeepsEveryCellInItsRowAndColumn) {
  const std::vector<std::string> texts = random_texts(300, 7);
  for (std::size_t i = 0; i + 1 < texts.size(); i += 2) {
    const std::string table =
        markdown_table({"name", texts[i]}, {{texts[i], "1"}, {"2", texts[i + 1]}}, {Align::left, Align::right});
    std::istringstream lines(table);
    std::size_t count = 0;
    for (std::string line; std::getline(lines, line); ++count) {
      for (const char c : line) ASSERT_FALSE(is_control(static_cast<unsigned char>(c)));
      EXPECT_EQ(cell_count(line), 2u) << line;
    }
    EXPECT_EQ(count, 4u) << table;  // header, rule, two rows
  }
}

// ---- CSV cells -------------------------------------------------------------------------------

/// The one RFC 4180 field `text` holds; fails the test if it is not exactly one.
std::string csv_field(std::string_view text) {
  if (text.empty() || text.front() != '"') {
    EXPECT_EQ(text.find_first_of(",\"\n\r"), std::string_view::npos) << text;
    return std::string(text);
  }
  std::string value;
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (text[i] == '"') {
      if (i + 1 < text.size() && text[i + 1] == '"') {
        value += '"';
        ++i;
        continue;
      }
      EXPECT_EQ(i + 1, text.size()) << "text after the closing quote: " << text;
      return value;
    }
    value += text[i];
  }
  ADD_FAILURE() << "unterminated quoted field: " << text;
  return value;
}

TEST(CsvCell, ReadsBackAsOneFieldThatNoSpreadsheetRuns) {
  for (const std::string& text : random_texts(3000, 8)) {
    std::string cell;
    append_csv_cell(cell, text);
    const std::string value = csv_field(cell);
    double number = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    const bool is_number = ec == std::errc() && end == text.data() + text.size();
    const bool formula =
        !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos && !is_number;
    EXPECT_EQ(value, formula ? "'" + text : text) << testing::PrintToString(text);
  }
  const auto cell = [](std::string_view text) {
    std::string out;
    append_csv_cell(out, text);
    return out;
  };
  EXPECT_EQ(cell("=HYPERLINK(\"http://x\")"), "\"'=HYPERLINK(\"\"http://x\"\")\"");
  EXPECT_EQ(cell("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(cell("+1"), "'+1");
  EXPECT_EQ(cell("\tx"), "'\tx");
  // Numbers stay numbers: a negative value or -inf is data, not a formula.
  EXPECT_EQ(cell("-1.5"), "-1.5");
  EXPECT_EQ(cell("-inf"), "-inf");
  EXPECT_EQ(cell("-1e-300"), "-1e-300");
  EXPECT_EQ(cell("a, b"), "\"a, b\"");
}

}  // namespace test_injection
}  // namespace trackline::io
