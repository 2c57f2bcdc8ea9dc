#include "trackline/study/route_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "trackline/core/angle.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/spline_path.hpp"
#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/report.hpp"

namespace trackline {

std::string_view to_string(RoutePieceKind kind) noexcept {
  switch (kind) {
    case RoutePieceKind::leg:
      return "leg";
    case RoutePieceKind::turn:
      return "turn";
    case RoutePieceKind::lap:
      return "lap";
  }
  return "?";  // unreachable: every kind is named above
}

double RouteStatistics::max_overshoot() const noexcept {
  double largest = std::numeric_limits<double>::quiet_NaN();
  for (const CornerOvershoot& c : corners)
    if (c.reached) largest = std::fmax(largest, c.overshoot);
  return largest;
}

RouteStatisticsAccumulator::RouteStatisticsAccumulator(const PathParams& path) {
  path.visit_type([&]<class P>(std::type_identity<P>) {
    if constexpr (std::is_same_v<P, WaypointRoute>) {
      const WaypointRoute route(path.of<P>());
      const auto& points = route.params().points;
      // The corners' turns delta_i = ssa(chi_i - chi_{i-1}) from the legs' bearings (M87).
      std::vector<double> bearing;
      for (std::size_t k = 0; k + 1 < points.size(); ++k)
        bearing.push_back(std::atan2(points[k + 1][1] - points[k][1], points[k + 1][0] - points[k][0]));
      std::vector<std::int64_t> corner_at(points.size(), -1);  // waypoint -> its entry in corners
      for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        const double turn = ssa(bearing[i] - bearing[i - 1]);
        if (turn == 0.0) continue;  // no corner: the legs are in line
        corner_at[i] = static_cast<std::int64_t>(statistics_.corners.size());
        statistics_.corners.push_back(CornerOvershoot{static_cast<std::int64_t>(i), turn});
      }
      // Segments line 0, [arc 1], line 1, ...: the k-th line is leg k; an arc is the turn at
      // the waypoint the line before it ends at. A corner's span is its arc and the leg after.
      std::int64_t leg = 0;
      for (std::size_t s = 0; s < route.segment_count(); ++s) {
        if (route.is_arc(s)) {
          segments_.push_back(PieceOf{RoutePieceKind::turn, leg, leg, leg, corner_at[static_cast<std::size_t>(leg)]});
        } else {
          segments_.push_back(PieceOf{RoutePieceKind::leg, leg, leg, leg + 1,
                                      leg == 0 ? -1 : corner_at[static_cast<std::size_t>(leg)]});
          ++leg;
        }
      }
    } else if constexpr (std::is_same_v<P, SplinePath>) {
      // Its intervals between waypoints are its legs; a spline has no corners to overshoot.
      const SplinePath spline(path.of<P>());
      for (std::size_t s = 0; s < spline.segment_count(); ++s) {
        const auto k = static_cast<std::int64_t>(s);
        segments_.push_back(PieceOf{RoutePieceKind::leg, k, k, k + 1, -1});
      }
    } else if constexpr (std::is_same_v<P, CirclePath>) {
      laps_ = true;
      circle_direction_ = CirclePath(path.of<P>()).direction_sign();
    }
    // A line (and a test's own path) has no pieces.
  });
  // A route's pieces are its segments: recording them then allocates nothing (a circle's laps
  // grow the list once a lap).
  statistics_.pieces.reserve(segments_.size());
}

std::int64_t RouteStatisticsAccumulator::piece_key(const Sample& sample) {
  if (!laps_) return sample.segment;
  // The swept angle about the centre, unwrapped from the tangent's change as the circle's end
  // clock does (M39): lap l while it is in [2 pi l, 2 pi (l + 1)).
  if (any_) swept_ += circle_direction_ * ssa(sample.frame.tangent - previous_tangent_);
  previous_tangent_ = sample.frame.tangent;
  return static_cast<std::int64_t>(std::floor(std::max(0.0, swept_) / (2.0 * std::numbers::pi)));
}

void RouteStatisticsAccumulator::add(const Sample& sample) {
  if (segments_.empty() && !laps_) return;
  const std::int64_t key = piece_key(sample);
  const double abs_y = std::abs(sample.measurement.cross_track);
  if (any_) {
    RoutePieceStatistics& open = statistics_.pieces.back();
    // The interval from the last row belongs to the piece that row was on.
    open.iae_y += 0.5 * (previous_abs_y_ + abs_y) * (sample.time - previous_time_);
    open.duration = sample.time - open.start_time;
  }
  if (!any_ || key != current_) {
    if (any_)
      statistics_.pieces.back().rms_y = std::sqrt(sum_y2_ / static_cast<double>(statistics_.pieces.back().samples));
    RoutePieceStatistics piece;
    if (laps_) {
      piece = RoutePieceStatistics{RoutePieceKind::lap, key, 0, 0};
    } else {
      const PieceOf& of = segments_[static_cast<std::size_t>(
          std::clamp<std::int64_t>(key, 0, static_cast<std::int64_t>(segments_.size()) - 1))];
      piece = RoutePieceStatistics{of.kind, of.index, of.from, of.to};
    }
    piece.start_time = sample.time;
    statistics_.pieces.push_back(piece);
    sum_y2_ = 0.0;
    current_ = key;
  }
  RoutePieceStatistics& piece = statistics_.pieces.back();
  ++piece.samples;
  sum_y2_ += sample.measurement.cross_track * sample.measurement.cross_track;
  piece.max_abs_y = std::max(piece.max_abs_y, abs_y);
  if (!laps_) {
    const PieceOf& of = segments_[static_cast<std::size_t>(
        std::clamp<std::int64_t>(key, 0, static_cast<std::int64_t>(segments_.size()) - 1))];
    if (of.corner >= 0) {
      CornerOvershoot& corner = statistics_.corners[static_cast<std::size_t>(of.corner)];
      // The excursion to the outside of the turn: to port (y < 0) of a turn to starboard.
      const double outside = -(corner.turn > 0.0 ? 1.0 : -1.0) * sample.measurement.cross_track;
      if (!corner.reached) {
        corner.reached = true;
        corner.time = sample.time;
      }
      if (outside > corner.overshoot) {
        corner.overshoot = outside;
        corner.time = sample.time;
      }
    }
  }
  previous_time_ = sample.time;
  previous_abs_y_ = abs_y;
  any_ = true;
}

RouteStatistics RouteStatisticsAccumulator::result() const {
  RouteStatistics out = statistics_;
  if (!out.pieces.empty()) {
    RoutePieceStatistics& last = out.pieces.back();
    last.rms_y = std::sqrt(sum_y2_ / static_cast<double>(last.samples));
    last.unfinished = true;
    // A circle's run that stops at the route's end (M85) records its last row just past the
    // lap: on the next lap, alone and for no time. That row closes the lap before, which is
    // then whole; a lap of one instant says nothing. (A route's run ends on its last leg.)
    if (laps_ && out.pieces.size() >= 2 && last.samples == 1 && last.duration == 0.0) {
      out.pieces.pop_back();
      out.pieces.back().unfinished = false;
    }
  }
  return out;
}

RouteStatistics route_statistics(const PathParams& path, std::span<const Sample> samples) {
  RouteStatisticsAccumulator accumulator(path);
  for (const Sample& s : samples) accumulator.add(s);
  return accumulator.result();
}

namespace io {

namespace {

Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

std::string piece_label(const RoutePieceStatistics& p) {
  switch (p.kind) {
    case RoutePieceKind::leg:
      return "leg " + std::to_string(p.index) + " (WP" + std::to_string(p.from) + " → WP" + std::to_string(p.to) + ")";
    case RoutePieceKind::turn:
      return "turn at WP" + std::to_string(p.from);
    case RoutePieceKind::lap:
      return "lap " + std::to_string(p.index);
  }
  return "?";  // unreachable: every kind is named above
}

/// A CSV number: shortest round-trip, as the trajectory's.
std::string csv_number(double value) { return std::isfinite(value) ? format_number(value) : std::string(); }

}  // namespace

Json route_statistics_json(const RouteStatistics& statistics) {
  Json pieces = Json::array();
  for (const RoutePieceStatistics& p : statistics.pieces)
    pieces.push_back({{"kind", std::string(to_string(p.kind))},
                      {"index", p.index},
                      {"from", p.from},
                      {"to", p.to},
                      {"start_time", p.start_time},
                      {"duration", p.duration},
                      {"samples", p.samples},
                      {"iae_y", p.iae_y},
                      {"rms_y", p.rms_y},
                      {"max_abs_y", p.max_abs_y},
                      {"unfinished", p.unfinished}});
  Json corners = Json::array();
  for (const CornerOvershoot& c : statistics.corners)
    corners.push_back({{"waypoint", c.waypoint},
                       {"turn", c.turn},
                       {"reached", c.reached},
                       {"overshoot", c.reached ? Json(c.overshoot) : Json(nullptr)},
                       {"time", c.reached ? Json(c.time) : Json(nullptr)}});
  return {{"pieces", std::move(pieces)},
          {"corners", std::move(corners)},
          {"max_corner_overshoot", number_or_null(statistics.max_overshoot())}};
}

Json route_statistics_columns(const RouteStatistics& statistics) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Json out = Json::object();
  if (!statistics.pieces.empty()) {
    Json pieces = Json::object();
    for (const RoutePieceStatistics& p : statistics.pieces) {
      pieces["kind"].push_back(std::string(to_string(p.kind)));
      pieces["index"].push_back(static_cast<double>(p.index));
      pieces["from"].push_back(static_cast<double>(p.from));
      pieces["to"].push_back(static_cast<double>(p.to));
      pieces["start_time"].push_back(p.start_time);
      pieces["duration"].push_back(p.duration);
      pieces["samples"].push_back(static_cast<double>(p.samples));
      pieces["iae_y"].push_back(p.iae_y);
      pieces["rms_y"].push_back(p.rms_y);
      pieces["max_abs_y"].push_back(p.max_abs_y);
      pieces["unfinished"].push_back(p.unfinished ? 1.0 : 0.0);
    }
    out["pieces"] = std::move(pieces);
  }
  if (!statistics.corners.empty()) {
    Json corners = Json::object();
    for (const CornerOvershoot& c : statistics.corners) {
      corners["waypoint"].push_back(static_cast<double>(c.waypoint));
      corners["turn"].push_back(c.turn);
      corners["reached"].push_back(c.reached ? 1.0 : 0.0);
      corners["overshoot"].push_back(c.reached ? c.overshoot : nan);
      corners["time"].push_back(c.reached ? c.time : nan);
    }
    out["corners"] = std::move(corners);
  }
  out["max_corner_overshoot"] = statistics.max_overshoot();
  return out;
}

std::string route_pieces_csv(std::span<const NamedRouteStatistics> runs) {
  std::string out = "run,kind,index,from,to,start_time_s,duration_s,samples,iae_y_m_s,rms_y_m,max_abs_y_m,unfinished\n";
  for (const NamedRouteStatistics& run : runs)
    for (const RoutePieceStatistics& p : run.statistics->pieces) {
      append_csv_cell(out, run.name);
      out += "," + std::string(to_string(p.kind)) + "," + std::to_string(p.index) + "," + std::to_string(p.from) + "," +
             std::to_string(p.to) + "," + csv_number(p.start_time) + "," + csv_number(p.duration) + "," +
             std::to_string(p.samples) + "," + csv_number(p.iae_y) + "," + csv_number(p.rms_y) + "," +
             csv_number(p.max_abs_y) + "," + (p.unfinished ? "1" : "0") + "\n";
    }
  return out;
}

std::string route_corners_csv(std::span<const NamedRouteStatistics> runs) {
  std::string out = "run,waypoint,turn_rad,reached,overshoot_m,time_s\n";
  for (const NamedRouteStatistics& run : runs)
    for (const CornerOvershoot& c : run.statistics->corners) {
      append_csv_cell(out, run.name);
      out += "," + std::to_string(c.waypoint) + "," + csv_number(c.turn) + "," + (c.reached ? "1" : "0") + "," +
             (c.reached ? csv_number(c.overshoot) : std::string()) + "," +
             (c.reached ? csv_number(c.time) : std::string()) + "\n";
    }
  return out;
}

std::string route_statistics_markdown(std::span<const NamedRouteStatistics> runs) {
  if (runs.empty() || runs.front().statistics->empty()) return {};
  std::vector<std::vector<std::string>> rows;
  // The pieces in the route's order (the run that reached the most of them), each with every
  // run that was on it: matched by kind and index, since a run may pass a piece between rows.
  const NamedRouteStatistics* longest = &runs.front();
  for (const NamedRouteStatistics& run : runs)
    if (run.statistics->pieces.size() > longest->statistics->pieces.size()) longest = &run;
  for (const RoutePieceStatistics& piece : longest->statistics->pieces)
    for (const NamedRouteStatistics& run : runs)
      for (const RoutePieceStatistics& p : run.statistics->pieces) {
        if (p.kind != piece.kind || p.index != piece.index) continue;
        rows.push_back({piece_label(p), run.name, format_short(p.duration, 5) + (p.unfinished ? " (run ends)" : ""),
                        format_short(p.iae_y, 5), format_short(p.rms_y, 4), format_short(p.max_abs_y, 4)});
        break;
      }
  std::string out =
      "## Per piece of the route\n\nTime on each piece and y_e over it, from the trajectory's rows "
      "(docs/metrics.md M86).\n\n" +
      markdown_table({"piece", "controller", "time [s]", "IAE y [m s]", "RMS y [m]", "max |y| [m]"}, rows,
                     {Align::left, Align::left, Align::right, Align::right, Align::right, Align::right});
  const auto& corners = runs.front().statistics->corners;
  if (corners.empty()) return out;
  std::vector<std::string> header{"corner", "turn [deg]"};
  std::vector<Align> align{Align::left, Align::right};
  for (const NamedRouteStatistics& run : runs) {
    header.push_back(run.name + " [m]");
    align.push_back(Align::right);
  }
  rows.clear();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    std::vector<std::string> row{"WP" + std::to_string(corners[i].waypoint),
                                 format_short(corners[i].turn * 180.0 / std::numbers::pi, 4)};
    for (const NamedRouteStatistics& run : runs) {
      const auto& c = run.statistics->corners;
      row.push_back(i < c.size() && c[i].reached ? format_short(c[i].overshoot, 4) : "n/a");
    }
    rows.push_back(std::move(row));
  }
  return out +
         "\n## Overshoot after each corner\n\nThe largest excursion to the outside of the turn over the "
         "corner's fillet and the leg after it, 0 if none (M87).\n\n" +
         markdown_table(header, rows, align);
}

}  // namespace io

}  // namespace trackline
