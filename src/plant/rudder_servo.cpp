#include "trackline/plant/rudder_servo.hpp"

namespace trackline {

void RudderServoParams::validate(const char* where) const { check_fields(*this, where); }

}  // namespace trackline
