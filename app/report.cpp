/// @file
/// `trackline report DIR`: one self-contained HTML page, DIR/report.html, for a directory
/// that `trackline run`, `compare` or `sweep` (or merge) wrote: its figures inline, its
/// metrics as tables, its manifest. This file reads the directory; the page itself is
/// io::html_report (output/html_report.hpp).

#include <unistd.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/output/html_report.hpp"
#include "trackline/output/json.hpp"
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
  return io::detail::read_json_file(file, what, io::detail::summary_json_limits);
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

/// A scratch directory for gnuplot's renderings, removed with everything in it.
struct ScratchDirectory {
  fs::path path;
  ScratchDirectory()
      : path(fs::temp_directory_path() / ("trackline-report-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

/// The figures of the page: each DIR/<name>.svg, or else DIR/<name>.gp rendered by gnuplot
/// (when it is on PATH and not `no_figures`) into a scratch directory from `data`, the CSVs
/// the script reads; a note in place of any figure that cannot be had.
std::vector<io::ReportFigure> read_figures(const fs::path& dir, const std::vector<std::string>& names,
                                           const std::vector<fs::path>& data, bool no_figures) {
  std::vector<io::ReportFigure> figures;
  std::optional<fs::path> gnuplot;
  bool looked = false;
  std::unique_ptr<ScratchDirectory> scratch;
  for (const std::string& name : names) {
    io::ReportFigure figure{name, {}, {}};
    const fs::path svg = dir / (name + ".svg");
    const fs::path script = dir / (name + ".gp");
    std::error_code error;
    if (fs::exists(svg, error)) {
      figure.svg = io::detail::read_text_file(svg, "figure", kMaxSvg);
    } else if (!fs::exists(script, error)) {
      figure.note = "the directory has neither " + name + ".svg nor " + name +
                    ".gp (written with --format mat, whose tables have no CSV for gnuplot to read?)";
    } else if (no_figures) {
      figure.note = name + ".svg is missing and --no-figures was given; run gnuplot " + script.string();
    } else {
      if (!looked) gnuplot = io::find_program("gnuplot");
      looked = true;
      std::string missing;
      for (const fs::path& d : data)
        if (!fs::exists(d, error)) missing += (missing.empty() ? "" : ", ") + d.filename().string();
      if (!gnuplot) {
        figure.note = name + ".svg is missing and gnuplot is not on PATH to render " + name +
                      ".gp; install gnuplot-nox and run trackline report again";
      } else if (!missing.empty()) {
        figure.note = name + ".svg is missing and " + name + ".gp cannot be rendered without " + missing;
      } else {
        if (!scratch) scratch = std::make_unique<ScratchDirectory>();
        io::GnuplotJob job{script, script.string(), {}};
        for (std::size_t i = 0; i < data.size(); ++i)
          job.variables.emplace_back(io::curve_variable(i), fs::absolute(data[i]).string());
        job.variables.emplace_back("png", (scratch->path / (name + ".png")).string());
        job.variables.emplace_back("svg", (scratch->path / (name + ".svg")).string());
        if (const std::string failure = io::run_gnuplot(*gnuplot, {job}).front(); failure.empty()) {
          figure.svg = io::detail::read_text_file(scratch->path / (name + ".svg"), "figure", kMaxSvg);
          figure.note = "rendered by trackline report from " + name + ".gp";
        } else {
          figure.note = "gnuplot could not render it: " + failure;
        }
      }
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
  std::vector<fs::path> csvs;
  switch (kind) {
    case io::ReportKind::run: csvs.push_back(dir / "trajectory.csv"); break;
    case io::ReportKind::compare:
      // The scripts read the controllers' CSVs as data1, data2, ... in results.json's order.
      for (const auto& [name, record] : data.at("controllers").items()) csvs.push_back(dir / (name + ".csv"));
      break;
    case io::ReportKind::sweep: {
      names = {"itae"};
      csvs.push_back(dir / "cases.csv");
      std::error_code error;
      if (fs::exists(dir / "cases.csv", error)) {
        // The header and the first 20 cases.
        page.cases = csv_records(io::detail::read_text_file(dir / "cases.csv", "sweep cases", kMaxCasesCsv), 21,
                                 page.case_rows);
        if (page.case_rows > 0) --page.case_rows;
      }
      break;
    }
  }
  page.data = std::move(data);
  page.figures = read_figures(dir, names, csvs, options.no_figures);
  std::error_code error;
  if (fs::exists(dir / "manifest.json", error)) {
    // Checked by the strict reader before html_report parses and pretty-prints it: a
    // manifest nested 50,000 deep would overflow the stack of nlohmann's recursive dump.
    const fs::path manifest = dir / "manifest.json";
    page.manifest = io::detail::read_text_file(manifest, "manifest", io::detail::manifest_json_limits.max_bytes);
    (void)io::detail::parse_json_text(*page.manifest, manifest.string(), io::detail::manifest_json_limits);
  }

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
  auto options = std::make_shared<ReportOptions>();
  CLI::App* app = parent.add_subcommand(
      "report", "Turn a run, compare or sweep directory into one self-contained HTML page, DIR/report.html");
  app->footer(
      "\nThe page holds the figures as inline SVG (DIR/*.svg; where one is missing, its DIR/*.gp rendered by "
      "gnuplot when it is on PATH, else a note), the metrics of summary.json or results.json as tables (compare: "
      "one column per controller; sweep: the statistics per controller and the first cases), and DIR/manifest.json "
      "when there is one. No script and no external resource: the file can be mailed or archived alone. It is "
      "written whole or not at all. DIR missing or not a trackline output directory: exit 66; its summary.json or "
      "results.json malformed: exit 65.\n");
  app->add_option("DIR", options->dir, "A directory written by trackline run, compare, sweep or merge")->required();
  app->add_flag("--no-figures", options->no_figures,
                "Do not run gnuplot for figures whose .svg is missing (a note takes their place)");
  add_figure_timeout_option(*app);
  return {app, [options] { return report(*options); }};
}

}  // namespace trackline::cli
