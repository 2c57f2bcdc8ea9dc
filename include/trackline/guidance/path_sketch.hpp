#pragma once
/// @file
/// What a route figure draws of a path, provided by each path part (RegisteredPath,
/// guidance/path_params.hpp): its polylines, markers and legend, sized by the tracks that
/// followed it. For tools, not the loop: these allocate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace trackline {

/// Points (north x, east y) [m] joined by straight lines.
using Polyline = std::vector<std::array<double, 2>>;

/// The smallest box holding a set of points (north x, east y) [m]; empty until one is added.
struct PlaneExtent {
  double min_x = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  /// Widens the box to hold (x, y); a non-finite coordinate is ignored.
  void add(double x, double y) noexcept;
  /// Widens the box to hold `other`.
  void add(const PlaneExtent& other) noexcept;
  /// True until a finite point has been added.
  [[nodiscard]] bool empty() const noexcept { return !(min_x <= max_x && min_y <= max_y); }
};

/// What a path's sketch needs of the tracks: the box they span, which sizes a line, and how
/// far along the path they got, to which a route's last leg is drawn on beyond the last
/// waypoint (WaypointRoute follows it on along its bearing, and so does the vessel).
struct TrackReach {
  PlaneExtent plane;  ///< of the positions (x, y)
  /// The highest active segment of any sample [-]; -1 until one is added.
  std::int64_t last_segment = -1;
  /// The largest along-track position x_e of the samples on last_segment [m] (measured from
  /// the segment's start, as in the path frame).
  double last_along_track = -std::numeric_limits<double>::infinity();
};

/// A path as a route figure draws it.
struct PathSketch {
  std::string title;             ///< the path's legend entry ("track line", "circle, R = 500 m, clockwise")
  std::vector<Polyline> lines;   ///< the path itself
  Polyline continued;            ///< a route's last leg beyond its last waypoint, as far as the tracks went
  Polyline waypoints;            ///< markers at the waypoints
  std::vector<Polyline> circles; ///< the switch circles about the inner waypoints
  std::string circles_title;     ///< their legend entry
};

/// The most switch circles a route figure draws: above it none are drawn and the legend says
/// so (30,000 circles of 181 points made a 198 MB route.gp). Fillet arcs share a budget of
/// max_drawn_arc_points points, drawn with fewer chords above it.
inline constexpr std::size_t max_drawn_switch_circles = 200;
inline constexpr std::size_t max_drawn_arc_points = 100'000;
/// The points of a drawn circle (closed: the first repeated last).
inline constexpr std::size_t circle_sketch_points = 181;

/// A circle as a closed polyline of circle_sketch_points points.
[[nodiscard]] Polyline circle_points(std::array<double, 2> center, double radius);

/// Where `extent` lies along the line through `origin` with unit direction (c, s): the
/// smallest and largest projection of its corners, from `origin` [m]; nullopt when empty.
[[nodiscard]] std::optional<std::array<double, 2>> projected_span(const std::array<double, 2>& origin, double c, double s,
                                                                  const PlaneExtent& extent);

/// How far a drawn line goes beyond the tracks' projected span at each end [m]: 5 % of the
/// span, at least 10 m, so that the tracks' ends do not sit on the line's ends.
[[nodiscard]] double span_margin(const std::array<double, 2>& span);

}  // namespace trackline
