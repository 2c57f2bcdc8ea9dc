#pragma once
/// @file
/// Where a scenario's path is on the Earth (docs/scenario-format.md, "Geographic routes";
/// model.md M88): the frame its coordinates are given in, the origin of the local tangent
/// plane, and a route file. Plain data in the core, which computes in metres only: the
/// scenario reader (io) converts a geodetic path and reads a route file once, before the
/// scenario is validated, into the `ned` frame; the outputs convert a track back.

#include <array>
#include <string>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/spelling.hpp"

namespace trackline {

/// `path.frame`: what the path's coordinates (points, centre) and the initial x, y are.
enum class CoordinateFrame : unsigned char {
  /// x north, y east [m] in a flat frame tied to no place on the Earth (the default; no
  /// geographic outputs).
  local,
  /// [latitude, longitude] [deg] on WGS84: the reader converts them to `ned` at
  /// `path.origin` (M88) before anything else sees them.
  geodetic,
  /// x north, y east [m] in the local tangent plane at `path.origin` (M88): what a geodetic
  /// path runs in, and what `check` prints for it.
  ned,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<CoordinateFrame>) noexcept {
  return std::array{Spelling{CoordinateFrame::local, "local"}, Spelling{CoordinateFrame::geodetic, "geodetic"},
                    Spelling{CoordinateFrame::ned, "ned"}};
}

/// The `path` section's geographic keys (spliced into it: `path.frame`, `path.origin`,
/// `path.file`).
struct GeoReference {
  CoordinateFrame frame = CoordinateFrame::local;
  /// [latitude, longitude] [deg] of the tangent plane's origin: latitude in [-90, 90],
  /// longitude in [-180, 180]. With frame `local` unused and left at [0, 0]; with `geodetic`
  /// the first point when not given; with `ned` the place the metres are measured from.
  std::array<double, 2> origin{0.0, 0.0};
  /// A GPX or RTZ route file (relative to the scenario file's directory) whose waypoints
  /// are the path's points, in latitude and longitude; empty for none. The reader reads it
  /// once into `points` (frame `ned`) and clears it.
  std::string file;

  /// Throws `ParameterError` naming `where`.origin (a latitude outside [-90, 90], a
  /// longitude outside [-180, 180], or a non-zero origin with frame local), `where`.frame
  /// (geodetic) or `where`.file (not empty): those two are the scenario reader's to resolve,
  /// a path the core runs is in metres.
  void validate(const char* where = "path") const;

  /// Whether the path has a place on the Earth (frame `ned`): the geographic outputs.
  [[nodiscard]] bool located() const noexcept { return frame == CoordinateFrame::ned; }
};

/// GeoReference's fields (core/fields.hpp), keys of the `path` section.
[[nodiscard]] constexpr auto fields(std::type_identity<GeoReference>) noexcept {
  return std::tuple{
      choice<all_values<CoordinateFrame>, &GeoReference::frame>(
          {.doc = "the frame of the coordinates: `local` metres, `geodetic` [latitude, longitude] in degrees "
                  "(WGS84), `ned` metres in the tangent plane at `origin`",
           .source = "library: local; model.md M88"}),
      coordinates<&GeoReference::origin>(
          {.doc = "[latitude, longitude] of the tangent plane's origin (frame geodetic: default the first point; "
                  "ned: required; local: unused, [0, 0])",
           .source = "model.md M88"},
          "deg"),
      text<&GeoReference::file>({.doc = "a GPX or RTZ route whose waypoints are the points (relative to the "
                                        "scenario's directory); read once, into frame ned",
                                 .source = "docs/scenario-format.md, Geographic routes"}),
  };
}

}  // namespace trackline
