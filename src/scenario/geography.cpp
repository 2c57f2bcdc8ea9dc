// A geographic path resolved into metres, once, after the file and the overrides are read
// and before the scenario is validated (docs/scenario-format.md, "Geographic routes";
// model.md M88): a route file read into the points, [latitude, longitude] converted into the
// local tangent plane at path.origin, and the frame set to `ned`. What runs, and what `check`
// prints, is then in metres with the origin that places it; reading that back gives the
// same scenario.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario_parts.hpp"
#include "trackline/core/error.hpp"
#include "trackline/geo/local_frame.hpp"
#include "trackline/geo/utc_time.hpp"
#include "trackline/scenario/route_file.hpp"

namespace trackline::io::scenario_parts {

namespace {

using Point = std::array<double, 2>;

/// Where `path` was given, or the scenario file when it was not (a default).
Origin given_at(const ParseState& state, const std::string& path, const std::string& file) {
  const auto found = state.origins.find(path);
  return found != state.origins.end() ? found->second : Origin{file, 0, 0};
}

std::string degrees_text(const Point& p) { return "[" + format_number(p[0]) + ", " + format_number(p[1]) + "]"; }

/// `p` as [latitude, longitude], refused at `path` unless both are in range.
void require_geodetic(const ParseState& state, const std::string& file, const std::string& path, const Point& p) {
  if (!geo::valid_latitude(p[0]) || !geo::valid_longitude(p[1]))
    fail(given_at(state, path, file), path,
         degrees_text(p) +
             " must be [latitude, longitude] in degrees (path.frame geodetic): a latitude in [-90, 90] "
             "and a longitude in [-180, 180]");
}

/// Calls f(point, key path) for every coordinate pair of the path of `type`: its points or
/// its centre (the table's CoordinatesFields), so that a path added to the registry is
/// converted too.
template <class F>
void for_each_path_point(PathParams& path, F&& f) {
  path.visit_type([&]<class P>(std::type_identity<P>) {
    for_each_field(path.of<P>(), [&](const auto& field, auto& owner) {
      if constexpr (field_kinds::is_a<field_t<decltype(field)>, CoordinatesField>) {
        auto& value = field.ref(owner);
        const std::string key = "path." + std::string(field.key);
        if constexpr (field_t<decltype(field)>::is_list) {
          for (std::size_t i = 0; i < value.size(); ++i) f(value[i], key + '[' + std::to_string(i) + ']');
        } else {
          f(value, key);
        }
      }
    });
  });
}

/// path.file: its waypoints become path.points (`type: waypoints`), in degrees.
void read_route_file(const ParseState& state, const std::string& file, Scenario& scenario,
                     std::vector<std::string>& notes) {
  GeoReference& geo = scenario.path.geo;
  const Origin file_key = given_at(state, "path.file", file);
  if (scenario.path.type != path_type_of<WaypointRoute>)
    fail(file_key, "path.file",
         "a route file gives the waypoints of `type: waypoints`, not of type " +
             std::string(to_string(scenario.path.type)));
  if (state.origins.contains("path.frame") && geo.frame != CoordinateFrame::geodetic)
    fail(given_at(state, "path.frame", file), "path.frame",
         "a route file's waypoints are latitude and longitude: give frame geodetic, or leave it out");
  if (state.origins.contains("path.points"))
    fail(given_at(state, "path.points", file), "path.points",
         "the waypoints are given twice, here and by path.file; give one of them");
  std::filesystem::path route = geo.file;
  if (route.is_relative()) route = std::filesystem::path(file).parent_path() / route;
  const RouteFile read = load_route(route);
  if (read.points.size() < 2)
    fail(Origin{route.string(), 0, 0}, "",
         "the route has " + std::to_string(read.points.size()) + " waypoint(s): a route needs at least 2");
  WaypointRoutePath& waypoints = scenario.path.of<WaypointRoute>();
  waypoints.points = read.points;
  // Radii of the inner corners (the ends have no turn). trackline's route has one fillet
  // radius: the smallest the file gives, so that every fillet is at most as wide as the
  // chart asks. A path.turn_radius in the scenario wins.
  std::optional<double> smallest, largest;
  for (std::size_t i = 1; i + 1 < read.radius.size(); ++i)
    if (const auto r = read.radius[i]) {
      smallest = smallest ? std::min(*smallest, *r) : *r;
      largest = largest ? std::max(*largest, *r) : *r;
    }
  if (smallest && !state.origins.contains("path.turn_radius")) {
    waypoints.turn_radius = *smallest;
    notes.push_back("path.turn_radius = " + format_number(*smallest) + " m from " + route.string() + " (" +
                    (*smallest == *largest
                         ? "every corner's radius"
                         : "the smallest corner radius; the file's run to " + format_number(*largest) + " m") +
                    ")");
  }
  geo.frame = CoordinateFrame::geodetic;
  geo.file.clear();
}

}  // namespace

void resolve_geography(const ParseState& state, const std::string& file, Scenario& scenario,
                       std::vector<std::string>& notes) {
  if (!geo::parse_utc(scenario.output.epoch))
    fail(given_at(state, "output.epoch", file), "output.epoch",
         "\"" + scenario.output.epoch +
             "\" must be a UTC time YYYY-MM-DDTHH:MM:SSZ (ISO 8601, e.g. 2000-01-01T00:00:00Z)");
  GeoReference& geo = scenario.path.geo;
  if (!geo.file.empty()) read_route_file(state, file, scenario, notes);
  if (geo.frame != CoordinateFrame::geodetic) return;
  std::optional<Point> first;
  for_each_path_point(scenario.path, [&](Point& p, const std::string& key) {
    require_geodetic(state, file, key, p);
    if (!first) first = p;
  });
  if (!state.origins.contains("path.origin")) {
    if (!first)
      fail(given_at(state, "path.frame", file), "path.origin",
           "is required with frame geodetic for type " + std::string(to_string(scenario.path.type)) +
               ", which has no point to take it from");
    geo.origin = *first;
  }
  require_geodetic(state, file, "path.origin", geo.origin);
  const geo::LocalFrame frame(geo::Geodetic{geo.origin[0], geo.origin[1]});
  for_each_path_point(scenario.path, [&](Point& p, const std::string&) { p = frame.to_ned(p[0], p[1]); });
  // The initial position is in the path's frame too: initial.x the latitude, initial.y the
  // longitude. Both are required; a default of x = 0, y = 300 read as degrees means nothing.
  for (const char* key : {"initial.x", "initial.y"})
    if (!state.origins.contains(key))
      fail(given_at(state, "path.frame", file), key,
           "is required with path.frame geodetic: give the initial position as initial.x = latitude and "
           "initial.y = longitude, in degrees");
  const Point start{scenario.initial.x, scenario.initial.y};
  if (!geo::valid_latitude(start[0]))
    fail(given_at(state, "initial.x", file), "initial.x",
         format_number(start[0]) + " must be a latitude in [-90, 90] degrees (path.frame geodetic)");
  if (!geo::valid_longitude(start[1]))
    fail(given_at(state, "initial.y", file), "initial.y",
         format_number(start[1]) + " must be a longitude in [-180, 180] degrees (path.frame geodetic)");
  const Point ned = frame.to_ned(start[0], start[1]);
  scenario.initial.x = ned[0];
  scenario.initial.y = ned[1];
  geo.frame = CoordinateFrame::ned;
}

}  // namespace trackline::io::scenario_parts
