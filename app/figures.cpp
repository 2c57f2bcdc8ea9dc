/// @file
/// How the CLI writes and renders its figures (every command that draws one), and the route
/// and signals figures of `trackline run` and `trackline compare`.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace trackline::cli {

namespace fs = std::filesystem;

namespace {

// The CLI's process-wide figure state: one --figure-timeout per command line, one list of
// the figures that failed, reported by main at exit (the library only returns the reasons).
std::atomic<double> figure_timeout_s{io::default_figure_timeout_s};
std::mutex failures_mutex;
std::vector<std::string> failures_so_far;

}  // namespace

double figure_timeout() noexcept { return figure_timeout_s; }

void add_figure_failure(std::string reason) {
  const std::lock_guard<std::mutex> guard(failures_mutex);
  failures_so_far.push_back(std::move(reason));
}

std::vector<std::string> figure_failures() {
  const std::lock_guard<std::mutex> guard(failures_mutex);
  return failures_so_far;
}

int figure_stride(double duration, double interval, double step) {
  const double rows = duration / std::max(interval, step);
  return std::max(1, static_cast<int>(std::ceil(rows / 2600.0)));
}

bool add_figures(io::OutputBatch& batch, const fs::path& dir, const std::vector<Figure>& figures, bool no_figures) {
  const std::optional<fs::path> gnuplot = no_figures ? std::nullopt : io::find_program("gnuplot");
  std::vector<io::GnuplotJob> jobs;
  for (const Figure& figure : figures) {
    const fs::path script = dir / (figure.name + ".gp");
    batch.write(script, figure.script);
    if (!gnuplot) continue;
    // Point gnuplot at the temporaries: nothing is under its final name before the commit.
    io::GnuplotJob job{io::temporary_path(script), script.string(), {}};
    for (std::size_t i = 0; i < figure.data.size(); ++i)
      job.variables.emplace_back(io::curve_variable(i), io::temporary_path(figure.data[i]).string());
    job.variables.emplace_back("png", batch.reserve(dir / (figure.name + ".png")).string());
    job.variables.emplace_back("svg", batch.reserve(dir / (figure.name + ".svg")).string());
    jobs.push_back(std::move(job));
  }
  if (!gnuplot) return false;
  // A figure that fails or times out costs only its own renderings: the data and the scripts
  // are committed, and main reports the reasons and exits 69.
  const std::vector<std::string> failures = io::run_gnuplot(*gnuplot, jobs, figure_timeout());
  bool all = true;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    if (failures[i].empty()) continue;
    add_figure_failure(failures[i]);
    all = false;
    batch.forget(dir / (figures[i].name + ".png"));
    batch.forget(dir / (figures[i].name + ".svg"));
  }
  return all;
}

void add_figure_timeout_option(CLI::App& command) {
  command
      .add_option_function<double>(
          "--figure-timeout", [](double seconds) { figure_timeout_s = seconds; },
          "Seconds gnuplot may take on the figures before it is killed; the data are written regardless (default " +
              format_short(io::default_figure_timeout_s, 3) + ")")
      ->type_name("SECONDS")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            double s = 0.0;
            try {
              std::size_t used = 0;
              s = std::stod(text, &used);
              if (used != text.size()) s = -1.0;
            } catch (const std::exception&) {
              s = -1.0;
            }
            if (std::isfinite(s) && s > 0.0 && s <= 86400.0) return {};
            return "'" + text + "' is not a number of seconds in (0, 86400]";
          },
          "", "seconds"));
}

void report_figures(const fs::path& dir, const std::vector<std::string>& names, bool rendered, bool no_figures) {
  // A gnuplot that ran and failed is reported by main, with its reason.
  if (rendered || no_figures || names.empty() || !figure_failures().empty()) return;
  std::string commands;
  for (const std::string& name : names) commands += (commands.empty() ? "gnuplot " : " and gnuplot ") + shown(dir / (name + ".gp"));
  print_diagnostic("gnuplot not found: figures not rendered; install gnuplot-nox and run: " + commands);
}

bool add_route_figures(io::OutputBatch& batch, const fs::path& dir, const Scenario& scenario,
                       const std::vector<io::FigureCurve>& curves, const io::TrackExtent& extent, bool no_figures) {
  const int stride = figure_stride(scenario.simulation.duration, scenario.output.interval, scenario.simulation.step);
  const io::RouteFigure route{"route", scenario.name + ": route and tracks", curves, scenario.path, extent, stride};
  const YawInput& input = scenario.vessel.yaw_input();
  const bool lags =
      scenario.vessel.visit_type([]<class V>(std::type_identity<V>) { return VesselWithActuatorState<V>; });
  // A vessel with a state beyond the pose (surge, sway: the ships, the Otter) changes its speed
  // in a turn (the Mariner loses a fifth in a 35° turn); the Nomoto model's state is the pose
  // alone (VesselState) and its speed a constant, so its speed panel would be a flat line.
  const bool speed_varies = scenario.vessel.visit_type(
      []<class V>(std::type_identity<V>) { return !std::is_same_v<typename V::State, VesselState>; });
  const io::SignalsFigure signals{"signals",
                                  scenario.name + ": w_e, cross-track error, heading and course" +
                                      (speed_varies ? ", speed" : "") + " and " + std::string(input.short_name) +
                                      (lags ? " (actual; command dotted)" : ""),
                                  curves,
                                  scenario.simulation.duration,
                                  stride,
                                  input,
                                  lags,
                                  speed_varies};
  std::vector<fs::path> data;
  for (const io::FigureCurve& curve : curves) data.push_back(curve.data);
  return add_figures(batch, dir,
                     {{route.name, io::gnuplot_route_script(route, dir), data},
                      {signals.name, io::gnuplot_signals_script(signals, dir), data}},
                     no_figures);
}

void report_route_figures(const fs::path& dir, bool rendered, bool no_figures) {
  report_figures(dir, {"route", "signals"}, rendered, no_figures);
}

}  // namespace trackline::cli
