/// @file
/// The route and signals figures of `trackline run` and `trackline compare`.

#include <algorithm>
#include <cmath>

#include "commands.hpp"

namespace trackline::cli {

namespace fs = std::filesystem;

bool add_route_figures(io::OutputBatch& batch, const fs::path& dir, const Scenario& scenario,
                       const std::vector<io::FigureCurve>& curves, const io::TrackExtent& extent, bool no_figures) {
  // About 2600 points a curve, as reproduce's figures: finer than the pixels, SVGs stay small.
  const double rows = scenario.simulation.duration / std::max(scenario.output.interval, scenario.simulation.step);
  const int stride = std::max(1, static_cast<int>(std::ceil(rows / 2600.0)));
  const io::RouteFigure route{"route", scenario.name + ": route and tracks", curves, scenario.path, extent, stride};
  const io::SignalsFigure signals{"signals", scenario.name + ": w_e, cross-track error and rudder", curves,
                                  scenario.simulation.duration, stride};
  const std::array<std::pair<std::string, std::string>, 2> scripts{
      {{route.name, io::gnuplot_route_script(route, dir)}, {signals.name, io::gnuplot_signals_script(signals, dir)}}};

  const std::optional<fs::path> gnuplot = no_figures ? std::nullopt : io::find_program("gnuplot");
  std::vector<io::GnuplotJob> jobs;
  for (const auto& [name, text] : scripts) {
    const fs::path script = dir / (name + ".gp");
    batch.write(script, text);
    if (!gnuplot) continue;
    // Point gnuplot at the temporaries: nothing is under its final name before the commit.
    io::GnuplotJob job{io::temporary_path(script), script.string(), {}};
    for (std::size_t i = 0; i < curves.size(); ++i)
      job.variables.emplace_back(io::curve_variable(i), io::temporary_path(curves[i].data).string());
    job.variables.emplace_back("png", batch.reserve(dir / (name + ".png")).string());
    job.variables.emplace_back("svg", batch.reserve(dir / (name + ".svg")).string());
    jobs.push_back(std::move(job));
  }
  if (gnuplot) io::run_gnuplot(*gnuplot, jobs);
  return gnuplot.has_value();
}

void report_route_figures(const fs::path& dir, bool rendered, bool no_figures) {
  if (!rendered && !no_figures)
    print_diagnostic("gnuplot not found: figures not rendered; install gnuplot-nox and run: gnuplot " +
                     (dir / "route.gp").string() + " and gnuplot " + (dir / "signals.gp").string());
}

}  // namespace trackline::cli
