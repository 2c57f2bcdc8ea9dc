/// @file
/// `trackline compare SCENARIO [--controllers a,b,...] [--out DIR] [--set ...] [--no-figures]
/// [--jobs N]`: one scenario run with several controllers; a table of every metric, the
/// results as JSON, one trajectory per controller and the route and signals figures.

#include "trackline/study/compare.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <variant>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/geo_files.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

/// The command line of `trackline compare`.
struct CompareOptions {
  std::string scenario;
  std::string from;         ///< a manifest.json to replay instead of SCENARIO
  std::string controllers;  ///< comma-separated registry names; empty = every registered one
  std::string out;          ///< empty = out/compare-<scenario name>
  std::vector<std::string> overrides;
  bool no_figures = false;
  unsigned jobs = 2;
  std::string format = "csv";
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
};

/// The registry's names, in its order.
std::vector<std::string_view> registry_names() {
  std::vector<std::string_view> names;
  for (ControllerType t : all_controller_types) names.push_back(to_string(t));
  return names;
}

/// The controllers named in `list` ("tlc,fdo-tlc"), in its order; an empty list is every
/// registered controller in registry order.
/// @return the types, or the problem with the list (unknown, duplicate or empty name).
std::variant<std::vector<ControllerType>, std::string> parse_controller_list(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  // A trailing comma leaves an empty last name, which getline would not report.
  if (!list.empty() && list.back() == ',') return std::string("empty controller name in '" + list + "'");
  while (std::getline(in, name, ',')) {
    if (name.empty()) return "empty controller name in '" + list + "'";
    names.push_back(name);
  }
  return io::controller_types(names);
}

/// A directory name from a scenario name: characters other than letters, digits, '.', '-'
/// and '_' become '_' (a name is free text and may hold '/' or spaces).
std::string directory_name(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                       c == '-' || c == '_';
    if (!plain) c = '_';
  }
  return out.empty() || out == "." || out == ".." ? "scenario" : out;
}

/// Streams each sample to the controller's CSV (unless null) and keeps the track's extent:
/// allocation-free, as run's sink. The trajectory is kept (for the MAT file) only with
/// --format mat or both: CSV rows stream to the batch as the run records them, as `run` does.
struct CompareSink {
  io::TrajectoryCsvWriter* csv;
  io::TrackExtent* extent;
  io::GeoTrack* geo = nullptr;  ///< for the GeoJSON and GPX files (a located path), reserved
  void operator()(const Sample& sample) noexcept {
    if (csv != nullptr) (*csv)(sample);
    extent->add(sample);
    if (geo != nullptr) geo->add(sample);
  }
};

/// A metric of summary.json times `scale` as a table cell: "n/a" where the run never got there (null).
std::string cell(const io::Json& value, double scale) {
  return value.is_null() ? "n/a" : format_short(value.get<double>() * scale, 6);
}

/// The markdown table: one row per controller, its status and every metric of metric_fields.
std::string comparison_table(const std::vector<io::ComparedRun>& runs) {
  std::vector<std::string> header{"controller", "status"};
  std::vector<io::Align> align{io::Align::left, io::Align::left};
  // Every run compares controllers on one vessel: its yaw input names the columns.
  const YawInput& input = runs.front().scenario->vessel.yaw_input();
  // Angles and angular rates in degrees (io::shown_unit), the rest in results.json's units.
  for (const MetricField& field : metric_fields) {
    const MetricName named = metric_name(field, input);
    const io::ShownUnit shown = io::shown_unit(named.unit);
    header.push_back(named.key + (shown.unit == "-" ? "" : " [" + shown.unit + "]"));
    align.push_back(io::Align::right);
  }
  std::vector<std::vector<std::string>> rows;
  for (const io::ComparedRun& run : runs) {
    const io::Json summary = io::summary_json(*run.scenario, run.result);
    std::vector<std::string> row{run.display_name(), std::string(to_string(run.result.status))};
    for (const MetricField& field : metric_fields) {
      const MetricName named = metric_name(field, run.scenario->vessel.yaw_input());
      row.push_back(cell(summary[named.key], io::shown_unit(named.unit).scale));
    }
    rows.push_back(std::move(row));
  }
  return io::markdown_table(header, rows, align);
}

/// The console's table, within 100 columns: the key indices of each run (the paper's ITAE of
/// w_e, the crab-aware ITAE and RMS of y_e, the actual rudder's RMS, the corner overshoot),
/// angles in degrees as people read them, the units in a line below; comparison.md has every
/// index (docs/cli.md).
std::string console_table(const std::vector<io::ComparedRun>& runs, const std::filesystem::path& full) {
  const YawInput& input = runs.front().scenario->vessel.yaw_input();
  struct Column {
    std::string_view key;
    std::string_view label;
  };
  constexpr std::array columns{Column{"itae_we", "ITAE w_e"}, Column{"itae_y", "ITAE y"}, Column{"rms_y", "RMS y"},
                               Column{"rms_rudder", "RMS rudder"}, Column{"max_corner_overshoot", "overshoot"}};
  std::vector<std::string> header{"controller", "status"};
  std::vector<io::Align> align{io::Align::left, io::Align::left};
  std::string units = "units:";
  std::vector<const MetricField*> fields;
  for (const Column& c : columns) {
    const auto field =
        std::find_if(metric_fields.begin(), metric_fields.end(), [&](const MetricField& f) { return f.key == c.key; });
    fields.push_back(&*field);
    const MetricName named = metric_name(*field, input);
    std::string label(c.label);
    if (field->of_yaw_input) label = "RMS " + std::string(input.short_name);
    header.push_back(label);
    align.push_back(io::Align::right);
    units += " " + label + " " + io::shown_unit(named.unit).unit + ",";
  }
  units.back() = ';';
  std::vector<std::vector<std::string>> rows;
  for (const io::ComparedRun& run : runs) {
    const io::Json summary = io::summary_json(*run.scenario, run.result);
    std::vector<std::string> row{run.display_name(), std::string(to_string(run.result.status))};
    for (const MetricField* field : fields) {
      const MetricName named = metric_name(*field, input);
      const io::Json& value = summary[named.key];
      row.push_back(value.is_null() ? "n/a" : format_short(value.get<double>() * io::shown_unit(named.unit).scale, 5));
    }
    rows.push_back(std::move(row));
  }
  return io::markdown_table(header, rows, align) + units + " every index in " + shown(full) + "\n";
}

/// results.json: the scenario's name and, per controller (registry name, in the order run),
/// its status, every metric keyed by metric_fields' names (null where the run never got
/// there), steps, the failure for a non-finite run, and its CSV if `csv` files are written.
io::Json results_json(const std::string& name, const std::vector<io::ComparedRun>& runs, bool csv) {
  io::Json controllers = io::Json::object();
  for (const io::ComparedRun& run : runs) {
    const io::Json summary = io::summary_json(*run.scenario, run.result);
    io::Json r;
    r["display_name"] = run.display_name();
    r["status"] = summary["status"];
    for (const MetricField& field : metric_fields) {
      const std::string key = metric_name(field, run.scenario->vessel.yaw_input()).key;
      r[key] = summary[key];
    }
    for (const char* key : {"steps", "failed_step", "failed_time"})
      if (summary.contains(key)) r[key] = summary[key];
    if (csv) r["csv"] = run.name() + ".csv";
    if (!run.route.empty()) r["route"] = io::route_statistics_json(run.route);
    controllers[run.name()] = std::move(r);
  }
  io::Json j;
  j["scenario"] = name;
  j["step"] = runs.front().scenario->simulation.step;
  j["duration"] = runs.front().scenario->simulation.duration;
  j["controllers"] = std::move(controllers);
  return j;
}

/// results.mat: results.json's keys as top-level variables (`scenario`, `step`, `duration`)
/// and `controllers`, a struct with one field per controller (its registry name with '-' as
/// '_', in the order run) holding its record (without `csv`) and its `trajectory`
/// (trajectory_mat). The same bytes for --format mat and both.
void add_compare_mat(io::OutputBatch& batch, const fs::path& file, const io::Json& results,
                     const std::vector<io::ComparedRun>& runs) {
  std::vector<io::MatField> variables;
  for (const auto& [key, value] : results.items())
    if (key != "controllers") variables.push_back({key, io::mat_from_json(value)});
  std::vector<io::MatField> controllers;
  for (const io::ComparedRun& run : runs) {
    const std::string name = run.name();
    io::Json fields = results.at("controllers").at(name);
    fields.erase("csv");  // the trajectory is in the record itself
    if (!run.route.empty()) fields["route"] = io::route_statistics_columns(run.route);
    io::MatValue record = io::mat_from_json(fields);
    record.fields.push_back({"trajectory", io::trajectory_mat(run.samples, run.scenario->vessel.yaw_input())});
    controllers.push_back({name, std::move(record)});
  }
  variables.push_back({"controllers", io::MatValue::record(std::move(controllers))});
  io::add_mat_file(batch, file, variables);
}

/// The scenario, controllers and options of the comparison: SCENARIO with --set and the
/// command line's, or those a manifest recorded (--from); with the manifest's opening.
struct CompareSetup {
  std::optional<Validated<Scenario>> base;  ///< validated once, where it was read
  std::vector<ControllerType> types;
  CompareOptions options;
  io::Json manifest;
};

CompareSetup set_up(const CompareOptions& given) {
  CompareSetup setup{{}, {}, given, manifest_for("compare")};
  io::Json overrides = given.overrides;
  if (given.from.empty()) {
    setup.base.emplace(load_scenario_reporting(given.scenario, given.overrides).validated());
    setup.manifest["inputs"] = {{"scenario", input_record(given.scenario)}};
  } else {
    const io::Json recorded = read_manifest(given.from, "compare");
    const io::Json& options = manifest_object(recorded, given.from, "options");
    replay_output_options(recorded, given.from, setup.options.no_figures, setup.options.format);
    setup.options.controllers = manifest_string(options, given.from, "options.controllers");
    if (const auto parsed = parse_controller_list(setup.options.controllers); std::holds_alternative<std::string>(parsed))
      throw io::ScenarioError(given.from, 0, 0, "options.controllers", std::get<std::string>(parsed));
    setup.base.emplace(replay_scenario(recorded, given.from));
    setup.manifest["inputs"] = replay_inputs(recorded, given.from);
    overrides = recorded.value("overrides", io::Json::array());
  }
  // The list was checked when the command line (or the manifest) was read.
  setup.types = std::get<std::vector<ControllerType>>(parse_controller_list(setup.options.controllers));
  std::string names;
  for (ControllerType type : setup.types) names += (names.empty() ? "" : ",") + std::string(to_string(type));
  record_scenario(setup.manifest, **setup.base, overrides);
  setup.manifest["options"] = output_options(setup.options.no_figures, setup.options.format);
  setup.manifest["options"]["controllers"] = names;
  return setup;
}

ExitCode compare(const CompareOptions& given) {
  CompareSetup setup = set_up(given);
  const CompareOptions& options = setup.options;
  const std::vector<ControllerType>& types = setup.types;
  const Scenario& base = **setup.base;
  // Each scenario validated first: e.g. a step too large for one controller's modes is exit
  // 65, before any run.
  std::vector<io::ComparedRun> runs = io::plan_comparison(*setup.base, types);
  const io::DataFormats formats = chosen_formats(options.format);
  // The sum of the runs: each CSV streamed, each trajectory held for the MAT file, one route.gp.
  io::RunCost cost;
  for (const io::ComparedRun& run : runs)
    cost += io::estimate_run(*run.scenario, {formats.csv, formats.mat ? double(sizeof(Sample)) : 0.0, false});
  cost.output_bytes += formats.csv ? static_cast<double>(io::route_figure_bytes(base.path)) : 0.0;
  check_cost(cost, "compare of " + std::to_string(runs.size()) + (runs.size() == 1 ? " controller" : " controllers"),
             options.allow_long);
  const fs::path dir = options.out.empty() ? fs::path("out") / ("compare-" + directory_name(base.name)) : fs::path(options.out);
  // Fail on an unusable output directory before spending time on the runs.
  io::claim_output_directory(dir);

  // Any exception from here to the commit destroys the batch, which removes the temporaries.
  // The CSVs are opened first and streamed to as the runs record, so memory stays flat
  // whatever the row count (1e6 rows x 5 controllers held 1.6 GB).
  io::OutputBatch batch;
  std::ostream null_stream(nullptr);
  std::vector<std::ostream*> streams;
  std::vector<io::TrajectoryCsvWriter> writers;
  writers.reserve(runs.size());
  for (const io::ComparedRun& run : runs) {
    streams.push_back(formats.csv ? &batch.open(dir / (run.name() + ".csv")) : &null_stream);
    writers.emplace_back(*streams.back(), run.scenario->vessel.yaw_input());
  }
  // Each run lands in its own slot and its own stream: the results do not depend on --jobs.
  std::vector<io::TrackExtent> extents(runs.size());
  std::vector<CompareSink> sinks;
  sinks.reserve(runs.size());
  // The tracks on the Earth (docs/scenario-format.md, "Geographic routes"), one per run.
  const bool located = base.path.geo.located();
  std::vector<io::GeoTrack> geo_tracks;
  geo_tracks.reserve(runs.size());
  for (const io::ComparedRun& run : runs) geo_tracks.emplace_back(located ? io::geo_track_rows(*run.scenario) : 0);
  for (std::size_t i = 0; i < runs.size(); ++i)
    sinks.push_back({formats.csv ? &writers[i] : nullptr, &extents[i], located ? &geo_tracks[i] : nullptr});
  io::ComparisonOptions how{options.jobs, formats.mat, {}, {}};
  for (CompareSink& sink : sinks) how.sinks.emplace_back(sink);
  io::run_comparison(runs, how);
  // gnuplot reads the CSVs' temporaries: all of them must be on disk first; a failed write
  // still surfaces at the commit.
  bool written = true;
  for (std::ostream* stream : streams) {
    stream->flush();
    written = written && (!formats.csv || stream->good());
  }

  const std::string table = comparison_table(runs);
  // The route's pieces and corners (M86-M87): tables in comparison.md and CSVs.
  std::vector<io::NamedRouteStatistics> routes;
  for (const io::ComparedRun& run : runs) routes.push_back({run.name(), &run.route});
  const std::string route_tables = io::route_statistics_markdown(routes);
  // Everything is computed; now write the rest, all files of the batch or none.
  batch.write(dir / "comparison.md", "# " + io::terminal_text(base.name) + ": controllers compared\n\n" + table +
                                         (route_tables.empty() ? "" : "\n" + route_tables));
  if (!route_tables.empty()) {
    batch.write(dir / "legs.csv", io::route_pieces_csv(routes));
    if (!runs.front().route.corners.empty()) batch.write(dir / "corners.csv", io::route_corners_csv(routes));
  }
  const io::Json results = results_json(base.name, runs, formats.csv);
  batch.write(dir / "results.json", io::json_text(results));
  if (formats.mat) add_compare_mat(batch, dir / "results.mat", results, runs);
  std::vector<io::FigureCurve> curves;
  io::TrackExtent extent;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    curves.push_back({runs[i].display_name(), dir / (runs[i].name() + ".csv")});
    extent.add(extents[i]);
  }
  // The figures' scripts read the CSVs: none without them.
  const bool rendered = formats.csv && add_route_figures(batch, dir, base, curves, extent, options.no_figures || !written);
  std::vector<io::NamedGeoTrack> named_tracks;
  for (std::size_t i = 0; i < runs.size(); ++i) named_tracks.push_back({runs[i].name(), &geo_tracks[i]});
  const bool geographic = io::add_geo_files(batch, dir, "tracks", base, named_tracks);
  io::add_manifest(batch, dir, std::move(setup.manifest));
  batch.commit();
  report_replay(dir);

  std::cout << console_table(runs, dir / "comparison.md");
  std::cout << "wrote " << shown(dir) << "/{comparison.md,results.json" << (formats.mat ? ",results.mat" : "")
            << (route_tables.empty()                 ? ""
                : runs.front().route.corners.empty() ? ",legs.csv"
                                                     : ",legs.csv,corners.csv")
            << (formats.csv ? ",<controller>.csv,route.gp,signals.gp" : "")
            << (geographic ? ",tracks.geojson,tracks.gpx" : "")
            << (rendered ? ",route.{png,svg},signals.{png,svg}}" : "}") << '\n';
  report_route_figures(dir, rendered, options.no_figures || !formats.csv);
  bool failed = false;
  for (const io::ComparedRun& run : runs)
    if (run.result.status == RunStatus::non_finite) {
      failed = true;
      report_non_finite(run.result, dir / "results.json", run.display_name());
    }
  return failed ? ExitCode::run_failed : ExitCode::success;
}

}  // namespace

Command add_compare(CLI::App& parent) {
  const auto [app, options] = add_subcommand<CompareOptions>(
      parent, "compare", "Run one scenario with several controllers; write a table of every metric, results.json, their "
                 "trajectories and the route and signals figures",
      "\nEach controller runs the scenario (after --set) with only controller.type changed. Prints the table and "
      "writes DIR/comparison.md, DIR/results.json, DIR/<controller>.csv (the trajectory format of run), "
      "DIR/route.gp, DIR/signals.gp and, with gnuplot on PATH, DIR/route.{png,svg} and DIR/signals.{png,svg}. All "
      "files are written together or not at all. A run that becomes non-finite is reported in the outputs and "
      "makes the command exit 1. DIR/manifest.json records what made the outputs; --from DIR/manifest.json runs "
      "it again, byte for byte.\n");
  CLI::Option* scenario = add_replayable_scenario_argument(*app, options->scenario);
  std::string valid;
  for (std::string_view name : registry_names()) valid += (valid.empty() ? "" : ",") + std::string(name);
  CLI::Option* controllers = app->add_option("--controllers", options->controllers,
                  "Controllers to run, comma-separated, in this order (default: every registered one: " + valid + ")")
      ->type_name("A,B,...")
      ->check(CLI::Validator(
          [](const std::string& list) -> std::string {
            const auto parsed = parse_controller_list(list);
            return std::holds_alternative<std::string>(parsed) ? std::get<std::string>(parsed) : std::string();
          },
          "", "controller list"));
  add_out_option(*app, options->out, "Output directory, created if missing (default: out/compare-<scenario name>)");
  add_set_option(*app, options->overrides);
  CLI::Option* no_figures = add_figure_options(*app, options->no_figures);
  add_jobs_option(*app, options->jobs);
  add_format_option(*app, options->format);
  add_allow_long_option(*app, options->allow_long);
  add_from_option(*app, options->from, scenario,
                  {controllers, app->get_option("--set"), no_figures, app->get_option("--format")});
  return {app, [options] { return compare(*options); }};
}

}  // namespace trackline::cli
