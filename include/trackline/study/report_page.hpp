#pragma once
/// @file
/// The page of `trackline report DIR` (and trackline.report in Python): one self-contained
/// HTML page for a directory that `trackline run`, `compare` or `sweep` (or merge) wrote. The
/// directory is data and never code: nothing in it is run, only its regular files are read,
/// each by a bounded reader, and a figure is shown only when the manifest records its SHA-256.
/// The page itself is io::html_report (output/html_report.hpp).

#include <filesystem>
#include <vector>

#include "trackline/output/html_report.hpp"

namespace trackline::io {

/// What write_report wrote.
struct WrittenReport {
  std::filesystem::path file;         ///< the page written
  std::vector<ReportFigure> figures;  ///< each figure: its SVG, or the note why it is not shown
  bool manifest = false;              ///< the page shows DIR/manifest.json
};

/// Reads `dir` and writes its page to `out` (empty: DIR/report.html), whole or not at all,
/// after claiming `dir` (output/atomic_file.hpp: not while a run writes into it).
/// @throws InputError if DIR is missing, not a trackline output directory, or a file in it is
/// not a regular file or too large; ScenarioError naming the file, line and column if its
/// summary.json, results.json or manifest.json is malformed.
[[nodiscard]] WrittenReport write_report(const std::filesystem::path& dir, bool no_figures,
                                         const std::filesystem::path& out = {});

}  // namespace trackline::io
