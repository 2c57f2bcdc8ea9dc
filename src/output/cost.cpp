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
namespace {

/// ns per RK4 step, one row per vessel model (all_vessel_types' order), one column per
/// controller in registry order (tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid) and a last for a
/// manoeuvre trial (no controller): the measured rates of docs/reliability.md section 17 (the
/// Nomoto vessel's on the slower of the line and a waypoint route, the ships' on a filleted
/// route in a current, waves and sensor noise) times 1.25, rounded up to 50 ns, so that the
/// estimate errs long. Its size is the registries': a vessel or controller added without its
/// measured rate does not compile (no guessed rate).
constexpr double rates[all_vessel_types.size()][Controllers::size + 1] = {
    // tlc  ndo   fdo   los   ilos  none
    {550, 550, 1100, 300, 250, 250},        // nomoto
    {1400, 1450, 2100, 1300, 1050, 900},    // mariner
    {1650, 1650, 2050, 1200, 1200, 1150},   // container
};
// Rows or columns left out are zero-filled by the language: refuse them.
static_assert(
    [] {
      for (const auto& row : rates)
        for (const double rate : row)
          if (!(rate > 0.0)) return false;
      return true;
    }(),
    "every registered vessel and controller needs its measured ns per step (docs/reliability.md section 17)");

}  // namespace

RunCost& RunCost::operator+=(const RunCost& other) noexcept {
  steps += other.steps;
  seconds += other.seconds;
  output_bytes += other.output_bytes;
  memory_bytes += other.memory_bytes;
  return *this;
}

double nanoseconds_per_step(VesselType vessel, std::optional<ControllerType> controller) noexcept {
  // Both are validated before an estimate is asked (VesselParams, ControllerParams).
  const std::size_t row = static_cast<std::size_t>(vessel);
  const std::size_t column = controller ? controller->index() : Controllers::size;
  return rates[row][column];
}

RunCost estimate_run(const Scenario& scenario, const RunRecording& recording, bool steered) {
  RunCost cost;
  const double h = scenario.simulation.step;
  // The step count as a double: duration / step may be beyond any integer's range, which
  // validate() refuses elsewhere; the estimate must still be a number.
  cost.steps = h > 0.0 ? std::max(0.0, std::round(scenario.simulation.duration / h)) : 0.0;
  const std::optional<ControllerType> controller = steered ? std::nullopt : std::optional(scenario.controller.type);
  cost.seconds = cost.steps * nanoseconds_per_step(scenario.vessel.type, controller) * 1e-9;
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
