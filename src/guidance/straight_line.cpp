#include "trackline/guidance/straight_line.hpp"

namespace trackline {

void StraightLinePath::validate(const char* where) const { check_fields(*this, where); }

}  // namespace trackline
