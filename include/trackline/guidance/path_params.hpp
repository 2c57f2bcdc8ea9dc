#pragma once
/// @file
/// The path registry `Paths` (docs/architecture.md, "Adding a path") and the scenario's
/// `path` section that follows from it: which path type, and the parameters of each (model.md
/// section 1.1). Every value is checked against its range whatever the type; the rules that
/// need a whole path (at least two waypoints, fillets that fit, ...) only for `type`, whose
/// parameters alone are used. Nothing outside a path's own files names a concrete path
/// except the registry line below.

#include <concepts>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "trackline/core/fields.hpp"
#include "trackline/core/part_section.hpp"
#include "trackline/core/registry.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/geo_reference.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/path_sketch.hpp"
#include "trackline/guidance/spline_path.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/guidance/waypoint_route.hpp"

// A test build (tests/parts) appends test-only parts to the registry line below.
#include "trackline/core/test_parts_hook.hpp"

namespace trackline {

/// What the registry needs of a path class P: the Path concept, its scenario name, its
/// Params with their field table (keys at the `path` section's top level, so no two paths
/// may share a key), and what the runner, the scenario's rules and the figures need of it:
/// - `P::EndClock`: its route end (M39), guidance/path.hpp (NeverEnds for a path without one);
/// - `P::farthest_coordinate(params)`: for the position-resolution rule (Scenario::validate);
/// - `P::sketch(params, tracks)` and `P::sketch_points(params)`: what a route figure draws;
/// - `P(Validated<P::Params>)`: built from parameters checked once (a validated scenario's
///   run), checking nothing; `P(params)` checks them (hand-built use);
/// and optionally `P::validate_start(Validated<P::Params>, x, y, key)`, a rule on the start
/// (the circle's centre).
template <class P>
concept RegisteredPath =
    Path<P> && Described<typename P::Params> &&
    requires(const typename P::Params params, const Validated<typename P::Params> checked, const char* where,
             const TrackReach tracks, typename P::EndClock clock, const P path, const Pose pose, const PathFrame frame) {
      { P::name } -> std::convertible_to<std::string_view>;
      params.validate(where);
      P(params);
      P(checked);
      { P::farthest_coordinate(params) } -> std::same_as<FarthestCoordinate>;
      { P::sketch(params, tracks) } -> std::same_as<PathSketch>;
      { P::sketch_points(params) } noexcept -> std::same_as<std::size_t>;
      { clock.observe(path, pose, frame, 0.0) } noexcept;
      { clock.end_time() } noexcept -> std::same_as<double>;
    };

/// A list of path classes (the registry's type).
template <RegisteredPath... P>
using PathList = PartList<P...>;

// ---- the registry ----------------------------------------------------------------------
// A test build may append its test-only parts (core/test_parts_hook.hpp).
/// Every path a scenario can follow. Adding a path: its header and source (the class with
/// its Params and fields, name, EndClock, farthest_coordinate, sketch), this line, and its
/// rows in docs/scenario-format.md.
using Paths = PathList<StraightLine, WaypointRoute, CirclePath, SplinePath TRACKLINE_TEST_PATHS>;

/// Which registered path: `path.type`.
using PathType = PartIndex<Paths>;

/// The PathType of path class P.
template <class P>
inline constexpr PathType path_type_of = PathType::of<P>();

/// Every PathType, in registry order.
inline constexpr const auto& all_path_types = all_parts<Paths>;

/// Every path a scenario can name, as the runner dispatches on them.
using AnyPath = Paths::Variant;

/// The `path` section: the type, and the parameters of every registered path
/// (core/part_section.hpp: `of<P>()`, `visit_type`).
struct PathParams : PartSection<PathParams, Paths> {
  PathType type = path_type_of<StraightLine>;
  Paths::ParamsTuple parameters;  ///< P::Params of each registered P, in registry order
  /// Where the path is on the Earth (`path.frame`, `path.origin`, `path.file`).
  GeoReference geo;

  /// Throws `ParameterError` naming `where`.key unless `type` is registered, every value of
  /// every path is in its range, the parameters of `type` are valid (their validate()) and
  /// `geo` is (GeoReference::validate: metres, a valid origin).
  void validate(const char* where = "path") const;
};

/// PathParams' fields (core/fields.hpp): `path.type`, the keys of every path, flat, and the
/// geographic keys (`frame`, `origin`, `file`).
[[nodiscard]] constexpr auto fields(std::type_identity<PathParams>) noexcept {
  return std::tuple_cat(
      part_section_fields<PathParams>({.key = "type",
                                       .doc = "the path: a line, a waypoint route, a circle or a spline",
                                       .source = "paper Figure 1: a line"}),
      std::tuple{embed<&PathParams::geo>()});
}

/// The path of `path.type` (validates). @throws ParameterError if `path` is invalid.
[[nodiscard]] AnyPath make_path(const PathParams& path);
/// The path of `path.type`, built unchecked (P(Validated<P::Params>)).
[[nodiscard]] AnyPath make_path(const Validated<PathParams>& path);

}  // namespace trackline
