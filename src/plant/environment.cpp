#include "trackline/plant/environment.hpp"

#include <string>
#include <utility>

#include "trackline/core/error.hpp"

namespace trackline {

void EnvironmentParams::validate(const char* where) const {
  const std::string prefix(where);
  validate_params(current, (prefix + ".current").c_str());
  validate_params(waves, (prefix + ".waves").c_str());
}

Environment::Environment(Disturbance yaw, SeaProcess sea) : yaw_(std::move(yaw)), sea_(std::move(sea)) {
  // over_step combines eta's values at t + h/2 and t + h with the sea's at the same instants:
  // both must be of the same h (bit for bit: it is one value, the run's step).
  if (yaw_.step() != sea_.step())
    throw ParameterError("simulation.step", "the disturbance is prepared for steps of " + format_number(yaw_.step()) +
                                                " s and the sea for " + format_number(sea_.step()) +
                                                " s: an environment has one step (build both with the run's step)");
}

void SensorParams::validate(const char* where) const { validate_params(noise, (std::string(where) + ".noise").c_str()); }

}  // namespace trackline
