/// @file
/// `trackline report DIR`: one self-contained HTML page, DIR/report.html, for a directory
/// that `trackline run`, `compare` or `sweep` (or merge) wrote: its figures as images, its
/// metrics as tables, its manifest. This file reads the directory, which is data and never
/// code: nothing in it is run, only its regular files are read, and a figure is shown only
/// when the manifest records its SHA-256. The page itself is io::html_report
/// (output/html_report.hpp).

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "trackline/output/html_report.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

/// The command line of `trackline report`.
struct ReportOptions {
  std::string dir;
  bool no_figures = false;
};

/// Files larger than this are not trackline's: gnuplot's SVGs are a few hundred kB, and a
/// cases.csv is shown by its first 20 cases (a million cases are ~150 MB). The JSON files
/// have the limits of the strict JSON reader (scenario/json_reader.hpp).
constexpr std::uintmax_t kMaxSvg = std::uintmax_t{32} << 20;
constexpr std::uintmax_t kMaxCasesCsv = std::uintmax_t{256} << 20;

/// `file`'s text parsed as JSON, by the one strict JSON reader.
/// @throws InputError if it cannot be read; ScenarioError naming it, with the line and
/// column, if it is not JSON, too large, too deep or has a key twice.
io::Json read_json(const fs::path& file, std::string_view what) {
  return io::detail::read_json_file(file, what, io::detail::summary_json_limits, nullptr,
                                    io::detail::FileKinds::regular_only);
}

bool is_object_with(const io::Json& j, const char* key) { return j.is_object() && j.contains(key); }

/// The kind of the directory and its summary (results.json for compare).
/// @throws InputError if DIR is missing or holds neither file; ScenarioError if the file
/// is malformed or is neither kind's.
std::pair<io::ReportKind, io::Json> read_summary(const fs::path& dir) {
  std::error_code error;
  if (!fs::exists(dir, error))
    throw io::InputError("cannot read output directory '" + dir.string() + "': no such directory");
  if (!fs::is_directory(dir, error))
    throw io::InputError("cannot read output directory '" + dir.string() + "': not a directory");
  const fs::path results = dir / "results.json";
  const fs::path summary = dir / "summary.json";
  if (fs::exists(results, error) && !fs::exists(summary, error)) {
    io::Json j = read_json(results, "compare results");
    if (j.is_array())
      throw io::InputError(results.string() +
                           " is a list of records, as trackline reproduce writes; trackline report reads the "
                           "directories of run, compare and sweep");
    if (!is_object_with(j, "controllers") || !j.at("controllers").is_object())
      throw io::ScenarioError(results.string(), 0, 0, "controllers",
                              "missing or not an object: not the results.json of trackline compare");
    return {io::ReportKind::compare, std::move(j)};
  }
  if (!fs::exists(summary, error))
    throw io::InputError(dir.string() +
                         " is not a trackline output directory: it has neither summary.json (run, sweep) nor "
                         "results.json (compare)");
  io::Json j = read_json(summary, "summary");
  if (is_object_with(j, "controllers") && j.at("controllers").is_object() && is_object_with(j, "spec_hash"))
    return {io::ReportKind::sweep, std::move(j)};
  if (is_object_with(j, "controller") && is_object_with(j, "status")) return {io::ReportKind::run, std::move(j)};
  throw io::ScenarioError(summary.string(), 0, 0, "",
                          "neither a run's summary (controller, status) nor a sweep's (spec_hash, controllers)");
}

/// Why DIR/`file` (its content `text`) is not shown, or empty if `manifest` vouches for it:
/// a trackline manifest that lists the file with its size and SHA-256.
std::string unverified(const std::optional<io::Json>& manifest, const std::string& file, const std::string& text) {
  if (!manifest) return "the directory has no manifest.json to show that trackline wrote it";
  const io::Json& m = *manifest;
  if (!m.is_object() || !m.contains("format") || m.at("format") != io::manifest_format)
    return "manifest.json is not a trackline manifest (format " + std::string(io::manifest_format) + ")";
  if (m.contains("files") && m.at("files").is_array())
    for (const io::Json& f : m.at("files"))
      if (f.is_object() && f.contains("path") && f.at("path") == file) {
        const bool same = f.contains("bytes") && f.at("bytes").is_number_unsigned() &&
                          f.at("bytes").get<std::uintmax_t>() == text.size() && f.contains("sha256") &&
                          f.at("sha256") == io::sha256_hex(text);
        return same ? std::string()
                    : "its size or SHA-256 is not the one manifest.json records: it changed since trackline wrote it";
      }
  return "manifest.json does not list it, so trackline did not write it";
}

/// The figures of the page: each DIR/<name>.svg that the manifest records with its SHA-256,
/// unless `no_figures`; a note in place of any other. A DIR/<name>.gp is never run: a script
/// in a directory someone sent is code, and gnuplot's system() would run it as the user.
std::vector<io::ReportFigure> read_figures(const fs::path& dir, const std::vector<std::string>& names,
                                           const std::optional<io::Json>& manifest, bool no_figures) {
  std::vector<io::ReportFigure> figures;
  for (const std::string& name : names) {
    io::ReportFigure figure{name, {}, {}};
    const fs::path svg = dir / (name + ".svg");
    std::error_code error;
    const bool has_svg = fs::exists(fs::symlink_status(svg, error));
    if (no_figures) {
      figure.note = "--no-figures was given";
    } else if (has_svg) {
      std::string text = io::detail::read_text_file(svg, "figure", kMaxSvg, io::detail::FileKinds::regular_only);
      if (const std::string why = unverified(manifest, name + ".svg", text); why.empty()) {
        figure.svg = std::move(text);
      } else {
        figure.note = name + ".svg is not shown: " + why;
      }
    } else if (fs::exists(fs::symlink_status(dir / (name + ".gp"), error))) {
      // (The message says why, so that no one renders a stranger's script to see the figure.)
      figure.note = name + ".svg is missing (written with --no-figures, or without gnuplot on PATH)";
      figure.note += "; trackline report does not run " + name + ".gp, a script that could run any command as you";
      figure.note += ": run the command again with gnuplot on PATH to have the figure";
    } else {
      figure.note = "the directory has neither " + name + ".svg nor " + name +
                    ".gp (written with --format mat, whose tables have no CSV for gnuplot to read?)";
    }
    figures.push_back(std::move(figure));
  }
  return figures;
}

/// The records of an RFC 4180 CSV text, at most `limit` of them; `count` gets them all.
std::vector<std::vector<std::string>> csv_records(const std::string& text, std::size_t limit, std::size_t& count) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string cell;
  bool quoted = false;
  count = 0;
  const auto end_record = [&] {
    record.push_back(std::move(cell));
    cell.clear();
    if (records.size() < limit) records.push_back(std::move(record));
    record.clear();
    ++count;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n') {
      end_record();
    } else if (c != '\r') {
      cell += c;
    }
  }
  if (!cell.empty() || !record.empty()) end_record();
  return records;
}

ExitCode report(const ReportOptions& options) {
  const fs::path dir(options.dir);
  auto [kind, data] = read_summary(dir);
  // Not while a run writes into DIR (nor two reports at once): its files would not match.
  io::claim_output_directory(dir);
  io::ReportPage page;
  page.kind = kind;
  page.directory = options.dir;
  std::vector<std::string> names{"route", "signals"};
  if (kind == io::ReportKind::sweep) {
    names = {"itae"};
    std::error_code error;
    if (fs::exists(fs::symlink_status(dir / "cases.csv", error))) {
      // The header and the first 20 cases.
      page.cases = csv_records(io::detail::read_text_file(dir / "cases.csv", "sweep cases", kMaxCasesCsv,
                                                          io::detail::FileKinds::regular_only),
                               21, page.case_rows);
      if (page.case_rows > 0) --page.case_rows;
    }
  }
  page.data = std::move(data);
  std::optional<io::Json> manifest;
  std::error_code error;
  if (fs::exists(fs::symlink_status(dir / "manifest.json", error))) {
    // Checked by the strict reader before html_report parses and pretty-prints it: a
    // manifest nested 50,000 deep would overflow the stack of nlohmann's recursive dump.
    const fs::path file = dir / "manifest.json";
    page.manifest = io::detail::read_text_file(file, "manifest", io::detail::manifest_json_limits.max_bytes,
                                               io::detail::FileKinds::regular_only);
    manifest = io::detail::parse_json_text(*page.manifest, file.string(), io::detail::manifest_json_limits);
  }
  page.figures = read_figures(dir, names, manifest, options.no_figures);

  const std::string html = io::html_report(page);
  io::OutputBatch batch;
  batch.write(dir / "report.html", html);
  batch.commit();

  std::size_t shown = 0;
  for (const io::ReportFigure& f : page.figures) {
    if (!f.svg.empty()) {
      ++shown;
    } else {
      print_diagnostic("note: " + f.name + ": no figure: " + f.note);
    }
  }
  std::cout << "wrote " << cli::shown(dir / "report.html") << " (" << shown << " of " << page.figures.size()
            << (page.figures.size() == 1 ? " figure" : " figures") << (page.manifest ? ", the manifest" : "") << ")\n";
  return ExitCode::success;
}

}  // namespace

Command add_report(CLI::App& parent) {
  const auto [app, options] = add_subcommand<ReportOptions>(
      parent, "report", "Turn a run, compare or sweep directory into one self-contained HTML page, DIR/report.html",
      "\nThe page holds the figures (DIR/*.svg that DIR/manifest.json records with their SHA-256, as images that "
      "can run no script and load nothing; a note in place of any other), the metrics of summary.json or "
      "results.json as tables (compare: one column per controller; sweep: the statistics per controller and the "
      "first cases), and DIR/manifest.json when there is one. It runs nothing from DIR (no gnuplot script), reads "
      "only regular files there, and the page has no script and loads nothing (a Content-Security-Policy forbids "
      "both): the file can be mailed or archived alone. It is written whole or not at all. DIR missing, not a "
      "trackline output directory, or a file in it not a regular file: exit 66; its summary.json or results.json "
      "malformed: exit 65.\n");
  app->add_option("DIR", options->dir, "A directory written by trackline run, compare, sweep or merge")->required();
  app->add_flag("--no-figures", options->no_figures, "Leave the figures out of the page (a note takes their place)");
  return {app, [options] { return report(*options); }};
}

}  // namespace trackline::cli
