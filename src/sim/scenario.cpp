#include "trackline/sim/scenario.hpp"

#include <cmath>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline {

void SimulationParams::validate(const NomotoParams& vessel, const char* where) const {
  const std::string prefix(where);
  require_nonnegative(duration, prefix + ".duration");
  require_positive(step, prefix + ".step");
  const double bound = max_step(vessel);
  if (step > bound)
    throw_parameter_error(prefix + ".step", step,
                          "must be <= " + format_number(bound) + " s (RK4 stability bound 2.785 T/4 for vessel.T = " +
                              format_number(vessel.T) + " s)");
  const double n = duration / step;
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    throw_parameter_error(prefix + ".duration", duration, "must be a whole number of simulation.step = " + format_number(step) + " s");
  if (n > 1e12) throw_parameter_error(prefix + ".duration", duration, "gives more than 1e12 steps");
  require_positive(converged_cross_track, prefix + ".converged_cross_track");
}

void Scenario::validate() const {
  vessel.validate("vessel");
  require_finite(initial.x, "initial.x");
  require_finite(initial.y, "initial.y");
  require_finite(initial.psi, "initial.psi");
  require_finite(initial.r, "initial.r");
  disturbance.validate("disturbance");
  path.validate("path");
  rudder.validate("rudder");
  controller.validate("controller");
  simulation.validate(vessel, "simulation");
  require_nonnegative(output.interval, "output.interval");
  if (output.interval > 0.0) {
    const double n = output.interval / simulation.step;
    if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
      throw_parameter_error("output.interval", output.interval,
                            "must be 0 or a whole multiple of simulation.step = " + format_number(simulation.step) + " s");
  }
  if (controller_model_from_vessel) resolved_controller().validate("controller");
}

ControllerParams Scenario::resolved_controller() const {
  ControllerParams params = controller;
  if (controller_model_from_vessel) params.tlc.model = vessel;
  return params;
}

std::int64_t Scenario::record_every() const noexcept {
  return output.interval > 0.0 ? std::llround(output.interval / simulation.step) : 1;
}

Plant make_plant(const Scenario& scenario) {
  return Plant{Nomoto(scenario.vessel), Disturbance(scenario.disturbance, scenario.simulation.step),
               StraightLine(scenario.path), scenario.rudder};
}

}  // namespace trackline
