/// @file
/// `trackline tune SCENARIO|SPEC [--controller C] [--metric M] [--bound KEY=LO:HI ...]
/// [--max KEY=VALUE ...]`: the controller's gains searched numerically with NLopt for the least
/// value of one index over one scenario or every case of a sweep spec (study/tune.hpp,
/// docs/tuning.md "trackline tune").

#include "trackline/study/tune.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/report.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

struct TuneCommandOptions {
  std::string input;
  std::vector<std::string> overrides;
  std::string controller;
  std::string metric = "itae_y";
  std::vector<std::string> bounds;
  std::vector<std::string> constraints;
  std::string aggregate = "mean";
  std::string algorithm = "LN_SBPLX";
  std::size_t max_evaluations = 60;
  std::uint64_t seed = 1;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::size_t lanes = 0;  ///< --lanes: 0 the machine's widest, 1 off
  std::string out = "out/tune";
  bool allow_long = false;
};

/// Whether `text` is a sweep spec: a YAML mapping with a `base` key (a scenario has none).
/// Text that is not YAML is left to the scenario parser, which says where it breaks.
bool is_sweep_spec(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["base"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

/// "1:05" for 65 s.
std::string tune_clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "-";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%lld:%02lld", s / 60, s % 60);
  return buffer;
}

std::string value_text(double v) { return std::isfinite(v) ? format_short(v, 6) : std::string("-"); }

ExitCode tune(const TuneCommandOptions& given) {
  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  io::TuneOptions options;
  if (!given.controller.empty()) {
    const std::optional<ControllerType> c = parse_controller_type(given.controller);
    if (!c) {
      std::vector<std::string_view> names;
      std::string listed;
      for (ControllerType t : all_controller_types) {
        names.push_back(to_string(t));
        listed += (listed.empty() ? "" : ", ") + std::string(to_string(t));
      }
      const auto near = io::detail::closest_name(given.controller, names);
      throw CLI::ValidationError("--controller", "'" + given.controller + "' is not one of " + listed +
                                                     (near ? " (did you mean " + *near + "?)" : ""));
    }
    options.controller = *c;
  }
  options.aggregate = *parse_spelling<io::TuneAggregate>(given.aggregate);  // the option's check admitted it
  options.algorithm = *parse_spelling<io::TuneAlgorithm>(given.algorithm);
  options.max_evaluations = given.max_evaluations;
  options.seed = given.seed;
  options.jobs = given.jobs;
  options.lanes = given.lanes;
  for (const std::string& b : given.bounds) options.bounds.push_back(io::parse_tune_bound(b));

  const std::string text = io::detail::read_text_file(given.input, "scenario", io::scenario_max_bytes);
  io::Json manifest = manifest_for("tune");
  std::optional<io::TuneProblem> problem;
  if (is_sweep_spec(text)) {
    if (!given.overrides.empty())
      throw CLI::ValidationError("--set", "a sweep spec sets its base scenario's keys itself (its `set`)");
    const io::SweepSpec spec = io::load_sweep_spec(given.input);
    for (const std::string& note : spec.notes) print_diagnostic("note: " + note);
    for (const std::string& warning : spec.warnings) print_diagnostic("warning: " + warning);
    manifest["inputs"] = {{"spec", input_record(given.input)}, {"base", input_record(spec.base_file)}};
    options.metric = io::tune_metric(given.metric, "--metric", spec.yaw_input);
    for (const std::string& c : given.constraints)
      options.constraints.push_back(io::parse_tune_constraint(c, spec.yaw_input));
    problem.emplace(io::make_tune_problem(spec, options));
  } else {
    const io::LoadedScenario loaded = load_scenario_reporting(given.input, given.overrides);
    manifest["inputs"] = {{"scenario", input_record(given.input)}};
    const YawInput& input = loaded.scenario.vessel.yaw_input();
    options.metric = io::tune_metric(given.metric, "--metric", input);
    for (const std::string& c : given.constraints) options.constraints.push_back(io::parse_tune_constraint(c, input));
    problem.emplace(
        io::make_tune_problem(io::ScenarioTemplate(text, given.input, given.overrides), given.input, options));
    problem->replay_overrides = given.overrides;
  }
  for (const std::string& note : problem->notes) print_diagnostic("note: " + note);
  const std::size_t cases = problem->case_keys.empty() ? 1 : problem->case_values.size();

  const io::RunCost cost = io::estimate_tune(*problem, options);
  check_cost(cost, "tune", given.allow_long);
  const fs::path dir(given.out);
  io::claim_output_directory(dir);

  const MetricName metric = metric_name(metric_fields[options.metric], problem->yaw_input);
  std::cout << "tune " << shown(given.input) << ": " << to_string(problem->controller) << ", " << problem->bounds.size()
            << " gains, " << cases << (cases == 1 ? " case" : " cases") << ", " << metric.key << " ("
            << to_string(options.aggregate) << "), " << to_string(options.algorithm) << ", up to "
            << options.max_evaluations << " candidates" << std::endl;

  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  std::function<void(const io::TuneEvaluation&, const io::TuneEvaluation&)> progress;
  double start_value = std::numeric_limits<double>::quiet_NaN();
  if (terminal)
    progress = [&](const io::TuneEvaluation& last, const io::TuneEvaluation& best) {
      if (last.index == 0) start_value = last.objective;
      const double seconds = std::chrono::duration<double>(clock::now() - started).count();
      const double done = static_cast<double>(last.index + 1);
      const double fraction = done / static_cast<double>(options.max_evaluations);
      constexpr int width = 24;
      const int filled = std::min(width, static_cast<int>(fraction * width));
      std::cerr << "\rtrackline: [" << std::string(static_cast<std::size_t>(filled), '#')
                << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << last.index + 1 << "/"
                << options.max_evaluations << " candidates, best " << metric.key << " "
                << (best.feasible ? value_text(best.objective) : std::string("none feasible"));
      if (best.feasible && std::isfinite(start_value) && start_value != 0.0)
        std::cerr << " (" << format_short(100.0 * (best.objective - start_value) / start_value, 3) << " %)";
      std::cerr << ", ETA " << tune_clock_text(seconds * (1.0 - fraction) / fraction) << "\x1b[K" << std::flush;
    };
  const io::TuneResult result = io::run_tune(*problem, options, progress);
  if (terminal) std::cerr << '\n';
  const double seconds = std::chrono::duration<double>(clock::now() - started).count();

  io::Json options_json{{"controller", std::string(to_string(problem->controller))},
                        {"metric", metric.key},
                        {"bounds", given.bounds},
                        {"max", given.constraints},
                        {"aggregate", given.aggregate},
                        {"algorithm", given.algorithm},
                        {"max_evaluations", given.max_evaluations},
                        {"seed", given.seed},
                        {"jobs", given.jobs},
                        {"overrides", given.overrides}};
  manifest["options"] = options_json;
  manifest["seeds"] = {{"tune.seed", given.seed}};

  io::OutputBatch batch;
  const io::Json summary = io::tune_json(*problem, options, result);
  batch.write(dir / "search.csv", io::tune_search_csv(*problem, options, result));
  batch.write(dir / "tune.json", io::json_text(summary));
  batch.write(dir / "report.md", io::tune_report_markdown(*problem, options, result));
  if (result.found_feasible) {
    batch.write(dir / "tuned.yaml", io::tuned_fragment_yaml(*problem, result));
    const io::LoadedScenario tuned = io::tuned_scenario(*problem, result.best_evaluation().values);
    batch.write(dir / "tuned-scenario.yaml", io::to_yaml(tuned.scenario));
  }
  io::add_manifest(batch, dir, std::move(manifest));
  const std::vector<fs::path> files = batch.commit();

  const io::TuneEvaluation& start = result.start();
  const io::TuneEvaluation& best = result.best_evaluation();
  std::cout << "simulated " << result.history.size() << " candidates x " << cases << (cases == 1 ? " case" : " cases")
            << " on " << options.jobs << (options.jobs == 1 ? " thread" : " threads") << " in "
            << format_short(seconds, 3) << " s; " << result.stop_reason << "\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"start", value_text(start.objective), start.feasible ? "yes" : "no: " + start.failure});
  if (result.found_feasible)
    rows.push_back({"tuned (candidate " + std::to_string(best.index) + ")", value_text(best.objective), "yes"});
  std::cout << io::markdown_table(std::vector<std::string>{"gains", metric.key + " [" + metric.unit + "]", "feasible"},
                                  rows, {io::Align::left, io::Align::right, io::Align::left});
  std::string names;
  for (const fs::path& f : files) names += (names.empty() ? "" : ",") + f.filename().string();
  if (!result.found_feasible) {
    std::cout << "\nwrote " << shown(dir) << "/{" << names << "}\n";
    print_diagnostic(
        "no candidate was feasible (every one had a case limit_cycle, non_finite or invalid, or broke a "
        "--max): nothing tuned; see " +
        shown(dir / "search.csv"));
    return ExitCode::run_failed;
  }
  std::cout << "\nreplay: trackline run " << shown(problem->replay_file);
  for (const std::string& o : problem->replay_overrides) std::cout << " --set " << o;
  for (const std::string& o : io::tune_overrides(*problem, best.values)) std::cout << " --set " << o;
  std::cout << "\n\nwrote " << shown(dir) << "/{" << names << "}\n";
  return ExitCode::success;
}

/// A word of `spelled`'s table, or a usage error naming them.
template <class E>
CLI::Validator spelled_word(std::string what) {
  return CLI::Validator(
      [what](const std::string& text) -> std::string {
        if (parse_spelling<E>(text)) return {};
        std::string listed;
        for (E value : all_values<E>) listed += (listed.empty() ? "" : ", ") + std::string(to_string(value));
        return "'" + text + "' is not " + what + ": one of " + listed;
      },
      "", what);
}

}  // namespace

Command add_tune(CLI::App& parent) {
  const auto [app, options] = add_subcommand<TuneCommandOptions>(
      parent, "tune",
      "Tune a controller's gains numerically (NLopt) for the least value of an index over a scenario or a sweep "
      "spec's cases, without limit cycles",
      "\nThe gains (default: every gain of the design rule the controller uses, from a factor 4 below the lesser "
      "of its value in the scenario and the design rule's to a factor 4 above the greater) are searched as ln(gain) by "
      "NLopt's derivative-free --algorithm; each candidate runs every "
      "case (a SPEC's grid or draws; cases in parallel, --jobs), and its value is the --aggregate of --metric over "
      "them. A candidate with a case limit_cycle, non_finite or invalid, or above a --max, is infeasible (a penalty, "
      "docs/tuning.md D18-D22). The search is the same for any --jobs and, for a --seed, on every run. Writes "
      "DIR/tuned.yaml (the tuned gains as a scenario fragment), DIR/tuned-scenario.yaml (the whole tuned scenario), "
      "DIR/search.csv (every candidate), DIR/tune.json, DIR/report.md and DIR/manifest.json, together; prints the "
      "start's and the tuned value and the --set overrides that replay it. Exit 1 if no candidate was feasible.\n");
  app->add_option("SCENARIO|SPEC", options->input, "Scenario file, or sweep spec (a file with a `base` key)")
      ->required();
  add_set_option(*app, options->overrides);
  app->add_option("--controller", options->controller, "The controller tuned (default: the scenario's)")
      ->type_name("NAME");
  app->add_option("--metric", options->metric, "The index minimised: any key of summary.json's metrics")
      ->type_name("KEY")
      ->capture_default_str();
  app->add_option("--bound", options->bounds,
                  "A searched gain and its range, e.g. controller.omega_n=0.05:0.4 (0 < LO < HI); repeatable")
      ->type_name("KEY=LO:HI");
  app->add_option("--max", options->constraints,
                  "An upper limit on an index, the largest over the cases, e.g. rms_rudder_rate=0.02; repeatable")
      ->type_name("KEY=VALUE");
  app->add_option("--aggregate", options->aggregate, "The value of a candidate over the cases: mean or max")
      ->type_name("mean|max")
      ->check(spelled_word<io::TuneAggregate>("an aggregate"))
      ->capture_default_str();
  app->add_option("--algorithm", options->algorithm,
                  "NLopt's algorithm: LN_SBPLX, LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA or GN_CRS2_LM+LN_SBPLX")
      ->type_name("NAME")
      ->check(spelled_word<io::TuneAlgorithm>("an algorithm"))
      ->capture_default_str();
  app->add_option("--max-evaluations", options->max_evaluations, "Candidates simulated, the start included")
      ->check(CLI::Range(std::size_t{2}, std::size_t{100000}))
      ->capture_default_str();
  app->add_option("--seed", options->seed, "The seed of the global algorithm's draws (nlopt_srand)")
      ->capture_default_str();
  add_jobs_option(*app, options->jobs, 4096, "Cases run in parallel (the results do not depend on it)");
  add_lanes_option(*app, options->lanes);
  add_out_option(*app, options->out)->capture_default_str();
  add_allow_long_option(*app, options->allow_long);
  return {app, [options] { return tune(*options); }};
}

}  // namespace trackline::cli
