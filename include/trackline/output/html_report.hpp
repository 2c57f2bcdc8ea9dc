#pragma once
/// @file
/// `trackline report`'s page: one self-contained HTML file for a run, compare, sweep, manoeuvre
/// or identify directory, with the scenario in words, its figures as SVG images (data: URIs),
/// its metrics as tables and its manifest. No script, no external resource (fonts, styles, images are all in the page), and
/// a Content-Security-Policy that forbids both. Reading the directory is the CLI's part
/// (app/report.cpp); this builds the text from what it read.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/output/json.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// What wrote the directory.
enum class ReportKind { run, compare, sweep, manoeuvre, identify };

/// The label and unit of a key of the directory's summary that the page cannot derive from a
/// field table (a manoeuvre's indices: study/manoeuvre_summary.hpp's rows).
struct ReportKeyLabel {
  std::string key;    ///< as the JSON spells it: "first_overshoot_deg"
  std::string label;  ///< "first overshoot angle"
  std::string unit;   ///< "°"
};

/// One figure of the page.
struct ReportFigure {
  std::string name;  ///< file stem: "route", "signals", "itae"
  std::string svg;   ///< the SVG text, shown as an image (svg_data_uri); empty when there is none
  std::string note;  ///< why there is no SVG (shown in its place), or a remark under it
};

/// Everything the page shows.
struct ReportPage {
  ReportKind kind = ReportKind::run;
  std::string directory;  ///< as the user named it, for the title
  Json data;              ///< summary.json (run, sweep) or results.json (compare)
  std::vector<ReportFigure> figures;
  /// sweep: the header and the first rows of cases.csv (empty when there is none).
  std::vector<std::vector<std::string>> cases;
  std::size_t case_rows = 0;             ///< sweep: all data rows of cases.csv
  std::optional<std::string> manifest;   ///< manifest.json's text, when the directory has one
  /// The resolved scenario that manifest.json's `scenario` holds, read by the strict scenario
  /// reader from that text (nothing it names is opened); empty when there is none or it was
  /// refused, and then `scenario_note` says why.
  std::optional<Scenario> scenario;
  /// What the scenario was read for: a closed loop (run, compare, sweep) or the vessel alone
  /// (manoeuvre, identify: their path and controller are not used).
  ScenarioUse scenario_use = ScenarioUse::closed_loop;
  std::string scenario_note;               ///< why the page shows no scenario (empty when it shows one)
  std::vector<ReportKeyLabel> key_labels;  ///< manoeuvre: its indices' labels and units
};

/// `text` with &, <, >, " and ' as character references.
[[nodiscard]] std::string html_escape(std::string_view text);

/// `bytes` in base64 (RFC 4648, with padding): the alphabet A-Z a-z 0-9 + / and =, none of
/// which means anything to HTML inside an attribute value.
[[nodiscard]] std::string base64(std::string_view bytes);

/// An SVG as a `data:image/svg+xml;base64,...` URI for an <img>. A browser renders an SVG
/// image in its secure mode: no script runs, no event handler fires, no link can be followed
/// and nothing is loaded (no external image, font or style sheet), whatever the SVG holds;
/// and base64 text cannot end the attribute or the element. So the SVG is embedded as it is,
/// without a sanitiser to get right (docs/reliability.md, section 15).
[[nodiscard]] std::string svg_data_uri(std::string_view svg);

/// The Content-Security-Policy of the page, a second line of defence should an element ever
/// slip in that would load or run something: nothing from anywhere but images from data:
/// URIs and the page's own <style>.
inline constexpr std::string_view report_content_security_policy =
    "default-src 'none'; img-src data:; style-src 'unsafe-inline'";

/// The page: a title and what was run, the scenario in words, as a table of the parts in use
/// and in full (output/report_scenario.hpp), the status explained, the figures, the tables (run: every summary key with
/// its unit; compare: one column per controller; sweep: runs and failures per controller,
/// then per controller a table of each metric's statistics, then the first cases), and the
/// manifest pretty-printed in a <details> element when there is one. Keys the page does not
/// know are shown as they are, so a newer summary still renders.
[[nodiscard]] std::string html_report(const ReportPage& page);

}  // namespace trackline::io
