#include "trackline/plant/rudder.hpp"

namespace trackline {

void RudderLimits::validate(const char* where) const {
  check_fields(*this, where);  // NaN fails `> 0`; +inf passes and means "no limit"
}

}  // namespace trackline
