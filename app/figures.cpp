/// @file
/// How the CLI writes and renders its figures (every command that draws one), and the route
/// and signals figures of `trackline run` and `trackline compare`.

#include <algorithm>
#include <cmath>

#include "commands.hpp"

namespace trackline::cli {

namespace fs = std::filesystem;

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
  if (gnuplot) io::run_gnuplot(*gnuplot, jobs);
  return gnuplot.has_value();
}

void report_figures(const fs::path& dir, const std::vector<std::string>& names, bool rendered, bool no_figures) {
  if (rendered || no_figures || names.empty()) return;
  std::string commands;
  for (const std::string& name : names) commands += (commands.empty() ? "gnuplot " : " and gnuplot ") + shown(dir / (name + ".gp"));
  print_diagnostic("gnuplot not found: figures not rendered; install gnuplot-nox and run: " + commands);
}

bool add_route_figures(io::OutputBatch& batch, const fs::path& dir, const Scenario& scenario,
                       const std::vector<io::FigureCurve>& curves, const io::TrackExtent& extent, bool no_figures) {
  const int stride = figure_stride(scenario.simulation.duration, scenario.output.interval, scenario.simulation.step);
  const io::RouteFigure route{"route", scenario.name + ": route and tracks", curves, scenario.path, extent, stride};
  const io::SignalsFigure signals{"signals", scenario.name + ": w_e, cross-track error and rudder", curves,
                                  scenario.simulation.duration, stride};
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
