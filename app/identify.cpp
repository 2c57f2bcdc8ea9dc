/// @file
/// `trackline identify SCENARIO [--manoeuvre zigzag-10|zigzag-20] [--out DIR]`: runs the
/// zig-zag on the scenario's vessel, fits the nonlinear Nomoto model to it (model.md §9) and
/// writes the design model as a `controller.model` YAML fragment.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/study/identify_run.hpp"
#include "trackline/study/manoeuvre_summary.hpp"

namespace trackline::cli {
namespace {

struct IdentifyOptions {
  std::string scenario;
  std::string manoeuvre = "zigzag-10";
  std::string out = "out/identify";
  std::vector<std::string> overrides;
  double sample_time = 0.0;        ///< when given: [s]
  bool sample_time_given = false;  ///< else every step
  double duration = 600.0;
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
};

std::string parameter_line(const char* name, const FitParameter& p, const char* unit) {
  std::ostringstream out;
  out << "  " << std::left << std::setw(14) << name << std::right << std::setw(14) << format_number(p.value) << ' '
      << std::left << std::setw(6) << unit;
  if (p.fitted)
    out << "  95 % CI [" << format_number(p.ci95_low) << ", " << format_number(p.ci95_high) << "], standard error "
        << format_number(p.standard_error);
  else
    out << "  (fixed)";
  return out.str() + '\n';
}

ExitCode run(const IdentifyOptions& options) {
  const Scenario scenario = load_scenario_reporting(options.scenario, options.overrides, ScenarioUse::vessel_only).scenario;
  io::IdentifyTrial trial;
  try {
    trial = io::identify_trial(scenario, options.manoeuvre,
                               options.sample_time_given ? std::optional<double>(options.sample_time) : std::nullopt,
                               options.duration);
  } catch (const io::OptionError& e) {
    // A usage error (exit 64) naming the option.
    throw CLI::ValidationError(e.where(), e.what());
  }
  const double sample_time = trial.sample_time;
  const YawInput& input = scenario.vessel.yaw_input();
  check_cost(io::identify_cost(scenario, trial), "identify", options.allow_long);
  const std::filesystem::path dir(options.out);
  io::claim_output_directory(dir);
  const io::Identification identified = io::identify_nomoto(scenario, trial, options.scenario);
  const NomotoFit& fit = identified.fit;
  const double speed = identified.speed;
  const std::string& yaml = identified.yaml;
  // A fit can land outside the model's ranges: a result, not bad input.
  if (yaml.empty())
    print_diagnostic("the fitted model is no valid design model (" + identified.invalid_model +
                     "); nothing written. Identify in calm water (no disturbance) or try the other zig-zag");
  if (!yaml.empty()) {
    io::OutputBatch batch;
    batch.write(dir / "model.yaml", yaml);
    // The fit in full, for `trackline report DIR` and scripts: what the terminal shows.
    batch.write(dir / "identification.json", io::json_text(io::identification_json(identified, trial)));
    io::Json manifest = manifest_for("identify");
    manifest["inputs"] = {{"scenario", input_record(options.scenario)}};
    record_scenario(manifest, scenario, options.overrides);
    manifest["options"] = {{"manoeuvre", options.manoeuvre}, {"sample_time_s", sample_time}, {"duration_s", options.duration}};
    io::add_manifest(batch, dir, std::move(manifest));
    batch.commit();
  }

 // K per unit of the yaw input: 1/s per rad of rudder, (rad/s)/(N m) for a yaw moment.
  const std::string k_unit = input.is_angle ? "1/s" : "rad/(s " + std::string(input.unit) + ")";
  // "rudder offset" as before; "tau_N offset" for a moment (the label column is 14 wide).
  const std::string offset_name = input.is_angle ? std::string("rudder offset") : std::string(input.plain_symbol) + " offset";
  std::cout << io::terminal_text(scenario.name) << ": Nomoto model of the " << to_string(scenario.vessel.type)
            << " vessel from a " << options.manoeuvre << " zig-zag (" << identified.steps_after_execute
            << " steps after the execute, sampled every " << format_number(sample_time) << " s)\n"
            << "  " << fit.formulation << '\n'
            << parameter_line("K", fit.K, k_unit.c_str()) << parameter_line("T", fit.T, "s")
            << parameter_line("alpha", fit.alpha, "s²")
            << parameter_line(offset_name.c_str(), fit.rudder_offset, std::string(input.unit).c_str())
            << "  residual     " << format_number(fit.residual_rms) << " rad/s RMS (R² " << format_number(fit.r_squared)
            << "), " << (fit.converged ? "converged" : "NOT converged") << " in " << fit.iterations << " iterations\n"
            << "  speed        " << format_number(speed) << " m/s (at the execute)\n";
  if (!fit.warning.empty()) print_diagnostic("warning: " + fit.warning);
  if (yaml.empty()) return ExitCode::run_failed;
  std::cout << "wrote " << shown(dir / "model.yaml") << " (paste it into a scenario, or run with --set "
            << "controller.model.K=" << format_number(fit.K.value) << " ...) and " << shown(dir / "identification.json")
            << " (the fit)\n";
  return fit.converged ? ExitCode::success : ExitCode::run_failed;
}

}  // namespace

Command add_identify(CLI::App& parent) {
  const auto [app, options] = add_subcommand<IdentifyOptions>(
      parent, "identify",
      "Fit the nonlinear Nomoto model (K, T, alpha) to a zig-zag of the scenario's vessel; print the fit and write "
      "DIR/model.yaml, a controller.model fragment, and DIR/identification.json, the fit",
      "\nThe zig-zag runs as `trackline manoeuvre zigzag` does (execute at 10 s). The fit (model.md section 9): "
      "equation error on the integrated yaw-rate equation for a start, then output error on r and psi by "
      "Levenberg-Marquardt, with 95 % confidence intervals from the residual variance. Exit 1 if it did not "
      "converge or gave no valid model (nothing is written then). Identify in calm water: the scenario's "
      "disturbance acts during the trial.\n");
  add_scenario_argument(*app, options->scenario);
  app->add_option("--manoeuvre", options->manoeuvre, "The zig-zag to fit: zigzag-10 (10/10) or zigzag-20 (20/20)")
      ->check(CLI::IsMember({"zigzag-10", "zigzag-20"}))
      ->capture_default_str();
  CLI::Option* sample_time =
      app->add_option(
             "--sample-time", options->sample_time,
             "Time between the samples the fit sees [s], a whole multiple of simulation.step; default: every step "
             "(the rudder then changes only at a sample, as the fit's zero-order hold assumes)")
          ->type_name("S")
          ->check(finite_number());
  app->add_option("--duration", options->duration, "Simulated time of the zig-zag [s]")
      ->type_name("S")
      ->check(finite_number())
      ->capture_default_str();
  add_out_option(*app, options->out)->capture_default_str();
  add_set_option(*app, options->overrides);
  add_allow_long_option(*app, options->allow_long);
  return {app, [options, sample_time] {
            options->sample_time_given = sample_time->count() > 0;
            return run(*options);
          }};
}

}  // namespace trackline::cli
