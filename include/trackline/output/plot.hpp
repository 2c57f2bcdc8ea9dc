#pragma once
/// @file
/// Figures in the layout of the paper's Figures 4-6, drawn by gnuplot: trackline writes a
/// gnuplot script next to the trajectory CSVs and runs gnuplot on it. Every file name in a
/// script is a gnuplot variable with a default, so the CLI can point gnuplot at temporary
/// names (whole-or-nothing output) while the saved script renders the final names when a
/// user runs `gnuplot DIR/figure4.gp`. This header builds the scripts' text only; running
/// gnuplot on them is output/gnuplot.hpp.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/guidance/path_params.hpp"
#include "trackline/guidance/path_sketch.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline::io {

/// One curve: its legend title and the trajectory CSV (csv.hpp columns) it is read from.
struct FigureCurve {
  std::string title;
  std::filesystem::path data;
};

/// A 2x2 figure in the paper's layout: (a) the path y over x with the track line y = 0 (the
/// paper's axes, north x to the right, east y up, which its title says), (b) the heading ψ
/// [deg], (c) the output w_e [deg], (d) the rudder δ [deg], each over the whole run t [s], one
/// legend. Every angle in degrees, as in every figure.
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
  /// The vessel's yaw input, which panel (d) shows in its display unit (core/yaw_input.hpp).
  YawInput input = rudder_angle_input;
};

/// A gnuplot string expression whose value is `text`, byte for byte (a NUL excepted, which
/// becomes the two characters \0): single-quoted runs, in which gnuplot expands nothing,
/// and each control byte and each quote as a double-quoted octal escape, joined by `.`,
/// e.g. 'a' . "\012" . 'b' . "\047" . 's'. The one way every script generator writes a string (paths, titles,
/// labels, names), so that no text can end the string or the line and run as a command.
[[nodiscard]] std::string gnuplot_string(std::string_view text);

/// `text` as one POSIX shell word in single quotes ('\'' for a quote), for the commands the
/// scripts' comments suggest.
[[nodiscard]] std::string shell_word(std::string_view text);

/// The gnuplot variable that holds the data file of curve `index` (0-based): "data1", ...
[[nodiscard]] std::string curve_variable(std::size_t index);

/// The gnuplot script of `figure`. Its variables and defaults: data1.. = the curves' data
/// files, png = `dir`/<name>.png, svg = `dir`/<name>.svg; `gnuplot -e "png='x.png'"` overrides.
/// @throws std::invalid_argument if the figure has no curves or more than 4.
[[nodiscard]] std::string gnuplot_script(const PaperFigure& figure, const std::filesystem::path& dir);

/// The box of the tracks' positions (guidance/path_sketch.hpp).
using trackline::PlaneExtent;

/// How much room a figure's text may take on the canvas, the bounds its layouts size tick
/// labels and legends with (docs/cli.md, "Figures"; tests/cli/support/tick_labels.py checks
/// the rendered SVGs with the same bounds). gnuplot's font "Sans" is DejaVu Sans (fontconfig),
/// whose widest glyph of a number's label is a digit (0.636 em; '-', '.' and ' ' are
/// narrower), and pngcairo draws a font of S points S × 4/3 px high on the canvas that the SVG
/// shares (10 digits at 12 points measured 97 px of ink in the PNG). So a label of n glyphs at S
/// points is at most n × 0.64 × 4/3 × S px wide and 1.2 × 4/3 × S px high (ascent and descent).
inline constexpr double glyph_width_em = 0.64;         ///< widest glyph of a number's label [em]
inline constexpr double text_height_em = 1.2;          ///< a line's ascent plus descent [em]
inline constexpr double pixels_per_point = 4.0 / 3.0;  ///< pngcairo's px per point [px/pt]
inline constexpr double tick_gap_em = 0.5;             ///< the least gap between two tick labels [em]
inline constexpr double tick_font_points = 12.0;       ///< the comparison figures' font size [pt]

/// An upper bound of the width [px] of `text` drawn at `points` [pt] (glyph_width_em a code
/// point, a UTF-8 continuation byte not counted).
[[nodiscard]] double text_width_bound(std::string_view text, double points) noexcept;

/// An axis's tic marks: at[i] [m] labelled labels[i], `step` apart.
struct AxisTicks {
  double step = 0.0;
  std::vector<double> at;
  std::vector<std::string> labels;
};

/// The tics of an axis from `lo` to `hi` (finite, lo < hi) drawn `pixels` [px] long: the
/// smallest step of the 1-2-5 × 10^k series whose labels (at `points` [pt], with as many
/// decimals as the step needs) are at least tick_gap_em apart on a horizontal axis, and whose
/// label lines leave that gap on a vertical one; the tics at every multiple of it in [lo, hi].
[[nodiscard]] AxisTicks axis_ticks(double lo, double hi, double pixels, bool horizontal,
                                   double points = tick_font_points);

/// What a route figure needs of the tracks: the box they span and how far along the path they
/// got, which a path's sketch may use (guidance/path_sketch.hpp: a line sized to the box, a
/// route's last leg drawn on as far as the tracks went beyond its last waypoint).
struct TrackExtent : TrackReach {
  /// Widens the box with the sample's position and the reach with its segment and x_e; a
  /// non-finite coordinate is ignored.
  void add(const Sample& sample) noexcept;
  /// Widens both to hold `other` (tracks of the same path).
  void add(const TrackExtent& other) noexcept;
};

/// Most curves a RouteFigure or SignalsFigure draws (one colour and dash pattern each).
inline constexpr std::size_t max_comparison_curves = 8;

/// The route in the plane as a chart shows it: east y [m] to the right, north x [m] up, at
/// equal scale (a port turn turns left on the page). It draws the path of `path` as the path's
/// own sketch gives it (guidance/path_sketch.hpp: the path, a route's last leg continued,
/// waypoints, switch circles, its legend), sized by the tracks' `extent`, and each curve's
/// track (y_m, x_m). The canvas takes the data's aspect within 1:3 and 3:1 (the short axis
/// padded to it), the tics are axis_ticks', the legend is outside the plot (below a wide
/// route, right of a tall one).
struct RouteFigure {
  std::string name;                 ///< file stem, e.g. "route"
  std::string title;                ///< figure title
  std::vector<FigureCurve> curves;  ///< 1 to max_comparison_curves tracks
  PathParams path;                  ///< the path the tracks followed (validated)
  TrackExtent extent;               ///< of every track (sizes a line path, continues a route)
  int stride = 1;                   ///< plot every stride-th row [-]
};

/// An upper bound of the bytes of a route script's path data for `path` (the waypoints, the
/// route's polyline and the circles drawn; 48 bytes a point), without building it: the
/// cost estimate's share of route.gp (sim/cost.hpp).
[[nodiscard]] std::size_t route_figure_bytes(const PathParams& path) noexcept;

/// The gnuplot script of `figure`, its canvas sized to the route (at most about 1500 x 1200);
/// variables and defaults as for gnuplot_script.
/// @throws std::invalid_argument if the figure has no curves or more than max_comparison_curves.
[[nodiscard]] std::string gnuplot_route_script(const RouteFigure& figure, const std::filesystem::path& dir);

/// Panels over time, one curve per run in each, every angle in degrees: the output w_e [deg]
/// (we_rad), the cross-track error y_e [m] (cross_track_m), the heading ψ [deg] with the
/// course over ground χ [deg] dotted beside it (psi_rad, course_rad: they part by the drift
/// angle and the current's set), for a vessel whose speed changes the speed over ground U
/// [m/s] (speed_m_s), and the rudder applied δ [deg] (rudder_angle_rad), or the vessel's yaw
/// input in its display unit (the Otter's yaw moment τ_N [N m], unscaled). Time tic labels
/// under the last panel only, so that each title stands clear of the panel above.
struct SignalsFigure {
  std::string name;                 ///< file stem, e.g. "signals"
  std::string title;                ///< figure title
  std::vector<FigureCurve> curves;  ///< 1 to max_comparison_curves runs
  double duration = 0.0;            ///< end of the time axes [s]
  int stride = 1;                   ///< plot every stride-th row [-]
  YawInput input = rudder_angle_input;  ///< the runs' vessel's yaw input (one vessel per figure)
  /// The last panel draws the actual yaw input (a servo's angle, the shafts' yaw moment); with
  /// this set, the command applied beside it, dashed in the same colour: for a vessel whose
  /// actuator lags its command (plant/vessel.hpp, VesselWithActuatorState). For the Nomoto
  /// model the two are one curve.
  bool command_dashed = false;
  /// The speed over ground panel: for a vessel whose surge is a state (the ships, the Otter),
  /// not the Nomoto model's constant speed.
  bool speed = false;
};

/// The gnuplot script of `figure`, 1200 x (100 + 250 a panel); variables and defaults as for gnuplot_script.
/// @throws std::invalid_argument if the figure has no curves or more than max_comparison_curves.
[[nodiscard]] std::string gnuplot_signals_script(const SignalsFigure& figure, const std::filesystem::path& dir);

/// The turning circle in the plane as a ship's track is drawn: east y [m] to the right, north
/// x [m] up, at equal scale (a heading of 0 points up the page). It draws the track (y_m, x_m of
/// the manoeuvre CSV, manoeuvre_columns()), the original course through the execute position
/// across the track's extent, the execute position and the positions at 90° and 180° heading
/// change, and the IMO MSC.137(76) measures as dimension arrows labelled with their values:
/// the advance along the original course (drawn beside it, on the side away from the turn),
/// the transfer across it to the 90° position and the tactical diameter across it to the 180°
/// position. A measure the trial never reached (NaN) is not drawn.
struct TurningCircleFigure {
  std::string name;              ///< file stem, e.g. "track"
  std::string title;             ///< figure title
  std::filesystem::path data;    ///< the manoeuvre CSV
  TrialOrigin origin;            ///< the execute position, original heading and side
  TurningCircleIndices indices;  ///< advance, transfer, tactical diameter, advance_at_180 [m]
  PlaneExtent extent;            ///< of the track (north x, east y) [m]
  int stride = 1;                ///< plot every stride-th row [-]
  YawInput input = rudder_angle_input;  ///< the vessel's yaw input: the CSV's column names
};

/// The gnuplot script of `figure`, 1000 x 1000; variables and defaults as for gnuplot_script
/// (data1 = the manoeuvre CSV).
[[nodiscard]] std::string gnuplot_turning_circle_script(const TurningCircleFigure& figure,
                                                        const std::filesystem::path& dir);

/// A trial's time histories, four panels over t [s]: the heading change ψ − ψ0 [deg] from the
/// original heading, with the 90° and 180° crossings marked; the yaw rate r [deg/s]; the speed
/// over ground U [m/s]; and the rudder angle δ [deg], the vessel's actual one (its servo's)
/// and the one commanded (the yaw moment τ_N [N m] for a thrust-steered vessel). A dotted line
/// marks the rudder execute in every panel.
struct TurningCircleSignalsFigure {
  std::string name;              ///< file stem, e.g. "signals"
  std::string title;             ///< figure title
  std::filesystem::path data;    ///< the manoeuvre CSV
  TrialOrigin origin;            ///< the execute time, original heading and side
  TurningCircleIndices indices;  ///< time_to_90, time_to_180 [s] (from the execute)
  double duration = 0.0;         ///< end of the time axes [s]
  int stride = 1;                ///< plot every stride-th row [-]
  YawInput input = rudder_angle_input;  ///< the vessel's yaw input: its columns and unit
};

/// The gnuplot script of `figure`, 1200 x 1100; variables and defaults as for gnuplot_script.
[[nodiscard]] std::string gnuplot_turning_circle_signals_script(const TurningCircleSignalsFigure& figure,
                                                                const std::filesystem::path& dir);

/// The heading-steps trial's time histories, two panels over t [s]: the heading ψ, the
/// reference model's ψ_d and the commanded ψ_ref [deg], each step's instant dotted; and the
/// yaw input, the vessel's actual one and the autopilot's command (a rudder angle [deg], or
/// the Otter's yaw moment τ_N [N m]).
struct HeadingStepsFigure {
  std::string name;                     ///< file stem, e.g. "heading"
  std::string title;                    ///< figure title
  std::filesystem::path data;           ///< the manoeuvre CSV (with psi_ref_rad, psi_d_rad)
  TrialOrigin origin;                   ///< the first step's time and the original heading
  std::vector<HeadingStep> steps;       ///< the steps' instants [s], dotted in both panels
  double duration = 0.0;                ///< end of the time axes [s]
  int stride = 1;                       ///< plot every stride-th row [-]
  YawInput input = rudder_angle_input;  ///< the vessel's yaw input: its columns and unit
};

/// The gnuplot script of `figure`, 1200 x 900; variables and defaults as for gnuplot_script.
[[nodiscard]] std::string gnuplot_heading_steps_script(const HeadingStepsFigure& figure,
                                                       const std::filesystem::path& dir);

/// The zig-zag plot of IMO MSC.137(76): the heading change ψ − ψ0 [deg] and the rudder angle δ
/// [deg] over t [s] on one axis (the commanded rudder thin beneath the actual one), the
/// heading changes ±heading_change that reverse the rudder as dashed lines, and the first and
/// second overshoots marked at their peaks with arrows from the reversal line and their values.
/// An overshoot the trial never reached (NaN) is not marked. A yaw input that is no angle
/// (the Otter's yaw moment τ_N [N m]) is drawn on a second axis on the right, unscaled.
struct ZigzagFigure {
  std::string name;         ///< file stem, e.g. "zigzag"
  std::string title;        ///< figure title
  std::filesystem::path data;  ///< the manoeuvre CSV
  TrialOrigin origin;       ///< the execute time, original heading and side
  double heading_change = 0.0;  ///< the heading change that reverses the rudder [rad], > 0
  ZigzagIndices indices;    ///< overshoot angles [rad] and times from the execute [s]
  double duration = 0.0;    ///< end of the time axis [s]
  int stride = 1;           ///< plot every stride-th row [-]
  YawInput input = rudder_angle_input;  ///< the vessel's yaw input: its columns and unit
  /// |the trial's amplitude| in the input's unit: the second axis spans ±1.25 times it (a
  /// yaw moment's, so that the square wave is not drawn on the frame); 0 = autoscaled.
  double amplitude = 0.0;
};

/// The gnuplot script of `figure`, 1200 x 700; variables and defaults as for gnuplot_script.
[[nodiscard]] std::string gnuplot_zigzag_script(const ZigzagFigure& figure, const std::filesystem::path& dir);

/// One group of a DistributionFigure: a box and the points of the rows of that group.
struct DistributionBox {
  std::string label;  ///< the axis label under the box, e.g. "FDO-TLC (n = 1000)"
  std::string group;  ///< the value of the group column that selects its rows, e.g. "fdo-tlc"
  /// The 5, 25, 50, 75 and 95 % quantiles drawn as whiskers, box and median line; all NaN
  /// when the group has no values (no box is drawn).
  std::array<double, 5> quantiles{};
};

/// Distributions side by side, one per group: a box from the 25 % to the 75 % quantile with a
/// line at the median and whiskers from 5 % to 95 %, over every value as a point jittered
/// sideways. The quantiles are given (computed by the caller's documented method, not
/// gnuplot's); the points are read from a CSV with a header row.
struct DistributionFigure {
  std::string name;             ///< file stem, e.g. "itae"
  std::string title;            ///< figure title
  std::string y_label;          ///< label of the value axis
  std::filesystem::path data;   ///< the CSV with the values
  std::string group_column;     ///< its column naming each row's group
  std::string value_column;     ///< its column of values
  std::string filter_column;    ///< a row is drawn only if this column holds one of `accepted`
  std::vector<std::string> accepted;
  std::vector<DistributionBox> boxes;  ///< left to right
  bool log_scale = false;       ///< a logarithmic value axis (every drawn value must be > 0)
};

/// The gnuplot script of `figure`, 1000 x 700. Variables and defaults as for gnuplot_script:
/// data1 = the CSV, png = `dir`/<name>.png, svg = `dir`/<name>.svg.
/// @throws std::invalid_argument if the figure has no boxes.
[[nodiscard]] std::string gnuplot_distribution_script(const DistributionFigure& figure,
                                                      const std::filesystem::path& dir);

}  // namespace trackline::io
