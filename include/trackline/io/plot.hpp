#pragma once
/// @file
/// Figures in the layout of the paper's Figures 4-6, drawn by gnuplot: trackline writes a
/// gnuplot script next to the trajectory CSVs and runs gnuplot on it. Every file name in a
/// script is a gnuplot variable with a default, so the CLI can point gnuplot at temporary
/// names (whole-or-nothing output) while the saved script renders the final names when a
/// user runs `gnuplot DIR/figure4.gp`.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trackline::io {

/// One curve: its legend title and the trajectory CSV (csv.hpp columns) it is read from.
struct FigureCurve {
  std::string title;
  std::filesystem::path data;
};

/// A 2x2 figure: (a) path y over x with the track line y = 0, (b) course psi [deg],
/// (c) output w_e [rad], (d) rudder delta [deg], each over the whole run t [s], one legend.
/// Panels (a) and (c) can carry an inset that magnifies the end of the run, where the
/// controllers differ by far less than the initial transient.
struct PaperFigure {
  std::string name;                 ///< file stem, e.g. "figure4"
  std::string title;                ///< e.g. "Figure 4. Simulation results of the TLC method"
  std::vector<FigureCurve> curves;  ///< 1 to 4 curves, drawn with distinct colours and dashes
  double duration = 0.0;            ///< end of the time axes [s]
  double path_zoom_from = -1.0;     ///< inset of (a) over t >= this [s]; none if < 0 or >= duration
  double output_zoom_from = -1.0;   ///< inset of (c) over t >= this [s]; none if < 0 or >= duration
  int stride = 1;                   ///< plot every stride-th row (keeps the SVG small) [-]
};

/// The gnuplot variable that holds the data file of curve `index` (0-based): "data1", ...
[[nodiscard]] std::string curve_variable(std::size_t index);

/// The gnuplot script of `figure`. Its variables and defaults: data1.. = the curves' data
/// files, png = `dir`/<name>.png, svg = `dir`/<name>.svg; `gnuplot -e "png='x.png'"` overrides.
/// @throws std::invalid_argument if the figure has no curves or more than 4.
[[nodiscard]] std::string gnuplot_script(const PaperFigure& figure, const std::filesystem::path& dir);

/// The first executable `name` on PATH, or nullopt.
[[nodiscard]] std::optional<std::filesystem::path> find_program(std::string_view name);

/// One gnuplot invocation: variables set before the script runs (name, string value).
struct GnuplotJob {
  std::filesystem::path script;
  std::string label;  ///< how messages name the script (it may run from a temporary name)
  std::vector<std::pair<std::string, std::string>> variables;
};

/// Runs `gnuplot` on every job concurrently and waits for all of them. gnuplot's own
/// messages go to this process's stderr.
/// @throws OutputError (write) naming the first script that could not be started or failed.
void run_gnuplot(const std::filesystem::path& gnuplot, const std::vector<GnuplotJob>& jobs);

}  // namespace trackline::io
