#include "trackline/output/report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "trackline/core/error.hpp"

namespace trackline::io {

std::size_t utf8_sequence(std::string_view text) noexcept {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // > U+10FFFF
  } else {
    return 0;
  }
  if (text.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  return length;
}

namespace {

void append_hex(std::string& out, const char* prefix, unsigned value) {
  static constexpr char digits[] = "0123456789abcdef";
  out += prefix;
  out += digits[(value >> 4) & 0xf];
  out += digits[value & 0xf];
}

/// The code point of the 2- or 3-byte UTF-8 sequence at the start of `text` if it is a
/// Unicode bidirectional formatting character, else 0: ALM U+061C, LRM and RLM U+200E-200F,
/// the embeddings and overrides U+202A-202E, the isolates U+2066-2069. A terminal that
/// honours them reorders the text after them (an RLO shows "gpj.exe" as "exe.jpg"), and a
/// line of diagnostics can be made to read as something else.
unsigned bidi_control(std::string_view text, std::size_t length) noexcept {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(text[i])); };
  unsigned code = 0;
  if (length == 2) code = (byte(0) & 0x1F) << 6 | (byte(1) & 0x3F);
  if (length == 3) code = (byte(0) & 0x0F) << 12 | (byte(1) & 0x3F) << 6 | (byte(2) & 0x3F);
  const bool bidi = code == 0x061C || code == 0x200E || code == 0x200F || (code >= 0x202A && code <= 0x202E) ||
                    (code >= 0x2066 && code <= 0x2069);
  return bidi ? code : 0;
}

}  // namespace

std::string terminal_text(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  while (!text.empty()) {
    const auto c = static_cast<unsigned char>(text.front());
    const std::size_t length = utf8_sequence(text);
    if (length == 0) {
      append_hex(out, "\\x", c);
    } else if (length == 2 && c == 0xC2 && static_cast<unsigned char>(text[1]) < 0xA0) {
      append_hex(out, "\\u00", static_cast<unsigned char>(text[1]));  // C1 control
    } else if (const unsigned bidi = bidi_control(text, length); bidi != 0) {
      append_hex(out, "\\u", bidi >> 8);
      append_hex(out, "", bidi & 0xff);
    } else if (length > 1) {
      out.append(text.substr(0, length));
    } else if (c == '\n') {
      out += keep_newlines ? "\n  " : "\\n";  // a continuation line, indented: never a forged message
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      append_hex(out, "\\x", c);
    } else {
      out += static_cast<char>(c);
    }
    text.remove_prefix(length == 0 ? 1 : length);
  }
  return out;
}

std::string summary_text(const Scenario& scenario, const RunResult& result) {
  const Metrics& m = result.metrics;
  constexpr double degrees = 180.0 / std::numbers::pi;
  std::vector<std::pair<std::string, std::string>> lines{
      {"scenario", terminal_text(scenario.name)},
      {"controller", std::string(display_name(scenario.controller.type))},
      {"status", std::string(to_string(result.status))},
      {"steps", std::to_string(result.steps) + " of h = " + format_short(scenario.simulation.step, 6) + " s (" +
                    format_short(static_cast<double>(result.steps) * scenario.simulation.step, 6) + " s of " +
                    format_short(scenario.simulation.duration, 6) + " s)"},
  };
  const bool stopped = result.status == RunStatus::non_finite;
  auto unless_stopped = [&](double v, const std::string& unit) {
    return stopped ? std::string("- (the run stopped early)") : format_short(v, 6) + unit;
  };
  if (stopped)
    lines.emplace_back("failed at", "step " + std::to_string(result.failed_step) + ", t = " +
                                        format_short(result.failed_time, 6) + " s (state became non-finite)");
  for (const MetricField& field : metric_fields) {
    const double v = field.get(m);
    const std::string unit = " " + std::string(field.unit);
    std::string value = field.span == MetricSpan::whole_run ? format_short(v, 6) + unit
                        : field.span == MetricSpan::may_be_missing
                            ? (std::isnan(v) ? std::string("- (not reached)") : format_short(v, 6) + unit)
                            : unless_stopped(v, unit);
    // The largest rudder angle is what a reader compares with a steering machine's limit,
    // usually given in degrees.
    if (field.member == &Metrics::max_abs_rudder) value += " (" + format_short(v * degrees, 4) + " deg)";
    lines.emplace_back(field.label, std::move(value));
  }
  std::size_t width = 0;
  for (const auto& [label, value] : lines) width = std::max(width, label.size());
  std::string out;
  for (const auto& [label, value] : lines) out += label + std::string(width + 2 - label.size(), ' ') + value + '\n';
  return out;
}

namespace {

/// Display width in terminal columns: counts UTF-8 code points, not bytes, so that "ω" or
/// "ε" in a header does not skew the padding.
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string markdown_table(const std::vector<std::string>& given_header,
                           const std::vector<std::vector<std::string>>& given_rows, const std::vector<Align>& align) {
  // A cell is one cell on one line whatever it holds: control bytes escaped as on a
  // terminal, a '|' as markdown's "\|" and a backslash as "\\" (else a text ending in a
  // backslash would escape the escape: "\\|" splits the cell).
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : terminal_text(text))
      out += c == '|' ? std::string("\\|") : c == '\\' ? std::string("\\\\") : std::string(1, c);
    return out;
  };
  std::vector<std::string> header;
  for (const std::string& h : given_header) header.push_back(cell(h));
  std::vector<std::vector<std::string>> rows;
  rows.reserve(given_rows.size());
  for (const auto& given : given_rows) {
    rows.emplace_back();
    for (const std::string& c : given) rows.back().push_back(cell(c));
  }
  std::vector<std::size_t> width(header.size(), 3);  // markdown needs at least "---"
  for (std::size_t c = 0; c < header.size(); ++c) width[c] = std::max(width[c], display_width(header[c]));
  for (const auto& row : rows) {
    if (row.size() != header.size())
      throw std::invalid_argument("markdown_table: a row has " + std::to_string(row.size()) + " cells for " +
                                  std::to_string(header.size()) + " columns");
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
  }
  auto alignment = [&](std::size_t c) { return c < align.size() ? align[c] : Align::left; };
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string pad(width[c] - display_width(cells[c]), ' ');
      out += ' ' + (alignment(c) == Align::right ? pad + cells[c] : cells[c] + pad) + " |";
    }
    return out + '\n';
  };
  std::string out = line(header);
  out += '|';
  for (std::size_t c = 0; c < header.size(); ++c)
    out += (alignment(c) == Align::right ? ' ' + std::string(width[c] - 1, '-') + ':'
                                         : ' ' + std::string(width[c], '-')) + " |";
  out += '\n';
  for (const auto& row : rows) out += line(row);
  return out;
}

}  // namespace trackline::io
