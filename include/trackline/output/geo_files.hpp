#pragma once
/// @file
/// A run's track and route on the Earth (docs/scenario-format.md, "Geographic routes"):
/// GeoJSON (RFC 7946: [longitude, latitude], 9 decimals of a degree, about 0.1 mm) and GPX 1.1
/// (the route as `<rte>`, each track as a `<trk>` with a `<time>` per point: output.epoch plus
/// t). Written for a path with a place on the Earth (path.frame ned, which a geodetic path or
/// a route file resolves into), beside the CSV.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "trackline/geo/local_frame.hpp"
#include "trackline/guidance/path_params.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// A run's positions as recorded: reserved once, then add() allocates nothing.
class GeoTrack {
 public:
  /// Room for `rows` samples.
  explicit GeoTrack(std::size_t rows = 0) { points_.reserve(rows); }
  /// Keeps t [s], x, y [m] of the sample; a sample past the reserved rows is dropped (the
  /// caller reserves the run's row count, so none is), as the recorder does.
  void add(const Sample& sample) noexcept {
    if (points_.size() < points_.capacity()) points_.push_back({sample.time, sample.vessel.x, sample.vessel.y});
  }
  [[nodiscard]] const std::vector<std::array<double, 3>>& points() const noexcept { return points_; }

 private:
  std::vector<std::array<double, 3>> points_;  ///< t [s], x north, y east [m]
};

/// One named track of a file (a controller's run).
struct NamedGeoTrack {
  std::string name;
  const GeoTrack* track;
};

/// The route of a geographic file: the waypoints [north, east] [m] of the path of `type`
/// (its list of points: `points`, `spline_points`); empty for a path without one (a line, a
/// circle), whose file then holds the tracks only.
[[nodiscard]] std::vector<std::array<double, 2>> route_waypoints(const PathParams& path);

/// The GeoJSON FeatureCollection: the route (a LineString, "kind": "route") when it has
/// points, then each track (a LineString, "kind": "track", with its "name").
[[nodiscard]] std::string geojson_text(const geo::LocalFrame& frame, const std::string& name,
                                       std::span<const std::array<double, 2>> route,
                                       std::span<const NamedGeoTrack> tracks);

/// The GPX 1.1 document: `<metadata>` with the name and the epoch, the route as `<rte>` of
/// `<rtept>` when it has points, each track as a `<trk>` whose points carry
/// `<time>` = epoch + t (format_utc, milliseconds).
[[nodiscard]] std::string gpx_text(const geo::LocalFrame& frame, const std::string& name, std::int64_t epoch_seconds,
                                   std::span<const std::array<double, 2>> route, std::span<const NamedGeoTrack> tracks);

/// Rows of a run's GeoTrack: every recorded sample of `scenario` (its steps / record_every,
/// and the first).
[[nodiscard]] std::size_t geo_track_rows(const Scenario& scenario) noexcept;

/// DIR/<stem>.geojson and DIR/<stem>.gpx of `tracks` and the route of `scenario`, added to
/// `batch` (atomic, listed in the manifest with the batch's other files), when the path has
/// a place on the Earth (scenario.path.geo.located()); nothing otherwise. Whether it wrote them.
bool add_geo_files(OutputBatch& batch, const std::filesystem::path& dir, const std::string& stem,
                   const Scenario& scenario, std::span<const NamedGeoTrack> tracks);

}  // namespace trackline::io
