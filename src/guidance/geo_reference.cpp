#include "trackline/guidance/geo_reference.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void GeoReference::validate(const char* where) const {
  const std::string base(where);
  const std::string origin_key = base + ".origin";
  const std::string origin_text = "[" + format_number(origin[0]) + ", " + format_number(origin[1]) + "]";
  // Not geo::valid_latitude: the core does not see the geo library (guidance/geo_reference.hpp).
  if (!(origin[0] >= -90.0 && origin[0] <= 90.0) || !(origin[1] >= -180.0 && origin[1] <= 180.0))
    throw ParameterError(origin_key, origin_key + " = " + origin_text +
                                         " must be [latitude, longitude] in degrees: a latitude in [-90, 90] and a "
                                         "longitude in [-180, 180]");
  switch (frame) {
    case CoordinateFrame::local:
      if (origin[0] != 0.0 || origin[1] != 0.0)
        throw ParameterError(origin_key, origin_key + " = " + origin_text +
                                             " is unused with frame local (a flat frame tied to no place); give "
                                             "frame ned for metres at this origin, or geodetic for degrees");
      break;
    case CoordinateFrame::geodetic:
      throw ParameterError(base + ".frame", base +
                                                ".frame = geodetic: the scenario reader converts a geodetic path "
                                                "into frame ned (model.md M88); a path built in code is in metres");
    case CoordinateFrame::ned:
      break;
  }
  if (!file.empty())
    throw ParameterError(base + ".file", base + ".file = \"" + file +
                                             "\": the scenario reader reads a route file into the points; a path "
                                             "built in code gives them");
}

}  // namespace trackline
