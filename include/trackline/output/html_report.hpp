#pragma once
/// @file
/// `trackline report`'s page: one self-contained HTML file for a run, compare or sweep
/// directory, with its figures as inline SVG, its metrics as tables and its manifest. No
/// script, no external resource (fonts, styles, images are all in the page). Reading the
/// directory is the CLI's part (app/report.cpp); this builds the text from what it read.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/output/json.hpp"

namespace trackline::io {

/// What wrote the directory.
enum class ReportKind { run, compare, sweep };

/// One figure of the page.
struct ReportFigure {
  std::string name;  ///< file stem: "route", "signals", "itae"
  std::string svg;   ///< gnuplot's SVG text; empty when there is none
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
};

/// `text` with &, <, >, " and ' as character references.
[[nodiscard]] std::string html_escape(std::string_view text);

/// gnuplot's SVG made fit to sit inside an HTML page: the XML prolog and doctype before
/// `<svg` dropped, and every id (and each reference to one: '#id', "#id", url(#id)) prefixed
/// with `id_prefix`, so that two figures' point markers (gnuplot names them alike) do not
/// collide.
/// @return empty if the text has no `<svg` element.
[[nodiscard]] std::string inline_svg(std::string_view svg, std::string_view id_prefix);

/// The page: a title and what was run, the figures, the tables (run: every summary key with
/// its unit; compare: one column per controller; sweep: runs and failures per controller,
/// then per controller a table of each metric's statistics, then the first cases), and the
/// manifest pretty-printed in a <details> element when there is one. Keys the page does not
/// know are shown as they are, so a newer summary still renders.
[[nodiscard]] std::string html_report(const ReportPage& page);

}  // namespace trackline::io
