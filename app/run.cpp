/// @file
/// `trackline run SCENARIO [--out DIR] [--set ...]`: simulate one scenario and write its
/// trajectory and summary.

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/report.hpp"

namespace trackline::cli {
namespace {

/// The command line of `trackline run`.
struct RunOptions {
  std::string scenario;
  std::string out = "out/run";
  std::vector<std::string> overrides;
};

/// Loads, simulates, writes DIR/trajectory.csv and DIR/summary.json together, prints the
/// summary. The trajectory is streamed to its temporary row by row as the run records it,
/// so memory stays flat whatever the step and row counts; the summary follows the run, and
/// both become visible together at the commit. A non-finite run is a whole, valid result
/// (the summary names the step), but not a success: exit 1.
ExitCode run(const RunOptions& options) {
  const Scenario scenario = load_scenario_reporting(options.scenario, options.overrides);
  const std::filesystem::path dir(options.out);
  // Fail on an unusable output directory before spending time on the run.
  io::ensure_directory(dir);

  // Any exception from here to the commit destroys the batch, which removes the temporaries.
  io::OutputBatch batch;
  io::TrajectoryCsvWriter trajectory(batch.open(dir / "trajectory.csv"));
  const RunResult result = simulate(scenario, trajectory, scenario.record_every());
  batch.write(dir / "summary.json", io::json_text(io::summary_json(scenario, result)));
  batch.commit();  // a failed trajectory write surfaces here: OutputError (write), exit 74

  std::cout << io::summary_text(scenario, result);
  std::cout << "wrote " << (dir / "trajectory.csv").string() << ", " << (dir / "summary.json").string() << '\n';
  if (result.status == RunStatus::non_finite) {
    print_diagnostic("the run became non-finite at step " + std::to_string(result.failed_step) + " (t = " +
                     io::format_short(result.failed_time) + " s); see " + (dir / "summary.json").string());
    return ExitCode::run_failed;
  }
  return ExitCode::success;
}

}  // namespace

Command add_run(CLI::App& parent) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* app = parent.add_subcommand(
      "run", "Simulate a scenario; write DIR/trajectory.csv and DIR/summary.json and print the summary");
  app->footer(
      "\nThe trajectory has one row per output.interval; both files are written together or not at all. "
      "A run that ends not_converged exits 0; one that becomes non-finite still writes both files "
      "(summary.json names the step and time) and exits 1.\n");
  app->add_option("SCENARIO", options->scenario, "Scenario file (YAML); trackline defaults prints a template")
      ->required();
  app->add_option("--out", options->out, "Output directory, created if missing")
      ->type_name("DIR")
      ->capture_default_str();
  add_set_option(*app, options->overrides);
  return {app, [options] { return run(*options); }};
}

}  // namespace trackline::cli
