/// @file
/// `trackline manoeuvre turning-circle|zigzag|heading-steps SCENARIO [--rudder DEG |
/// --yaw-moment NM] [--heading DEG] [--step T:DEG ...] ...`: the standard manoeuvring trials
/// (IMO MSC.137(76)) on the scenario's vessel, in its yaw input (a rudder angle, or the
/// Otter's yaw moment), and the PID heading autopilot's steps (SIMotter.m's mode 1); writes
/// the trajectory, the indices and the trial's figures, and prints the indices as a table.

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/sim/manoeuvre.hpp"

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

/// The trial's parameters from the command line, with the documented defaults: 35° for the
/// turning circle, 10/10 for the zig-zag; 1200 s and 600 s. A vessel steered by a yaw moment
/// (`input` no angle: the Otter) takes --yaw-moment [N m], default 20 N m (its turning circle
/// of docs/vessels.md), and a zig-zag reversed at 10° unless --heading; --rudder is refused for
/// it, as --yaw-moment is for a rudder-steered one (usage errors, exit 64).
/// One --step T:DEG: from T [s] on, the commanded heading DEG [deg] (a usage error otherwise).
HeadingStep parse_step(const std::string& text) {
  const std::size_t colon = text.find(':');
  const auto number = [&](const std::string& part, double& value) {
    std::size_t used = 0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    return used == part.size() && used > 0 && std::isfinite(value);
  };
  double time = 0.0, heading = 0.0;
  if (colon == std::string::npos || !number(text.substr(0, colon), time) || !number(text.substr(colon + 1), heading))
    throw CLI::ValidationError("--step", "'" + text + "' is not T:DEG (a time [s] and a heading [deg], e.g. 100:0)");
  return {time, heading * degree};
}

/// The heading steps from the command line: each --step in order, or without one a single step
/// of --heading (10°) to starboard from the initial heading at --execute-at; 600 s unless
/// --duration. --rudder and --yaw-moment are refused: the autopilot sets the command.
ManoeuvreParams heading_steps_params(const ManoeuvreOptions& o, double initial_heading) {
  ManoeuvreParams p;
  p.type = ManoeuvreType::heading_steps;
  if (!std::isnan(o.rudder_deg) || !std::isnan(o.yaw_moment))
    throw CLI::ValidationError(!std::isnan(o.rudder_deg) ? "--rudder" : "--yaw-moment",
                               "is an open-loop trial's amplitude; in heading-steps the autopilot sets the command: "
                               "give --step T:DEG");
  for (const std::string& step : o.steps) p.steps.push_back(parse_step(step));
  if (p.steps.empty())
    p.steps.push_back({o.execute_time, initial_heading + (std::isnan(o.heading_deg) ? 10.0 : o.heading_deg) * degree});
  else if (!std::isnan(o.heading_deg))
    throw CLI::ValidationError("--heading", "is the single step's size without --step; with --step give each heading");
  p.execute_time = p.steps.front().time;
  p.duration = std::isnan(o.duration) ? 600.0 : o.duration;
  return p;
}

ManoeuvreParams trial_params(const ManoeuvreOptions& o, const YawInput& input, VesselType vessel,
                             double initial_heading) {
  if (o.trial == "heading-steps") return heading_steps_params(o, initial_heading);
  if (!o.steps.empty()) throw CLI::ValidationError("--step", "is a heading-steps trial's; " + o.trial + " has none");
  ManoeuvreParams p;
  p.type = o.trial == "zigzag" ? ManoeuvreType::zigzag : ManoeuvreType::turning_circle;
  const bool zigzag = p.type == ManoeuvreType::zigzag;
  const std::string steered = "vessel.type " + std::string(to_string(vessel)) + " is steered by its " +
                              std::string(input.name) + " [" + std::string(input.unit) + "]";
  if (input.is_angle) {
    if (!std::isnan(o.yaw_moment))
      throw CLI::ValidationError("--yaw-moment", "is the amplitude of a thrust-steered vessel's yaw moment [N m]; " +
                                                     steered + ": give --rudder DEG");
    p.rudder = (std::isnan(o.rudder_deg) ? (zigzag ? 10.0 : 35.0) : o.rudder_deg) * degree;
    p.heading_change = (std::isnan(o.heading_deg) ? std::abs(p.rudder) / degree : o.heading_deg) * degree;
  } else {
    if (!std::isnan(o.rudder_deg))
      throw CLI::ValidationError("--rudder", "is a rudder angle [deg], and " + steered +
                                                 ": give --yaw-moment NM (default " +
                                                 format_number(zigzag ? input.zigzag_amplitude : input.turning_circle_amplitude) +
                                                 " N m)");
    p.rudder = std::isnan(o.yaw_moment) ? (zigzag ? input.zigzag_amplitude : input.turning_circle_amplitude) : o.yaw_moment;
    p.heading_change = (std::isnan(o.heading_deg) ? 10.0 : o.heading_deg) * degree;
  }
  p.execute_time = o.execute_time;
  p.duration = std::isnan(o.duration) ? (zigzag ? 600.0 : 1200.0) : o.duration;
  return p;
}

/// The tightest bound on the rudder angle of a trial and the key that sets it.
struct RudderClamp {
  double limit = std::numeric_limits<double>::infinity();  ///< [rad]
  std::string key;
};

RudderClamp rudder_clamp(const Scenario& scenario) {
  RudderClamp clamp{scenario.rudder.max_angle, "rudder.max_angle"};
  const auto tighten = [&](double limit, const char* key) {
    if (limit < clamp.limit) clamp = {limit, key};
  };
  // A vessel with a steering machine of its own (rudder_limits, plant/vessel.hpp) bounds the
  // trial by its servo's angle bound, the key its max_rudder_key names.
  std::visit(
      [&]<class V>(const V& vessel) {
        if constexpr (requires { V::max_rudder_key; }) {
          const std::string key =
              "vessel." + std::string(FieldDoc(V::section).key) + "." + std::string(V::max_rudder_key);
          tighten(rudder_limits_of(vessel, RudderLimits{}).max_angle, key.c_str());
        }
      },
      make_vessel(scenario.vessel));
  return clamp;
}

/// A number or JSON null for NaN (an index the trial never reached).
io::Json number_or_null(double v) { return std::isfinite(v) ? io::Json(v) : io::Json(nullptr); }

/// The indices, in the units of the table: metres, seconds, degrees and degrees per second.
struct Row {
  const char* key;
  const char* label;
  const char* unit;
  double value;
};

/// The rows of one heading step (its number `n` from 1 in the labels, not in the keys: the
/// JSON lists the steps in order).
std::vector<Row> step_rows(const HeadingStepIndices& s, const YawInput& input) {
  return {
      {"time_s", "step at", "s", s.time},
      {"from_deg", "from heading", "°", s.from_heading / degree},
      {"to_deg", "to heading ψ_ref", "°", s.to_heading / degree},
      {"rise_time_s", "rise time, 10 % to 90 % of the change", "s", s.rise_time},
      {"time_to_90_percent_s", "time to 90 % of the change", "s", s.time_to_90_percent},
      {"overshoot_deg", "overshoot past ψ_ref", "°", s.overshoot / degree},
      {"settling_time_s", "settling time (within ±1° of ψ_ref)", "s", s.settling_time},
      {"max_tracking_error_deg", "max |ψ − ψ_d|", "°", s.max_tracking_error / degree},
      {input.is_angle ? "max_rudder_deg" : "max_yaw_moment_n_m", input.is_angle ? "max |rudder|" : "max |yaw moment|",
       input.is_angle ? "°" : "N m", input.display_value(s.max_yaw_input)}};
}

std::vector<Row> rows_of(const ManoeuvreResult& r) {
  if (r.params.type == ManoeuvreType::heading_steps) return {};  // per step: step_rows
  if (r.params.type == ManoeuvreType::turning_circle) {
    const TurningCircleIndices& t = r.turning_circle;
    return {{"advance_m", "advance at 90°", "m", t.advance},
            {"transfer_m", "transfer at 90°", "m", t.transfer},
            {"tactical_diameter_m", "tactical diameter (transfer at 180°)", "m", t.tactical_diameter},
            {"steady_turning_radius_m", "steady turning radius U/|r|", "m", t.steady_turning_radius},
            {"steady_yaw_rate_deg_s", "steady yaw rate |r|", "°/s", t.steady_yaw_rate / degree},
            {"steady_speed_m_s", "steady speed", "m/s", t.steady_speed},
            {"time_to_90_s", "time to 90°", "s", t.time_to_90},
            {"time_to_180_s", "time to 180°", "s", t.time_to_180},
            {"max_advance_m", "maximum advance", "m", t.max_advance},
            {"max_transfer_m", "maximum transfer", "m", t.max_transfer}};
  }
  const ZigzagIndices& z = r.zigzag;
  return {{"first_overshoot_deg", "first overshoot angle", "°", z.first_overshoot / degree},
          {"second_overshoot_deg", "second overshoot angle", "°", z.second_overshoot / degree},
          {"initial_turning_time_s", "initial turning time (to the first reversal)", "s", z.initial_turning_time},
          {"first_overshoot_time_s", "time of the first overshoot", "s", z.first_overshoot_time},
          {"second_reversal_time_s", "time of the second reversal", "s", z.second_reversal_time},
          {"second_overshoot_time_s", "time of the second overshoot", "s", z.second_overshoot_time}};
}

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
  const ManoeuvreParams params = trial_params(options, input, scenario.vessel.type, scenario.initial.psi);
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
  io::Json indices = io::Json::object();
  for (const Row& row : rows_of(result)) indices[row.key] = number_or_null(row.value);
  if (heading_steps) {
    io::Json steps = io::Json::array();
    for (const HeadingStepIndices& step : result.heading_steps) {
      io::Json one = io::Json::object();
      for (const Row& row : step_rows(step, input)) one[row.key] = number_or_null(row.value);
      steps.push_back(one);
    }
    indices["steps"] = steps;
    const ManoeuvreSample& last = result.samples.back();
    indices["final_x_m"] = last.x;
    indices["final_y_m"] = last.y;
    indices["final_heading_deg"] = last.heading / degree;
    indices["final_speed_m_s"] = last.speed;
  }
  io::Json json = io::Json::object();
  json["scenario"] = scenario.name;
  json["vessel"] = std::string(to_string(scenario.vessel.type));
  json["manoeuvre"] = std::string(to_string(params.type));
  // The amplitude in the display unit: rudder_deg, or yaw_moment_n_m for the Otter; the heading
  // steps' commanded headings instead.
  if (heading_steps) {
    io::Json steps = io::Json::array();
    for (const HeadingStep& step : params.steps)
      steps.push_back({{"time_s", step.time}, {"heading_deg", step.heading / degree}});
    json["steps"] = steps;
  } else if (input.is_angle) {
    json["rudder_deg"] = params.rudder / degree;
  } else {
    json[input.applied_column()] = params.rudder;
  }
  // A command beyond the rudder's limit runs clamped (the servo's own or rudder.max_angle):
  // the trial is then one at the angle reached, recorded and warned about.
  const RudderClamp clamp = rudder_clamp(scenario);
  if (!heading_steps && std::abs(params.rudder) > clamp.limit) {
    double reached = 0.0;
    for (const ManoeuvreSample& sample : result.samples) reached = std::max(reached, std::abs(sample.rudder_angle));
    json["rudder_reached_deg"] = std::copysign(reached, params.rudder) / degree;
    print_diagnostic("warning: --rudder " + format_number(std::abs(params.rudder) / degree) +
                     "° is beyond the rudder limit of " + format_number(clamp.limit / degree) + "° (" + clamp.key +
                     "): the trial ran clamped and reached " + format_short(reached / degree, 4) +
                     "° (manoeuvre.json: rudder_reached_deg)");
  }
  if (params.type == ManoeuvreType::zigzag) json["heading_change_deg"] = params.heading_change / degree;
  if (!heading_steps) json["execute_time_s"] = params.execute_time;
  json["duration_s"] = params.duration;
  json["step_s"] = scenario.simulation.step;
  json["definitions"] =
      heading_steps
          ? "each step's change from the heading at the step to psi_ref; rise time 10 % to 90 % of it, crossings "
            "interpolated; settling within 1 degree; the PID autopilot and its reference model at the step h "
            "(docs/vessels.md, \"Heading steps\")"
          : "IMO MSC.137(76): distances from the position at the rudder execute along and across the heading at t = "
            "0, heading changes from it; crossings interpolated (docs/vessels.md)";
  json["indices"] = indices;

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
  const auto print = [&](const Row& row, int indent) {
    table << std::string(static_cast<std::size_t>(indent), ' ') << std::left << std::setw(50 - indent) << row.label
          << std::right << std::setw(12);
    if (std::isfinite(row.value)) {
      table << format_fixed(row.value, row.unit[0] == 'm' && row.unit[1] == '\0' ? 1 : 3);
    } else {
      table << "-";
    }
    table << ' ' << (std::isfinite(row.value) ? row.unit : "(not reached)") << '\n';
  };
  for (const Row& row : rows_of(result)) print(row, 2);
  for (std::size_t i = 0; i < result.heading_steps.size(); ++i) {
    table << "  step " << i + 1 << '\n';
    for (const Row& row : step_rows(result.heading_steps[i], input)) print(row, 4);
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
