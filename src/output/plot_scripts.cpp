// The text of the figures' gnuplot scripts (output/plot.hpp), one builder per figure. Running
// gnuplot on them is gnuplot_process.cpp's job; the path geometry a route figure draws is
// the path's own sketch (guidance/path_sketch.hpp).
#include "trackline/output/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "trackline/core/error.hpp"
#include "trackline/guidance/path_sketch.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/terminal_text.hpp"

namespace trackline::io {
namespace fs = std::filesystem;

namespace {

/// gnuplot_string (the one quoting of text in the scripts).
std::string quote(std::string_view text) { return gnuplot_string(text); }

/// A title or key entry that holds user text (a scenario name in a figure's title, a curve's
/// name): drawn as written. In gnuplot's enhanced mode, which trackline's own labels use for
/// ψ_0 and w_e, "my_route_v2" would be set as "my", subscript "r", "oute", subscript "v", "2".
std::string user_text(std::string_view text) { return quote(text) + " noenhanced"; }

/// One line of a script comment holding `text`: its control bytes escaped as on a terminal
/// (a newline would end the comment and start a command), and never ending in a backslash,
/// which would make gnuplot read the next line as part of the comment.
std::string comment_line(std::string_view text) {
  std::string s = "# " + terminal_text(text);
  if (s.back() == '\\') s += ' ';
  return s + "\n";
}

/// A rectangle in screen coordinates (0..1 of the canvas).
struct Box {
  double left, right, bottom, top;
};

/// One panel: its box, title, axis labels, and the trajectory columns it plots; the y
/// value is the column times `y_scale` (rad -> deg where the paper plots degrees).
struct Panel {
  Box box;
  const char* title;
  const char* x_label;
  const char* y_label;
  const char* x_column;
  const char* y_column;
  const char* y_scale;
};

// The 2x2 grid, placed by hand so that insets can be drawn inside panels and the four
// plot areas align exactly. The top tenth holds the figure title and the one legend.
constexpr std::array<Panel, 4> panels{{
    {{0.075, 0.475, 0.55, 0.87}, "(a) Path following result", "x [m]", "y [m]", "x_m", "y_m", ""},
    {{0.575, 0.975, 0.55, 0.87}, "(b) Course", "t [s]", "ψ [deg]", "t_s", "psi_rad", "*deg"},
    {{0.075, 0.475, 0.08, 0.40}, "(c) Output-redefinition w_e", "t [s]", "w_e [rad]", "t_s", "we_rad", ""},
    {{0.575, 0.975, 0.08, 0.40}, "(d) Rudder angle", "t [s]", "δ [deg]", "t_s", "rudder_rad", "*deg"},
}};

/// Where the legend sits: a row between the figure title and the top panels.
constexpr Box legend_box{0.15, 0.85, 0.915, 0.955};

/// Inset boxes of panels (a) and (c), in the empty space above the converged curves.
constexpr Box path_inset{0.235, 0.46, 0.675, 0.835};
constexpr Box output_inset{0.215, 0.46, 0.195, 0.365};

/// 1-based column of `name` among `columns` (csv.hpp is the one list of each CSV's columns).
int column_in(const std::vector<std::string>& columns, const char* name, const char* csv) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i) + 1;
  throw std::logic_error(std::string("plot: no ") + csv + " column " + name);
}

/// 1-based column of `name` in the trajectory CSV.
int column_of(const char* name) { return column_in(trajectory_columns(), name, "trajectory"); }

std::string margins(const Box& b) {
  return "  set lmargin at screen " + format_number(b.left) + "; set rmargin at screen " + format_number(b.right) +
         "; set bmargin at screen " + format_number(b.bottom) + "; set tmargin at screen " + format_number(b.top) + "\n";
}

/// The `plot` command drawing every curve of `panel`; with `from` >= 0 only rows with
/// t >= from (the others become NaN, which gnuplot skips).
std::string plot_curves(const PaperFigure& figure, const Panel& panel, double from) {
  const std::string x = "$" + std::to_string(column_of(panel.x_column));
  const std::string y = "$" + std::to_string(column_of(panel.y_column)) + panel.y_scale;
  const std::string t = "$" + std::to_string(column_of("t_s"));
  const std::string using_x = from >= 0.0 ? "(" + t + " >= " + format_number(from) + " ? " + x + " : NaN)" : "(" + x + ")";
  std::string s = "  plot";
  for (std::size_t i = 0; i < figure.curves.size(); ++i) {
    s += (i == 0 ? " " : ", \\\n       ") + curve_variable(i) + " every stride using " + using_x + ":(" + y +
         ") with lines lt " + std::to_string(i + 1) + " notitle";
  }
  return s;
}

/// An inset over t >= from inside `box`: a white card hiding the panel beneath, small tics.
std::string inset(const PaperFigure& figure, const Panel& panel, const Box& box, double from, bool track_line) {
  std::string s = "  # inset: the end of the run magnified\n";
  s += "  set object 1 rectangle from screen " + format_number(box.left - 0.05) + "," + format_number(box.bottom - 0.045) +
       " to screen " + format_number(box.right + 0.008) + "," + format_number(box.top + 0.03) +
       " fillcolor rgb 'white' fillstyle solid 1.0 border lc rgb '#999999' behind\n";
  s += margins(box);
  s += "  set title " + quote("zoom: t ≥ " + format_number(from) + " s") + " font ',10' offset 0,-0.7\n";
  s += "  set xlabel " + quote(panel.x_label) + " font ',10' offset 0,0.9\n";
  s += "  set ylabel " + quote(panel.y_label) + " font ',10' offset 2.2,0\n";
  s += "  set tics font ',10'\n  set xtics offset 0,0.4\n  set ytics offset 0.6,0\n";
  s += panel.x_column == std::string("t_s") ? "  set xrange [" + format_number(from) + ":duration]\n" : "  set xrange [*:*]\n";
  s += plot_curves(figure, panel, from);
  if (track_line) s += ", \\\n       0 with lines ls 100 notitle";
  s += "\n  unset object 1\n  set tics font ''\n  set xtics offset 0,0\n  set ytics offset 0,0\n";
  return s;
}

/// The head of every script of `figure`: its title, how to render it again, and the file-name
/// variables with their defaults (data1.. = the data of its curves, or its one `data`; png
/// and svg = DIR/<name>.png, .svg). DIR made absolute, so that `gnuplot DIR/figure4.gp` works
/// from any working directory.
template <class Figure>
std::string preamble(const Figure& figure, const fs::path& dir) {
  const fs::path base = fs::absolute(dir).lexically_normal();
  std::vector<fs::path> data;
  if constexpr (requires { figure.curves; }) {
    for (const FigureCurve& curve : figure.curves) data.push_back(curve.data);
  } else {
    data.push_back(figure.data);
  }
  const std::string& name = figure.name;
  std::string s = comment_line(figure.title);
  s += comment_line("Written by trackline. Render again with: gnuplot " + shell_word((base / (name + ".gp")).string()));
  s += "# Every file name below is a variable; override one with gnuplot -e \"png='other.png'\".\n";
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::string v = curve_variable(i);
    s += "if (!exists(\"" + v + "\")) " + v + " = " + quote(fs::absolute(data[i]).lexically_normal().string()) + "\n";
  }
  s += "if (!exists(\"png\")) png = " + quote((base / (name + ".png")).string()) + "\n";
  s += "if (!exists(\"svg\")) svg = " + quote((base / (name + ".svg")).string()) + "\n";
  return s;
}

}  // namespace

std::string curve_variable(std::size_t index) { return "data" + std::to_string(index + 1); }

std::string gnuplot_string(std::string_view text) {
  // Single quotes: gnuplot expands nothing inside them (no `command`, no @macro, no
  // backslash escape), unlike double quotes. A control byte cannot stand inside one (a
  // newline would end the string and the line, and the rest would run as a command), so it
  // is a double-quoted octal escape "\ooo" (digits only: nothing to expand) joined on with
  // gnuplot's `.`; so is a quote, since gnuplot 5.4 reads a doubled quote at the start of
  // a string as the empty string (a lone quote, four quotes, is a syntax error there). NUL,
  // which would end gnuplot's C string, is the visible text \0.
  std::string out;
  bool open = false;  // inside a single-quoted run
  const auto join = [&] {
    if (!out.empty()) out += " . ";
  };
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c != 0 && (c < 0x20 || c == 0x7f || c == '\'')) {
      if (open) out += '\'';
      open = false;
      join();
      static constexpr char octal[] = "01234567";
      out += "\"\\";
      out += octal[(c >> 6) & 7];
      out += octal[(c >> 3) & 7];
      out += octal[c & 7];
      out += '"';
      continue;
    }
    if (!open) {
      join();
      out += '\'';
      open = true;
    }
    out += c == 0 ? std::string_view("\\0") : std::string_view(&ch, 1);
  }
  if (open) out += '\'';
  return out.empty() ? "''" : out;
}

std::string shell_word(std::string_view text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_script(const PaperFigure& figure, const fs::path& dir) {
  if (figure.curves.empty() || figure.curves.size() > 4)
    throw std::invalid_argument("gnuplot_script: a figure needs 1 to 4 curves, not " +
                                std::to_string(figure.curves.size()));
  std::string s = preamble(figure, dir);
  s += "\n# Trajectory columns:";
  const std::vector<std::string> columns = trajectory_columns(figure.input);
  for (std::size_t i = 0; i < columns.size(); ++i) s += " " + std::to_string(i + 1) + "=" + columns[i];
  s += "\nduration = " + format_number(figure.duration) + "\n";
  s += "stride = " + std::to_string(std::max(figure.stride, 1)) + "\n";
  s += R"(
set encoding utf8
set datafile separator comma
set datafile columnheaders
deg = 180.0 / pi
# Okabe-Ito colours, told apart by dash pattern too (print and colour-blind readers).
set linetype 1 lc rgb '#0072B2' lw 2.5 dt 1
set linetype 2 lc rgb '#D55E00' lw 2.5 dt 2
set linetype 3 lc rgb '#009E73' lw 2.5 dt 4
set linetype 4 lc rgb '#CC79A7' lw 2.5 dt 5
set style line 100 lc rgb '#000000' lw 1.5 dt 3
set grid lc rgb '#d8d8d8' lw 1
set border lw 1.2
set tics nomirror out
set samples 2

do for [pass = 1:2] {
  if (pass == 1) {
    set terminal pngcairo size 1400,1000 enhanced font 'Sans,13' linewidth 1
    set output png
  } else {
    set terminal svg size 1400,1000 dynamic enhanced font 'Sans,13' linewidth 1
    set output svg
  }
)";
  s += "  set multiplot title " + quote(figure.title) + " font ',16'\n";
  // Panel (d) shows the vessel's yaw input in its display unit (the rudder in degrees).
  const std::string input_title = "(d) " + std::string(figure.input.title);
  const std::string input_label = figure.input.axis_label();
  const std::string input_scale(figure.input.gnuplot_scale());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    Panel panel = panels[p];
    if (panel.y_column == std::string_view("rudder_rad")) {
      panel.title = input_title.c_str();
      panel.y_label = input_label.c_str();
      panel.y_scale = input_scale.c_str();
    }
    s += "  # " + std::string(panel.title) + "\n";
    s += margins(panel.box);
    s += "  set title " + quote(panel.title) + " font ',14' offset 0,0\n";
    s += "  set xlabel " + quote(panel.x_label) + " font '' offset 0,0\n";
    s += "  set ylabel " + quote(panel.y_label) + " font '' offset 0,0\n";
    s += "  unset key\n";
    s += p == 0 ? "  set xrange [0:*]; set autoscale xfixmax\n" : "  set autoscale xfix\n  set xrange [0:duration]\n";
    s += plot_curves(figure, panel, -1.0);
    // The track line y = 0 (paper Figure 1); two samples draw a straight line.
    if (p == 0) s += ", \\\n       0 with lines ls 100 notitle";
    s += "\n";
    const double zoom = p == 0 ? figure.path_zoom_from : p == 2 ? figure.output_zoom_from : -1.0;
    if (zoom >= 0.0 && zoom < figure.duration) s += inset(figure, panel, p == 0 ? path_inset : output_inset, zoom, p == 0);
  }
  // One legend for the whole figure, in a row under its title: a frameless plot of
  // undefined curves whose only visible part is its key.
  s += "  # the legend\n" + margins(legend_box);
  s += "  unset border; unset tics; unset grid; unset title; unset xlabel; unset ylabel\n";
  s += "  set xrange [0:1]; set yrange [0:1]\n";
  s += "  set key center center horizontal maxrows 1 box samplen 5 spacing 1.2 width -2\n  plot";
  for (std::size_t i = 0; i < figure.curves.size(); ++i)
    s += (i == 0 ? " " : ", ") + std::string("NaN with lines lt ") + std::to_string(i + 1) + " title " +
         user_text(figure.curves[i].title);
  s += ", NaN with lines ls 100 title 'track line y = 0'\n";
  s += R"(  unset multiplot
  set border; set tics; set grid; set yrange [*:*]
}
set output
)";
  return s;
}

namespace {

/// The curve styles of the comparison figures: Okabe-Ito colours with distinct dash
/// patterns, so that up to max_comparison_curves runs stay apart in print and for
/// colour-blind readers; style 100 draws the path, 101 the switch circles.
constexpr const char* comparison_styles = R"(set linetype 1 lc rgb '#0072B2' lw 2 dt 1
set linetype 2 lc rgb '#D55E00' lw 2 dt 2
set linetype 3 lc rgb '#009E73' lw 2 dt 4
set linetype 4 lc rgb '#CC79A7' lw 2 dt 5
set linetype 5 lc rgb '#E69F00' lw 2 dt 1
set linetype 6 lc rgb '#56B4E9' lw 2 dt 2
set linetype 7 lc rgb '#999933' lw 2 dt 4
set linetype 8 lc rgb '#882255' lw 2 dt 5
set style line 100 lc rgb '#000000' lw 1.5 dt 3
set style line 101 lc rgb '#777777' lw 1 dt 1
set style line 102 lc rgb '#777777' lw 1.5 dt (12, 8)
set grid lc rgb '#d8d8d8' lw 1
set border lw 1.2
set tics nomirror out
)";

void check_curve_count(const char* function, std::size_t count) {
  if (count == 0 || count > max_comparison_curves)
    throw std::invalid_argument(std::string(function) + ": a figure needs 1 to " +
                                std::to_string(max_comparison_curves) + " curves, not " + std::to_string(count));
}

/// The two passes of a comparison script: PNG, then SVG, both `size`.
std::string render_passes(const std::string& size, const std::string& font) {
  return "do for [pass = 1:2] {\n"
         "  if (pass == 1) {\n"
         "    set terminal pngcairo size " + size + " enhanced font '" + font + "' linewidth 1\n"
         "    set output png\n"
         "  } else {\n"
         "    set terminal svg size " + size + " dynamic enhanced font '" + font + "' linewidth 1\n"
         "    set output svg\n"
         "  }\n";
}


/// An inline gnuplot data block `$name` of (x, y) rows with a header; polylines are
/// separated by a blank line, so that `with lines` does not join them.
std::string data_block(const std::string& name, const std::vector<Polyline>& lines) {
  std::string s = "$" + name + " << EOD\nx,y\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) s += "\n";
    for (const auto& [x, y] : lines[i]) s += format_number(x) + "," + format_number(y) + "\n";
  }
  return s + "EOD\n";
}

/// Widens `extent`'s reach with x_e = `along_track` [m] on `segment`: a higher segment
/// replaces it, the same one keeps the larger x_e, a lower one is behind it.
void add_reach(TrackExtent& extent, std::int64_t segment, double along_track) noexcept {
  if (segment < extent.last_segment) return;
  extent.last_along_track =
      segment > extent.last_segment ? along_track : std::max(extent.last_along_track, along_track);
  extent.last_segment = segment;
}

}  // namespace

void TrackExtent::add(const Sample& sample) noexcept {
  plane.add(sample.vessel.x, sample.vessel.y);
  if (std::isfinite(sample.frame.along_track)) add_reach(*this, sample.segment, sample.frame.along_track);
}

void TrackExtent::add(const TrackExtent& other) noexcept {
  plane.add(other.plane);
  if (other.last_segment >= 0) add_reach(*this, other.last_segment, other.last_along_track);
}

std::size_t route_figure_bytes(const PathParams& path) noexcept {
  constexpr std::size_t point_bytes = 48;  // two shortest doubles, a comma and a newline, rounded up
  constexpr std::size_t fixed = 16'384;    // the script around the data
  const std::size_t points =
      path.visit_type([&]<class P>(std::type_identity<P>) noexcept { return P::sketch_points(path.of<P>()); });
  return fixed + points * point_bytes;
}

std::string gnuplot_route_script(const RouteFigure& figure, const fs::path& dir) {
  check_curve_count("gnuplot_route_script", figure.curves.size());
  std::string s = preamble(figure, dir);

  // The path's geometry, as the path itself sketches it (guidance/path_sketch.hpp).
  const PathParams& path = figure.path;
  const PathSketch sketch =
      path.visit_type([&]<class P>(std::type_identity<P>) { return P::sketch(path.of<P>(), figure.extent); });
  const std::vector<Polyline>& path_lines = sketch.lines;
  const std::vector<Polyline>& switch_circles = sketch.circles;
  const Polyline& waypoints = sketch.waypoints;
  const Polyline& continued = sketch.continued;
  const std::string& path_title = sketch.title;
  s += "\n# The path (x north, y east [m]).\n" + data_block("path", path_lines);
  if (!continued.empty()) s += data_block("continued", {continued});
  if (!waypoints.empty()) s += data_block("waypoints", {waypoints});
  if (!switch_circles.empty()) s += data_block("switch", switch_circles);
  s += "\n# Trajectory columns: x_m = " + std::to_string(column_of("x_m")) + ", y_m = " + std::to_string(column_of("y_m"));
  s += "\nstride = " + std::to_string(std::max(figure.stride, 1)) + "\n";
  s += "\nset encoding utf8\nset datafile separator comma\nset datafile columnheaders\n";
  s += comparison_styles;
  // Equal scale on both axes, so that circles look round and distances compare.
  s += "set size ratio -1\nset key outside below horizontal box spacing 1.2 samplen 4\n";
  s += "set title " + user_text(figure.title) + " font ',15'\n";
  s += "set xlabel 'x, north [m]'\nset ylabel 'y, east [m]'\nset offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\n\n";
  s += render_passes("1200,900", "Sans,12");
  s += "  plot $path using 1:2 with lines ls 100 title " + quote(path_title);
  if (!continued.empty()) s += ", \\\n       $continued using 1:2 with lines ls 102 title 'last leg continued'";
  if (!switch_circles.empty())
    s += ", \\\n       $switch using 1:2 with lines ls 101 title " +
         quote(sketch.circles_title);
  if (!waypoints.empty()) s += ", \\\n       $waypoints using 1:2 with points pt 7 ps 1.3 lc rgb '#000000' title 'waypoints'";
  const std::string x = std::to_string(column_of("x_m")), y = std::to_string(column_of("y_m"));
  for (std::size_t i = 0; i < figure.curves.size(); ++i)
    s += ", \\\n       " + curve_variable(i) + " every stride using " + x + ":" + y + " with lines lt " +
         std::to_string(i + 1) + " title " + user_text(figure.curves[i].title);
  s += "\n}\nset output\n";
  return s;
}

std::string gnuplot_signals_script(const SignalsFigure& figure, const fs::path& dir) {
  check_curve_count("gnuplot_signals_script", figure.curves.size());
  std::string s = preamble(figure, dir);
  s += "\nduration = " + format_number(figure.duration) + "\n";
  s += "stride = " + std::to_string(std::max(figure.stride, 1)) + "\n";
  s += "\nset encoding utf8\nset datafile separator comma\nset datafile columnheaders\ndeg = 180.0 / pi\n";
  s += comparison_styles;
  s += "set xrange [0:duration]\n\n";
  s += render_passes("1200,1000", "Sans,12");
  s += "  set multiplot layout 3,1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, 0.075, 0.92 spacing 0, 0.07\n";
  struct SignalPanel {
    const char* title;
    const char* y_label;
    const char* column;
    const char* scale;
  };
  // The last panel is the vessel's yaw input in its display unit (the rudder in degrees).
  const std::string input_title(figure.input.title);
  const std::string input_label = figure.input.axis_label();
  const std::string input_scale(figure.input.gnuplot_scale());
  const std::array<SignalPanel, 3> signal_panels{{
      {"Output-redefinition w_e", "w_e [rad]", "we_rad", ""},
      {"Cross-track error y_e", "y_e [m]", "cross_track_m", ""},
      {input_title.c_str(), input_label.c_str(), "rudder_angle_rad", input_scale.c_str()},
  }};
  const std::string t = "$" + std::to_string(column_of("t_s"));
  for (std::size_t p = 0; p < signal_panels.size(); ++p) {
    const SignalPanel& panel = signal_panels[p];
    s += "  set title " + quote(panel.title) + "\n";
    s += "  set ylabel " + quote(panel.y_label) + "\n";
    s += std::string("  set xlabel ") + (p + 1 == signal_panels.size() ? "'t [s]'" : "''") + "\n";
    s += p == 0 ? "  set key top right box opaque spacing 1.1 samplen 4 width 2\n" : "  unset key\n";
    const std::string y = "$" + std::to_string(column_of(panel.column)) + panel.scale;
    s += "  plot";
    for (std::size_t i = 0; i < figure.curves.size(); ++i)
      s += (i == 0 ? " " : ", \\\n       ") + curve_variable(i) + " every stride using (" + t + "):(" + y +
           ") with lines lt " + std::to_string(i + 1) + " title " + user_text(figure.curves[i].title);
    // The actual input is drawn; the command applied, where it differs, dashed and thin.
    if (p + 1 == signal_panels.size() && figure.command_dashed) {
      const std::string command = "$" + std::to_string(column_of("rudder_rad")) + panel.scale;
      for (std::size_t i = 0; i < figure.curves.size(); ++i)
        s += ", \\\n       " + curve_variable(i) + " every stride using (" + t + "):(" + command + ") with lines lt " +
             std::to_string(i + 1) + " dt 3 lw 1 notitle";
    }
    s += "\n";
  }
  s += "  unset multiplot\n}\nset output\n";
  return s;
}

namespace {

/// gnuplot's reference to column `name` of the manoeuvre CSV: "$<1-based index>". The
/// heading steps' list is the others' with two columns after them, so one index serves all.
std::string manoeuvre_column(const char* name) {
  return "$" + std::to_string(
                   column_in(manoeuvre_columns(rudder_angle_input, ManoeuvreType::heading_steps), name, "manoeuvre"));
}

/// The head shared by the manoeuvre figures: the preamble (data1 = the manoeuvre CSV), the
/// column map, the stride, the original heading ψ0 [rad] the heading changes are taken from
/// (shortest round-trip text, so that the plotted change is the one the indices were computed
/// from) and the execute time [s], then the duration [s] of a figure over time.
template <class Figure>
std::string manoeuvre_head(const Figure& figure, const fs::path& dir) {
  const TrialOrigin& origin = figure.origin;
  const int stride = figure.stride;
  std::string s = preamble(figure, dir);
  s += "\n# Manoeuvre columns:";
  const ManoeuvreType type =
      std::is_same_v<Figure, HeadingStepsFigure> ? ManoeuvreType::heading_steps : ManoeuvreType::turning_circle;
  const std::vector<std::string> columns = manoeuvre_columns(figure.input, type);
  for (std::size_t i = 0; i < columns.size(); ++i) s += " " + std::to_string(i + 1) + "=" + columns[i];
  s += "\nstride = " + std::to_string(std::max(stride, 1)) + "\n";
  s += "psi0 = " + format_number(origin.original_heading) + "  # the original heading [rad]\n";
  s += "execute = " + format_number(origin.time) + "  # the " + std::string(figure.input.short_name) + " execute [s]\n";
  s += "\nset encoding utf8\nset datafile separator comma\nset datafile columnheaders\ndeg = 180.0 / pi\n";
  s += comparison_styles;
  s += "set style textbox opaque noborder margins 2, 1\n";
  if constexpr (requires { figure.duration; }) s += "duration = " + format_number(figure.duration) + "\n";
  return s;
}

}  // namespace

std::string gnuplot_turning_circle_script(const TurningCircleFigure& figure, const fs::path& dir) {
  std::string s = manoeuvre_head(figure, dir);

  const TrialOrigin& o = figure.origin;
  const TurningCircleIndices& m = figure.indices;
  const double c = std::cos(o.original_heading), sn = std::sin(o.original_heading);
  // The point `along` the original heading and `across` it to the turning side from the
  // execute position, as the figure's axes take it: east, then north [m].
  const auto point = [&](double along, double across) -> std::array<double, 2> {
    return {o.y + along * sn + o.side * across * c, o.x + along * c - o.side * across * sn};
  };
  const PlaneExtent& e = figure.extent;
  const double scale = e.empty() ? 100.0 : std::max({e.max_x - e.min_x, e.max_y - e.min_y, 1.0});

  // The original course across the track's extent, as a line path is drawn in the route figure.
  double lo = 0.0, hi = 100.0;
  if (const auto span = projected_span({o.x, o.y}, c, sn, e)) {
    lo = (*span)[0] - span_margin(*span);
    hi = (*span)[1] + span_margin(*span);
  }
  s += "\n# The original course (the heading at t = 0) through the execute position (east, north [m]).\n";
  s += data_block("course", {{point(lo, 0.0), point(hi, 0.0)}});
  s += data_block("execute", {{point(0.0, 0.0)}});

  // The IMO measures, as dimension arrows (x, y, dx, dy) with their labels at the middle.
  std::string arrows, extensions, labels;
  const auto arrow = [&](std::string& block, std::array<double, 2> from, std::array<double, 2> to) {
    block += format_number(from[0]) + "," + format_number(from[1]) + "," + format_number(to[0] - from[0]) + "," +
             format_number(to[1] - from[1]) + "\n";
  };
  const auto label = [&](std::array<double, 2> at, const std::string& text) {
    labels += format_number(at[0]) + "," + format_number(at[1]) + "," + text + "\n";
  };
  const bool at_90 = std::isfinite(m.advance) && std::isfinite(m.transfer);
  const bool at_180 = std::isfinite(m.advance_at_180) && std::isfinite(m.tactical_diameter);
  if (at_90) {
    // The advance beside the course, away from the turn, so that it does not hide the approach.
    const double offset = -0.06 * scale;
    arrow(arrows, point(0.0, offset), point(m.advance, offset));
    arrow(extensions, point(0.0, 0.0), point(0.0, 1.3 * offset));
    arrow(extensions, point(m.advance, 0.0), point(m.advance, 1.3 * offset));
    label(point(0.5 * m.advance, offset), "advance " + format_fixed(m.advance, 1) + " m");
    arrow(arrows, point(m.advance, 0.0), point(m.advance, m.transfer));
    // The transfer's and the tactical diameter's labels beside their arrows, towards each other
    // (the gap between the 90° and the 180° positions), so that a short arrow stays visible.
    label(point(m.advance - 0.035 * scale, 0.5 * m.transfer), "transfer " + format_fixed(m.transfer, 1) + " m");
    s += data_block("at90", {{point(m.advance, m.transfer)}});
  }
  if (at_180) {
    arrow(arrows, point(m.advance_at_180, 0.0), point(m.advance_at_180, m.tactical_diameter));
    label(point(m.advance_at_180 + 0.035 * scale, 0.5 * m.tactical_diameter),
          "tactical diameter " + format_fixed(m.tactical_diameter, 1) + " m");
    s += data_block("at180", {{point(m.advance_at_180, m.tactical_diameter)}});
  }
  if (!arrows.empty()) s += "$dimensions << EOD\nx,y,dx,dy\n" + arrows + "EOD\n";
  if (!extensions.empty()) s += "$extensions << EOD\nx,y,dx,dy\n" + extensions + "EOD\n";
  if (!labels.empty()) s += "$labels << EOD\nx,y,text\n" + labels + "EOD\n";

  // Equal scale on both axes, so that the circle looks round and distances compare.
  // `height 1`: gnuplot sizes the key's rows without the subscripts and the box would cover
  // the axis label.
  s += "\nset size ratio -1\nset key outside below horizontal box spacing 1.2 samplen 4 height 1\n";
  s += "set title " + user_text(figure.title) + " font ',15'\n";
  s += "set xlabel 'y, east [m]'\nset ylabel 'x, north [m]'\nset offsets graph 0.04, graph 0.04, graph 0.04, graph 0.04\n\n";
  s += render_passes("1000,1000", "Sans,12");
  s += "  plot $course using 1:2 with lines ls 100 title 'original course'";
  if (!extensions.empty()) s += ", \\\n       $extensions using 1:2:3:4 with vectors nohead ls 101 notitle";
  if (!arrows.empty())
    s += ", \\\n       $dimensions using 1:2:3:4 with vectors heads size screen 0.012, 20 filled lc rgb '#000000' "
         "lw 1.2 dt solid notitle";
  s += ", \\\n       data1 every stride using (" + manoeuvre_column("y_m") + "):(" + manoeuvre_column("x_m") +
       ") with lines lt 1 title 'track'";
  // The labels before the marks, so that no label box hides a mark.
  if (!labels.empty()) s += ", \\\n       $labels using 1:2:3 with labels center boxed font ',11' notitle";
  s += ", \\\n       $execute using 1:2 with points pt 7 ps 1.4 lc rgb '#000000' title " +
       quote(std::string(figure.input.short_name) + " execute");
  if (at_90) s += ", \\\n       $at90 using 1:2 with points pt 5 ps 1.3 lc rgb '#D55E00' title '90° heading change'";
  if (at_180) s += ", \\\n       $at180 using 1:2 with points pt 9 ps 1.6 lc rgb '#009E73' title '180° heading change'";
  s += "\n}\nset output\n";
  return s;
}

std::string gnuplot_turning_circle_signals_script(const TurningCircleSignalsFigure& figure, const fs::path& dir) {
  std::string s = manoeuvre_head(figure, dir);
  // The instants of 90° and 180° heading change (t [s], ψ − ψ0 [deg]), where the trial got there.
  std::vector<std::array<double, 2>> crossings;
  for (const auto& [time, degrees] : {std::pair{figure.indices.time_to_90, 90.0}, std::pair{figure.indices.time_to_180, 180.0}})
    if (std::isfinite(time)) crossings.push_back({figure.origin.time + time, figure.origin.side * degrees});
  if (!crossings.empty()) s += data_block("crossings", {crossings});
  s += "set xrange [0:duration]\n";
  s += "# The " + std::string(figure.input.short_name) + " execute, in every panel.\nset arrow 1 from first execute, graph 0 to first execute, graph 1 nohead ls 100 back\n\n";
  s += render_passes("1200,1100", "Sans,12");
  s += "  set multiplot layout 4,1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, 0.06, 0.93 spacing 0, 0.055\n";
  const std::string t = "(" + manoeuvre_column("t_s") + ")";
  const std::string curve = "  plot data1 every stride using " + t + ":";
  // Time tic labels only under the last panel, where the t axis is labelled.
  s += "  set format x ''\n";
  s += "  set title 'Heading change ψ − ψ_0 from the original heading'\n  set ylabel 'ψ − ψ_0 [deg]'\n  set xlabel ''\n";
  s += "  set key top left box opaque spacing 1.1 samplen 4\n";
  s += curve + "((" + manoeuvre_column("psi_rad") + " - psi0) * deg) with lines lt 1 title 'heading change'";
  if (!crossings.empty())
    s += ", \\\n       $crossings using 1:2 with points pt 7 ps 1.3 lc rgb '#000000' title '90° and 180° reached'";
  s += ", \\\n       NaN with lines ls 100 title " + quote(std::string(figure.input.short_name) + " execute") + "\n";
  s += "  unset key\n";
  s += "  set title 'Yaw rate'\n  set ylabel 'r [deg/s]'\n";
  s += curve + "(" + manoeuvre_column("r_rad_s") + " * deg) with lines lt 1 notitle\n";
  // From 0, so that the speed lost in the turn reads as a fraction, and a constant speed (the
  // Nomoto vessel's) is not an empty range.
  s += "  set title 'Speed over ground'\n  set ylabel 'U [m/s]'\n  set yrange [0:*]\n";
  s += curve + "(" + manoeuvre_column("speed_m_s") + ") with lines lt 1 notitle\n  set yrange [*:*]\n";
  const YawInput& input = figure.input;
  const std::string scaled = input.is_angle ? " * deg" : "";
  s += "  set title " + quote(input.title) + "\n  set ylabel " + quote(input.axis_label()) +
       "\n  set xlabel 't [s]'\n  set format x '% h'\n";
  s += "  set key bottom right box opaque spacing 1.1 samplen 4\n";
  s += curve + "(" + manoeuvre_column("rudder_angle_rad") + scaled + ") with lines lt 1 title 'actual', \\\n"
       "       data1 every stride using " + t + ":(" + manoeuvre_column("rudder_command_rad") +
       scaled + ") with lines lt 2 title 'commanded'\n";
  s += "  unset multiplot\n}\nset output\n";
  return s;
}

std::string gnuplot_heading_steps_script(const HeadingStepsFigure& figure, const fs::path& dir) {
  std::string s = manoeuvre_head(figure, dir);
  s += "set xrange [0:duration]\n# The heading steps, in both panels.\n";
  for (std::size_t i = 0; i < figure.steps.size(); ++i)
    s += "set arrow " + std::to_string(i + 1) + " from first " + format_number(figure.steps[i].time) +
         ", graph 0 to first " + format_number(figure.steps[i].time) + ", graph 1 nohead ls 100 back\n";
  s += "\n" + render_passes("1200,900", "Sans,12");
  s += "  set multiplot layout 2,1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, 0.08, 0.91 spacing 0, 0.08\n";
  const std::string t = "(" + manoeuvre_column("t_s") + ")";
  const std::string curve = "data1 every stride using " + t + ":";
  s += "  set format x ''\n  set xlabel ''\n";
  s += "  set title 'Heading, the reference model and the command'\n  set ylabel 'ψ [deg]'\n";
  s += "  set key top right box opaque spacing 1.1 samplen 4\n";
  s += "  plot " + curve + "(" + manoeuvre_column("psi_rad") + " * deg) with lines lt 1 title 'heading ψ', \\\n";
  s += "       " + curve + "(" + manoeuvre_column("psi_d_rad") +
       " * deg) with lines lt 2 title 'reference model ψ_d', \\\n";
  s += "       " + curve + "(" + manoeuvre_column("psi_ref_rad") +
       " * deg) with lines ls 101 title 'commanded ψ_{ref}', \\\n";
  s += "       NaN with lines ls 100 title 'heading step'\n";
  const YawInput& input = figure.input;
  const std::string scaled = input.is_angle ? " * deg" : "";
  s += "  set title " + quote(input.title) + "\n  set ylabel " + quote(input.axis_label()) +
       "\n  set xlabel 't [s]'\n  set format x '% h'\n";
  s += "  plot " + curve + "(" + manoeuvre_column("rudder_angle_rad") + scaled +
       ") with lines lt 1 title 'actual', \\\n";
  s += "       " + curve + "(" + manoeuvre_column("rudder_command_rad") + scaled +
       ") with lines lt 2 title 'commanded'\n";
  s += "  unset multiplot\n}\nset output\n";
  return s;
}

std::string gnuplot_zigzag_script(const ZigzagFigure& figure, const fs::path& dir) {
  std::string s = manoeuvre_head(figure, dir);
  const YawInput& input = figure.input;
  s += "reversal = " + format_number(figure.heading_change) + " * deg  # the heading change that reverses the " +
       std::string(input.short_name) + " [deg]\n";
  // Each overshoot: an arrow from the reversal line to the peak and the value beside it,
  // above a peak to starboard (ψ increasing), below one to port.
  const ZigzagIndices& z = figure.indices;
  const TrialOrigin& o = figure.origin;
  struct Overshoot {
    const char* name;
    double angle, time, sign;
  };
  const std::array<Overshoot, 2> overshoots{{{"1st overshoot", z.first_overshoot, z.first_overshoot_time, o.side},
                                             {"2nd overshoot", z.second_overshoot, z.second_overshoot_time, -o.side}}};
  constexpr double degrees = 180.0 / std::numbers::pi;
  std::vector<std::array<double, 2>> peaks;
  for (std::size_t i = 0; i < overshoots.size(); ++i) {
    const Overshoot& v = overshoots[i];
    if (!(std::isfinite(v.angle) && std::isfinite(v.time))) continue;
    const double t = o.time + v.time;
    const double from = v.sign * figure.heading_change * degrees;
    const double peak = v.sign * (figure.heading_change + v.angle) * degrees;
    peaks.push_back({t, peak});
    const std::string n = std::to_string(i + 1);
    s += "set arrow " + n + " from first " + format_number(t) + ", first " + format_number(from) + " to first " +
         format_number(t) + ", first " + format_number(peak) + " heads size screen 0.008, 25 filled lc rgb '#000000' lw 1.2 front\n";
    s += "set label " + n + " " + quote(std::string(v.name) + " " + format_fixed(v.angle * degrees, 2) + "°") + " at first " +
         format_number(t) + ", first " + format_number(peak) + " center offset 0, " + (v.sign > 0 ? "1.3" : "-1.3") +
         " boxed front font ',11'\n";
  }
  if (!peaks.empty()) s += data_block("peaks", {peaks});
  s += "set xrange [0:duration]\nset xzeroaxis lt -1 lw 1\n";
  // Room above and below the curves for the overshoot labels.
  s += "set offsets 0, 0, graph 0.1, graph 0.1\n";
  s += "set title " + user_text(figure.title) + " font ',15'\n";
  // An angle shares the heading's axis; another input (a yaw moment) has its own on the right.
  if (input.is_angle)
    s += "set xlabel 't [s]'\nset ylabel 'ψ − ψ_0, " + std::string(input.symbol) + " [deg]'\n";
  else
    s += "set xlabel 't [s]'\nset ylabel 'ψ − ψ_0 [deg]'\nset y2label " + quote(input.axis_label()) +
         "\nset y2tics\nset ytics nomirror\n" +
         (figure.amplitude > 0.0 ? "set y2range [" + format_number(-1.25 * figure.amplitude) + ":" +
                                       format_number(1.25 * figure.amplitude) + "]\n"
                                 : std::string());
  const std::string scaled = input.is_angle ? " * deg" : "";
  const std::string axes = input.is_angle ? "" : " axes x1y2";
  s += "set key outside below horizontal box spacing 1.2 samplen 4 height 1\n\n";
  s += render_passes("1200,700", "Sans,12");
  const std::string t = "(" + manoeuvre_column("t_s") + ")";
  s += "  plot data1 every stride using " + t + ":((" + manoeuvre_column("psi_rad") +
       " - psi0) * deg) with lines lt 1 title 'heading change ψ − ψ_0', \\\n";
  s += "       data1 every stride using " + t + ":(" + manoeuvre_column("rudder_angle_rad") + scaled + ")" + axes +
       " with lines lt 2 title " + quote(std::string(input.name) + " " + std::string(input.symbol)) + ", \\\n";
  s += "       data1 every stride using " + t + ":(" + manoeuvre_column("rudder_command_rad") + scaled + ")" + axes +
       " with lines ls 101 title " + quote(std::string(input.short_name) + " commanded") + ", \\\n";
  s += "       reversal with lines ls 102 title " +
       quote("±" + format_fixed(figure.heading_change * degrees, 1) + "°: the " + std::string(input.short_name) +
             " is reversed") + ", \\\n";
  s += "       -reversal with lines ls 102 notitle";
  if (!peaks.empty()) s += ", \\\n       $peaks using 1:2 with points pt 7 ps 1.1 lc rgb '#000000' title 'overshoot peaks'";
  s += "\n}\nset output\n";
  return s;
}

std::string gnuplot_distribution_script(const DistributionFigure& figure, const fs::path& dir) {
  if (figure.boxes.empty()) throw std::invalid_argument("gnuplot_distribution_script: a figure needs a box");
  std::string s = preamble(figure, dir);
  // The boxes as an inline table: x, q05, q25, q50, q75, q95, comma-separated with a header
  // like every file under `set datafile` below. A group without values has no row; only its
  // label shows.
  s += "\n# The boxes: x, then the 5, 25, 50, 75 and 95 % quantiles (computed by trackline).\n"
       "$boxes << EOD\nx,q05,q25,q50,q75,q95\n";
  bool any = false;
  for (std::size_t i = 0; i < figure.boxes.size(); ++i) {
    const auto& q = figure.boxes[i].quantiles;
    if (!std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); })) continue;
    any = true;
    s += std::to_string(i + 1);
    for (double v : q) s += "," + format_number(v);
    s += "\n";
  }
  s += "EOD\n";
  std::string groups, tics, accepted = " ";
  for (std::size_t i = 0; i < figure.boxes.size(); ++i) {
    groups += (i == 0 ? "" : " ") + figure.boxes[i].group;
    tics += (i == 0 ? "" : ", ") + quote(figure.boxes[i].label) + " " + std::to_string(i + 1);
  }
  for (const std::string& a : figure.accepted) accepted += a + " ";
  s += "groups = " + quote(groups) + "\n";
  s += "accepted = " + quote(accepted) + "\n";
  s += R"(
set encoding utf8
set datafile separator comma
set datafile columnheaders
# Sideways jitter of the points from the row number: the same picture on every rendering.
jitter(n) = 0.32 * (n * 0.6180339887498949 - floor(n * 0.6180339887498949) - 0.5)
)";
  s += "drawn(group, filter) = strcol(" + quote(figure.group_column) +
       ") eq group && strstrt(accepted, ' ' . filter . ' ') > 0\n";
  s += "set title " + quote(figure.title) + " font ',15'\n";
  s += "set ylabel " + quote(figure.y_label) + "\n";
  s += "set xtics (" + tics + ") nomirror\n";
  s += "set xrange [0.4:" + format_number(static_cast<double>(figure.boxes.size()) + 0.6) + "]\n";
  // Log axis: labelled tics at 1, 2 and 5 per decade, so that a range of one or two decades
  // is readable (gnuplot labels only the decades).
  if (figure.log_scale && any)
    s += "set logscale y\nset ytics format '%g'\nset mytics 10\n"
         "do for [e = -20:20] { set ytics add (10.0**e, 2 * 10.0**e, 5 * 10.0**e) }\n";
  // The value axis spans the data (not widened to the next tic), plus a margin.
  s += "set autoscale yfix\nset offsets 0, 0, graph 0.05, graph 0.05\n";
  if (!any) s += "set yrange [0:1]\nset label 1 'no successful runs' at graph 0.5, 0.5 center\n";
  s += R"(set grid ytics mytics lc rgb '#d8d8d8'
set border 3 lw 1.2
set tics out nomirror
set key top right box opaque
set style fill solid 0.25 border lc rgb '#000000'
set boxwidth 0.5

do for [pass = 1:2] {
  if (pass == 1) {
    set terminal pngcairo size 1000,700 enhanced font 'Sans,12'
    set output png
  } else {
    set terminal svg size 1000,700 dynamic enhanced font 'Sans,12'
    set output svg
  }
)";
  const std::string value = "column(" + quote(figure.value_column) + ")";
  const std::string filter = "strcol(" + quote(figure.filter_column) + ")";
  if (!any) {
    // Nothing to draw: the frame and its label (points from an empty table would only
    // make gnuplot warn).
    s += "  plot NaN notitle";
  } else {
    // The points from the CSV, then the boxes from $boxes over them.
    s += "  plot for [g = 1:words(groups)] data1 using (g + jitter($0)):(drawn(word(groups, g), " + filter +
         ") ? " + value + " : NaN) with points pt 7 ps 0.8 lc rgb '#800072B2' title (g == 1 ? 'one case' : ''), \\\n"
         "       $boxes using 1:3:2:6:5 with candlesticks whiskerbars 0.6 lw 1.5 lc rgb '#D55E00' "
         "title 'box 25-75 %, whiskers 5-95 %', \\\n"
         "       $boxes using 1:4:4:4:4 with candlesticks lw 3 lc rgb '#000000' title 'median'";
  }
  s += "\n}\nset output\n";
  return s;
}

}  // namespace trackline::io
