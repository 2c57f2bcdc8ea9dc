// The one cost estimate of every entry point that simulates (sim/cost.hpp).
#include "trackline/output/cost.hpp"

#include <algorithm>
#include <cmath>

#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace trackline::io {

RunCost& RunCost::operator+=(const RunCost& other) noexcept {
  steps += other.steps;
  seconds += other.seconds;
  output_bytes += other.output_bytes;
  memory_bytes += other.memory_bytes;
  return *this;
}

double nanoseconds_per_step(VesselType vessel, std::optional<ControllerType> controller) noexcept {
  // Each part states its own measured cost (RegisteredVessel, RegisteredController): the
  // vessel's step without a controller plus what the controller adds. Both are validated
  // before an estimate is asked (VesselParams, ControllerParams).
  const double vessel_ns = Vessels::visit(vessel.index(), []<class V>(std::type_identity<V>) { return double(V::step_cost_ns); });
  const double controller_ns =
      controller ? visit_controller_type(*controller, []<class C>(std::type_identity<C>) { return double(C::step_cost_ns); })
                 : 0.0;
  return vessel_ns + controller_ns;
}

RunCost estimate_run(const Scenario& scenario, const RunRecording& recording, bool steered) {
  RunCost cost;
  const double h = scenario.simulation.step;
  // The step count as a double: duration / step may be beyond any integer's range, which
  // validate() refuses elsewhere; the estimate must still be a number.
  cost.steps = h > 0.0 ? std::max(0.0, std::round(scenario.simulation.duration / h)) : 0.0;
  const std::optional<ControllerType> controller = steered ? std::nullopt : std::optional(scenario.controller.type);
  // simulation.stop route_end runs up to twice (M85): a first run to find the route's end.
  const double runs = scenario.simulation.stop == RunEnd::route_end ? 2.0 : 1.0;
  cost.seconds = runs * cost.steps * nanoseconds_per_step(scenario.vessel.type, controller) * 1e-9;
  const double every = static_cast<double>(std::max<std::int64_t>(1, scenario.record_every()));
  const double rows = std::floor(cost.steps / every) + 2.0;
  if (recording.csv) cost.output_bytes += rows * trajectory_csv_row_bytes;
  if (recording.route_figure) cost.output_bytes += static_cast<double>(route_figure_bytes(scenario.path));
  cost.memory_bytes = (recording.every_step ? cost.steps + 1.0 : rows) * recording.held_row_bytes;
  return cost;
}

std::string describe_cost(const RunCost& cost) {
  return format_short(cost.steps, 3) + " steps: estimated " + format_short(cost.seconds / 60.0, 3) +
         " min of CPU time, " + format_short(cost.output_bytes / 1e9, 3) + " GB written and " +
         format_short(cost.memory_bytes / 1e9, 3) + " GB held in memory";
}

bool beyond_limits(const RunCost& cost) noexcept {
  // NaN counts as beyond: an estimate that is not a number is no reason to start.
  return !(cost.seconds <= max_unasked_seconds && cost.output_bytes <= max_unasked_bytes &&
           cost.memory_bytes <= max_unasked_bytes);
}

void check_cost(const RunCost& cost, std::string_view what, std::string_view allow, bool allowed,
                const std::function<void(const std::string&)>& warn) {
  if (!beyond_limits(cost)) return;
  const std::string estimate = std::string(what) + " of " + describe_cost(cost);
  if (!allowed)
    throw ParameterError("simulation.duration",
                         "simulation.duration: the " + estimate + ", above the limits of 10 min and 1 GB; " + std::string(allow) +
                             " to run it anyway (docs/cli.md, \"Cost limits\")");
  if (warn) warn("the " + estimate);
}

}  // namespace trackline::io
