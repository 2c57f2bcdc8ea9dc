// The local tangent plane of model.md M88 over GeographicLib's LocalCartesian.
#include "trackline/geo/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <stdexcept>
#include <string>

#include "trackline/core/error.hpp"

namespace trackline::geo {

struct LocalFrame::Projection {
  GeographicLib::LocalCartesian enu;
};

LocalFrame::LocalFrame(Geodetic origin) : origin_(origin) {
  if (!valid_latitude(origin.latitude_deg) || !valid_longitude(origin.longitude_deg))
    throw std::invalid_argument("LocalFrame: origin [" + format_number(origin.latitude_deg) + ", " +
                                format_number(origin.longitude_deg) +
                                "] must be a latitude in [-90, 90] and a longitude in [-180, 180] (degrees)");
  // WGS84 (GeographicLib::Geocentric::WGS84(), the default), height 0.
  projection_ = std::make_shared<const Projection>(
      Projection{GeographicLib::LocalCartesian(origin.latitude_deg, origin.longitude_deg, 0.0)});
}

std::array<double, 2> LocalFrame::to_ned(double latitude_deg, double longitude_deg) const noexcept {
  double east = 0.0, north = 0.0, up = 0.0;
  projection_->enu.Forward(latitude_deg, longitude_deg, 0.0, east, north, up);
  return {north, east};  // M88: x_north = enu_y, y_east = enu_x (down = -up is dropped)
}

Geodetic LocalFrame::to_geodetic(double x_north_m, double y_east_m) const noexcept {
  // M88's inverse: the point on the ellipsoid (height 0) whose north and east components
  // are the given ones; its up component u < 0 (the sea curves away below the plane) is
  // found by Newton steps on the height h(u), dh/du = cos(angle between the two normals),
  // 1 to within 1e-5 over 20 km. Taking u = 0 instead would put the point d^2/(2 R) above
  // the sea and displace it by about d^3/(2 R^2) (0.1 m at d = 20 km).
  double latitude = 0.0, longitude = 0.0, height = 0.0, up = 0.0;
  for (int i = 0; i < 4; ++i) {
    projection_->enu.Reverse(y_east_m, x_north_m, up, latitude, longitude, height);
    up -= height;
  }
  projection_->enu.Reverse(y_east_m, x_north_m, up, latitude, longitude, height);
  return {latitude, longitude};
}

}  // namespace trackline::geo
