#pragma once
/// @file
/// What a run will cost, estimated before it starts: the one estimate behind every entry
/// point that simulates (run, compare, sweep, reproduce, manoeuvre, identify; Python's
/// simulate, compare and sweep), and the limits above which each refuses unless asked
/// (`--allow-long`, `allow_long=True`). The rates are measured (docs/reliability.md section
/// 17, the table and the command).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "trackline/control/controller.hpp"
#include "trackline/plant/vessel_type.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// The estimated cost of one or more runs; sums with +=.
struct RunCost {
  double steps = 0.0;         ///< RK4 steps, over every run
  double seconds = 0.0;       ///< CPU time [s], over every run (as on one core)
  double output_bytes = 0.0;  ///< bytes written to files
  double memory_bytes = 0.0;  ///< bytes held in memory at once (recorded trajectories)
  RunCost& operator+=(const RunCost& other) noexcept;
};

/// What a run produces besides its result: each is an output the estimate counts.
struct RunRecording {
  bool csv = false;             ///< a trajectory CSV row every output.interval (streamed to a file)
  double held_row_bytes = 0.0;  ///< bytes of each recorded row held in memory (0: none held)
  bool route_figure = false;    ///< a route.gp for the scenario's path
  bool every_step = false;      ///< rows held at every step, not every output.interval (manoeuvres)
};

/// The CPU time of one RK4 step [ns] of `vessel` with `controller` (nullopt: the rudder
/// given, as a manoeuvre trial steers): the measured rate, on the slower path and with the
/// sea, times 1.25 (docs/reliability.md section 17).
[[nodiscard]] double nanoseconds_per_step(VesselType vessel, std::optional<ControllerType> controller) noexcept;

/// Bytes of a trajectory CSV row (docs/reliability.md section 14: 310 measured).
inline constexpr double trajectory_csv_row_bytes = 310.0;

/// CPU time of `identify`'s fit [ns] per sample it fits (equation error, then
/// Levenberg-Marquardt on r and psi, each iteration a pass over the record): the measured
/// rate (28.5 us, the slowest vessel) rounded up to 40 us (docs/reliability.md section 17), far
/// above a step's.
inline constexpr double identify_fit_ns_per_sample = 40000.0;

/// The cost of simulating `scenario` as it stands (its controller, or none with
/// `steered`), recording what `recording` says.
[[nodiscard]] RunCost estimate_run(const Scenario& scenario, const RunRecording& recording, bool steered = false);

/// The estimate's limits: above either a command refuses unless asked.
inline constexpr double max_unasked_seconds = 600.0;  ///< 10 min of CPU time
inline constexpr double max_unasked_bytes = 1e9;      ///< 1 GB written, or 1 GB held in memory

/// "1.2e+07 steps: estimated 34 min of CPU time, 2.1 GB written and 0 GB in memory".
[[nodiscard]] std::string describe_cost(const RunCost& cost);

/// Whether `cost` is above a limit.
[[nodiscard]] bool beyond_limits(const RunCost& cost) noexcept;

/// Refuses `cost` above the limits unless `allowed`, when it calls `warn` with the same
/// estimate instead. `what` names the job ("run", "compare of 5 controllers", "sweep of 400
/// runs"), `allow` how to ask for it ("pass --allow-long", "pass allow_long=True").
/// @throws ParameterError("simulation.duration", ...) with the estimate and the limits.
void check_cost(const RunCost& cost, std::string_view what, std::string_view allow, bool allowed,
                const std::function<void(const std::string&)>& warn);

}  // namespace trackline::io
