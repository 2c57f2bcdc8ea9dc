/// @file
/// `trackline reproduce [--out DIR] [--step H]`: the paper's three cases with its three
/// controllers, under the parameter set that reproduces Table 2 and under the values the
/// paper prints; Table 2 beside the paper's, results.json, one CSV per run, Figures 4-6.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/study/parallel.hpp"
#include "trackline/study/recorded_run.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;
using paper::ParameterSet;

constexpr std::array<ParameterSet, 2> parameter_sets{ParameterSet::reproduction, ParameterSet::printed};

/// One cell of the 2 x 3 x 3 study.
struct Cell {
  ParameterSet set;
  int paper_case;
  ControllerType controller;
  Validated<Scenario> scenario;  ///< validated once, as the cell is made
  std::size_t run = 0;  ///< index of the run that produces this cell
  bool shared = false;  ///< a printed-set cell that reuses the default set's run
  fs::path csv;         ///< the run's CSV, relative to DIR (printed set: printed/...)
};

/// What a worker thread produces for one run.
struct RunOutput {
  RunResult result;
  std::string csv;
};

/// A parameter worth printing beside a result: its JSON key, symbol, unit and value.
struct KeyParameter {
  const char* key;
  const char* symbol;
  const char* unit;
  double value;
};

/// The key parameters of a scenario's controller, plus T_f and h: the one list behind the
/// "parameters" of results.json and the parameter lines of table2.md.
std::vector<KeyParameter> key_parameters(const Scenario& s) {
  const TlcParams& tlc = s.controller.tlc;
  std::vector<KeyParameter> p{{"omega_n", "ω_n", "rad/s", tlc.omega_n},
                              {"zeta", "ζ", "", tlc.zeta},
                              {"k", "k", "1/m", tlc.k},
                              {"sold_time_constant", "T_s", "s", tlc.sold.time_constant}};
  if (s.controller.type == ControllerType::ndo_tlc) p.push_back({"ndo_gain", "c", "1/s", s.controller.ndo.gain});
  if (s.controller.type == ControllerType::fdo_tlc) {
    p.push_back({"epsilon", "ε", "1/s", s.controller.fdo.epsilon});
    p.push_back({"beta", "β", "", s.controller.fdo.beta});
  }
  p.push_back({"duration", "T_f", "s", s.simulation.duration});
  p.push_back({"step", "h", "s", s.simulation.step});
  return p;
}

io::Json parameters_json(const Scenario& s) {
  io::Json j = io::Json::object();
  for (const KeyParameter& p : key_parameters(s)) j[p.key] = p.value;
  return j;
}

std::string parameters_text(const Scenario& s) {
  std::string out;
  for (const KeyParameter& p : key_parameters(s)) {
    if (!out.empty()) out += ", ";
    out += std::string(p.symbol) + " = " + format_short(p.value, 6) + (*p.unit ? " " : "") + p.unit;
  }
  return out;
}

/// All cells. A printed-set cell whose key parameters equal the default's shares its run
/// (TLC: the sets differ only in NDO-TLC's omega_n and FDO-TLC's epsilon).
std::vector<Cell> make_cells(double step) {
  std::vector<Cell> cells;
  for (ParameterSet set : parameter_sets)
    for (int k = 1; k <= paper::case_count; ++k)
      for (ControllerType type : paper::table2_controllers) {
        Scenario s = paper::case_scenario(k, type, set);
        s.simulation.step = step;
        // A --step that does not divide the duration or the output interval fails here (65).
        cells.push_back(Cell{set, k, type, Validated<Scenario>(std::move(s)), 0, false, {}});
      }
  std::size_t runs = 0;
  for (Cell& c : cells) {
    const fs::path name = "case" + std::to_string(c.paper_case) + "-" + std::string(to_string(c.controller)) + ".csv";
    const auto twin = std::find_if(cells.begin(), cells.end(), [&](const Cell& d) {
      return d.set == ParameterSet::reproduction && d.paper_case == c.paper_case && d.controller == c.controller;
    });
    c.shared = c.set == ParameterSet::printed && parameters_json(*twin->scenario) == parameters_json(*c.scenario);
    if (c.shared) {
      c.run = twin->run;
      c.csv = twin->csv;
    } else {
      c.run = runs++;
      c.csv = c.set == ParameterSet::printed ? "printed" / name : name;
    }
  }
  return cells;
}

/// Runs every distinct scenario on `jobs` threads (io::parallel_for). Each run is
/// independent and lands in its own slot, so the results do not depend on the thread count.
std::vector<RunOutput> run_all(const std::vector<Cell>& cells, unsigned jobs) {
  std::vector<const Validated<Scenario>*> scenarios;
  for (const Cell& c : cells)
    if (!c.shared) scenarios.push_back(&c.scenario);
  std::vector<RunOutput> outputs(scenarios.size());
  // A worker's exception is rethrown here once the others have stopped, for main to report.
  io::parallel_for(scenarios.size(), jobs, [&](std::size_t i) {
    io::RecordedRun run = io::simulate_recorded(*scenarios[i]);
    outputs[i] = RunOutput{run.result, io::trajectory_csv(run.samples, (*scenarios[i])->vessel.yaw_input())};
  });
  return outputs;
}

std::string ratio_text(double ours, double theirs) { return format_fixed(ours / theirs, 3); }

/// Table 2 for one parameter set, with a heading and the parameters that set uses.
std::string table2_text(const std::vector<Cell>& cells, const std::vector<RunOutput>& outputs, ParameterSet set) {
  const bool printed = set == ParameterSet::printed;
  std::string out =
      std::string("## Table 2, parameter set \"") + std::string(trackline::to_string(set)) + "\": ITAE of w_e [rad s²]\n\n";
  out += printed ? "The values the paper prints in section 5; where it prints none, the default set's readings.\n\n"
                 : "The readings that reproduce the paper's Table 2 (see docs/reproduction.md).\n\n";
  out += "Parameters:\n\n";
  for (const Cell& c : cells)
    if (c.set == set && c.paper_case == 1)
      out += "- " + std::string(display_name(c.controller)) + ": " + parameters_text(*c.scenario) + "\n";
  out += "\n";
  std::vector<std::string> header{"case"};
  std::vector<io::Align> align{io::Align::left};
  for (ControllerType t : paper::table2_controllers) {
    header.insert(header.end(), {std::string(display_name(t)), "paper", "ratio"});
    align.insert(align.end(), {io::Align::right, io::Align::right, io::Align::right});
  }
  bool any_shared = false;
  std::vector<std::vector<std::string>> rows;
  for (int k = 1; k <= paper::case_count; ++k) {
    std::vector<std::string> row{std::to_string(k)};
    for (ControllerType t : paper::table2_controllers) {
      const auto cell = std::find_if(cells.begin(), cells.end(), [&](const Cell& c) {
        return c.set == set && c.paper_case == k && c.controller == t;
      });
      const double ours = outputs[cell->run].result.metrics.itae_we;
      const double theirs = paper::table2_itae(t, k);
      any_shared = any_shared || cell->shared;
      row.insert(row.end(), {format_short(ours, 5) + (cell->shared ? " †" : ""), format_short(theirs, 5),
                             ratio_text(ours, theirs)});
    }
    rows.push_back(std::move(row));
  }
  out += io::markdown_table(header, rows, align);
  if (any_shared) out += "\n† the default set's run: no parameter of this controller differs between the sets.\n";
  return out;
}

io::Json results_json(const std::vector<Cell>& cells, const std::vector<RunOutput>& outputs) {
  io::Json records = io::Json::array();
  for (const Cell& c : cells) {
    const RunResult& result = outputs[c.run].result;
    const double theirs = paper::table2_itae(c.controller, c.paper_case);
    io::Json r;
    r["controller"] = std::string(to_string(c.controller));
    r["case"] = c.paper_case;
    r["parameter_set"] = std::string(trackline::to_string(c.set));
    r["parameters"] = parameters_json(*c.scenario);
    r["itae_we"] = result.metrics.itae_we;
    r["paper_itae_we"] = theirs;
    r["ratio"] = result.metrics.itae_we / theirs;
    const io::Json summary = io::summary_json(*c.scenario, result);
    for (const auto& [key, value] : summary.items())
      if (!r.contains(key)) r[key] = value;
    r["csv"] = c.csv.generic_string();
    if (c.shared) r["same_run_as"] = std::string(trackline::to_string(ParameterSet::reproduction));
    records.push_back(std::move(r));
  }
  return records;
}

/// Figures 4-6 of the paper from the default set's CSVs: Figure 4 = TLC in cases 1-3,
/// Figures 5 and 6 = the three controllers in cases 2 and 3.
std::vector<io::PaperFigure> paper_figures(const std::vector<Cell>& cells, const fs::path& dir) {
  auto find = [&](int k, ControllerType t) -> const Cell& {
    return *std::find_if(cells.begin(), cells.end(), [&](const Cell& c) {
      return c.set == ParameterSet::reproduction && c.paper_case == k && c.controller == t;
    });
  };
  const Scenario& first = *cells.front().scenario;
  const double duration = first.simulation.duration;
  const int stride = figure_stride(duration, first.output.interval, first.simulation.step);
  // Insets: the path once it has nearly reached the line (1/(k U) = 40 s time constant),
  // and w_e after its transient, where the controllers' residual oscillations differ.
  auto figure = [&](std::string name, std::string title) {
    return io::PaperFigure{std::move(name), std::move(title), {}, duration, 300.0, 100.0, stride};
  };
  io::PaperFigure fig4 = figure("figure4", "Figure 4. Simulation results of the TLC method");
  for (int k = 1; k <= paper::case_count; ++k)
    fig4.curves.push_back({"Case " + std::to_string(k), dir / find(k, ControllerType::tlc).csv});
  std::vector<io::PaperFigure> figures{fig4};
  for (int k : {2, 3}) {
    io::PaperFigure f =
        figure("figure" + std::to_string(k + 3),
               "Figure " + std::to_string(k + 3) + ". Simulation results under Case " + std::to_string(k));
    for (ControllerType t : paper::table2_controllers)
      f.curves.push_back({std::string(display_name(t)), dir / find(k, t).csv});
    figures.push_back(std::move(f));
  }
  return figures;
}

/// --step is a finite number > 0; whether it divides the runs' spans is the scenarios' rule.
CLI::Validator positive_step() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        double h = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), h);
        if (error != std::errc() || end != text.data() + text.size()) return text + " is not a number";
        if (!(std::isfinite(h) && h > 0.0)) return text + " must be finite and > 0";
        return {};
      },
      "", "positive step");
}

/// The command line of `trackline reproduce`.
struct ReproduceOptions {
  std::string out = "out/paper";
  double step = SimulationParams{}.step;
  unsigned jobs = 2;
  bool no_figures = false;
  bool allow_long = false;  ///< --allow-long: run past the cost limits (check_cost, output/cost.hpp)
};

/// Runs the study, then writes every output as one batch.
ExitCode reproduce(const ReproduceOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const fs::path dir(options.out);
  const std::vector<Cell> cells = make_cells(options.step);  // each validated
  // Each distinct run: its CSV written and, until the batch, held as text with its samples.
  io::RunCost cost;
  for (const Cell& c : cells)
    if (!c.shared) cost += io::estimate_run(*c.scenario, {true, sizeof(Sample) + io::trajectory_csv_row_bytes, false});
  check_cost(cost, "reproduce", options.allow_long);
  // Fail on an unusable output directory before computing anything.
  io::claim_output_directory(dir);
  io::ensure_directory(dir / "printed");

  const std::vector<RunOutput> outputs = run_all(cells, options.jobs);
  const auto simulated = clock::now();

  std::string tables;
  for (ParameterSet set : parameter_sets) tables += (tables.empty() ? "" : "\n") + table2_text(cells, outputs, set);

  // Everything is computed; now write it, all files of the batch or none.
  io::OutputBatch batch;
  batch.write(dir / "table2.md", "# Qiu et al. 2018, Table 2 reproduced by trackline\n\n" + tables);
  batch.write(dir / "results.json", io::json_text(results_json(cells, outputs)));
  for (const Cell& c : cells)
    if (!c.shared) batch.write(dir / c.csv, outputs[c.run].csv);
  std::vector<Figure> figures;
  std::vector<std::string> names;
  for (const io::PaperFigure& f : paper_figures(cells, dir)) {
    Figure figure{f.name, io::gnuplot_script(f, dir), {}};
    for (const io::FigureCurve& curve : f.curves) figure.data.push_back(curve.data);
    figures.push_back(std::move(figure));
    names.push_back(f.name);
  }
  const bool rendered = add_figures(batch, dir, figures, options.no_figures);
  // The paper's cases are built in (paper/qiu2018.hpp): the version, revision and options
  // say everything that made them.
  io::Json manifest = manifest_for("reproduce");
  manifest["options"] = {{"step_s", options.step}, {"jobs", options.jobs}, {"no_figures", options.no_figures}};
  io::add_manifest(batch, dir, std::move(manifest));
  batch.commit();
  const auto end = clock::now();

  std::cout << tables << '\n';
  const auto seconds = [](auto d) { return format_short(std::chrono::duration<double>(d).count(), 3); };
  std::cout << "wall time: " << seconds(end - start) << " s (" << outputs.size() << " runs on " << options.jobs
            << (options.jobs == 1 ? " thread: " : " threads: ") << seconds(simulated - start) << " s; writing"
            << (rendered ? " and figures: " : ": ") << seconds(end - simulated) << " s)\n";
  std::cout << "wrote " << shown(dir) << "/{table2.md,results.json,case*.csv,printed/case*.csv,figure{4,5,6}.gp"
            << (rendered ? ",figure{4,5,6}.png,figure{4,5,6}.svg}" : "}") << '\n';
  report_figures(dir, names, rendered, options.no_figures);
  return ExitCode::success;
}

}  // namespace

Command add_reproduce(CLI::App& parent) {
  const auto [app, options] = add_subcommand<ReproduceOptions>(
      parent, "reproduce",
      "Reproduce the paper's Table 2 and Figures 4-6 into DIR (3 controllers x 3 cases, two parameter sets)",
      "\nRuns TLC, NDO-TLC and FDO-TLC in the paper's cases 1-3 with the parameters that reproduce Table 2 "
      "(\"default\") and with the values the paper prints (\"printed\"; TLC has none that differ and shares the "
      "default run). Prints both Table 2s beside the paper's and the wall time; writes DIR/table2.md, "
      "DIR/results.json, DIR/case<k>-<controller>.csv, DIR/printed/case<k>-<controller>.csv, DIR/figure{4,5,6}.gp "
      "and, with gnuplot on PATH, DIR/figure{4,5,6}.png and .svg. All files are written together or not at all.\n");
  add_out_option(*app, options->out)->capture_default_str();
  app->add_option("--step", options->step,
                  "RK4 step [s]; it must divide the duration (520 s) and the output interval (0.1 s) into whole steps")
      ->type_name("H")
      ->check(positive_step())
      ->capture_default_str();
  add_jobs_option(*app, options->jobs);
  add_figure_options(*app, options->no_figures, "Write the figure data and gnuplot scripts but do not run gnuplot");
  add_allow_long_option(*app, options->allow_long);

  return {app, [options] { return reproduce(*options); }};
}

}  // namespace trackline::cli
