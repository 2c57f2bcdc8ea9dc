#include "trackline/plant/environment.hpp"

#include <string>

namespace trackline {

void EnvironmentParams::validate(const char* where) const {
  const std::string prefix(where);
  current.validate((prefix + ".current").c_str());
  waves.validate((prefix + ".waves").c_str());
}

void SensorParams::validate(const char* where) const { noise.validate((std::string(where) + ".noise").c_str()); }

}  // namespace trackline
