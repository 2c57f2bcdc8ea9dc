#pragma once
/// @file
/// GPX and RTZ route files (docs/scenario-format.md, "Geographic routes"): the waypoints of a
/// route planned on a chart (OpenCPN, QGIS, an ECDIS), read as data: bounded in size (the
/// bounded reader, docs/reliability.md), no DTD and so no entity expansion, every problem a
/// ScenarioError at the file's line and column.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trackline::io {

/// A route file may be at most this long [bytes] (16 MiB: a day's GPX track at 1 Hz).
inline constexpr std::uintmax_t route_max_bytes = std::uintmax_t{1} << 24;
/// ... and have at most this many points.
inline constexpr std::size_t route_max_points = 100000;

/// What a route file gives: its waypoints and, from an RTZ file, the turn radii.
struct RouteFile {
  /// [latitude, longitude] [deg] of each waypoint, in order (WGS84).
  std::vector<std::array<double, 2>> points;
  /// RTZ: the turn radius of each waypoint [m] (its `radius` attribute, else the
  /// defaultWaypoint's, in nautical miles in the file); nullopt where neither gives one and
  /// for GPX, which has none.
  std::vector<std::optional<double>> radius;
  std::string format;  ///< "GPX" or "RTZ", for messages
};

/// The route in GPX text (the `<rte>`'s `<rtept lat lon>`, or, without a route, the points
/// of the first `<trk>`, all its segments) or RTZ text (IEC 61174: `<route><waypoints>
/// <waypoint><position lat lon>`), told apart by the root element (`gpx` or `route`).
/// `file` names the text in messages. @throws ScenarioError "file:line:col: problem" for
/// malformed XML, a DTD, another root element, no waypoints, too many, or a missing or
/// invalid attribute (naming the element and its number).
[[nodiscard]] RouteFile parse_route(const std::string& text, const std::string& file);

/// parse_route of a file's text, read with at most route_max_bytes.
/// @throws InputError if the file cannot be read; ScenarioError as parse_route.
[[nodiscard]] RouteFile load_route(const std::filesystem::path& file);

}  // namespace trackline::io
