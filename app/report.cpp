/// @file
/// `trackline report DIR`: one self-contained HTML page, DIR/report.html, for a directory
/// that `trackline run`, `compare`, `sweep` (or merge), `manoeuvre` or `identify` wrote: the
/// scenario in words and as a table, the status explained, its figures as images, its
/// metrics as tables with their units and meanings, the resolved scenario and the manifest. The directory is read, as
/// data and never code, and the page written by io::write_report (study/report_page.hpp), which trackline.report calls
/// too.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/study/report_page.hpp"

namespace trackline::cli {
namespace {

/// The command line of `trackline report`.
struct ReportOptions {
  std::string dir;
  bool no_figures = false;
};

ExitCode report(const ReportOptions& options) {
  const io::WrittenReport written = io::write_report(options.dir, options.no_figures);
  std::size_t shown = 0;
  for (const io::ReportFigure& f : written.figures) {
    if (!f.svg.empty()) {
      ++shown;
    } else {
      print_diagnostic("note: " + f.name + ": no figure: " + f.note);
    }
  }
  std::cout << "wrote " << cli::shown(written.file) << " (" << shown << " of " << written.figures.size()
            << (written.figures.size() == 1 ? " figure" : " figures") << (written.manifest ? ", the manifest" : "")
            << ")\n";
  return ExitCode::success;
}

}  // namespace

Command add_report(CLI::App& parent) {
  const auto [app, options] = add_subcommand<ReportOptions>(
      parent, "report",
      "Turn a run, compare, sweep, manoeuvre or identify directory into one self-contained HTML page, "
      "DIR/report.html",
      "\nThe page opens with the scenario of DIR/manifest.json in words and as a table of the parts in use (the "
      "vessel model and its parameters, the path, the sea channels that act, the controller and its gains, the "
      "simulation), and each status with what it means and why the run got it. It holds the figures (DIR/*.svg that "
      "DIR/manifest.json records with their SHA-256, as images that "
      "can run no script and load nothing; a note in place of any other), the metrics of summary.json or "
      "results.json as tables with each metric's unit and meaning, angles in degrees (compare: one column per "
      "controller; sweep: the statistics per controller and the first cases; manoeuvre: the trial and its indices; "
      "identify: the fitted parameters and the fit), the resolved scenario with the parts not in use collapsed, and "
      "DIR/manifest.json when there is one. A scenario the manifest lacks or that cannot be read is a note; the rest "
      "of the page is written. It runs nothing from DIR (no gnuplot script), reads "
      "only regular files there, and the page has no script and loads nothing (a Content-Security-Policy forbids "
      "both): the file can be mailed or archived alone. It is written whole or not at all. DIR missing, not a "
      "trackline output directory, or a file in it not a regular file: exit 66; its summary.json or results.json "
      "malformed: exit 65.\n");
  app->add_option("DIR", options->dir,
                  "A directory written by trackline run, compare, sweep, merge, manoeuvre or identify")
      ->required();
  app->add_flag("--no-figures", options->no_figures, "Leave the figures out of the page (a note takes their place)");
  return {app, [options] { return report(*options); }};
}

}  // namespace trackline::cli
