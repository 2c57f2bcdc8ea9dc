#include "trackline/guidance/path_params.hpp"

#include <string>

namespace trackline {

void PathParams::validate(const char* where) const {
  // Every type's ranges, so that a value out of range is refused whatever the type; the
  // rules that need a complete path (at least two points, fillets that fit) only for `type`.
  check_fields(*this, where);
  check_fields(line, where);
  check_fields(waypoints, where);
  check_fields(circle, where);
  switch (type) {
    case PathType::line: line.validate(where); break;
    case PathType::waypoints: waypoints.validate(where); break;
    case PathType::circle: circle.validate(where); break;
  }
}

}  // namespace trackline
