/// @file
/// `trackline run SCENARIO [--out DIR] [--set ...] [--no-figures]`: simulate one scenario and
/// write its trajectory, summary and route and signals figures.

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"

namespace trackline::cli {
namespace {

/// The command line of `trackline run`.
struct RunOptions {
  std::string scenario;
  std::string from;  ///< a manifest.json to replay instead of SCENARIO
  std::string out = "out/run";
  std::vector<std::string> overrides;
  bool no_figures = false;
};

/// The scenario and the options of the run: SCENARIO with --set, or those a manifest
/// recorded (--from), with the manifest's opening for this run.
struct RunSetup {
  Scenario scenario;
  RunOptions options;
  io::Json manifest;
};

RunSetup set_up(const RunOptions& given) {
  io::Json manifest = manifest_for("run");
  if (given.from.empty()) {
    Scenario scenario = load_scenario_reporting(given.scenario, given.overrides);
    manifest["inputs"] = {{"scenario", input_record(given.scenario)}};
    record_scenario(manifest, scenario, given.overrides);
    manifest["options"] = {{"no_figures", given.no_figures}};
    return {std::move(scenario), given, std::move(manifest)};
  }
  const io::Json recorded = read_manifest(given.from, "run");
  RunOptions options = given;
  options.no_figures = manifest_flag(manifest_object(recorded, given.from, "options"), given.from, "options.no_figures");
  Scenario scenario = replay_scenario(recorded, given.from);
  manifest["inputs"] = replay_inputs(recorded, given.from);
  record_scenario(manifest, scenario, recorded.value("overrides", io::Json::array()));
  manifest["options"] = {{"no_figures", options.no_figures}};
  return {std::move(scenario), std::move(options), std::move(manifest)};
}

/// Streams each sample to the trajectory CSV and keeps the extent of the track, which sizes
/// a line path and continues a route's last leg in the route figure. Allocation-free like
/// the writer it wraps.
struct TrackingCsvWriter {
  io::TrajectoryCsvWriter* csv;
  io::TrackExtent* extent;
  void operator()(const Sample& sample) noexcept {
    (*csv)(sample);
    extent->add(sample);
  }
};

/// Loads, simulates, writes DIR/trajectory.csv, DIR/summary.json and the figures
/// (add_route_figures) together, prints the summary. The trajectory is streamed to its temporary row by row as the run records it,
/// so memory stays flat whatever the step and row counts; the summary follows the run, and
/// both become visible together at the commit. A non-finite run is a whole, valid result
/// (the summary names the step), but not a success: exit 1.
ExitCode run(const RunOptions& given) {
  RunSetup setup = set_up(given);
  const Scenario& scenario = setup.scenario;
  const RunOptions& options = setup.options;
  const std::filesystem::path dir(options.out);
  // Fail on an unusable output directory before spending time on the run.
  io::ensure_directory(dir);

  // Any exception from here to the commit destroys the batch, which removes the temporaries.
  io::OutputBatch batch;
  std::ostream& trajectory_stream = batch.open(dir / "trajectory.csv");
  io::TrajectoryCsvWriter trajectory(trajectory_stream);
  io::TrackExtent extent;
  const RunResult result = simulate(scenario, TrackingCsvWriter{&trajectory, &extent}, scenario.record_every());
  batch.write(dir / "summary.json", io::json_text(io::summary_json(scenario, result)));
  // gnuplot reads the trajectory's temporary, so all of it must be on disk first; a failed
  // write still surfaces at the commit.
  trajectory_stream.flush();
  // A non-finite run keeps its scripts but is not rendered: its curves end where it failed,
  // often after a step or two, and gnuplot would only warn about empty ranges. Neither is a
  // trajectory whose write failed: the commit reports that failure.
  const bool failed = result.status == RunStatus::non_finite;
  const bool rendered =
      add_route_figures(batch, dir, scenario, {{std::string(display_name(scenario.controller.type)), dir / "trajectory.csv"}},
                        extent, options.no_figures || failed || !trajectory_stream.good());
  io::add_manifest(batch, dir, std::move(setup.manifest));
  batch.commit();  // a failed trajectory write surfaces here: OutputError (write), exit 74

  std::cout << io::summary_text(scenario, result);
  std::cout << "wrote " << (dir / "trajectory.csv").string() << ", " << (dir / "summary.json").string() << ", "
            << (dir / "{route,signals}.gp").string() << (rendered ? ", " + (dir / "{route,signals}.{png,svg}").string() : "")
            << '\n';
  report_route_figures(dir, rendered, options.no_figures || failed);
  if (failed) {
    report_non_finite(result, dir / "summary.json");
    return ExitCode::run_failed;
  }
  return ExitCode::success;
}

}  // namespace

Command add_run(CLI::App& parent) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* app = parent.add_subcommand(
      "run", "Simulate a scenario; write DIR/trajectory.csv, DIR/summary.json and the route and signals figures, and print "
      "the summary");
  app->footer(
      "\nThe trajectory has one row per output.interval. The figures: DIR/route.gp (the path, waypoints, switch "
      "circles and the track in the plane) and DIR/signals.gp (w_e, cross-track error and rudder over time) and, with "
      "gnuplot on PATH, their .png and .svg (not for a non-finite run). All files are written together or not at all. "
      "A run that ends not_converged exits 0; one that becomes non-finite still writes both files "
      "(summary.json names the step and time) and exits 1. DIR/manifest.json records what made the outputs; "
      "--from DIR/manifest.json runs it again, byte for byte.\n");
  CLI::Option* scenario =
      app->add_option("SCENARIO", options->scenario, "Scenario file (YAML); trackline defaults prints a template");
  app->add_option("--out", options->out, "Output directory, created if missing")
      ->type_name("DIR")
      ->capture_default_str();
  add_set_option(*app, options->overrides);
  CLI::Option* no_figures =
      app->add_flag("--no-figures", options->no_figures, "Write the gnuplot scripts but do not run gnuplot");
  add_from_option(*app, options->from, scenario, {app->get_option("--set"), no_figures});
  return {app, [options] { return run(*options); }};
}

}  // namespace trackline::cli
