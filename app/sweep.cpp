/// @file
/// `trackline sweep SPEC [--jobs N] [--out DIR] [--shard K/N]`: a batch study of one base
/// scenario over a grid or Monte Carlo draws of any keys and several controllers
/// (docs/sweep.md); and the result report that `trackline merge` shares.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/version.hpp"


namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

/// The command line of `trackline sweep`.
struct SweepOptions {
  std::string spec;
  std::string from;  ///< a manifest.json to replay instead of SPEC
  std::string out = "out/sweep";
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::size_t lanes = 0;  ///< --lanes: 0 the machine's widest, 1 off
  std::string shard = "0/1";
  bool no_figures = false;
  std::string format = "csv";
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
};

/// "1:05" for 65 s; "-" before there is a rate to extrapolate.
std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "-";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld", s / 60, s % 60);
  return buffer;
}

/// One line redrawn in place: bar, cases done of all, rate, time left. The rate counts runs
/// (a case is one run per controller), so it moves smoothly within a case.
void draw_progress(const io::SweepProgress& p) {
  const double seconds = std::chrono::duration<double>(p.elapsed).count();
  const double fraction = p.runs == 0 ? 1.0 : static_cast<double>(p.runs_done) / static_cast<double>(p.runs);
  const double cases_per_second = seconds > 0.0 ? fraction * static_cast<double>(p.cases) / seconds : 0.0;
  const double left = fraction > 0.0 ? seconds * (1.0 - fraction) / fraction : -1.0;
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::cerr << "\rtrackline: [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << p.cases_done << "/" << p.cases
            << " cases, " << format_short(cases_per_second, 3) << " cases/s, ETA " << clock_text(left) << "\x1b[K"
            << std::flush;
}

/// The spec's design in words, for the first line of the report.
std::string design_text(const io::SweepSpec& spec) {
  if (spec.design == io::SweepSpec::Design::monte_carlo) return "Monte Carlo, seed " + std::to_string(spec.seed);
  return "grid";
}

/// The spec and options of the sweep: SPEC and the command line's, or those a manifest
/// recorded (--from: the spec's and the base scenario's texts, the shard and --no-figures;
/// --jobs is the command line's, since the results do not depend on it); with the
/// manifest's opening.
struct SweepSetup {
  io::SweepSpec spec;
  SweepOptions options;
  io::Json manifest;
};

SweepSetup set_up(const SweepOptions& given) {
  SweepSetup setup{{}, given, manifest_for("sweep")};
  if (given.from.empty()) {
    setup.spec = io::load_sweep_spec(given.spec);
    setup.manifest["inputs"] = {{"spec", input_record(given.spec)}, {"base", input_record(setup.spec.base_file)}};
  } else {
    const io::Json recorded = read_manifest(given.from, "sweep");
    const io::Json& options = manifest_object(recorded, given.from, "options");
    replay_output_options(recorded, given.from, setup.options.no_figures, setup.options.format);
    setup.options.shard = manifest_string(options, given.from, "options.shard");
    if (!io::parse_shard(setup.options.shard))
      throw io::ScenarioError(
          given.from, 0, 0, "options.shard",
          "'" + setup.options.shard + "' is not K/N with 0 <= K < N <= " + std::to_string(io::max_sweep_shards));
    const io::Json& spec = manifest_object(recorded, given.from, "spec");
    const std::string file = manifest_string(spec, given.from, "spec.file");
    setup.options.spec = file;
    setup.spec = io::parse_sweep_spec(manifest_string(spec, given.from, "spec.text"), file,
                                      fs::path(file).parent_path(), manifest_string(spec, given.from, "spec.base_text"));
    setup.manifest["inputs"] = replay_inputs(recorded, given.from);
  }
  const io::SweepSpec& spec = setup.spec;
  setup.manifest["spec"] = {{"file", spec.file},       {"text", spec.text}, {"base_file", spec.base_file.string()},
                            {"base_text", spec.base_text}, {"spec_hash", spec.hash}};
  io::Json seeds = io::Json::object();
  if (spec.design == io::SweepSpec::Design::monte_carlo) seeds["monte_carlo.seed"] = spec.seed;
  setup.manifest["seeds"] = std::move(seeds);
  setup.manifest["options"] = output_options(setup.options.no_figures, setup.options.format);
  setup.manifest["options"]["shard"] = setup.options.shard;
  setup.manifest["options"]["jobs"] = setup.options.jobs;
  return setup;
}

/// The scenario warnings the cases' values brought (`run` prints them for one scenario): once
/// per key path, with the number of runs, the first case's text as the example, and where the
/// cases are listed (summary.json, "warnings"). 200 draws that "look like degrees" were silent.
void report_case_warnings(const io::SweepSpec& spec, const std::vector<io::CaseRow>& rows) {
  std::map<std::string, std::pair<std::size_t, const io::CaseRow*>> warned;  // key -> runs, first row
  for (const io::CaseRow& row : rows)
    for (const std::string& key : row.warnings) {
      auto& [runs, first] = warned[key];
      if (runs++ == 0) first = &row;
    }
  for (const auto& [key, counted] : warned) {
    const auto& [runs, first] = counted;
    std::string example;
    try {
      const io::LoadedScenario loaded = spec.case_scenario(first->case_index, first->controller);
      for (std::size_t w = 0; w < loaded.warning_keys.size(); ++w)
        if (loaded.warning_keys[w] == key) example = loaded.warnings[w];
    } catch (const std::exception&) {
    }
    print_diagnostic("warning: " + key + ": a scenario warning in " + std::to_string(runs) + " of " +
                     std::to_string(rows.size()) + " runs (summary.json \"warnings\" lists the cases)" +
                     (example.empty() ? "" : "; case " + std::to_string(first->case_index) + ": " + example));
  }
}

ExitCode sweep(const SweepOptions& given) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  SweepSetup setup = set_up(given);
  const io::SweepSpec& spec = setup.spec;
  const SweepOptions& options = setup.options;
  for (const std::string& note : spec.notes) print_diagnostic("note: " + note);
  for (const std::string& warning : spec.warnings) print_diagnostic("warning: " + warning);
  const io::Shard shard = *io::parse_shard(options.shard);  // the option's check admitted it
  check_cost(io::estimate_sweep(spec, shard), "sweep", options.allow_long);
  const fs::path dir(options.out);
  // Fail on an unusable output directory before spending time on the runs.
  io::claim_output_directory(dir);

  std::cout << "sweep " << shown(options.spec) << ": " << spec.case_count() << " cases x " << spec.controllers.size()
            << " controllers (" << design_text(spec) << ")";
  if (shard.count > 1) std::cout << ", shard " << options.shard;
  std::cout << std::endl;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  std::function<void(const io::SweepProgress&)> progress;
  if (terminal) progress = draw_progress;
  const std::vector<io::CaseRow> rows = io::run_sweep(spec, shard, options.jobs, progress, options.lanes);
  if (terminal) std::cerr << '\n';
  report_case_warnings(spec, rows);
  const double seconds = std::chrono::duration<double>(clock::now() - start).count();
  // Printed after the commit, with the table (report_sweep_result).
  const std::string heading = "simulated " + std::to_string(rows.size()) + " runs on " + std::to_string(options.jobs) +
                              (options.jobs == 1 ? " thread" : " threads") + " in " + format_short(seconds, 3) +
                              " s (" + format_short(static_cast<double>(rows.size()) / seconds, 3) + " runs/s)\n";
  return report_sweep_result(dir, io::sweep_info(spec, shard, std::string(trackline::version)), rows, options.no_figures,
                             std::move(setup.manifest), chosen_formats(options.format), heading);
}

/// --shard is K/N with 0 <= K < N.
CLI::Validator shard_syntax() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        if (io::parse_shard(text)) return {};
        return "'" + text + "' is not K/N with whole numbers 0 <= K < N <= " + std::to_string(io::max_sweep_shards) +
               " (K is 0-based, e.g. 0/4 ... 3/4)";
      },
      "", "shard");
}

}  // namespace

ExitCode report_sweep_result(const fs::path& dir, const io::SweepInfo& info, const std::vector<io::CaseRow>& rows,
                             bool no_figures, io::Json manifest, io::DataFormats formats,
                             const std::string& heading) {
  // Without the CSV there is no figure to draw (its script reads cases.csv).
  no_figures = no_figures || !formats.csv;
  const std::optional<fs::path> gnuplot = no_figures ? std::nullopt : io::find_program("gnuplot");
  const io::SweepOutputs outputs =
      io::write_sweep_outputs(dir, info, rows, gnuplot, std::move(manifest), formats, figure_timeout());
  if (!outputs.figure_failure.empty()) add_figure_failure(outputs.figure_failure);
  report_replay(dir);

  std::cout << heading;
  const io::Json& summary = outputs.summary;
  // A statistic of no values is NaN (null in the file).
  const auto cell = [](const io::Json& v) {
    return v.is_number() && std::isfinite(v.get<double>()) ? format_short(v.get<double>(), 5) : "-";
  };
  std::vector<std::vector<std::string>> table;
  std::size_t failures = 0;
  for (ControllerType c : info.controllers) {
    const io::Json& s = summary.at("controllers").at(std::string(to_string(c)));
    const io::Json& itae = s.at("metrics").at(summary.at("primary_metric").get<std::string>());
    failures += s.at("failed").get<std::size_t>();
    table.push_back({std::string(display_name(c)), std::to_string(s.at("runs").get<std::size_t>()),
                     std::to_string(s.at("failed").get<std::size_t>()), cell(itae.at("q05")), cell(itae.at("q50")),
                     cell(itae.at("q95")), cell(itae.at("mean"))});
  }
  std::cout << '\n'
            << io::markdown_table(
                   {"controller", "runs", "failed",
                    metric_name(metric_fields[info.metric], info.yaw_input).label + " q05", "median", "q95", "mean"},
                   table,
                   {io::Align::left, io::Align::right, io::Align::right, io::Align::right, io::Align::right,
                    io::Align::right, io::Align::right});
  std::string names;
  for (const fs::path& f : outputs.files) names += (names.empty() ? "" : ",") + f.filename().string();
  std::cout << "\nwrote " << shown(dir) << "/{" << names << "}\n";
  if (!gnuplot && !no_figures)
    print_diagnostic("gnuplot not found: figure not rendered; install gnuplot-nox and run: gnuplot " +
                     shown(outputs.script));
  if (failures > 0) {
    print_diagnostic(std::to_string(failures) + " of " + std::to_string(rows.size()) +
                     " runs failed (status non_finite or invalid); their reasons are in " +
                     (dir / (formats.csv ? "cases.csv" : "cases.mat")).string());
    return ExitCode::run_failed;
  }
  return ExitCode::success;
}

Command add_sweep(CLI::App& parent) {
  const auto [app, options] = add_subcommand<SweepOptions>(
      parent, "sweep", "Run a batch study: a base scenario over a grid or Monte Carlo draws of any keys, per controller",
      "\nSPEC names a base scenario, the controllers and the cases (docs/sweep.md). Writes DIR/cases.csv (one row "
      "per case and controller), DIR/rows.json (the same rows for merge), DIR/summary.json (statistics per "
      "controller), DIR/shard.json and the ITAE figure "
      "DIR/itae.gp (with gnuplot on PATH also DIR/itae.png and .svg), all together or not at all. The files are "
      "byte-identical for any --jobs; shards joined by `trackline merge` equal the unsharded run. A case that fails "
      "(non-finite, or a drawn value the scenario rules refuse) is recorded with its reason and the others go on; "
      "the exit code is then 1, after every file is written. A progress bar is drawn on stderr when it is a "
      "terminal. DIR/manifest.json records what made the outputs (both texts of the spec and base scenario); "
      "--from DIR/manifest.json runs it again, byte for byte.\n");
  CLI::Option* spec = app->add_option("SPEC", options->spec, "Sweep spec (YAML)");
  add_out_option(*app, options->out)->capture_default_str();
  add_jobs_option(*app, options->jobs, 4096, "Runs in parallel (the results do not depend on it)");
  add_lanes_option(*app, options->lanes);
  CLI::Option* shard = app->add_option("--shard", options->shard,
                  "Run only shard K of N: the cases whose index i has i mod N = K (K from 0 to N-1, as "
                  "$SLURM_ARRAY_TASK_ID with --array=0-<N-1>)")
      ->type_name("K/N")
      ->check(shard_syntax())
      ->capture_default_str();
  CLI::Option* no_figures =
      add_figure_options(*app, options->no_figures, "Write the figure's gnuplot script but do not run gnuplot");
  add_format_option(*app, options->format);
  add_allow_long_option(*app, options->allow_long);
  add_from_option(*app, options->from, spec, {shard, no_figures, app->get_option("--format")});
  return {app, [options] { return sweep(*options); }};
}

}  // namespace trackline::cli
