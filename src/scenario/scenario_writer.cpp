// Writing a scenario as YAML: the resolved scenario (to_yaml, which parse_scenario reads back
// to an identical Scenario) and the commented defaults (defaults_yaml), the keys, units, docs
// and sources all from the core's field tables.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "scenario_parts.hpp"
#include "trackline/control/design.hpp"
#include "trackline/core/error.hpp"

namespace trackline::io {

namespace scenario_parts {

namespace {

/// Calls `f(field, value_owner, fallback_owner)` for every keyed field of S's table, walking
/// `value` and `fallback` side by side (embedded structs spliced in, as for_each_field does).
template <class S, class F>
void for_each_field_of_both(const S& value, const S& fallback, F&& f) {
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& one) {
              if constexpr (field_kinds::is_a<field_t<decltype(one)>, EmbeddedFields>)
                for_each_field_of_both(one.get(value), one.get(fallback), f);
              else
                f(one, value, fallback);
            }(field),
            ...);
      },
      fields_of<S>());
}

}  // namespace

/// Double-quoted YAML string: every string reads back as itself, and none holds a raw
/// control character (check prints it on a terminal): C1 controls (U+0080..U+009F, among
/// them NEL, which YAML takes as a line break) as \xHH and U+2028, U+2029 (YAML line breaks
/// too) as \uHHHH.
std::string quote(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string quoted = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    const auto next = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
    if (byte == 0xC2 && next(1) >= 0x80 && next(1) <= 0x9F) {
      quoted += "\\x";
      quoted += hex[next(1) >> 4];
      quoted += hex[next(1) & 0xf];
      ++i;
    } else if (byte == 0xE2 && next(1) == 0x80 && (next(2) == 0xA8 || next(2) == 0xA9)) {
      quoted += next(2) == 0xA8 ? "\\u2028" : "\\u2029";
      i += 2;
    } else if ((byte == 0xE2 && next(1) == 0x80 &&
                (next(2) == 0x8E || next(2) == 0x8F || (next(2) >= 0xAA && next(2) <= 0xAE))) ||
               (byte == 0xE2 && next(1) == 0x81 && next(2) >= 0xA6 && next(2) <= 0xA9) ||
               (byte == 0xD8 && next(1) == 0x9C)) {
      // A bidirectional formatting character (U+200E-200F, U+202A-202E, U+2066-2069, U+061C):
      // a terminal showing `check` would reorder what follows it. YAML reads \uHHHH back.
      const unsigned code = byte == 0xD8 ? 0x061Cu : 0x2000u | (next(1) & 0x3Fu) << 6 | (next(2) & 0x3Fu);
      quoted += "\\u";
      for (int shift = 12; shift >= 0; shift -= 4) quoted += hex[(code >> shift) & 0xf];
      i += byte == 0xD8 ? 1 : 2;
    } else if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (c == '\n') {
      quoted += "\\n";
    } else if (c == '\t') {
      quoted += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      quoted += "\\x";
      quoted += hex[byte >> 4];
      quoted += hex[byte & 0xf];
    } else {
      quoted += c;
    }
  }
  return quoted + '"';
}

namespace {

/// "[kind] doc (source)"; for a value that is not the default, the default is named, since
/// the source describes the default and not this value.
std::string value_comment(std::string_view kind, std::string_view doc, std::string_view source,
                          std::string_view value, std::string_view fallback) {
  std::string comment = "[" + std::string(kind) + "] " + std::string(doc);
  if (source.empty()) return comment;
  if (value == fallback) return comment + " (" + std::string(source) + ")";
  return comment + " (default " + std::string(fallback) + ": " + std::string(source) + ")";
}

/// Emits block YAML, the keys of the core's tables in their order, with optional trailing
/// comments ("[unit] doc (source)", from the same tables) aligned in one column.
class Writer {
 public:
  /// `inherited`: Scenario::controller_model_inherited (used when not model_from_vessel);
  /// `derived_gains`: Scenario::controller_gains_derived.
  /// `given_units`: Scenario::given_units, the numbers to write with their unit (none if null).
  Writer(bool comments, bool model_from_vessel, std::uint8_t inherited = 0, std::uint16_t derived_gains = 0,
         const std::map<std::string, Quantity>* given_units = nullptr)
      : comments_(comments),
        model_from_vessel_(model_from_vessel),
        inherited_(inherited),
        derived_gains_(derived_gains),
        given_units_(given_units) {}

  /// Writes every field of S's table for `value` at `path`; `fallback` is the same part of the
  /// default Scenario, for the comments. Top-level sections are separated by a blank line.
  template <class S>
  void mapping(const S& value, const S& fallback, int depth, const std::string& path) {
    bool first = true;
    for_each_field_of_both(value, fallback, [&](const auto& field, const auto& owner, const auto& fallback_owner) {
      if (depth == 0 && comments_ && !first) out_ += '\n';
      first = false;
      write(field, owner, fallback_owner, depth, join(path, field.key));
    });
  }

  [[nodiscard]] std::string str() && { return std::move(out_); }

 private:
  static constexpr std::size_t kCommentColumn = 36;
  static std::string indentation(int depth) { return std::string(static_cast<std::size_t>(2 * depth), ' '); }

  /// One "key: value" line at `depth`; `comment` is dropped unless comments are on.
  void line(int depth, std::string_view key, std::string_view value, std::string_view comment) {
    std::string text = indentation(depth);
    if (item_pending_) {  // first key of a list item: "- " takes the last two columns
      text.replace(text.size() - 2, 2, "- ");
      item_pending_ = false;
    }
    if (commented_from_ >= 0) text.insert(static_cast<std::size_t>(2 * commented_from_), "# ");
    text.append(key).append(":");
    if (!value.empty()) text.append(" ").append(value);
    if (comments_ && !comment.empty()) {
      text.resize(std::max(text.size() + 1, kCommentColumn), ' ');
      text.append("# ").append(comment);
    }
    out_ += text + '\n';
  }

  /// `value` at `path` as the text gave it, with its unit ("35 deg"), while it is the value
  /// that unit converted to; else bare, in the SI unit.
  [[nodiscard]] std::string number_text(double value, const std::string& path) const {
    if (given_units_ != nullptr)
      if (const auto given = given_units_->find(path); given != given_units_->end() && given->second.value == value)
        return quantity_text(given->second.number, given->second.unit);
    return yaml_number(value);
  }

  /// Whether `path` is a gain the design rule derived (control/design.hpp, gain_keys).
  [[nodiscard]] bool derived_gain(const std::string& path) const noexcept {
    constexpr std::string_view prefix = "controller.";
    if (derived_gains_ == 0 || !path.starts_with(prefix)) return false;
    const std::string_view key = std::string_view(path).substr(prefix.size());
    for (std::size_t i = 0; i < gain_keys.size(); ++i)
      if (gain_keys[i] == key) return ((derived_gains_ >> i) & 1u) != 0;
    return false;
  }

  /// Whether every key of section `value` at `path` is a number the design rule derived.
  template <class T>
  [[nodiscard]] bool every_key_derived(const T& value, const std::string& path) const {
    if (derived_gains_ == 0) return false;
    bool all = true, any = false;
    for_each_field(value, [&](const auto& f, const auto&) {
      any = true;
      if constexpr (field_kinds::is_a<field_t<decltype(f)>, NumberField>)
        all = all && derived_gain(join(path, f.key));
      else
        all = false;
    });
    return any && all;
  }

  template <class S>
  void write(const NumberField<S>& field, const S& value, const S& fallback, int depth, const std::string& path) {
    const std::string text = number_text(field.get(value), path);
    if (derived_gain(path)) {
      // A gain the design rule derived (controller.gains: derived): written as a comment (or
      // left out), so that reading the output back derives it again (--set vessel.T moves it).
      if (!comments_) return;
      const int commented = commented_from_;
      commented_from_ = depth;
      line(depth, field.key, text, "derived (docs/tuning.md, `trackline design`); uncomment to fix it");
      commented_from_ = commented;
      return;
    }
    std::string doc(field.doc);
    if (field.range.allows_infinity()) doc += "; .inf = no limit";  // YAML's spelling
    if (design_model_index_ >= 0 && (inherited_ >> design_model_index_++ & 1u) != 0) {
      // A design-model key taken from the vessel: written as a comment (or left out), so
      // that reading the output back takes it from the vessel again (--set vessel.T moves it).
      if (!comments_) return;
      const int commented = commented_from_;
      commented_from_ = depth;
      line(depth, field.key, text, "inherited from vessel." + std::string(field.key) + "; uncomment to fix it");
      commented_from_ = commented;
      return;
    }
    line(depth, field.key, text, value_comment(field.unit, doc, field.source, text, yaml_number(field.get(fallback))));
  }

  template <class S, class E>
  void write(const ChoiceField<S, E>& field, const S& value, const S& fallback, int depth, const std::string&) {
    std::string options;
    for (const E& v : field.values) options += (options.empty() ? "" : " | ") + std::string(field.name(v));
    const std::string_view text = name_of(field, field.get(value));
    line(depth, field.key, text,
         value_comment(options, field.doc, field.source, text, name_of(field, field.get(fallback))));
  }

  template <class S>
  void write(const TextField<S>& field, const S& value, const S&, int depth, const std::string&) {
    line(depth, field.key, quote(field.get(value)), field.doc);
  }

  template <class S, class T>
  void write(const SectionField<S, T>& field, const S& value, const S& fallback, int depth, const std::string& path) {
    if (path == kDesignModelPath && model_from_vessel_) {
      // Omitted, so taken from the vessel on reading: with comments shown commented out, so
      // that parsing the output again still takes it from the vessel.
      if (!comments_) return;
      commented_from_ = depth;
      line(depth, field.key, "", "omitted, so equal to the vessel; uncomment to fix the design model");
      mapping(field.get(value), field.get(fallback), depth + 1, path);
      commented_from_ = -1;
      return;
    }
    if (comments_ && commented_from_ < 0 && every_key_derived(field.get(value), path)) {
      // A section of derived gains alone (controller.ndo, controller.pid): commented out
      // whole, so that reading the output back neither finds an empty section nor fixes them.
      commented_from_ = depth;
      line(depth, field.key, "", "every key derived (docs/tuning.md); uncomment to fix them");
      mapping(field.get(value), field.get(fallback), depth + 1, path);
      commented_from_ = -1;
      return;
    }
    if (!comments_ && every_key_derived(field.get(value), path)) return;
    std::string comment(field.doc);
    if (!field.source.empty()) comment += " (" + std::string(field.source) + ")";
    line(depth, field.key, "", comment);
    if (path == kDesignModelPath) design_model_index_ = 0;
    mapping(field.get(value), field.get(fallback), depth + 1, path);
    if (path == kDesignModelPath) design_model_index_ = -1;
  }

  template <class S, class T>
  void write(const CoordinatesField<S, T>& field, const S& value, const S& fallback, int depth, const std::string&) {
    const auto point_text = [](const std::array<double, 2>& p) {
      return "[" + yaml_number(p[0]) + ", " + yaml_number(p[1]) + "]";
    };
    const auto text_of = [&](const T& v) {
      if constexpr (CoordinatesField<S, T>::is_list) {
        std::string text = "[";
        for (std::size_t i = 0; i < v.size(); ++i) text += (i > 0 ? ", " : "") + point_text(v[i]);
        return text + "]";
      } else {
        return point_text(v);
      }
    };
    const std::string text = text_of(field.get(value));
    line(depth, field.key, text, value_comment(field.unit, field.doc, field.source, text, text_of(field.get(fallback))));
  }

  template <class S, class T>
  void write(const ListField<S, T>& field, const S& value, const S& fallback, int depth, const std::string& path) {
    const std::vector<T>& items = field.get(value);
    const std::string text = items.empty() ? "[]" : "";
    const std::string default_text = field.get(fallback).empty() ? "[]" : "a list";
    line(depth, field.key, text,
         value_comment("list", field.doc, field.source, text.empty() ? "a list" : text, default_text));
    const T no_default{};  // an item has no default worth citing (its table has no sources)
    for (std::size_t i = 0; i < items.size(); ++i) {
      item_pending_ = true;
      mapping(items[i], no_default, depth + 2, path + '[' + std::to_string(i) + ']');
    }
  }

  bool comments_;
  bool model_from_vessel_;
  std::uint8_t inherited_;
  std::uint16_t derived_gains_;
  const std::map<std::string, Quantity>* given_units_;
  int design_model_index_ = -1;  ///< the next design-model number's index in its table; -1 outside it
  bool item_pending_ = false;
  int commented_from_ = -1;  ///< lines are comments from this depth on; -1 for none
  std::string out_;
};

}  // namespace

std::string to_yaml_text(const Scenario& scenario, bool comments, bool model_from_vessel, std::uint8_t inherited) {
  Writer writer(comments, model_from_vessel, inherited, scenario.controller_gains_derived, &scenario.given_units);
  writer.mapping(scenario, Scenario{}, 0, "");
  return std::move(writer).str();
}

}  // namespace scenario_parts

using scenario_parts::quote;
using scenario_parts::to_yaml_text;

std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return format_number(value);
}

std::string yaml_scalar(const ScenarioValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return quote(*text);
  return yaml_number(std::get<double>(value));
}

std::string to_yaml(const Scenario& scenario, bool comments) {
  std::string header;
  if (comments)
    header = "# trackline scenario, every key resolved; format: docs/scenario-format.md\n"
             "# Comments: [unit] meaning (source of the default value).\n\n";
  return header + to_yaml_text(scenario, comments, scenario.controller_model_from_vessel,
                               scenario.controller_model_inherited);
}

std::string defaults_yaml(ControllerType type) {
  Scenario scenario;
  scenario.controller.type = type;
  return "# trackline scenario with every key at its default, controller " + std::string(to_string(type)) +
         ".\n"
         "# The defaults are the paper's case 1 (Qiu et al. 2018, section 5 and Table 1: the LanXin USV,\n"
         "# 300 m off the track line, no disturbance) with the readings that reproduce Table 2 where\n"
         "# the paper prints no value or a value that does not reproduce it (docs/reproduction.md).\n"
         "# Every key is optional: delete a key to keep its default, or change it here or with\n"
         "# --set key.path=value. Angles are in rad, or in degrees with the unit: 35 deg. Format:\n"
         "# docs/scenario-format.md.\n"
         "# Comments: [unit] meaning (source of the default value).\n\n" +
         to_yaml_text(scenario, true, scenario.controller_model_from_vessel);
}

}  // namespace trackline::io
