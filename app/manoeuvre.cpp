/// @file
/// `trackline manoeuvre turning-circle|zigzag|heading-steps SCENARIO [--rudder DEG |
/// --yaw-moment NM] [--heading DEG] [--step T:DEG ...] ...`: the standard manoeuvring trials
/// (IMO MSC.137(76)) on the scenario's vessel, in its yaw input (a rudder angle, or the
/// Otter's yaw moment), and the PID heading autopilot's steps (SIMotter.m's mode 1); writes
/// the trajectory, the indices and the trial's figures, and prints the indices as a table.

#include "trackline/sim/manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/study/manoeuvre_summary.hpp"

namespace trackline::cli {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

struct ManoeuvreOptions {
  std::string trial;
  std::string scenario;
  std::string out;
  std::vector<std::string> overrides;
  double rudder_deg = std::nan("");
  double yaw_moment = std::nan("");  ///< --yaw-moment [N m]: a thrust-steered vessel's amplitude
  double heading_deg = std::nan("");
  std::vector<std::string> steps;  ///< --step T:DEG, the heading steps' commanded headings
  double execute_time = 10.0;
  double duration = std::nan("");
  bool no_figures = false;
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
};

/// The trial's figures as a marine engineer reads them (plot.hpp): for the turning circle the
/// track in the plane with advance, transfer and tactical diameter marked ("track") and the
/// heading change, yaw rate, speed and rudder over time ("signals"); for the zig-zag the
/// heading change and rudder over time with the overshoots marked ("zigzag").
std::vector<Figure> trial_figures(const Scenario& scenario, const ManoeuvreResult& result,
                                  const std::filesystem::path& dir, const std::filesystem::path& csv) {
  const ManoeuvreParams& p = result.params;
  const YawInput& input = scenario.vessel.yaw_input();
  const int stride = figure_stride(p.duration, scenario.output.interval, scenario.simulation.step);
  const std::string amplitude = format_number(input.display_value(std::abs(p.rudder))) + input.display_suffix();
  const std::string input_name(input.short_name);
  const std::string rudder = amplitude + " to " + (p.rudder > 0.0 ? "starboard" : "port");
  const std::string vessel = " of the " + std::string(to_string(scenario.vessel.type)) + " vessel";
  if (p.type == ManoeuvreType::heading_steps) {
    const io::HeadingStepsFigure heading{
        "heading", scenario.name + ": heading steps" + vessel + ", PID autopilot on the " + input_name,
        csv,       result.origin,
        p.steps,   p.duration,
        stride,    input};
    return {{heading.name, io::gnuplot_heading_steps_script(heading, dir), {csv}}};
  }
  if (p.type == ManoeuvreType::zigzag) {
    const io::ZigzagFigure zigzag{"zigzag",
                                  scenario.name + ": zig-zag " + amplitude + "/" +
                                      format_number(p.heading_change / degree) + "°" + vessel + ", " + input_name +
                                      " first to " + (p.rudder > 0.0 ? "starboard" : "port"),
                                  csv,
                                  result.origin,
                                  p.heading_change,
                                  result.zigzag,
                                  p.duration,
                                  stride,
                                  input,
                                  std::abs(p.rudder)};
    return {{zigzag.name, io::gnuplot_zigzag_script(zigzag, dir), {csv}}};
  }
  io::PlaneExtent extent;
  for (const ManoeuvreSample& sample : result.samples) extent.add(sample.x, sample.y);
  const io::TurningCircleFigure track{
      "track", scenario.name + ": turning circle" + vessel + ", " + input_name + " " + rudder, csv, result.origin,
      result.turning_circle, extent, stride, input};
  const io::TurningCircleSignalsFigure signals{
      "signals", scenario.name + ": turning circle" + vessel + ", heading, yaw rate, speed and " + input_name, csv,
      result.origin, result.turning_circle, p.duration, stride, input};
  return {{track.name, io::gnuplot_turning_circle_script(track, dir), {csv}},
          {signals.name, io::gnuplot_turning_circle_signals_script(signals, dir), {csv}}};
}

ExitCode run(const ManoeuvreOptions& options) {
  const Scenario scenario = load_scenario_reporting(options.scenario, options.overrides, ScenarioUse::vessel_only).scenario;
  const YawInput& input = scenario.vessel.yaw_input();
  ManoeuvreParams params;
  try {
    io::ManoeuvreOptions trial;
    trial.type = *parse_spelling<ManoeuvreType>(options.trial);  // checked by CLI::IsMember
    trial.rudder_deg = options.rudder_deg;
    trial.yaw_moment = options.yaw_moment;
    trial.heading_deg = options.heading_deg;
    trial.steps = options.steps;
    trial.execute_time = options.execute_time;
    trial.duration = options.duration;
    params = io::manoeuvre_params(trial, input, scenario.vessel.type, scenario.initial.psi);
  } catch (const io::OptionError& e) {
    throw CLI::ValidationError(e.where(), e.what());
  }
  // The trial steers its own rudder for --duration and keeps every step's sample.
  Scenario timed = scenario;
  timed.simulation.duration = params.duration;
  check_cost(io::estimate_run(timed, {true, double(sizeof(ManoeuvreSample)), false, true}, true), "manoeuvre",
             options.allow_long);
  validate_manoeuvre(scenario, params);  // refused before the directory is made
  const std::filesystem::path dir(options.out.empty() ? "out/" + options.trial : options.out);
  io::claim_output_directory(dir);
  const ManoeuvreResult result = run_manoeuvre(scenario, params);

  const bool heading_steps = params.type == ManoeuvreType::heading_steps;
  const io::Json json = io::manoeuvre_summary(scenario, params, result);
  if (json.contains("rudder_reached_deg")) {
    const io::RudderClamp clamp = io::rudder_clamp(scenario);
    print_diagnostic("warning: --rudder " + format_number(std::abs(params.rudder) / degree) +
                     "° is beyond the rudder limit of " + format_number(clamp.limit / degree) + "° (" + clamp.key +
                     "): the trial ran clamped and reached " +
                     format_short(std::abs(json.at("rudder_reached_deg").get<double>()), 4) +
                     "° (manoeuvre.json: rudder_reached_deg)");
  }

  // All files of the trial or none: gnuplot renders from the CSV's temporary, which
  // batch.write has put on disk whole.
  io::OutputBatch batch;
  const std::filesystem::path csv = dir / "manoeuvre.csv";
  batch.write(csv, io::manoeuvre_csv(result.samples, scenario.record_every(), input, params.type));
  batch.write(dir / "manoeuvre.json", io::json_text(json));
  const std::vector<Figure> figures = trial_figures(scenario, result, dir, csv);
  const bool rendered = add_figures(batch, dir, figures, options.no_figures);
  io::Json manifest = manifest_for("manoeuvre");
  manifest["inputs"] = {{"scenario", input_record(options.scenario)}};
  record_scenario(manifest, scenario, options.overrides);
  manifest["options"] = json;
  manifest["options"].erase("definitions");
  manifest["options"].erase("indices");
  manifest["options"]["no_figures"] = options.no_figures;
  io::add_manifest(batch, dir, std::move(manifest));
  batch.commit();

  std::ostringstream table;
  table << io::terminal_text(scenario.name) << ": " << to_string(params.type) << " of the "
        << to_string(scenario.vessel.type) << " vessel, ";
  if (heading_steps) {
    table << params.steps.size() << (params.steps.size() == 1 ? " step" : " steps") << " of the PID autopilot on the "
          << input.short_name << "\n";
  } else {
    table << input.short_name << " " << format_number(input.display_value(params.rudder)) << input.display_suffix();
    if (params.type == ManoeuvreType::zigzag)
      table << ", heading change " << format_number(params.heading_change / degree) << "°";
    table << ", executed at " << format_number(params.execute_time) << " s\n";
  }
  const auto print = [&](const io::ManoeuvreRow& row, int indent) {
    table << std::string(static_cast<std::size_t>(indent), ' ') << std::left << std::setw(50 - indent) << row.label
          << std::right << std::setw(12);
    if (std::isfinite(row.value)) {
      table << format_fixed(row.value, row.unit[0] == 'm' && row.unit[1] == '\0' ? 1 : 3);
    } else {
      table << "-";
    }
    table << ' ' << (std::isfinite(row.value) ? row.unit : "(not reached)") << '\n';
  };
  for (const io::ManoeuvreRow& row : io::manoeuvre_rows(result)) print(row, 2);
  for (std::size_t i = 0; i < result.heading_steps.size(); ++i) {
    table << "  step " << i + 1 << '\n';
    for (const io::ManoeuvreRow& row : io::heading_step_rows(result.heading_steps[i], input)) print(row, 4);
  }
  std::vector<std::string> names;
  for (const Figure& figure : figures) names.push_back(figure.name);
  const std::string stems = names.size() == 1 ? names.front() : "{" + names.front() + "," + names.back() + "}";
  std::cout << table.str() << "wrote " << shown(csv) << ", " << shown(dir / "manoeuvre.json") << ", "
            << shown(dir / (stems + ".gp")) << (rendered ? ", " + shown(dir / (stems + ".{png,svg}")) : "")
            << '\n';
  report_figures(dir, names, rendered, options.no_figures);
  return ExitCode::success;
}

}  // namespace

Command add_manoeuvre(CLI::App& parent) {
  const auto [app, options] = add_subcommand<ManoeuvreOptions>(
      parent, "manoeuvre",
      "Run a standard manoeuvring trial (IMO MSC.137(76)) on the scenario's vessel: the turning circle or the zig-zag; "
      "write DIR/manoeuvre.csv, DIR/manoeuvre.json and the trial's figures and print the indices",
      "\nThe vessel starts at the scenario's initial pose at its nominal speed and runs straight with the rudder "
      "amidships until the execute time; then the rudder goes to starboard (positive DEG; negative for port). "
      "Turning circle: advance and transfer at 90° heading change, tactical diameter at 180°, steady turning radius "
      "U/|r| at the end. Zig-zag: the rudder is reversed at the first step past each heading change of ±HEADING; "
      "the first and second overshoot angles and their times. The scenario's path and controller are not used; its "
      "disturbance, rudder limits and simulation.step are (docs/vessels.md, \"Manoeuvres\"). Figures: for the turning "
      "circle DIR/track.gp (the track, east to the right and north up at equal scale, with advance, transfer and "
      "tactical diameter marked) and DIR/signals.gp (heading change, yaw rate, speed and rudder over time); for the "
      "zig-zag DIR/zigzag.gp (heading change and rudder angle over time, the overshoots marked); with gnuplot on PATH "
      "their .png and .svg. Heading steps: the scenario's PID heading autopilot (controller.omega_n, zeta, pid and "
      "the design model) and its reference model (controller.reference) steer, run at simulation.step as MSS's "
      "SIMotter.m runs them, told the headings of each --step T:DEG in turn; per step the rise time (10 % to 90 %), "
      "the overshoot, the settling time within ±1° and the largest |ψ − ψ_d|; DIR/heading.gp. All files are "
      "written together or not at all.\n");
  app->add_option("TRIAL", options->trial, "turning-circle, zigzag or heading-steps")
      ->required()
      ->check(CLI::IsMember({"turning-circle", "zigzag", "heading-steps"}));
  add_scenario_argument(*app, options->scenario);
  app->add_option("--rudder", options->rudder_deg,
                  "Rudder angle [deg] of a rudder-steered vessel: 35 for the turning circle, 10 for the zig-zag")
      ->type_name("DEG")
      ->check(finite_number());
  app->add_option("--yaw-moment", options->yaw_moment,
                  "Yaw moment tau_N [N m] of a thrust-steered vessel (vessel.type otter), by differential thrust: "
                  "20 for both trials")
      ->type_name("NM")
      ->check(finite_number());
  app->add_option("--heading", options->heading_deg,
                  "Zig-zag heading change that reverses the rudder [deg] (= --rudder; 10 with --yaw-moment); "
                  "heading-steps without --step: the one step's size [deg], 10")
      ->type_name("DEG")
      ->check(finite_number());
  app->add_option("--step", options->steps,
                  "heading-steps: from T [s] on, the commanded heading DEG [deg], not wrapped (repeat for each step, "
                  "in time order; default one step of --heading to starboard at --execute-at)")
      ->type_name("T:DEG")
      ->take_all();
  app->add_option("--execute-at", options->execute_time, "Time of the rudder execute [s]")
      ->type_name("S")
      ->check(finite_number())
      ->capture_default_str();
  app->add_option("--duration", options->duration,
                  "Simulated time [s]: 1200 for the turning circle, 600 for the zig-zag and the heading steps")
      ->type_name("S")
      ->check(finite_number());
  add_out_option(*app, options->out, "Output directory, created if missing (default out/TRIAL)");
  add_set_option(*app, options->overrides);
  add_figure_options(*app, options->no_figures);
  add_allow_long_option(*app, options->allow_long);
  return {app, [options] { return run(*options); }};
}

}  // namespace trackline::cli
