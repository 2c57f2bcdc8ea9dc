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
    {{0.075, 0.475, 0.55, 0.87},
     "(a) Path following result (paper's axes: north x right, east y up)",
     "x, north [m]",
     "y, east [m]",
     "x_m",
     "y_m",
     ""},
    {{0.575, 0.975, 0.55, 0.87}, "(b) Heading ψ", "t [s]", "ψ [deg]", "t_s", "psi_rad", "*deg"},
    {{0.075, 0.475, 0.08, 0.40}, "(c) Output-redefinition w_e", "t [s]", "w_e [deg]", "t_s", "we_rad", "*deg"},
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

double text_width_bound(std::string_view text, double points) noexcept {
  std::size_t glyphs = 0;
  for (const char c : text) glyphs += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return static_cast<double>(glyphs) * glyph_width_em * points * pixels_per_point;
}

AxisTicks axis_ticks(double lo, double hi, double pixels, bool horizontal, double points) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi && std::isfinite(pixels) && pixels > 0.0))
    throw std::invalid_argument("axis_ticks: needs finite lo < hi and pixels > 0, not [" + format_number(lo) + ", " +
                                format_number(hi) + "] over " + format_number(pixels) + " px");
  const double em = points * pixels_per_point;
  const double per_unit = pixels / (hi - lo);
  // At least 5 em apart (about ten tics on an axis of a figure), and the labels clear.
  const double least_apart = 5.0 * em;
  const int first = static_cast<int>(std::floor(std::log10(hi - lo))) - 3;
  for (int e = first;; ++e) {
    for (const int m : {1, 2, 5}) {
      const double step = m * std::pow(10.0, e);
      if (step * per_unit < least_apart) continue;
      AxisTicks ticks;
      ticks.step = step;
      const int decimals = std::max(0, -e);
      double widest = 0.0;
      for (double i = std::ceil(lo / step); i * step <= hi; ++i) {
        const double at = i == 0.0 ? 0.0 : i * step;  // not -0
        std::string label = format_fixed(at, decimals);
        if (label.find_first_not_of("-0.") == std::string::npos) label = format_fixed(0.0, decimals);  // no "-0"
        widest = std::max(widest, text_width_bound(label, points));
        ticks.at.push_back(at);
        ticks.labels.push_back(std::move(label));
      }
      const double needed = (horizontal ? widest : text_height_em * em) + tick_gap_em * em;
      if (step * per_unit >= needed) return ticks;
    }
  }
}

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

/// The canvas and the commands of a plan view (a route, a turning circle): east to the right,
/// north up, at equal scale, the canvas's aspect the data's within 1:3 and 3:1 (the short
/// axis padded to it), axis_ticks on both axes, and the legend outside the plot: below a
/// wide view, right of a tall one, in as many columns as fit (docs/cli.md, "Figures").
struct PlanLayout {
  std::string size;      ///< the terminal size "W,H" [px]
  std::string commands;  ///< margins, ranges, tics, labels and the key
};

/// `lo`..`hi` widened about its middle to at least `least` long.
void widen(double& lo, double& hi, double least) {
  if (hi - lo >= least) return;
  const double middle = 0.5 * (lo + hi);
  lo = middle - 0.5 * least;
  hi = middle + 0.5 * least;
}

/// The gnuplot tic list of `ticks`: ("label" at, ...), the labels written by axis_ticks.
std::string tic_list(const AxisTicks& ticks) {
  std::string s = "(";
  for (std::size_t i = 0; i < ticks.at.size(); ++i)
    s += (i == 0 ? "" : ", ") + quote(ticks.labels[i]) + " " + format_number(ticks.at[i]);
  return s + ")";
}

/// The widest label of `ticks` [px] at the figures' font.
double widest_label(const AxisTicks& ticks) {
  double w = 0.0;
  for (const std::string& l : ticks.labels) w = std::max(w, text_width_bound(l, tick_font_points));
  return w;
}

/// The layout of a plan view of `data` (north x, east y [m]) whose legend lists `key_titles`
/// under a title of `title` at `title_points` [pt].
PlanLayout plan_layout(const PlaneExtent& data, const std::vector<std::string>& key_titles, std::string_view title,
                       double title_points) {
  // The plot area: about 720 x 720 px of data, at most 1300 wide and 1000 high.
  constexpr double area = 720.0 * 720.0, most_wide = 1300.0, most_high = 1000.0;
  constexpr double least_span = 20.0;  // [m] a point or a line along an axis still gets a box
  double e0 = 0.0, e1 = 100.0, n0 = 0.0, n1 = 100.0;
  if (!data.empty()) {
    e0 = data.min_y, e1 = data.max_y, n0 = data.min_x, n1 = data.max_x;
  }
  widen(e0, e1, least_span);
  widen(n0, n1, least_span);
  // 4 % of the longer span around the data, so that no track runs along the frame.
  const double pad = 0.04 * std::max(e1 - e0, n1 - n0);
  e0 -= pad, e1 += pad, n0 -= pad, n1 += pad;
  const double aspect = std::clamp((e1 - e0) / (n1 - n0), 1.0 / 3.0, 3.0);
  double pw = std::sqrt(area * aspect), ph = std::sqrt(area / aspect);
  const double shrink = std::min({1.0, most_wide / pw, most_high / ph});
  pw = std::round(pw * shrink);
  ph = std::round(ph * shrink);
  // Equal scale: the short axis padded to the plot area's aspect (in whole pixels).
  widen(e0, e1, (n1 - n0) * pw / ph);
  widen(n0, n1, (e1 - e0) * ph / pw);
  const AxisTicks east = axis_ticks(e0, e1, pw, true), north = axis_ticks(n0, n1, ph, false);

  // Margins [px] from the text they hold (plot.hpp's bounds): the tic labels, the axis labels,
  // the title.
  const double em = tick_font_points * pixels_per_point, line = text_height_em * em;
  double left = 1.0 * em + line + widest_label(north) + 1.5 * em;
  double right = std::max(
      1.5 * em, 0.5 * text_width_bound(east.labels.empty() ? "" : east.labels.back(), tick_font_points) + 0.5 * em);
  const double top = 2.6 * text_height_em * title_points * pixels_per_point;
  const double bottom = 1.0 * em + line + 0.6 * em + line + 1.0 * em;

  // The legend: gnuplot's column is its longest title, the sample (samplen 4) and gaps.
  double entry = 0.0;
  for (const std::string& t : key_titles) entry = std::max(entry, text_width_bound(t, tick_font_points));
  entry += 7.0 * em;
  const double row = 1.25 * line;
  const double n = static_cast<double>(std::max<std::size_t>(key_titles.size(), 1));
  const double title_width = text_width_bound(title, title_points) + 2.0 * em;
  const bool below = aspect >= 1.0;
  double width = 0.0, height = 0.0, columns = 1.0, key_x = 0.0, key_y = 0.0;
  if (below) {
    // As many columns as the plot's width holds; more, widening the canvas up to 1500 px,
    // while the legend would be over 4 rows (a quarter of a wide figure).
    const double base = std::max(left + pw + right, 640.0);
    const double free_columns = std::floor((base - 2.0 * em) / entry);
    const double most_columns = std::floor((std::max(base, 1500.0) - 2.0 * em) / entry);
    columns = std::clamp(std::max(free_columns, std::min(std::ceil(n / 4.0), most_columns)), 1.0, n);
    const double rows = std::ceil(n / columns);
    width = std::max({left + pw + right, columns * entry + 2.0 * em, title_width, 640.0});
    const double extra = width - (left + pw + right);
    left += 0.5 * extra;
    right += 0.5 * extra;
    height = top + ph + bottom + rows * row + 1.5 * em;
    key_x = 0.5 * width;
    key_y = height - (top + ph + bottom);
  } else {
    const double most_rows = std::max(1.0, std::floor(ph / row));
    columns = std::ceil(n / most_rows);
    width = left + pw + 1.5 * em + columns * entry + 1.0 * em;
    if (width < title_width) {
      right += title_width - width;
      width = title_width;
    }
    height = top + std::max(ph, std::ceil(n / columns) * row) + bottom;
    key_x = left + pw + 1.5 * em;
    key_y = height - top;
  }
  width = std::ceil(width);
  height = std::ceil(height);
  const auto at_x = [&](double px) { return format_fixed(px / width, 5); };
  const auto at_y = [&](double px) { return format_fixed(px / height, 5); };
  PlanLayout layout;
  layout.size = format_fixed(width, 0) + "," + format_fixed(height, 0);
  std::string& s = layout.commands;
  s += "# The plot area " + format_fixed(pw, 0) + " x " + format_fixed(ph, 0) +
       " px at equal scale: east to the right, north up (axis_ticks, output/plot.hpp).\n";
  s += "set size ratio -1\n";
  s += "set lmargin at screen " + at_x(left) + "; set rmargin at screen " + at_x(left + pw) + "\n";
  s += "set bmargin at screen " + at_y(height - top - ph) + "; set tmargin at screen " + at_y(height - top) + "\n";
  s += "set xrange [" + format_number(e0) + ":" + format_number(e1) + "]\n";
  s += "set yrange [" + format_number(n0) + ":" + format_number(n1) + "]\n";
  s += "set xtics " + tic_list(east) + "\nset ytics " + tic_list(north) + "\n";
  s += "set xlabel 'y, east [m]'\nset ylabel 'x, north [m]'\n";
  // Filled column by column, maxrows a column: gnuplot would fit a horizontal key's columns
  // into the plot's width, not the canvas's.
  s += "set key at screen " + at_x(key_x) + ", " + at_y(key_y) + (below ? " center top" : " left top") +
       " vertical maxrows " + format_fixed(std::ceil(n / columns), 0) +
       " Left reverse box spacing 1.2 samplen 4 height 1\n";
  // The title centred on the canvas, which is wider than it (a tall view's plot is not).
  s += "set label 1000 " + user_text(title) + " at screen 0.5, " + at_y(height - 0.45 * top) + " center font '," +
       format_fixed(title_points, 0) + "'\n";
  return layout;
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
  s += "\n# The path (x north, y east [m]; drawn east to the right, north up).\n" + data_block("path", path_lines);
  if (!continued.empty()) s += data_block("continued", {continued});
  if (!waypoints.empty()) s += data_block("waypoints", {waypoints});
  if (!switch_circles.empty()) s += data_block("switch", switch_circles);
  s += "\n# Trajectory columns: x_m = " + std::to_string(column_of("x_m")) + ", y_m = " + std::to_string(column_of("y_m"));
  s += "\nstride = " + std::to_string(std::max(figure.stride, 1)) + "\n";
  s += "\nset encoding utf8\nset datafile separator comma\nset datafile columnheaders\n";
  s += comparison_styles;

  // The box of everything drawn: the tracks and the path's sketch.
  PlaneExtent box = figure.extent.plane;
  for (const std::vector<Polyline>* lines : {&path_lines, &switch_circles})
    for (const Polyline& line : *lines)
      for (const auto& [x, y] : line) box.add(x, y);
  for (const Polyline* line : {&continued, &waypoints})
    for (const auto& [x, y] : *line) box.add(x, y);
  std::vector<std::string> key{path_title};
  if (!continued.empty()) key.emplace_back("last leg continued");
  if (!switch_circles.empty()) key.push_back(sketch.circles_title);
  if (!waypoints.empty()) key.emplace_back("waypoints");
  for (const FigureCurve& curve : figure.curves) key.push_back(curve.title);
  const PlanLayout layout = plan_layout(box, key, figure.title, 15.0);
  s += layout.commands + "\n";
  s += render_passes(layout.size, "Sans,12");
  // The path's blocks are (north, east): column 2 across, column 1 up.
  s += "  plot $path using 2:1 with lines ls 100 title " + quote(path_title);
  if (!continued.empty()) s += ", \\\n       $continued using 2:1 with lines ls 102 title 'last leg continued'";
  if (!switch_circles.empty())
    s += ", \\\n       $switch using 2:1 with lines ls 101 title " + quote(sketch.circles_title);
  if (!waypoints.empty())
    s += ", \\\n       $waypoints using 2:1 with points pt 7 ps 1.3 lc rgb '#000000' title 'waypoints'";
  const std::string x = std::to_string(column_of("x_m")), y = std::to_string(column_of("y_m"));
  for (std::size_t i = 0; i < figure.curves.size(); ++i)
    s += ", \\\n       " + curve_variable(i) + " every stride using " + y + ":" + x + " with lines lt " +
         std::to_string(i + 1) + " title " + user_text(figure.curves[i].title);
  s += "\n}\nset output\n";
  return s;
}

namespace {

/// The gnuplot functions of fitted_panel: a 1-2-5 × 10^k step of at least `raw`, and the least
/// distance [px] of two value tics, 2 em (a label's line of 1.2 em and the 0.5 em gap fit).
std::string fitted_panel_functions() {
  return "\n# The panels' value ranges from the data and tic steps least_px apart (axis_ticks' rule,\n"
         "# output/plot.hpp, in gnuplot: the data are not known when the script is written).\n"
         "nice_m(f) = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10\n"
         "nice_of(raw) = nice_m(raw / 10.0**floor(log10(raw))) * 10.0**floor(log10(raw))\n"
         "least_px = " +
         format_fixed(2.0 * tick_font_points * pixels_per_point, 1) + "\n";
}

/// gnuplot commands that set lo<n>, hi<n> and step<n> of a panel `panel_px` [px] high from the
/// values `y` (gnuplot expressions) of `sources` (gnuplot data sources, e.g. "data1 every
/// stride"): the range of every value (from 0 if `from_zero`), 5 % wider, and the step
/// nice_of(range × least_px / panel_px). A constant (or absent) signal gets ±1 about its value.
std::string fitted_panel(const std::string& n, const std::vector<std::string>& sources,
                         const std::vector<std::string>& y, bool from_zero, double panel_px) {
  const std::string lo = "lo" + n, hi = "hi" + n;
  std::string s = lo + " = " + (from_zero ? "0.0" : "NaN") + "; " + hi + " = NaN\n";
  for (const std::string& value : y)
    for (const std::string& source : sources) {
      s += "stats " + source + " using (" + value + ") nooutput\n";
      s += "if (STATS_records > 0) { " + lo + " = (" + lo + " == " + lo + " && " + lo + " < STATS_min) ? " + lo +
           " : STATS_min; " + hi + " = (" + hi + " == " + hi + " && " + hi + " > STATS_max) ? " + hi +
           " : STATS_max }\n";
    }
  s += "if (!(" + hi + " > " + lo + ")) { " + lo + " = (" + lo + " == " + lo + " ? " + lo + " : 0) - 1; " + hi + " = " +
       lo + " + 2 }\n";
  s += "pad" + n + " = 0.05 * (" + hi + " - " + lo + "); " + lo + " = " + lo + " - " + (from_zero ? "0" : "pad" + n) +
       "; " + hi + " = " + hi + " + pad" + n + "\n";
  s += "step" + n + " = nice_of((" + hi + " - " + lo + ") * least_px / " + format_fixed(panel_px, 1) + ")\n";
  return s;
}

/// The commands that draw panel n in its fitted range and steps (fitted_panel).
std::string fitted_axis(const std::string& n) {
  return "  set yrange [lo" + n + ":hi" + n + "]\n  set ytics step" + n + "\n";
}

/// The time tics of a figure `pixels` [px] wide over [0, duration] (axis_ticks), as an
/// increment, so that `set format x ''` can hide their labels above the last panel; and the
/// printf format of the labels.
std::pair<std::string, std::string> time_tics(double duration, double pixels) {
  const AxisTicks time = axis_ticks(0.0, std::max(duration, 1e-9), pixels, true);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(time.step) + 1e-9)));
  return {"set xtics 0, " + format_number(time.step) + "\n", "'%." + std::to_string(decimals) + "f'"};
}

}  // namespace

std::string gnuplot_signals_script(const SignalsFigure& figure, const fs::path& dir) {
  check_curve_count("gnuplot_signals_script", figure.curves.size());
  std::string s = preamble(figure, dir);
  s += "\nduration = " + format_number(figure.duration) + "\n";
  s += "stride = " + std::to_string(std::max(figure.stride, 1)) + "\n";
  s += "\nset encoding utf8\nset datafile separator comma\nset datafile columnheaders\ndeg = 180.0 / pi\n";
  s += comparison_styles;
  s += "set xrange [0:duration]\n\n";
  struct SignalPanel {
    const char* title;
    const char* y_label;
    const char* column;
    const char* scale;
    const char* second;  ///< a second column drawn dotted in the same colour, or null
  };
  // The yaw input's panel is in its display unit (the rudder in degrees); every angle in deg.
  const std::string input_title(figure.input.title);
  const std::string input_label = figure.input.axis_label();
  const std::string input_scale(figure.input.gnuplot_scale());
  std::vector<SignalPanel> signal_panels{
      {"Output-redefinition w_e", "w_e [deg]", "we_rad", "*deg", nullptr},
      {"Cross-track error y_e", "y_e [m]", "cross_track_m", "", nullptr},
      {"Heading ψ (solid) and course over ground χ (dotted)", "ψ, χ [deg]", "psi_rad", "*deg", "course_rad"},
  };
  if (figure.speed) signal_panels.push_back({"Speed over ground U", "U [m/s]", "speed_m_s", "", nullptr});
  signal_panels.push_back({input_title.c_str(), input_label.c_str(), "rudder_angle_rad", input_scale.c_str(),
                           figure.command_dashed ? "rudder_rad" : nullptr});
  const std::size_t count = signal_panels.size();
  // 250 px a panel; the titles clear of the panel above: time tic labels under the last only.
  constexpr double width = 1200.0, top = 90.0, bottom = 75.0, gap = 55.0;
  const double height = 100.0 + 250.0 * static_cast<double>(count);
  const double panel_px = (height - top - bottom - gap * static_cast<double>(count - 1)) / static_cast<double>(count);
  const std::string t = "$" + std::to_string(column_of("t_s"));
  // Each panel's value range from the data (gnuplot's stats, over every run) and its tic step.
  s += fitted_panel_functions();
  std::vector<std::string> sources;
  for (std::size_t i = 0; i < figure.curves.size(); ++i) sources.push_back(curve_variable(i) + " every stride");
  for (std::size_t p = 0; p < count; ++p) {
    const SignalPanel& panel = signal_panels[p];
    std::vector<std::string> values;
    for (const char* column : {panel.column, panel.second})
      if (column != nullptr) values.push_back("$" + std::to_string(column_of(column)) + panel.scale);
    s += fitted_panel(std::to_string(p + 1), sources, values, panel.column == std::string_view("speed_m_s"), panel_px);
  }
  // The time tics as axis_ticks spaces them; labelled under the last panel only.
  const auto [time_increment, time_format] = time_tics(figure.duration, 0.88 * width);
  s += time_increment;
  s += "\n" + render_passes(format_fixed(width, 0) + "," + format_fixed(height, 0), "Sans,12");
  s += "  set multiplot layout " + std::to_string(count) + ",1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, " + format_fixed(bottom / height, 4) + ", " +
       format_fixed(1.0 - top / height, 4) + " spacing 0, " + format_fixed(gap / height, 4) + "\n";
  s += "  set format x ''\n  set xlabel ''\n";
  for (std::size_t p = 0; p < count; ++p) {
    const SignalPanel& panel = signal_panels[p];
    const std::string n = std::to_string(p + 1);
    s += "  set title " + quote(panel.title) + "\n";
    s += "  set ylabel " + quote(panel.y_label) + "\n";
    if (p + 1 == count) s += "  set xlabel 't [s]'\n  set format x " + time_format + "\n";
    s += p == 0 ? "  set key top right box opaque spacing 1.1 samplen 4 width 2\n" : "  unset key\n";
    s += fitted_axis(n);
    const std::string y = "$" + std::to_string(column_of(panel.column)) + panel.scale;
    s += "  plot";
    for (std::size_t i = 0; i < figure.curves.size(); ++i)
      s += (i == 0 ? " " : ", \\\n       ") + curve_variable(i) + " every stride using (" + t + "):(" + y +
           ") with lines lt " + std::to_string(i + 1) + " title " + user_text(figure.curves[i].title);
    // The course beside the heading; the command applied beside the actual input, where it
    // differs: dotted and thin in the curve's colour.
    if (panel.second != nullptr) {
      const std::string second = "$" + std::to_string(column_of(panel.second)) + panel.scale;
      for (std::size_t i = 0; i < figure.curves.size(); ++i)
        s += ", \\\n       " + curve_variable(i) + " every stride using (" + t + "):(" + second + ") with lines lt " +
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
  std::vector<std::array<double, 2>> drawn;  // the arrows' ends (east, north) [m]
  const auto arrow = [&](std::string& block, std::array<double, 2> from, std::array<double, 2> to) {
    drawn.push_back(from);
    drawn.push_back(to);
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
  // The plan view's box: the track, the course drawn and the measures' arrows (north, east).
  PlaneExtent box = e;
  for (const auto& [east, north] : {point(lo, 0.0), point(hi, 0.0)}) box.add(north, east);
  for (const std::array<double, 2>& p : drawn) box.add(p[1], p[0]);
  std::vector<std::string> key{"original course", "track", std::string(figure.input.short_name) + " execute"};
  if (at_90) key.emplace_back("90° heading change");
  if (at_180) key.emplace_back("180° heading change");
  const PlanLayout layout = plan_layout(box, key, figure.title, 15.0);
  s += "\n" + layout.commands + "\n";
  s += render_passes(layout.size, "Sans,12");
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
  s += "# The " + std::string(figure.input.short_name) +
       " execute, in every panel.\nset arrow 1 from first execute, graph 0 to first execute, graph 1 nohead ls 100 "
       "back\n";
  // 1100 px high, margins 0.06 and 0.07, 3 gaps of 0.055: each panel 194 px high.
  const double panel_px = (1100.0 * (0.93 - 0.06) - 3.0 * 0.055 * 1100.0) / 4.0;
  const YawInput& input = figure.input;
  const std::string scaled = input.is_angle ? " * deg" : "";
  s += fitted_panel_functions();
  s += fitted_panel("1", {"data1 every stride"}, {"(" + manoeuvre_column("psi_rad") + " - psi0) * deg"}, false,
                    panel_px);
  s += fitted_panel("2", {"data1 every stride"}, {manoeuvre_column("r_rad_s") + " * deg"}, false, panel_px);
  s += fitted_panel("3", {"data1 every stride"}, {manoeuvre_column("speed_m_s")}, true, panel_px);
  s += fitted_panel("4", {"data1 every stride"},
                    {manoeuvre_column("rudder_angle_rad") + scaled, manoeuvre_column("rudder_command_rad") + scaled},
                    false, panel_px);
  const auto [time_increment, time_format] = time_tics(figure.duration, 0.88 * 1200.0);
  s += time_increment + "\n";
  s += render_passes("1200,1100", "Sans,12");
  s += "  set multiplot layout 4,1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, 0.06, 0.93 spacing 0, 0.055\n";
  const std::string t = "(" + manoeuvre_column("t_s") + ")";
  const std::string curve = "  plot data1 every stride using " + t + ":";
  // Time tic labels only under the last panel, where the t axis is labelled.
  s += "  set format x ''\n";
  s += "  set title 'Heading change ψ − ψ_0 from the original heading'\n  set ylabel 'ψ − ψ_0 [deg]'\n  set xlabel ''\n";
  s += "  set key top left box opaque spacing 1.1 samplen 4\n" + fitted_axis("1");
  s += curve + "((" + manoeuvre_column("psi_rad") + " - psi0) * deg) with lines lt 1 title 'heading change'";
  if (!crossings.empty())
    s += ", \\\n       $crossings using 1:2 with points pt 7 ps 1.3 lc rgb '#000000' title '90° and 180° reached'";
  s += ", \\\n       NaN with lines ls 100 title " + quote(std::string(figure.input.short_name) + " execute") + "\n";
  s += "  unset key\n";
  s += "  set title 'Yaw rate'\n  set ylabel 'r [deg/s]'\n" + fitted_axis("2");
  s += curve + "(" + manoeuvre_column("r_rad_s") + " * deg) with lines lt 1 notitle\n";
  // From 0, so that the speed lost in the turn reads as a fraction, and a constant speed (the
  // Nomoto vessel's) is not an empty range.
  s += "  set title 'Speed over ground'\n  set ylabel 'U [m/s]'\n" + fitted_axis("3");
  s += curve + "(" + manoeuvre_column("speed_m_s") + ") with lines lt 1 notitle\n";
  s += "  set title " + quote(input.title) + "\n  set ylabel " + quote(input.axis_label()) +
       "\n  set xlabel 't [s]'\n  set format x " + time_format + "\n";
  s += "  set key bottom right box opaque spacing 1.1 samplen 4\n" + fitted_axis("4");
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
  const YawInput& input = figure.input;
  const std::string scaled = input.is_angle ? " * deg" : "";
  // 900 px high, margins 0.08 and 0.09, a gap of 0.08: each panel 337 px high.
  const double panel_px = (900.0 * (0.91 - 0.08) - 0.08 * 900.0) / 2.0;
  s += fitted_panel_functions();
  s += fitted_panel("1", {"data1 every stride"},
                    {manoeuvre_column("psi_rad") + " * deg", manoeuvre_column("psi_d_rad") + " * deg",
                     manoeuvre_column("psi_ref_rad") + " * deg"},
                    false, panel_px);
  s += fitted_panel("2", {"data1 every stride"},
                    {manoeuvre_column("rudder_angle_rad") + scaled, manoeuvre_column("rudder_command_rad") + scaled},
                    false, panel_px);
  const auto [time_increment, time_format] = time_tics(figure.duration, 0.88 * 1200.0);
  s += time_increment;
  s += "\n" + render_passes("1200,900", "Sans,12");
  s += "  set multiplot layout 2,1 title " + user_text(figure.title) +
       " font ',15' margins 0.09, 0.97, 0.08, 0.91 spacing 0, 0.08\n";
  const std::string t = "(" + manoeuvre_column("t_s") + ")";
  const std::string curve = "data1 every stride using " + t + ":";
  s += "  set format x ''\n  set xlabel ''\n";
  s += "  set title 'Heading, the reference model and the command'\n  set ylabel 'ψ [deg]'\n";
  s += "  set key top right box opaque spacing 1.1 samplen 4\n" + fitted_axis("1");
  s += "  plot " + curve + "(" + manoeuvre_column("psi_rad") + " * deg) with lines lt 1 title 'heading ψ', \\\n";
  s += "       " + curve + "(" + manoeuvre_column("psi_d_rad") +
       " * deg) with lines lt 2 title 'reference model ψ_d', \\\n";
  s += "       " + curve + "(" + manoeuvre_column("psi_ref_rad") +
       " * deg) with lines ls 101 title 'commanded ψ_{ref}', \\\n";
  s += "       NaN with lines ls 100 title 'heading step'\n";
  s += "  set title " + quote(input.title) + "\n  set ylabel " + quote(input.axis_label()) +
       "\n  set xlabel 't [s]'\n  set format x " + time_format + "\n" + fitted_axis("2");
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
