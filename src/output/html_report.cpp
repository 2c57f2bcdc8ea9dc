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
#include "trackline/metrics/metrics.hpp"
#include "trackline/output/report.hpp"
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
    const std::string u = unit_of(key);
    out += "<div class=\"card\"><b" + (key == "status" ? status_class(v) : std::string()) + ">" +
           html_escape(cell(v)) + (u.empty() ? "" : " <small>" + html_escape(u) + "</small>") + "</b><span>" +
           html_escape(label) + "</span></div>";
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
      if (key != "route")  // its own tables, below
        out += "<tr><td class=\"k\">" + html_escape(key) + "</td><td" + (key == "status" ? status_class(value) : "") +
               ">" + html_escape(cell(value)) + "</td><td class=\"k\">" + html_escape(unit_of(key)) +
               "</td><td class=\"doc\">" + html_escape(doc_of(key)) + "</td></tr>\n";
  out += "</table>\n";
  if (summary.is_object() && summary.contains("route")) out += route_tables({{"run", &summary.at("route")}});
  return out;
}

/// compare: one column per controller, one row per key of the records (first seen order).
std::string compare_tables(const Json& results) {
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
  out += "</tr>\n";
  for (const std::string& key : keys) {
    out += "<tr><td class=\"k\" title=\"" + html_escape(doc_of(key)) + "\">" + html_escape(key) +
           "</td><td class=\"k\">" + html_escape(unit_of(key)) + "</td>";
    for (const auto& [name, record] : controllers.items()) {
      const bool has = record.is_object() && record.contains(key);
      out += "<td" + (has && key == "status" ? status_class(record.at(key)) : std::string()) + ">" +
             (has ? html_escape(cell(record.at(key))) : "") + "</td>";
    }
    out += "</tr>\n";
  }
  out += "</table></div>\n";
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
  out += "</table>\n";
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
    out += "</tr>\n";
    for (const auto& [metric_name, stats] : metrics.items()) {
      out += "<tr><td class=\"k\" title=\"" + html_escape(doc_of(metric_name)) + "\">" + html_escape(metric_name) +
             "</td><td class=\"k\">" + html_escape(unit_of(metric_name)) + "</td>";
      for (const std::string& k : statistic_columns) out += "<td>" + html_escape(cell(get(stats, k))) + "</td>";
      out += "</tr>\n";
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

std::string figure_caption(const std::string& name) {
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
  switch (page.kind) {
    case ReportKind::run: out += run_tables(d); break;
    case ReportKind::compare: out += compare_tables(d); break;
    case ReportKind::sweep: break;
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
           html_escape(f.name) + " figure\">\n<figcaption>" + html_escape(figure_caption(f.name)) +
           (f.note.empty() ? "" : " (" + html_escape(f.note) + ")") + "</figcaption></figure>\n";
  }
  if (page.kind == ReportKind::sweep) out += sweep_tables(page);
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
