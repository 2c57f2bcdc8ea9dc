/// @file
/// `trackline run SCENARIO [--out DIR] [--set ...] [--no-figures]`: simulate one scenario and
/// write its trajectory, summary and route and signals figures.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/geo_files.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/study/route_statistics.hpp"

namespace trackline::cli {
namespace {

/// The command line of `trackline run`.
struct RunOptions {
  std::string scenario;
  std::string from;  ///< a manifest.json to replay instead of SCENARIO
  std::string out = "out/run";
  std::vector<std::string> overrides;
  bool no_figures = false;
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
  std::string format = "csv";
};

/// The scenario and the options of the run: SCENARIO with --set, or those a manifest
/// recorded (--from), with the manifest's opening for this run.
struct RunSetup {
  Validated<Scenario> scenario;  ///< validated once, where it was read
  RunOptions options;
  io::Json manifest;
};

RunSetup set_up(const RunOptions& given) {
  io::Json manifest = manifest_for("run");
  if (given.from.empty()) {
    Validated<Scenario> scenario = load_scenario_reporting(given.scenario, given.overrides).validated();
    manifest["inputs"] = {{"scenario", input_record(given.scenario)}};
    record_scenario(manifest, *scenario, given.overrides);
    manifest["options"] = output_options(given.no_figures, given.format);
    return {std::move(scenario), given, std::move(manifest)};
  }
  const io::Json recorded = read_manifest(given.from, "run");
  RunOptions options = given;
  replay_output_options(recorded, given.from, options.no_figures, options.format);
  Validated<Scenario> scenario = replay_scenario(recorded, given.from);
  manifest["inputs"] = replay_inputs(recorded, given.from);
  record_scenario(manifest, *scenario, recorded.value("overrides", io::Json::array()));
  manifest["options"] = output_options(options.no_figures, options.format);
  return {std::move(scenario), std::move(options), std::move(manifest)};
}

/// The progress line of a run on a terminal's stderr, as `sweep` draws its bar: redrawn at
/// every whole percent of the simulated time (at recorded samples), cleared at the end.
struct RunProgress {
  double duration = 0.0;  ///< simulation.duration [s]
  int shown = -1;         ///< the percentage drawn last
  void operator()(double time) noexcept {
    const int percent = duration > 0.0 ? static_cast<int>(std::floor(100.0 * time / duration)) : 100;
    if (percent <= shown) return;
    shown = percent;
    constexpr int width = 30;
    const int filled = std::min(width, percent * width / 100);
    std::cerr << "\rtrackline: [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << percent << " % of "
              << format_short(duration, 4) << " s simulated\x1b[K" << std::flush;
  }
};

/// Streams each sample to the trajectory CSV (unless null), records it for the MAT file
/// (unless null) and keeps the extent of the track, which sizes a line path and continues a
/// route's last leg in the route figure. Allocation-free like the writer and the reserved
/// recorder it wraps.
struct TrackingCsvWriter {
  io::TrajectoryCsvWriter* csv;
  io::TrackExtent* extent;
  io::TrajectoryRecorder* recorder = nullptr;
  RunProgress* progress = nullptr;
  /// The route's pieces and corners (M86-M87); it allocates only when a piece begins.
  RouteStatisticsAccumulator* route = nullptr;
  /// The track for the GeoJSON and GPX files (a path with a place on the Earth), reserved.
  io::GeoTrack* geo = nullptr;
  void operator()(const Sample& sample) {
    if (csv != nullptr) (*csv)(sample);
    if (recorder != nullptr) (*recorder)(sample);
    extent->add(sample);
    if (route != nullptr) route->add(sample);
    if (geo != nullptr) geo->add(sample);
    if (progress != nullptr) (*progress)(sample.time);
  }
};

/// summary.json with the speed controller's tracking (model.md M77-M79) when one ran: a
/// "speed_tracking" object; every other run's summary stays as it was.
io::Json run_summary_json(const Scenario& scenario, const RunResult& result) {
  io::Json summary = io::summary_json(scenario, result);
  const SpeedTracking& t = result.speed_tracking;
  if (t.controlled) {
    const auto value = [](double v) { return std::isnan(v) ? io::Json(nullptr) : io::Json(v); };
    summary["speed_tracking"] = {{"desired", t.desired},
                                 {"settling_time", t.settling_time},
                                 {"samples", t.samples},
                                 {"mean_abs_error", value(t.mean_abs_error)},
                                 {"max_abs_error", value(t.max_abs_error)},
                                 {"rms_error", value(t.rms_error)}};
  }
  return summary;
}

/// The summary text's lines of the speed controller's tracking, when one ran.
std::string speed_tracking_text(const RunResult& result) {
  const SpeedTracking& t = result.speed_tracking;
  if (!t.controlled) return {};
  const auto shown_value = [](double v) { return std::isnan(v) ? std::string("- (not reached)") : format_short(v, 6) + " m/s"; };
  const std::string from = " (t >= " + format_short(t.settling_time, 6) + " s, u_d = " + format_short(t.desired, 6) + " m/s)";
  return "speed: mean |u - u_d|  " + shown_value(t.mean_abs_error) + from + "\n" +
         "speed: max |u - u_d|   " + shown_value(t.max_abs_error) + "\n" +
         "speed: rms u - u_d     " + shown_value(t.rms_error) + "\n";
}

/// Loads, simulates, writes DIR/trajectory.csv, DIR/summary.json and the figures
/// (add_route_figures) together, prints the summary. The trajectory is streamed to its temporary row by row as the run records it,
/// so memory stays flat whatever the step and row counts; the summary follows the run, and
/// both become visible together at the commit. A non-finite run is a whole, valid result
/// (the summary names the step), but not a success: exit 1.
ExitCode run(const RunOptions& given) {
  RunSetup setup = set_up(given);
  const Scenario& scenario = *setup.scenario;
  const RunOptions& options = setup.options;
  const io::DataFormats chosen = chosen_formats(options.format);
  // The trajectory streamed to its CSV, held in memory for the MAT file, and route.gp.
  check_cost(io::estimate_run(scenario, {chosen.csv, chosen.mat ? double(sizeof(Sample)) : 0.0, chosen.csv}), "run",
             options.allow_long);
  const std::filesystem::path dir(options.out);
  // Fail on an unusable output directory before spending time on the run.
  io::claim_output_directory(dir);

  // Any exception from here to the commit destroys the batch, which removes the temporaries.
  io::OutputBatch batch;
  const io::DataFormats formats = chosen_formats(options.format);
  // --format mat: no CSV; the stream is then a null one that is never written.
  std::ostream null_stream(nullptr);
  std::ostream& trajectory_stream = formats.csv ? batch.open(dir / "trajectory.csv") : null_stream;
  io::TrajectoryCsvWriter trajectory(trajectory_stream, scenario.vessel.yaw_input());
  io::TrackExtent extent;
  // The MAT file needs the whole trajectory: recorded in memory only when it is asked for.
  std::optional<io::TrajectoryRecorder> recorder;
  if (formats.mat) recorder.emplace(scenario.simulation.steps(), scenario.record_every());
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  RunProgress progress{scenario.simulation.duration};
  RouteStatisticsAccumulator route_accumulator(scenario.path);
  const bool located = scenario.path.geo.located();
  io::GeoTrack geo_track(located ? io::geo_track_rows(scenario) : 0);
  const RunResult result =
      simulate(setup.scenario,
               TrackingCsvWriter{formats.csv ? &trajectory : nullptr, &extent, recorder ? &*recorder : nullptr,
                                 terminal ? &progress : nullptr, &route_accumulator, located ? &geo_track : nullptr},
               scenario.record_every());
  if (terminal) std::cerr << "\r\x1b[K" << std::flush;
  const RouteStatistics route = route_accumulator.result();
  io::Json summary = run_summary_json(scenario, result);
  if (!route.empty()) summary["route"] = io::route_statistics_json(route);
  batch.write(dir / "summary.json", io::json_text(summary));
  // The route's tables beside the trajectory (docs/metrics.md M86-M87).
  if (!route.empty() && formats.csv) {
    const io::NamedRouteStatistics named[] = {{std::string(to_string(scenario.controller.type)), &route}};
    batch.write(dir / "legs.csv", io::route_pieces_csv(named));
    if (!route.corners.empty()) batch.write(dir / "corners.csv", io::route_corners_csv(named));
  }
  if (formats.mat) {
    io::Json mat_summary = run_summary_json(scenario, result);
    if (!route.empty()) mat_summary["route"] = io::route_statistics_columns(route);
    add_run_mat(batch, dir / "trajectory.mat", mat_summary, recorder->samples(), scenario.vessel.yaw_input());
  }
  // gnuplot reads the trajectory's temporary, so all of it must be on disk first; a failed
  // write still surfaces at the commit.
  trajectory_stream.flush();
  // A non-finite run keeps its scripts but is not rendered: its curves end where it failed,
  // often after a step or two, and gnuplot would only warn about empty ranges. Neither is a
  // trajectory whose write failed: the commit reports that failure.
  const bool failed = result.status == RunStatus::non_finite;
  // The figures' scripts read the CSV: none without it.
  const bool rendered =
      formats.csv &&
      add_route_figures(batch, dir, scenario, {{std::string(display_name(scenario.controller.type)), dir / "trajectory.csv"}},
                        extent, options.no_figures || failed || !trajectory_stream.good());
  // The track and the route on the Earth (docs/scenario-format.md, "Geographic routes").
  const io::NamedGeoTrack geo_tracks[] = {{std::string(to_string(scenario.controller.type)), &geo_track}};
  const bool geographic = io::add_geo_files(batch, dir, "track", scenario, geo_tracks);
  io::add_manifest(batch, dir, std::move(setup.manifest));
  batch.commit();  // a failed trajectory write surfaces here: OutputError (write), exit 74
  report_replay(dir);

  std::cout << io::summary_text(scenario, result) << speed_tracking_text(result);
  std::cout << "wrote " << (formats.csv ? shown(dir / "trajectory.csv") + ", " : "") << shown(dir / "summary.json")
            << (!route.empty() && formats.csv
                    ? ", " + shown(dir / (route.corners.empty() ? "legs.csv" : "{legs,corners}.csv"))
                    : "")
            << (formats.mat ? ", " + shown(dir / "trajectory.mat") : "")
            << (geographic ? ", " + shown(dir / "track.{geojson,gpx}") : "")
            << (formats.csv ? ", " + shown(dir / "{route,signals}.gp") : "")
            << (rendered ? ", " + shown(dir / "{route,signals}.{png,svg}") : "") << '\n';
  report_route_figures(dir, rendered, options.no_figures || failed || !formats.csv);
  if (failed) {
    report_non_finite(result, dir / "summary.json");
    return ExitCode::run_failed;
  }
  return ExitCode::success;
}

}  // namespace

Command add_run(CLI::App& parent) {
  const auto [app, options] = add_subcommand<RunOptions>(
      parent, "run",
      "Simulate a scenario; write DIR/trajectory.csv, DIR/summary.json and the route and signals figures, and print "
      "the summary",
      "\nThe trajectory has one row per output.interval. On a route or a circle, DIR/legs.csv (per leg, fillet turn or "
      "lap: time, IAE, RMS and max |y_e|) and DIR/corners.csv (each corner's overshoot) too. The figures: DIR/route.gp "
      "(the path, waypoints, switch "
      "circles and the track in the plane) and DIR/signals.gp (w_e, cross-track error and rudder over time) and, with "
      "gnuplot on PATH, their .png and .svg (not for a non-finite run). All files are written together or not at all. "
      "A run that ends not_converged or limit_cycle exits 0; one that becomes non-finite still writes both files "
      "(summary.json names the step and time) and exits 1. DIR/manifest.json records what made the outputs; "
      "--from DIR/manifest.json runs it again, byte for byte.\n");
  CLI::Option* scenario = add_replayable_scenario_argument(*app, options->scenario);
  add_out_option(*app, options->out)->capture_default_str();
  add_set_option(*app, options->overrides);
  CLI::Option* no_figures = add_figure_options(*app, options->no_figures);
  add_format_option(*app, options->format);
  add_allow_long_option(*app, options->allow_long);
  add_from_option(*app, options->from, scenario, {app->get_option("--set"), no_figures, app->get_option("--format")});
  return {app, [options] { return run(*options); }};
}

}  // namespace trackline::cli
