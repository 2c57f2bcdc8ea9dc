/// @file
/// The scenario on `trackline report`'s page (output/report_scenario.hpp): words, a table and
/// the resolved scenario with the parts not in use collapsed, all from the parsed Scenario and
/// its field tables.

#include "trackline/output/report_scenario.hpp"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "trackline/control/design.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/html_report.hpp"

namespace trackline::io {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// The unit as a person reads it: empty for the docs' "–" (no unit).
std::string_view plain_unit(std::string_view unit) { return unit == "–" || unit == "-" ? std::string_view{} : unit; }

/// "7.72 m/s", "40°", "0.003 1/m".
std::string with_unit(double value, std::string_view unit, bool angle) {
  const std::string shown = shown_value(value, unit, angle);
  const std::string_view u = plain_unit(unit);
  if (std::isfinite(value) && (u == "rad" || (angle && u == "rad/s")))
    return shown;  // shown_value wrote the degree sign
  return u.empty() ? shown : shown + " " + std::string(u);
}

/// The text of a choice or a number of a field, for a table cell or a sentence.
template <class Field, class Owner>
std::string field_text(const Field& field, const Owner& owner) {
  using F = std::remove_cvref_t<Field>;
  if constexpr (detail::is_a<F, NumberField>) {
    return with_unit(field.get(owner), field.unit, field.unit == "rad");
  } else if constexpr (detail::is_a<F, ChoiceField>) {
    return std::string(field.name(field.get(owner)));
  } else if constexpr (detail::is_a<F, TextField>) {
    return "\"" + field.get(owner) + "\"";
  } else if constexpr (detail::is_a<F, CoordinatesField>) {
    const auto& value = field.get(owner);
    if constexpr (F::is_list) {
      return std::to_string(value.size()) + (value.size() == 1 ? " point" : " points");
    } else {
      return "(" + format_short(value[0], 6) + ", " + format_short(value[1], 6) + ") " + std::string(field.unit);
    }
  } else {
    return {};
  }
}

/// "key value unit, ..." for every number, choice and point of `params` (sections below it
/// as "section.key"), in table order: a part's settings in one cell.
template <class P>
std::string settings_of(const P& params, const std::string& prefix = {}) {
  std::string out;
  const auto add = [&](const std::string& text) {
    if (text.empty()) return;
    if (!out.empty()) out += ", ";
    out += text;
  };
  for_each_field(params, [&](const auto& field, const auto& owner) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (detail::is_a<F, SectionField>) {
      add(settings_of(field.get(owner), prefix + std::string(field.key) + "."));
    } else if constexpr (detail::is_a<F, ListField>) {
      add(prefix + std::string(field.key) + " " + std::to_string(field.get(owner).size()) + " items");
    } else {
      add(prefix + std::string(field.key) + " " + field_text(field, owner));
    }
  });
  return out;
}

/// Calls `f(std::integral_constant<std::size_t, I>{}, field)` for each field of S's own table.
template <class S, class F>
void each_table_field(F&& f) {
  constexpr auto table = fields_of<S>();
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::integral_constant<std::size_t, I>{}, std::get<I>(table)), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<decltype(table)>>{});
}

/// A part section's (core/part_section.hpp) table is its `type` key, then each registered
/// part's Params in registry order: field I in [1, parts] is part I - 1. Fields after the parts
/// (the path's geographic reference, shared by every path type) are not parts.
template <class Section, class F>
void each_part(const Section& section, F&& f) {
  using List = typename Section::Registry;
  each_table_field<Section>([&](auto index, const auto& field) {
    constexpr std::size_t I = decltype(index)::value;
    if constexpr (I > 0 && I <= List::size) {
      using P = typename List::template At<I - 1>;
      f(std::type_identity<P>{}, I - 1 == section.type.index(), field);
    }
  });
}

/// The Params of the part in use of a part section, by its class.
template <class Section, class F>
decltype(auto) with_part_in_use(const Section& section, F&& f) {
  return section.visit_type([&]<class P>(std::type_identity<P> part) { return f(part, section.template of<P>()); });
}

/// The length of a drawn path [m]: its polylines' (the fillet arcs as the sketch's chords).
double sketch_length(const PathSketch& sketch) {
  double length = 0.0;
  for (const Polyline& line : sketch.lines)
    for (std::size_t i = 1; i < line.size(); ++i)
      length += std::hypot(line[i][0] - line[i - 1][0], line[i][1] - line[i - 1][1]);
  return length;
}

/// "1.2 km" or "800 m".
std::string distance(double metres) {
  return metres >= 1000.0 ? format_short(metres / 1000.0, 3) + " km" : format_short(metres, 3) + " m";
}

/// The path in words: its sketch's title (the part's own description), its waypoints and length.
std::string path_words(const Scenario& s) {
  return with_part_in_use(s.path, [&]<class P>(std::type_identity<P>, const typename P::Params& params) {
    const PathSketch sketch = P::sketch(params, TrackReach{});
    std::string out = "the " + sketch.title + " (path.type " + std::string(P::name);
    if (sketch.waypoints.size() >= 2) out += ", " + std::to_string(sketch.waypoints.size()) + " waypoints";
    const double length = sketch_length(sketch);
    if (length > 0.0 && std::isfinite(length) && sketch.continued.empty()) out += ", " + distance(length) + " long";
    return out + ")";
  });
}

std::string angle_text(double radians) { return format_short(radians / kDegree, 3) + "°"; }

/// The channels of the sea that act, in words (empty for calm water with no disturbance).
std::vector<std::string> sea_words(const Scenario& s) {
  std::vector<std::string> out;
  const CurrentParams& c = s.environment.current;
  if (c.acts()) {
    std::string w = "a current of " + format_short(c.speed, 3) + " m/s towards " + angle_text(c.direction);
    if (c.speed_sigma > 0.0 || c.direction_sigma > 0.0)
      w += " (varying by σ " + format_short(c.speed_sigma, 3) + " m/s and " + angle_text(c.direction_sigma) + ")";
    out.push_back(w);
  }
  const WaveParams& w = s.environment.waves;
  if (w.acts()) out.push_back("waves of H_s " + format_short(w.significant_height, 3) + " m");
  if (s.disturbance.acts()) {
    std::string d = "a yaw disturbance η(t)";
    if (s.disturbance.constant != 0.0) d += " of constant " + format_short(s.disturbance.constant, 3) + " rad/s²";
    if (!s.disturbance.sine.empty())
      d += std::string(s.disturbance.constant != 0.0 ? " and " : " of ") + std::to_string(s.disturbance.sine.size()) +
           (s.disturbance.sine.size() == 1 ? " sine" : " sines");
    out.push_back(d);
  }
  if (s.sensors.noise.acts()) out.push_back("sensor noise");
  return out;
}

/// A list in words: "a", "a and b", "a, b and c".
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
    out += items[i];
  }
  return out;
}

/// Whether gain key `key` (control/design.hpp's gain_keys: "k", "fdo.beta") is one the
/// controller of the scenario uses: a top-level key is every TLC-family controller's, a key in
/// a section that section's (controller_uses_section).
bool gain_in_use(const Scenario& s, std::string_view key) {
  const std::size_t dot = key.find('.');
  return dot == std::string_view::npos || controller_uses_section(s, key.substr(0, dot));
}

/// "k 0.003 1/m, zeta 0.7, ..." for the gains the controller uses (gain_keys' order).
std::string gains_text(const Scenario& s) {
  std::string out;
  const ControllerParams controller = s.resolved_controller();
  for (const std::string_view key : gain_keys) {
    if (!gain_in_use(s, key)) continue;
    with_number_at(controller, key, [&](const auto& field, const auto& owner) {
      if (!out.empty()) out += ", ";
      out += std::string(key) + " " + field_text(field, owner);
    });
  }
  return out;
}

std::string simulation_words(const SimulationParams& sim) {
  std::string out = format_short(sim.duration, 6) + " s at h = " + format_short(sim.step, 6) + " s";
  if (sim.stop == RunEnd::route_end)
    out += ", ending at the route's end plus " + format_short(sim.stop_margin, 4) + " s if that comes first";
  return out;
}

/// Whether the section at key path `path` (below the scenario's top level) is in use.
bool section_in_use(const Scenario& s, ScenarioUse use, std::string_view path) {
  const bool closed_loop = use == ScenarioUse::closed_loop;
  if (path == "disturbance") return s.disturbance.acts();
  if (path == "environment") return s.environment.current.acts() || s.environment.waves.acts();
  if (path == "environment.current") return s.environment.current.acts();
  if (path == "environment.waves") return s.environment.waves.acts();
  if (path == "sensors" || path == "sensors.noise") return s.sensors.noise.acts();
  if (path == "rudder") return std::isfinite(s.rudder.max_angle) || std::isfinite(s.rudder.max_rate);
  if (path == "path" || path == "metrics") return closed_loop;
  if (path == "controller") return closed_loop;
  if (path.starts_with("controller.") && path.find('.', 11) == std::string_view::npos)
    return closed_loop && (path == "controller.model" || controller_uses_section(s, path.substr(11)));
  return true;
}

// ---- the scenario in full, as HTML --------------------------------------------------------

std::string details_open(bool open, const std::string& key, const std::string& doc, const std::string& note) {
  return std::string("<details class=\"scenario\"") + (open ? " open" : "") + "><summary><code>" + html_escape(key) +
         "</code>" + (doc.empty() ? "" : " &middot; " + html_escape(doc)) +
         (note.empty() ? "" : " <span class=\"sub\">(" + html_escape(note) + ")</span>") + "</summary>\n";
}

struct HtmlWriter {
  const Scenario& scenario;
  ScenarioUse use;
  std::string out;

  void row(const std::string& key, const std::string& value, std::string_view unit, std::string_view doc) {
    out += "<tr><td class=\"k\"><code>" + html_escape(key) + "</code></td><td class=\"k\">" + html_escape(value) +
           "</td><td class=\"k\">" + html_escape(std::string(plain_unit(unit))) + "</td><td class=\"doc\">" +
           html_escape(std::string(doc)) + "</td></tr>\n";
  }
  void table_start() {
    out +=
        "<table><tr><th class=\"k\">key</th><th class=\"k\">value</th><th class=\"k\">unit</th>"
        "<th class=\"k\">meaning</th></tr>\n";
  }

  /// The keys of `object` (fields of embedded structs spliced in) under `path`: numbers,
  /// choices, text and points as rows of one table, sections and lists as nested elements.
  template <class S>
  void fields(const S& object, const std::string& path) {
    std::string nested;
    bool table = false;
    const auto ensure_table = [&] {
      if (!table) table_start();
      table = true;
    };
    for_each_field(object, [&](const auto& field, const auto& owner) {
      using F = std::remove_cvref_t<decltype(field)>;
      const std::string key = path.empty() ? std::string(field.key) : path + "." + std::string(field.key);
      if constexpr (detail::is_a<F, SectionField>) {
        std::swap(out, nested);
        section(field.get(owner), key, std::string(field.doc));
        std::swap(out, nested);
      } else if constexpr (detail::is_a<F, ListField>) {
        std::swap(out, nested);
        const auto& items = field.get(owner);
        out += details_open(!items.empty(), key, std::string(field.doc),
                            std::to_string(items.size()) + (items.size() == 1 ? " item" : " items"));
        for (std::size_t i = 0; i < items.size() && i < 100; ++i) {
          out += "<p class=\"sub\">" + html_escape(key) + "[" + std::to_string(i) + "]</p>\n";
          fields(items[i], key + "[" + std::to_string(i) + "]");
        }
        if (items.size() > 100) out += "<p class=\"sub\">(the first 100 of " + std::to_string(items.size()) + ")</p>\n";
        out += "</details>\n";
        std::swap(out, nested);
      } else if constexpr (detail::is_a<F, NumberField>) {
        ensure_table();
        const double v = field.get(owner);
        std::string value = format_number(v);
        if (field.unit == "rad" && std::isfinite(v) && v != 0.0)
          value += " (" + shown_value(v, field.unit, true) + ")";
        row(key, value, field.unit, field.doc);
      } else if constexpr (detail::is_a<F, CoordinatesField>) {
        ensure_table();
        const auto& value = field.get(owner);
        std::string text;
        if constexpr (F::is_list) {
          text = "[";
          for (std::size_t i = 0; i < value.size() && i < 50; ++i)
            text += (i ? ", [" : "[") + format_short(value[i][0], 6) + ", " + format_short(value[i][1], 6) + "]";
          if (value.size() > 50) text += ", ... (" + std::to_string(value.size()) + " points)";
          text += "]";
        } else {
          text = "[" + format_short(value[0], 6) + ", " + format_short(value[1], 6) + "]";
        }
        row(key, text, field.unit, field.doc);
      } else {
        ensure_table();
        row(key, field_text(field, owner), "", field.doc);
      }
    });
    if (table) out += "</table>\n";
    out += nested;
  }

  /// A section: a part section's parts each in their own element, open for the one in use;
  /// another section open when in use.
  template <class T>
  void section(const T& object, const std::string& key, const std::string& doc) {
    if constexpr (requires {
                    typename T::Registry;
                    object.type;
                  }) {
      const bool open = section_in_use(scenario, use, key);
      out += details_open(open, key, doc, {});
      table_start();
      row(key + ".type", std::string(to_string(object.type)), "", "which part is in use");
      out += "</table>\n";
      each_part(object, [&]<class P>(std::type_identity<P>, bool in_use, const auto& field) {
        using F = std::remove_cvref_t<decltype(field)>;
        const bool shown = open && in_use;
        const std::string note =
            in_use ? std::string("in use") : "not in use: " + key + ".type is " + std::string(to_string(object.type));
        if constexpr (detail::is_a<F, SectionField>) {
          const std::string part_key = key + "." + std::string(field.key);
          out += details_open(shown, part_key, std::string(field.doc), note);
          fields(field.get(object), part_key);
        } else {
          // A part whose keys sit at the section's top level (the Nomoto model's vessel.K).
          std::string part_doc;
          if constexpr (requires { P::section; }) part_doc = std::string(FieldDoc(P::section).doc);
          out += details_open(shown, key + " (" + std::string(P::name) + ")",
                              part_doc.empty() ? std::string(P::name) : part_doc, note);
          fields(field.get(object), key);
        }
        out += "</details>\n";
      });
      // What the section holds beside its parts, for every part (the path's geographic
      // reference): rows of the section itself.
      each_table_field<T>([&](auto index, const auto& field) {
        if constexpr (decltype(index)::value > T::Registry::size) {
          using F = std::remove_cvref_t<decltype(field)>;
          static_assert(detail::is_a<F, EmbeddedFields>, "a part section's table ends with its parts or embedded structs");
          fields(field.get(object), key);
        }
      });
      out += "</details>\n";
    } else {
      const bool open = section_in_use(scenario, use, key);
      out += details_open(open, key, doc, open ? std::string() : "not in use");
      fields(object, key);
      out += "</details>\n";
    }
  }
};

}  // namespace

std::string shown_value(double value, std::string_view unit, bool angle) {
  if (!std::isfinite(value)) return std::isnan(value) ? "n/a" : value > 0 ? "none (inf)" : "-inf";
  // An angle in rad is shown in degrees whether or not its row is flagged; a rad/s is one
  // only when flagged (a rate of an angle), not a frequency such as ω_n.
  if ((angle || unit == "rad") && unit == "rad") return format_short(value / kDegree, 4) + "°";
  if (angle && unit == "rad/s") return format_short(value / kDegree, 4) + "°/s";
  return format_short(value, 4);
}

bool controller_uses_section(const Scenario& scenario, std::string_view key) {
  if (key == "speed") return scenario.controller.speed.type == SpeedControlType::pi;
  const ControllerParams base = scenario.resolved_controller();
  bool found = false;
  bool used = false;
  ControllerParams probe = base;
  for_each_field(probe, [&](const auto& field, auto& owner) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (detail::is_a<F, SectionField>) {
      if (found || field.key != key) return;
      found = true;
      for_each_number(field.ref(owner), [](const std::string&, const auto& number, auto& holder) {
        number.set(holder, std::numeric_limits<double>::quiet_NaN());
      });
    }
  });
  if (!found) return false;
  // The controller's Params are assembled from the sections it uses and validated when it is
  // built: NaN in a section it reads is refused, in one it does not read never seen.
  used = visit_controller_type(probe.type, [&]<class C>(std::type_identity<C>) {
    try {
      const C controller(params_for<C>(probe));
      (void)controller;
      return false;
    } catch (const ParameterError&) {
      return true;
    }
  });
  return used;
}

std::string scenario_in_words(const Scenario& s, ScenarioUse use) {
  const bool closed_loop = use == ScenarioUse::closed_loop;
  std::string vessel = s.vessel.visit_type([&]<class V>(std::type_identity<V>) {
    const FieldDoc doc(V::section);
    return doc.doc.empty() ? "vessel.type " + std::string(V::name) : std::string(doc.doc);
  });
  if (!vessel.empty()) vessel[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(vessel[0])));
  std::string out = vessel + ", starting at " + format_short(s.vessel.start_speed(), 3) + " m/s from (" +
                    format_short(s.initial.x, 4) + " m, " + format_short(s.initial.y, 4) + " m) heading " +
                    angle_text(s.initial.psi);
  if (closed_loop) out += ", follows " + path_words(s);
  const std::vector<std::string> sea = sea_words(s);
  out += sea.empty() ? " in calm water" : " in a sea with " + joined(sea);
  if (closed_loop) {
    out += "; " + std::string(display_name(s.controller.type)) + " steers, gains " +
           std::string(to_string(s.controller.gains)) + " (" + gains_text(s) + ")";
  }
  out += "; " + std::string(closed_loop ? "run " : "simulated with h = ") +
         (closed_loop ? simulation_words(s.simulation) : format_short(s.simulation.step, 6) + " s") + ".";
  return out;
}

std::vector<ScenarioRow> scenario_rows(const Scenario& s, ScenarioUse use) {
  std::vector<ScenarioRow> rows;
  const bool closed_loop = use == ScenarioUse::closed_loop;
  with_part_in_use(s.vessel, [&]<class V>(std::type_identity<V>, const typename V::Params& params) {
    rows.push_back({"vessel: " + std::string(V::name), settings_of(params)});
    return 0;
  });
  rows.push_back({"initial state", settings_of(s.initial)});
  if (closed_loop)
    with_part_in_use(s.path, [&]<class P>(std::type_identity<P>, const typename P::Params& params) {
      rows.push_back({"path: " + std::string(P::name), path_words(s) + "; " + settings_of(params)});
      return 0;
    });
  if (s.disturbance.acts()) rows.push_back({"sea: disturbance η", settings_of(s.disturbance)});
  if (s.environment.current.acts()) rows.push_back({"sea: current", settings_of(s.environment.current)});
  if (s.environment.waves.acts()) rows.push_back({"sea: waves", settings_of(s.environment.waves)});
  if (s.sensors.noise.acts()) rows.push_back({"sea: sensor noise", settings_of(s.sensors.noise)});
  if (sea_words(s).empty()) rows.push_back({"sea", "calm water: no disturbance, current, waves or sensor noise"});
  if (section_in_use(s, use, "rudder")) rows.push_back({"rudder limits", settings_of(s.rudder)});
  if (closed_loop) {
    const ControllerParams c = s.resolved_controller();
    rows.push_back(
        {"controller: " + std::string(to_string(c.type)),
         std::string(display_name(c.type)) + ", gains " + std::string(to_string(c.gains)) + ": " + gains_text(s)});
    rows.push_back({"controller: design model",
                    settings_of(c.tlc.model) + (s.controller_model_from_vessel ? " (the vessel's own)" : "")});
    rows.push_back({"controller: connection", settings_of(c.connection)});
    if (controller_uses_section(s, "speed")) rows.push_back({"controller: speed", settings_of(c.speed)});
  }
  // A trial (vessel_only) runs for its own duration, at the scenario's step.
  rows.push_back({"simulation",
                  closed_loop ? simulation_words(s.simulation) + "; " + settings_of(s.simulation)
                              : "step " + format_short(s.simulation.step, 6) + " s (the trial sets its own duration)"});
  return rows;
}

std::string scenario_details_html(const Scenario& scenario, ScenarioUse use) {
  HtmlWriter writer{scenario, use, {}};
  writer.fields(scenario, {});
  return writer.out;
}

}  // namespace trackline::io
