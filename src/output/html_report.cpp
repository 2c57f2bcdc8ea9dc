#include "trackline/output/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/core/status.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/output/report.hpp"
#include "trackline/output/report_scenario.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace trackline::io {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                   static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                   static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += alphabet[v >> 6 & 63];
    out += alphabet[v & 63];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (left == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += left == 2 ? alphabet[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string svg_data_uri(std::string_view svg) { return "data:image/svg+xml;base64," + base64(svg); }

namespace {

/// A number for people: 6 significant digits; "n/a" for null (a value the run never reached).
std::string cell(const Json& value) {
  if (value.is_null()) return "n/a";
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number()) {
    const double v = value.get<double>();
    return std::isfinite(v) ? format_short(v, 6) : std::string(std::isnan(v) ? "n/a" : v > 0 ? "inf" : "-inf");
  }
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

/// The metric of metric_fields called `key` for some registered vessel's yaw input
/// (max_abs_rudder, max_abs_yaw_moment), with its names for that input, if it is one.
std::optional<MetricName> metric(std::string_view key) {
  for (const MetricField& f : metric_fields)
    for (const YawInput& input : registered_yaw_inputs())
      if (MetricName named = metric_name(f, input); named.key == key) return named;
  return std::nullopt;
}

/// The unit of a summary key: a metric's, else the few others the outputs have.
std::string unit_of(std::string_view key) {
  if (const std::optional<MetricName> f = metric(key)) return f->unit == "-" ? "" : f->unit;
  if (key == "step" || key == "duration" || key == "failed_time") return "s";
  return "";
}

/// The meaning of a summary key, for the table's last column.
std::string doc_of(std::string_view key) {
  if (const std::optional<MetricName> f = metric(key)) return f->doc;
  if (key == "steps") return "steps completed";
  if (key == "step") return "RK4 step h";
  if (key == "duration") return "simulated time T_f";
  if (key == "failed_step") return "first step whose state was not finite";
  if (key == "failed_time") return "time of that step";
  return "";
}

std::string status_class(const Json& status) {
  if (!status.is_string()) return "";
  const std::string s = status.get<std::string>();
  if (s == "converged") return " class=\"good\"";
  if (s == "non_finite" || s == "invalid") return " class=\"bad\"";
  return " class=\"meh\"";
}

/// A summary value as the human tables show it (issue 25: angles in degrees there, the data
/// files in SI): a key whose unit is rad or rad/s in ° or °/s, with that unit; the rest as
/// it is, with unit_of's. Integrals of an angle (ITAE of w_e, rad s^2) keep the paper's SI.
std::pair<std::string, std::string> human_value(std::string_view key, const Json& value) {
  const ShownUnit shown = shown_unit(unit_of(key));
  if (!shown.angle) return {cell(value), shown.unit};
  const std::string symbol = shown.unit == "deg" ? "°" : "°/s";
  if (value.is_number() && std::isfinite(value.get<double>()))
    return {format_short(value.get<double>() * shown.scale, 6), symbol};
  return {cell(value), symbol};
}

/// A member of a JSON object, or null.
const Json& member_or_null(const Json& object, std::string_view key) {
  static const Json null;
  if (!object.is_object()) return null;
  const auto it = object.find(std::string(key));
  return it == object.end() ? null : *it;
}

/// A number of a JSON object as text with `digits` significant digits, or "n/a".
std::string number_text(const Json& object, std::string_view key, int digits = 4) {
  const Json& v = member_or_null(object, key);
  return v.is_number() && std::isfinite(v.get<double>()) ? format_short(v.get<double>(), digits) : std::string("n/a");
}

/// Why the run got its status, from its summary and, when the page has it, the scenario (the
/// band, the limit-cycle rule): empty when the data says nothing more than the status.
std::string status_reason(const std::string& status, const Json& summary, const std::optional<Scenario>& scenario) {
  const std::string band = scenario ? format_short(scenario->simulation.converged_cross_track, 4) + " m" : "";
  const std::string tail_y = number_text(summary, "tail_max_abs_y");
  if (status == "converged")
    return "max |y| over the last 10 % was " + tail_y + " m" +
           (band.empty() ? "" : ", within the band simulation.converged_cross_track = " + band) +
           ", and the rudder reversed " + number_text(summary, "tail_rudder_reversals_per_minute") +
           " times per minute in the last window: no limit cycle.";
  if (status == "not_converged")
    return "max |y| over the last 10 % was " + tail_y + " m" +
           (band.empty() ? ", outside the convergence band"
                         : ", above the band simulation.converged_cross_track = " + band) +
           "; the final |y| was " + number_text(summary, "final_abs_y") + " m.";
  if (status == "limit_cycle") {
    std::string out = "over the last window";
    if (scenario)
      out += " (metrics.oscillation_window = " + format_short(scenario->metrics.oscillation_window, 3) + " of the run)";
    const Json& amplitude = member_or_null(summary, "tail_rudder_amplitude");
    out += " the rudder reversed " + number_text(summary, "tail_rudder_reversals_per_minute") +
           " times per minute across ±b" +
           (scenario ? " (metrics.oscillation_band = " + format_short(scenario->metrics.oscillation_band, 3) +
                           " of its limit; M81 calls a run with metrics.limit_cycle_reversals = " +
                           format_short(scenario->metrics.limit_cycle_reversals, 3) +
                           " reversals in the window a limit cycle)"
                     : std::string()) +
           ", with period " + number_text(summary, "tail_rudder_period") + " s and amplitude " +
           (amplitude.is_number() ? human_value("tail_rudder_amplitude", amplitude).first +
                                        (human_value("tail_rudder_amplitude", amplitude).second == "°" ? "" : " ") +
                                        human_value("tail_rudder_amplitude", amplitude).second
                                  : std::string("n/a")) +
           ", at its limit " +
           (member_or_null(summary, "tail_rudder_at_limit_share").is_number()
                ? format_short(100.0 * member_or_null(summary, "tail_rudder_at_limit_share").get<double>(), 3) + " %"
                : std::string("n/a")) +
           " of the window; max |y| over the last 10 % was " + tail_y + " m.";
    return out;
  }
  if (status == "non_finite")
    return "the state stopped being finite at step " + cell(member_or_null(summary, "failed_step")) +
           ", t = " + number_text(summary, "failed_time", 6) + " s.";
  return {};
}

/// The status in a sentence: what it means (core/status.hpp's table) and why this run got it.
std::string status_paragraph(const std::string& status, const Json& summary, const std::optional<Scenario>& scenario) {
  const std::string_view meaning = status_meaning(status);
  const std::string reason = status_reason(status, summary, scenario);
  return "<p class=\"status\"><b" + status_class(Json(status)) + ">" + html_escape(status) + "</b>: " +
         html_escape(meaning.empty() ? std::string("a status this page does not know") : std::string(meaning)) + "." +
         (reason.empty() ? "" : " This run: " + html_escape(reason)) + "</p>\n";
}

/// The descriptions of the statuses `names` (those a table shows), once each.
std::string status_legend(const std::vector<std::string>& names) {
  std::string out = "<table class=\"legend\"><tr><th class=\"k\">status</th><th class=\"k\">meaning</th></tr>\n";
  std::set<std::string> seen;
  for (const std::string& name : names)
    if (seen.insert(name).second)
      out += "<tr><td class=\"k\">" + html_escape(name) + "</td><td class=\"doc\">" +
             html_escape(std::string(status_meaning(name))) + "</td></tr>\n";
  return out + "</table>\n";
}

/// The scenario: in words, the table of the parts in use, and in full with the rest
/// collapsed; or the note why there is none.
std::string scenario_section(const ReportPage& page) {
  if (!page.scenario) return "<p class=\"note\"><b>No scenario.</b> " + html_escape(page.scenario_note) + "</p>\n";
  const Scenario& s = *page.scenario;
  std::string out = "<p class=\"words\">" + html_escape(scenario_in_words(s, page.scenario_use)) + "</p>\n";
  out += "<table class=\"scenario\"><tr><th class=\"k\">part</th><th class=\"k\">in use</th></tr>\n";
  for (const ScenarioRow& row : scenario_rows(s, page.scenario_use))
    out += "<tr><td class=\"k\">" + html_escape(row.part) + "</td><td class=\"doc\">" + html_escape(row.setting) +
           "</td></tr>\n";
  out += "</table>\n";
  return out;
}

/// The resolved scenario in full (manifest.json's `scenario`), the parts not in use collapsed.
std::string scenario_full(const ReportPage& page) {
  if (!page.scenario) return {};
  return "<h2>The scenario in full</h2>\n<p class=\"sub\">The resolved scenario of manifest.json: the parts in use "
         "open, the others (other vessel models and path types, controller sections its type does not read, sea "
         "channels that do not act) collapsed. Values in SI as the file has them; angles also in degrees.</p>\n" +
         scenario_details_html(*page.scenario, page.scenario_use);
}

/// The unit a manoeuvre key carries in its name (study/manoeuvre_summary.hpp: metres,
/// seconds, degrees, degrees per second): "_deg_s" °/s, "_m_s" m/s, "_deg" °, "_s" s, "_m" m.
std::string unit_of_suffix(std::string_view key) {
  for (const auto& [suffix, unit] : {std::pair{"_deg_s", "°/s"}, std::pair{"_m_s", "m/s"}, std::pair{"_n_m", "N m"},
                                     std::pair{"_deg", "°"}, std::pair{"_s", "s"}, std::pair{"_m", "m"}})
    if (key.ends_with(suffix)) return unit;
  return "";
}

/// manoeuvre.json: the trial in words, its settings and its indices with their labels.
std::string manoeuvre_tables(const ReportPage& page) {
  const Json& d = page.data;
  const auto label_of = [&](const std::string& key) -> std::pair<std::string, std::string> {
    for (const ReportKeyLabel& l : page.key_labels)
      if (l.key == key) return {l.label, l.unit};
    return {"", unit_of_suffix(key)};
  };
  std::string out =
      "<h2>The trial</h2>\n<table><tr><th class=\"k\">setting</th><th>value</th><th class=\"k\">unit"
      "</th></tr>\n";
  if (d.is_object())
    for (const auto& [key, value] : d.items())
      if (key != "indices" && key != "definitions" && key != "steps")
        out += "<tr><td class=\"k\">" + html_escape(key) + "</td><td>" + html_escape(cell(value)) +
               "</td><td class=\"k\">" + html_escape(unit_of_suffix(key)) + "</td></tr>\n";
  out += "</table>\n";
  if (const Json& defs = member_or_null(d, "definitions"); defs.is_string())
    out += "<p class=\"sub\">" + html_escape(defs.get<std::string>()) + "</p>\n";
  const auto index_table = [&](const Json& indices) {
    std::string t =
        "<table><tr><th class=\"k\">index</th><th class=\"k\">meaning</th><th>value</th><th class=\"k\">"
        "unit</th></tr>\n";
    for (const auto& [key, value] : indices.items()) {
      if (!value.is_primitive()) continue;
      const auto [label, unit] = label_of(key);
      t += "<tr><td class=\"k\">" + html_escape(key) + "</td><td class=\"doc\">" + html_escape(label) + "</td><td>" +
           html_escape(cell(value)) + "</td><td class=\"k\">" + html_escape(unit) + "</td></tr>\n";
    }
    return t + "</table>\n";
  };
  const Json& indices = member_or_null(d, "indices");
  if (indices.is_object()) {
    out += "<h2>Indices</h2>\n" + index_table(indices);
    if (const Json& steps = member_or_null(indices, "steps"); steps.is_array())
      for (std::size_t i = 0; i < steps.size(); ++i)
        if (steps[i].is_object()) out += "<h3>Step " + std::to_string(i + 1) + "</h3>\n" + index_table(steps[i]);
  }
  return out;
}

/// identification.json: the fitted parameters with their uncertainty, then the fit.
std::string identify_tables(const ReportPage& page) {
  const Json& d = page.data;
  const bool rudder = !page.scenario || page.scenario->vessel.yaw_input().is_angle;
  const std::string input_unit =
      page.scenario ? std::string(page.scenario->vessel.yaw_input().unit) : std::string("rad");
  std::string out =
      "<h2>The identified model</h2>\n<p class=\"words\">The nonlinear Nomoto model (model.md M60) "
      "fitted to a zig-zag of the vessel: " +
      html_escape(cell(member_or_null(d, "formulation"))) +
      ".</p>\n<table><tr><th class=\"k\">parameter</th><th>value</th><th class=\"k\">unit</th>"
      "<th>standard error</th><th>95 % interval</th><th class=\"k\">fitted</th></tr>\n";
  const std::array<std::pair<const char*, std::string>, 4> parameters{
      std::pair{"K", rudder ? std::string("1/s") : "rad/(s " + input_unit + ")"}, std::pair{"T", std::string("s")},
      std::pair{"alpha", std::string("s²")}, std::pair{"rudder_offset", rudder ? std::string("°") : input_unit}};
  for (const auto& [name, unit] : parameters) {
    const Json& p = member_or_null(d, name);
    if (!p.is_object()) continue;
    // The rudder offset [rad] in degrees, as the other angles of the page.
    const double scale = std::string_view(name) == "rudder_offset" && rudder ? 180.0 / std::numbers::pi : 1.0;
    const auto scaled = [&](const char* key) {
      const Json& v = member_or_null(p, key);
      return v.is_number() && std::isfinite(v.get<double>()) ? format_short(v.get<double>() * scale, 6)
                                                             : std::string("n/a");
    };
    out += "<tr><td class=\"k\">" + html_escape(name) + "</td><td>" + scaled("value") + "</td><td class=\"k\">" +
           html_escape(unit) + "</td><td>" + scaled("standard_error") + "</td><td>[" + scaled("ci95_low") + ", " +
           scaled("ci95_high") + "]</td><td class=\"k\">" + html_escape(cell(member_or_null(p, "fitted"))) +
           "</td></tr>\n";
  }
  out +=
      "</table>\n<h2>The fit</h2>\n<table><tr><th class=\"k\">key</th><th>value</th><th class=\"k\">unit</th>"
      "</tr>\n";
  if (d.is_object())
    for (const auto& [key, value] : d.items())
      if (value.is_primitive() && key != "formulation" && key != "warning")
        out += "<tr><td class=\"k\">" + html_escape(key) + "</td><td>" + html_escape(cell(value)) +
               "</td><td class=\"k\">" + html_escape(key.ends_with("_rad_s") ? "rad/s" : unit_of_suffix(key)) +
               "</td></tr>\n";
  out += "</table>\n";
  const Json& converged = member_or_null(d, "converged");
  out +=
      "<p class=\"status\"><b" + std::string(converged == Json(true) ? " class=\"good\"" : " class=\"bad\"") + ">" +
      (converged == Json(true) ? "converged" : "not converged") + "</b>: " +
      (converged == Json(true) ? "the fit's iterations met their tolerance; the model.yaml fragment holds the design "
                                 "model"
                               : "the fit stopped before its tolerance; treat the parameters with caution") +
      ".</p>\n";
  if (const Json& invalid = member_or_null(d, "invalid_model"); invalid.is_string())
    out += "<p class=\"note\"><b>No design model:</b> " + html_escape(invalid.get<std::string>()) + "</p>\n";
  if (const Json& warning = member_or_null(d, "warning"); warning.is_string() && !warning.get<std::string>().empty())
    out += "<p class=\"note\"><b>Warning:</b> " + html_escape(warning.get<std::string>()) + "</p>\n";
  return out;
}

const char* const kStyle = R"(
body{font:15px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,Helvetica,Arial,sans-serif;margin:0;color:#1d2430;background:#f4f6f9}
main{max-width:1180px;margin:0 auto;padding:24px 28px 48px}
h1{font-size:26px;margin:0 0 4px}h2{font-size:19px;margin:32px 0 10px;border-bottom:2px solid #d6dde8;padding-bottom:4px}
h3{font-size:16px;margin:20px 0 8px}
.sub{color:#5b6676;margin:0 0 18px}
.cards{display:flex;flex-wrap:wrap;gap:12px;margin:14px 0}
.card{background:#fff;border:1px solid #d6dde8;border-radius:8px;padding:10px 16px;min-width:150px}
.card b{display:block;font-size:20px}.card span{color:#5b6676;font-size:13px}
figure{background:#fff;border:1px solid #d6dde8;border-radius:8px;margin:14px 0;padding:10px}
figure img{display:block;width:100%;height:auto}
figcaption{color:#5b6676;font-size:13px;margin-top:6px}
.missing{background:#fff7e6;border-color:#f0c36d;padding:14px}
table{border-collapse:collapse;background:#fff;margin:8px 0 16px;font-variant-numeric:tabular-nums}
th,td{border:1px solid #d6dde8;padding:4px 10px;text-align:right;vertical-align:top;white-space:nowrap}
th{background:#e9eef5}td.k,th.k{text-align:left}td.doc{text-align:left;color:#5b6676;font-size:13px;white-space:normal}
.scroll{overflow-x:auto}
.good{color:#17703a;font-weight:600}.meh{color:#8a6100;font-weight:600}.bad{color:#b3261e;font-weight:600}
details{background:#fff;border:1px solid #d6dde8;border-radius:8px;padding:8px 14px;margin:10px 0}
summary{cursor:pointer;font-weight:600}
pre{white-space:pre-wrap;word-break:break-all;font-size:12.5px;margin:8px 0 0}
footer{color:#8390a2;font-size:12px;margin-top:40px}
.words{font-size:16px;background:#fff;border-left:4px solid #6b8cc7;padding:10px 14px;margin:10px 0}
.status{background:#fff;border:1px solid #d6dde8;border-radius:8px;padding:10px 14px}
.note{background:#fff7e6;border:1px solid #f0c36d;border-radius:8px;padding:10px 14px}
details.scenario details{margin-left:14px}details.scenario:not([open])>summary{color:#8390a2;font-weight:400}
)";

/// The route's pieces and corners (summary.json's or each controller's `route`, M86-M87) as
/// two tables: a row per piece and run, and a row per corner with a column of overshoot per
/// run. The files are data: anything not shaped as trackline writes it is shown as it is or
/// left out, never trusted.
std::string route_tables(const std::vector<std::pair<std::string, const Json*>>& runs) {
  const auto member = [](const Json& object, const char* key) -> const Json* {
    return object.is_object() && object.contains(key) ? &object.at(key) : nullptr;
  };
  std::string pieces;
  std::size_t most = 0;
  for (const auto& [name, route] : runs)
    if (const Json* p = member(*route, "pieces"); p != nullptr && p->is_array()) most = std::max(most, p->size());
  for (std::size_t i = 0; i < most; ++i)
    for (const auto& [name, route] : runs) {
      const Json* list = member(*route, "pieces");
      if (list == nullptr || !list->is_array() || i >= list->size()) continue;
      const Json& p = (*list)[i];
      const auto field = [&](const char* key) {
        const Json* v = member(p, key);
        return v ? cell(*v) : std::string();
      };
      const std::string kind = field("kind");
      const std::string label = kind == "leg"
                                    ? "leg " + field("index") + " (WP" + field("from") + " → WP" + field("to") + ")"
                                : kind == "turn" ? "turn at WP" + field("from")
                                                 : kind + " " + field("index");
      pieces += "<tr><td class=\"k\">" + html_escape(label) + "</td><td class=\"k\">" + html_escape(name) +
                "</td><td>" + html_escape(field("duration")) + "</td><td>" + html_escape(field("iae_y")) + "</td><td>" +
                html_escape(field("rms_y")) + "</td><td>" + html_escape(field("max_abs_y")) + "</td></tr>\n";
    }
  if (pieces.empty()) return {};
  std::string out =
      "<h2>Per piece of the route</h2>\n<div class=\"scroll\"><table><tr><th class=\"k\">piece</th>"
      "<th class=\"k\">run</th><th>time [s]</th><th>IAE y [m s]</th><th>RMS y [m]</th><th>max |y| [m]</th>"
      "</tr>\n" +
      pieces + "</table></div>\n";
  const Json* first = member(*runs.front().second, "corners");
  if (first == nullptr || !first->is_array() || first->empty()) return out;
  out +=
      "<h2>Overshoot after each corner [m]</h2>\n<div class=\"scroll\"><table><tr><th class=\"k\">corner</th>"
      "<th>turn [deg]</th>";
  for (const auto& [name, route] : runs) out += "<th>" + html_escape(name) + "</th>";
  out += "</tr>\n";
  for (std::size_t i = 0; i < first->size(); ++i) {
    const Json& c = (*first)[i];
    const Json* turn = member(c, "turn");
    const Json* waypoint = member(c, "waypoint");
    out += "<tr><td class=\"k\">WP" + html_escape(waypoint ? cell(*waypoint) : std::string()) + "</td><td>" +
           html_escape(turn && turn->is_number() ? format_short(turn->get<double>() * 180.0 / std::numbers::pi, 4)
                                                 : std::string()) +
           "</td>";
    for (const auto& [name, route] : runs) {
      const Json* list = member(*route, "corners");
      const Json* overshoot = list && list->is_array() && i < list->size() ? member((*list)[i], "overshoot") : nullptr;
      out += "<td>" + html_escape(overshoot ? cell(*overshoot) : std::string()) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table></div>\n";
}

/// The run's summary as cards (status, the ITAE of w_e, steps) and a table of every key.
std::string run_tables(const Json& summary) {
  std::string out = "<div class=\"cards\">";
  const auto card = [&](const std::string& key, const std::string& label) {
    if (!summary.is_object() || !summary.contains(key)) return;
    const Json& v = summary.at(key);
    const auto [shown, u] = human_value(key, v);
    out += "<div class=\"card\"><b" + (key == "status" ? status_class(v) : std::string()) + ">" + html_escape(shown) +
           (u.empty() ? "" : " <small>" + html_escape(u) + "</small>") + "</b><span>" + html_escape(label) +
           "</span></div>";
  };
  card("status", "status");
  card("itae_we", "ITAE of w_e");
  card("tail_max_abs_y", "max |y| over the last 10 %");
  // The summary's key of the largest yaw input, whichever vessel's it is.
  for (const YawInput& input : registered_yaw_inputs())
    if (summary.is_object() && summary.contains(input.key("max_abs_rudder"))) {
      card(input.key("max_abs_rudder"), "max |" + std::string(input.short_name) + "|");
      break;
    }
  out += "</div>\n<h2>Summary</h2>\n<table><tr><th class=\"k\">key</th><th>value</th><th class=\"k\">unit</th>"
         "<th class=\"k\">meaning</th></tr>\n";
  if (summary.is_object())
    for (const auto& [key, value] : summary.items())
      if (key != "route") {  // its own tables, below
        const auto [shown, unit] = human_value(key, value);
        out += "<tr><td class=\"k\">" + html_escape(key) + "</td><td" + (key == "status" ? status_class(value) : "") +
               ">" + html_escape(shown) + "</td><td class=\"k\">" + html_escape(unit) + "</td><td class=\"doc\">" +
               html_escape(doc_of(key)) + "</td></tr>\n";
      }
  out += "</table>\n";
  if (summary.is_object() && summary.contains("route")) out += route_tables({{"run", &summary.at("route")}});
  return out;
}

/// compare: each controller's status with its meaning and why.
std::string compare_statuses(const Json& controllers, const std::optional<Scenario>& scenario) {
  std::string out =
      "<h2>Status of each controller</h2>\n<table><tr><th class=\"k\">controller</th><th class=\"k\">"
      "status</th><th class=\"k\">why</th></tr>\n";
  std::vector<std::string> names;
  for (const auto& [name, record] : controllers.items()) {
    const Json& status = member_or_null(record, "status");
    if (!status.is_string()) continue;
    names.push_back(status.get<std::string>());
    out += "<tr><td class=\"k\">" + html_escape(name) + "</td><td class=\"k\"" + status_class(status).substr(0) + ">" +
           html_escape(names.back()) + "</td><td class=\"doc\">" +
           html_escape(status_reason(names.back(), record, scenario)) + "</td></tr>\n";
  }
  return out + "</table>\n" + status_legend(names);
}

/// compare: one column per controller, one row per key of the records (first seen order).
std::string compare_tables(const Json& results, const std::optional<Scenario>& scenario) {
  const Json& controllers = results.contains("controllers") ? results.at("controllers") : Json::object();
  std::vector<std::string> keys;
  std::set<std::string> seen{"display_name", "csv", "route"};
  for (const auto& [name, record] : controllers.items())
    if (record.is_object())
      for (const auto& [key, value] : record.items())
        if (seen.insert(key).second) keys.push_back(key);
  std::string out = "<h2>Controllers compared</h2>\n<div class=\"scroll\"><table><tr><th class=\"k\">metric</th>"
                    "<th class=\"k\">unit</th>";
  for (const auto& [name, record] : controllers.items()) {
    const std::string shown =
        record.is_object() && record.contains("display_name") ? cell(record.at("display_name")) : name;
    out += "<th>" + html_escape(shown) + "</th>";
  }
  out += "<th class=\"k\">meaning</th></tr>\n";
  for (const std::string& key : keys) {
    out += "<tr><td class=\"k\" title=\"" + html_escape(doc_of(key)) + "\">" + html_escape(key) +
           "</td><td class=\"k\">" + html_escape(human_value(key, Json(0.0)).second) + "</td>";
    for (const auto& [name, record] : controllers.items()) {
      const bool has = record.is_object() && record.contains(key);
      out += "<td" + (has && key == "status" ? status_class(record.at(key)) : std::string()) + ">" +
             (has ? html_escape(human_value(key, record.at(key)).first) : "") + "</td>";
    }
    out += "<td class=\"doc\">" + html_escape(doc_of(key)) + "</td></tr>\n";
  }
  out += "</table></div>\n";
  out += compare_statuses(controllers, scenario);
  std::vector<std::pair<std::string, const Json*>> routes;
  for (const auto& [name, record] : controllers.items())
    if (record.is_object() && record.contains("route")) routes.emplace_back(name, &record.at("route"));
  if (!routes.empty()) out += route_tables(routes);
  return out;
}

/// sweep: runs and failures per controller, each metric's statistics per controller.
std::string sweep_tables(const ReportPage& page) {
  const Json& summary = page.data;
  const Json& controllers = summary.contains("controllers") ? summary.at("controllers") : Json::object();
  std::string out = "<h2>Runs per controller</h2>\n<table><tr><th class=\"k\">controller</th><th>runs</th>"
                    "<th>failed</th>";
  std::vector<std::string> statuses;
  for (const auto& [name, c] : controllers.items())
    if (c.is_object() && c.contains("status") && c.at("status").is_object()) {
      for (const auto& [s, n] : c.at("status").items()) statuses.push_back(s);
      break;
    }
  for (const std::string& s : statuses) out += "<th>" + html_escape(s) + "</th>";
  out += "</tr>\n";
  const auto get = [](const Json& j, const std::string& key) { return j.is_object() && j.contains(key) ? j.at(key) : Json(); };
  for (const auto& [name, c] : controllers.items()) {
    out += "<tr><td class=\"k\">" + html_escape(name) + "</td><td>" + html_escape(cell(get(c, "runs"))) +
           "</td><td" + (get(c, "failed").is_number() && get(c, "failed").get<double>() > 0 ? " class=\"bad\"" : "") +
           ">" + html_escape(cell(get(c, "failed"))) + "</td>";
    for (const std::string& s : statuses) out += "<td>" + html_escape(cell(get(get(c, "status"), s))) + "</td>";
    out += "</tr>\n";
  }
  out += "</table>\n" + status_legend(statuses);
  if (summary.contains("statistics") && summary.at("statistics").is_string())
    out += "<p class=\"sub\">Statistics " + html_escape(summary.at("statistics").get<std::string>()) + ".</p>\n";
  for (const auto& [name, c] : controllers.items()) {
    const Json metrics = get(c, "metrics");
    if (!metrics.is_object() || metrics.empty()) continue;
    out += "<h3>" + html_escape(name) + "</h3>\n<div class=\"scroll\"><table><tr><th class=\"k\">metric</th>"
           "<th class=\"k\">unit</th>";
    // Not `columns`: csv.cpp's file-local list of that name shares this unit in a unity build.
    std::vector<std::string> statistic_columns;
    for (const auto& [metric_name, stats] : metrics.items())
      if (stats.is_object()) {
        for (const auto& [k, v] : stats.items()) statistic_columns.push_back(k);
        break;
      }
    for (const std::string& k : statistic_columns) out += "<th>" + html_escape(k) + "</th>";
    out += "<th class=\"k\">meaning</th></tr>\n";
    for (const auto& [metric_name, stats] : metrics.items()) {
      out += "<tr><td class=\"k\" title=\"" + html_escape(doc_of(metric_name)) + "\">" + html_escape(metric_name) +
             "</td><td class=\"k\">" + html_escape(human_value(metric_name, Json(0.0)).second) + "</td>";
      for (const std::string& k : statistic_columns)
        out += "<td>" + html_escape(human_value(metric_name, get(stats, k)).first) + "</td>";
      out += "<td class=\"doc\">" + html_escape(doc_of(metric_name)) + "</td></tr>\n";
    }
    out += "</table></div>\n";
  }
  if (!page.cases.empty()) {
    out += "<h2>Cases</h2>\n<p class=\"sub\">The first " + std::to_string(page.cases.size() - 1) + " of " +
           std::to_string(page.case_rows) + " rows of cases.csv.</p>\n<div class=\"scroll\"><table>";
    for (std::size_t r = 0; r < page.cases.size(); ++r) {
      out += "<tr>";
      for (const std::string& v : page.cases[r]) out += (r == 0 ? "<th>" : "<td>") + html_escape(v) + (r == 0 ? "</th>" : "</td>");
      out += "</tr>\n";
    }
    out += "</table></div>\n";
  }
  return out;
}

std::string figure_caption(ReportKind kind, const std::string& name) {
  // A trial's figures (app/manoeuvre.cpp): the track and the time series of that trial.
  if (kind == ReportKind::manoeuvre) {
    if (name == "track") return "track.svg: the vessel's track in the plane (east to the right, north up)";
    if (name == "signals")
      return "signals.svg: the heading change, the yaw rate, the speed and the yaw input over time (angles in "
             "degrees)";
    if (name == "zigzag") return "zigzag.svg: the heading change and the rudder angle (or yaw input) over time (degrees)";
    if (name == "heading") return "heading.svg: the heading, the reference model and the command (degrees)";
    return name + ".svg";
  }
  if (name == "route")
    return "route.svg: the path, the waypoints and the track in the plane (east to the right, north up)";
  if (name == "signals")
    return "signals.svg: w_e, the cross-track error, heading and course, speed (a ship's) and the rudder over time "
           "(angles in degrees)";
  if (name == "itae") return "itae.svg: the distribution of the ITAE of w_e per controller";
  return name + ".svg";
}

}  // namespace

std::string html_report(const ReportPage& page) {
  const Json& d = page.data;
  const auto text = [&](const char* key) {
    return d.is_object() && d.contains(key) && d.at(key).is_string() ? d.at(key).get<std::string>() : std::string();
  };
  std::string title;
  std::string subtitle;
  switch (page.kind) {
    case ReportKind::run:
      title = "Run: " + text("scenario");
      subtitle = "controller " + text("controller") + ", status " + text("status");
      break;
    case ReportKind::compare:
      title = "Compare: " + text("scenario");
      subtitle = std::to_string(d.is_object() && d.contains("controllers") ? d.at("controllers").size() : 0) +
                 " controllers on one scenario";
      break;
    case ReportKind::sweep:
      title = "Sweep " + text("spec_hash");
      subtitle = (d.is_object() && d.contains("cases") ? cell(d.at("cases")) : std::string("?")) + " cases x " +
                 std::to_string(d.is_object() && d.contains("controllers") ? d.at("controllers").size() : 0) +
                 " controllers";
      break;
    case ReportKind::manoeuvre:
      title = "Manoeuvre: " + text("manoeuvre") + ", " + text("scenario");
      subtitle = "vessel " + text("vessel");
      break;
    case ReportKind::identify:
      title = "Identify: " + (page.scenario ? page.scenario->name : std::string("a Nomoto model"));
      subtitle =
          "the Nomoto model of " +
          (page.scenario ? "vessel " + std::string(to_string(page.scenario->vessel.type)) : std::string("the vessel")) +
          " from a " + cell(member_or_null(d, "manoeuvre")) + " zig-zag";
      break;
  }
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"" +
      std::string(report_content_security_policy) +
      "\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>trackline: " +
      html_escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<main>\n<h1>" +
      html_escape(title) + "</h1>\n<p class=\"sub\">" + html_escape(subtitle) + " &middot; <code>" +
      html_escape(page.directory) + "</code></p>\n";
  out += "<h2>Scenario</h2>\n" + scenario_section(page);
  switch (page.kind) {
    case ReportKind::run:
      if (const Json& status = member_or_null(d, "status"); status.is_string())
        out += status_paragraph(status.get<std::string>(), d, page.scenario);
      out += run_tables(d);
      break;
    case ReportKind::compare:
      out += compare_tables(d, page.scenario);
      break;
    case ReportKind::sweep: break;
    case ReportKind::manoeuvre:
      out += manoeuvre_tables(page);
      break;
    case ReportKind::identify:
      out += identify_tables(page);
      break;
  }
  if (!page.figures.empty()) out += "<h2>Figures</h2>\n";
  for (std::size_t i = 0; i < page.figures.size(); ++i) {
    const ReportFigure& f = page.figures[i];
    if (f.svg.empty()) {
      out += "<figure class=\"missing\"><b>" + html_escape(f.name) + ": no figure.</b> " + html_escape(f.note) +
             "</figure>\n";
      continue;
    }
    // An image, not inline SVG: whatever the file holds, it can neither run nor load anything.
    out += "<figure id=\"figure-" + html_escape(f.name) + "\">\n<img src=\"" + svg_data_uri(f.svg) + "\" alt=\"" +
           html_escape(f.name) + " figure\">\n<figcaption>" + html_escape(figure_caption(page.kind, f.name)) +
           (f.note.empty() ? "" : " (" + html_escape(f.note) + ")") + "</figcaption></figure>\n";
  }
  if (page.kind == ReportKind::sweep) out += sweep_tables(page);
  out += scenario_full(page);
  if (page.manifest) {
    std::string shown = *page.manifest;
    const Json parsed = Json::parse(shown, nullptr, false);
    if (!parsed.is_discarded()) shown = json_text(parsed);
    out += "<h2>Provenance</h2>\n<details><summary>manifest.json</summary>\n<pre>" + html_escape(shown) +
           "</pre>\n</details>\n";
  }
  out += "<footer>Written by trackline report. Self-contained: no script and no external resource.</footer>\n"
         "</main>\n</body>\n</html>\n";
  return out;
}

}  // namespace trackline::io
