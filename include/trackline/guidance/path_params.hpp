#pragma once
/// @file
/// The scenario's `path` section: which path type, and the parameters of each (model.md
/// section 1.1). Every value is checked against its range whatever the type; the rules that
/// need a whole path (at least two waypoints, fillets that fit, ...) only for `type`, whose
/// parameters alone are used.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/guidance/waypoint_route.hpp"

namespace trackline {

/// The path types a scenario can follow.
enum class PathType : std::uint8_t {
  line,       ///< StraightLine: `x0`, `y0`, `course` (the paper's x axis by default)
  waypoints,  ///< WaypointRoute: `points`, `switch_radius`, `turn_radius`
  circle,     ///< CirclePath: `center`, `radius`, `direction`
};

/// The scenario spelling: "line", "waypoints" or "circle".
[[nodiscard]] constexpr std::string_view to_string(PathType type) noexcept {
  switch (type) {
    case PathType::waypoints: return "waypoints";
    case PathType::circle: return "circle";
    default: return "line";
  }
}

/// Every PathType, in the docs' order.
inline constexpr std::array all_path_types{PathType::line, PathType::waypoints, PathType::circle};

/// The `path` section.
struct PathParams {
  PathType type = PathType::line;
  StraightLinePath line;
  WaypointRoutePath waypoints;
  CirclePathParams circle;
  /// Throws `ParameterError` naming `where`.key unless `type` is known, every value is in
  /// its range, and the parameters of `type` are valid (StraightLinePath,
  /// WaypointRoutePath, CirclePathParams::validate).
  void validate(const char* where = "path") const;
};

/// PathParams' fields (core/fields.hpp): `path.type` and the keys of every type, flat.
[[nodiscard]] constexpr auto fields(std::type_identity<PathParams>) noexcept {
  return std::tuple{
      choice<all_path_types, &PathParams::type>(
          {.key = "type", .doc = "the path: a line, a waypoint route or a circle", .source = "paper Figure 1: a line"}),
      embed<&PathParams::line>(),
      embed<&PathParams::waypoints>(),
      embed<&PathParams::circle>(),
  };
}

}  // namespace trackline
