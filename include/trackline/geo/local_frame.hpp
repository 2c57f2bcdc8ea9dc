#pragma once
/// @file
/// Geographic positions and trackline's local frame (model.md M88): WGS84 latitude and
/// longitude [deg] at height 0, and x north, y east [m] in the local tangent plane (NED) at an
/// origin. Outside the core (which knows metres only): the scenario reader converts a
/// geodetic path to metres once, the outputs convert a track back (docs/scenario-format.md,
/// "Geographic routes").

#include <array>
#include <memory>

namespace trackline::geo {

/// A position on the WGS84 ellipsoid, height 0.
struct Geodetic {
  double latitude_deg = 0.0;   ///< phi [deg], in [-90, 90]
  double longitude_deg = 0.0;  ///< lambda [deg], in [-180, 180]
};

/// The local tangent plane at `origin`: GeographicLib::LocalCartesian (east, north, up)
/// turned into trackline's north, east, down (M88). Copyable; converting allocates nothing.
class LocalFrame {
 public:
  /// @throws std::invalid_argument unless origin's latitude is in [-90, 90] and its
  /// longitude in [-180, 180] (both finite).
  explicit LocalFrame(Geodetic origin);

  [[nodiscard]] Geodetic origin() const noexcept { return origin_; }

  /// {x_north, y_east} [m] of a position at height 0: the north and east components of its
  /// offset from the origin (M88); the down component (the sea's drop below the plane,
  /// d^2/(2 R)) is not kept, a vessel stays on the sea.
  [[nodiscard]] std::array<double, 2> to_ned(double latitude_deg, double longitude_deg) const noexcept;
  /// The position at height 0 whose north and east components are {x_north, y_east} [m]:
  /// the inverse of to_ned (M88).
  [[nodiscard]] Geodetic to_geodetic(double x_north_m, double y_east_m) const noexcept;

 private:
  struct Projection;
  Geodetic origin_;
  std::shared_ptr<const Projection> projection_;  ///< immutable: copies share it
};

/// Whether a latitude [deg] is finite and in [-90, 90], a longitude finite and in [-180, 180].
[[nodiscard]] constexpr bool valid_latitude(double deg) noexcept { return deg >= -90.0 && deg <= 90.0; }
[[nodiscard]] constexpr bool valid_longitude(double deg) noexcept { return deg >= -180.0 && deg <= 180.0; }

}  // namespace trackline::geo
