// Escaping user text for a terminal (output/terminal_text.hpp).
#include "trackline/output/terminal_text.hpp"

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

}  // namespace trackline::io
