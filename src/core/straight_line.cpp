#include "trackline/guidance/straight_line.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void StraightLinePath::validate(const char* where) const {
  const std::string prefix(where);
  require_finite(x0, prefix + ".x0");
  require_finite(y0, prefix + ".y0");
  require_finite(course, prefix + ".course");
}

}  // namespace trackline
