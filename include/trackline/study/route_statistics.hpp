#pragma once
/// @file
/// A run's cross-track error per piece of its route and its overshoot after each corner
/// (model.md M86-M87, docs/metrics.md): per leg of a waypoint route or a spline, per fillet
/// arc, per lap of a circle; the tables a paper reports beside the whole run's indices. Read
/// from the recorded trajectory (its rows at output.interval, or every step with interval 0),
/// so that the runner's step does not carry them: each row is given in order, as the run
/// records it.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/guidance/path_params.hpp"
#include "trackline/output/json.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline {

/// What a piece of a route is.
enum class RoutePieceKind : unsigned char {
  leg,   ///< the line (or spline interval) from waypoint `from` to waypoint `to`
  turn,  ///< the fillet arc at waypoint `from` (= `to`)
  lap,   ///< lap `index` of a circle
};

/// The name of `kind` in every output: "leg", "turn", "lap".
[[nodiscard]] std::string_view to_string(RoutePieceKind kind) noexcept;

/// The cross-track error over one piece of a route (M86): the rows recorded while it was the
/// active one.
struct RoutePieceStatistics {
  RoutePieceKind kind = RoutePieceKind::leg;
  std::int64_t index = 0;   ///< the leg (0 first), the turn's waypoint, the lap (0 first)
  std::int64_t from = 0;    ///< its first waypoint (a lap: 0)
  std::int64_t to = 0;      ///< its last waypoint (a turn: the same; a lap: 0)
  double start_time = 0.0;  ///< the first row on it [s]
  /// The time on it [s]: from its first row to the first row on the next piece, or to the last
  /// row of the run for the piece the run ends on.
  double duration = 0.0;
  std::int64_t samples = 0;  ///< rows on it
  double iae_y = 0.0;        ///< sum of (|y_i| + |y_{i+1}|) / 2 (t_{i+1} - t_i) from its rows [m s]
  double rms_y = 0.0;        ///< sqrt(mean y_i^2) over its rows [m]
  double max_abs_y = 0.0;    ///< max |y_i| over its rows [m]
  /// The run ended on this piece: its duration is that of a piece not finished.
  bool unfinished = false;
};

/// The overshoot after one corner of a waypoint route (M87): the largest cross-track excursion
/// to the outside of the turn, -d_i y, over the corner's span: its fillet arc (if any) and the
/// leg after it, 0 when the vessel stays inside.
struct CornerOvershoot {
  std::int64_t waypoint = 0;  ///< the corner's waypoint i (1 ... n - 2)
  double turn = 0.0;          ///< delta_i, the leg's change of course, positive to starboard [rad]
  bool reached = false;       ///< whether the run reached the corner's span
  double overshoot = 0.0;     ///< max(0, max -sign(delta_i) y) over the span [m]; 0 if not reached
  double time = 0.0;          ///< when the largest excursion was recorded [s] (of the span's first row if none)
};

/// A run's pieces and corners, in the order of the route.
struct RouteStatistics {
  std::vector<RoutePieceStatistics> pieces;
  std::vector<CornerOvershoot> corners;
  /// No pieces: a straight line, or a run with no rows.
  [[nodiscard]] bool empty() const noexcept { return pieces.empty(); }
  /// The largest overshoot over the corners reached [m], NaN without one.
  [[nodiscard]] double max_overshoot() const noexcept;
};

/// Accumulates RouteStatistics over the rows of a run on `path` (validated): add() each row
/// in order, then result(). A straight line has no pieces.
class RouteStatisticsAccumulator {
 public:
  explicit RouteStatisticsAccumulator(const PathParams& path);
  /// The row `sample` (its time, true cross-track error and active segment).
  void add(const Sample& sample);
  [[nodiscard]] RouteStatistics result() const;

 private:
  struct PieceOf {
    RoutePieceKind kind;
    std::int64_t index, from, to;
    std::int64_t corner;  ///< the corner whose span the piece is in, or -1
  };
  [[nodiscard]] std::int64_t piece_key(const Sample& sample);
  std::vector<PieceOf> segments_;  ///< a route's segments, in the runner's order
  bool laps_ = false;              ///< a circle: pieces are laps
  double circle_direction_ = 1.0;  ///< its d (+1 ccw, -1 cw)
  double swept_ = 0.0;             ///< a circle's swept angle so far [rad]
  double previous_tangent_ = 0.0;
  RouteStatistics statistics_;
  std::int64_t current_ = -1;  ///< the key of the piece of the last row, -1 before the first
  double previous_time_ = 0.0;
  double previous_abs_y_ = 0.0;
  double sum_y2_ = 0.0;  ///< of the open piece
  bool any_ = false;
};

/// The statistics of the rows `samples` of a run on `path`.
[[nodiscard]] RouteStatistics route_statistics(const PathParams& path, std::span<const Sample> samples);

namespace io {

/// One run's RouteStatistics in summary.json and results.json: {"pieces": [...], "corners":
/// [...], "max_corner_overshoot": m or null}, each piece and corner an object keyed as its
/// struct's members (SI units, docs/metrics.md).
[[nodiscard]] Json route_statistics_json(const RouteStatistics& statistics);

/// The same as columns, for a MAT file (output/mat.hpp takes no array of objects):
/// {"pieces": {"kind": [...], "index": [...], ...}, "corners": {...}, "max_corner_overshoot"},
/// flags as 0/1, a corner not reached NaN; a table without rows left out.
[[nodiscard]] Json route_statistics_columns(const RouteStatistics& statistics);

/// A run's name (the controller's) and its statistics, for the tables of several runs.
struct NamedRouteStatistics {
  std::string name;
  const RouteStatistics* statistics;
};

/// legs.csv: one row per run and piece: run, kind, index, from, to, start_time_s, duration_s,
/// samples, iae_y_m_s, rms_y_m, max_abs_y_m, unfinished (0/1).
[[nodiscard]] std::string route_pieces_csv(std::span<const NamedRouteStatistics> runs);
/// corners.csv: one row per run and corner: run, waypoint, turn_rad, reached (0/1),
/// overshoot_m (empty if not reached), time_s.
[[nodiscard]] std::string route_corners_csv(std::span<const NamedRouteStatistics> runs);
/// The markdown of comparison.md: the pieces (a row per piece and run: time, IAE, RMS, max
/// |y_e|) and the corners (a row per corner, a column of overshoot per run); empty when the
/// path has no pieces. Angles in degrees, as people read them.
[[nodiscard]] std::string route_statistics_markdown(std::span<const NamedRouteStatistics> runs);

}  // namespace io

}  // namespace trackline
