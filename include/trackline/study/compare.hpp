#pragma once
/// @file
/// One scenario run with several controllers, only controller.type changed between them:
/// `trackline compare` and Python's `trackline.compare` both run it through here. Controllers
/// outside the registry (an ExternalController, an unregistered ContinuousController) run
/// beside the registered ones on the same scenario (ExternalRun).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/sim/simulate_with.hpp"
#include "trackline/study/route_statistics.hpp"

namespace trackline::io {

/// The controllers named in `names`, in that order; no name at all is every registered
/// controller in registry order.
/// @return the types, or what is wrong with a name: "'x' is not one of ... (did you mean
/// 'y'?)" or "'x' is named twice".
[[nodiscard]] std::variant<std::vector<ControllerType>, std::string> controller_types(
    std::span<const std::string> names);

/// A controller of a comparison that is not registered (docs/own-controller.md): its names
/// and how it runs a scenario (the base scenario, its controller.type left as it is).
struct ExternalRun {
  std::string name;          ///< as a registered controller's to_string: results' keys, file names
  std::string display_name;  ///< tables and figures
  /// The run of a scenario recorded through the sink every so many steps.
  std::function<RunResult(const Validated<Scenario>&, SampleSink, std::int64_t)> run;
  bool needs_sampled = false;  ///< refused for a continuous scenario (an ExternalController)
};

/// An ExternalController as a comparison's controller (run by simulate(scenario, controller),
/// sim/external_controller.hpp). `controller` must outlive the comparison, and run one run
/// at a time: give each comparison its own object.
[[nodiscard]] ExternalRun external_run(ExternalController& controller);

/// A continuous-time law C that models ContinuousController, not registered, as a comparison's
/// controller (run by simulate_with, sim/simulate_with.hpp: compiled here, for C).
template <ContinuousController C>
[[nodiscard]] ExternalRun external_run(C law, std::string name, std::string display_name = {}) {
  if (display_name.empty()) display_name = name;
  return ExternalRun{std::move(name), std::move(display_name),
                     [law = std::move(law)](const Validated<Scenario>& s, SampleSink sink, std::int64_t every) {
                       return simulate_with(s, law, sink, every);
                     },
                     false};
}

/// One controller of a comparison: a registered type, or one outside the registry.
struct ComparedController {
  ControllerType type{};                ///< the registered controller (when !external)
  std::optional<ExternalRun> external;  ///< the one outside the registry, if any
};

/// One controller's run of a comparison.
struct ComparedRun {
  ControllerType type{};
  Validated<Scenario> scenario;  ///< the base scenario with controller.type = type, validated once
  RunResult result;             ///< filled by run_comparison
  std::vector<Sample> samples;  ///< the recorded trajectory, if run_comparison was asked to keep it
  /// A controller outside the registry, run on the base scenario in place of `type`'s.
  std::optional<ExternalRun> external = std::nullopt;
  RouteStatistics route{};  ///< per piece of the route and corner (M86-M87), filled by run_comparison

  /// The controller's name: to_string(type), or the external one's.
  [[nodiscard]] std::string name() const { return external ? external->name : std::string(to_string(type)); }
  /// Its display name: display_name(type), or the external one's.
  [[nodiscard]] std::string display_name() const {
    return external ? external->display_name : std::string(trackline::display_name(type));
  }
};

/// The runs of comparing `types` on `base`, in that order, not yet run. Each scenario with
/// another controller.type than base's is validated here, once, so that one a controller
/// cannot run (e.g. a step too large for its modes) fails before any run; the one with
/// base's type is `base`, already validated.
/// @throws ParameterError for the first scenario that is invalid.
[[nodiscard]] std::vector<ComparedRun> plan_comparison(const Validated<Scenario>& base,
                                                       std::span<const ControllerType> types);
/// The same with controllers outside the registry among them: each runs `base` itself (one
/// that needs_sampled refused, with ParameterError naming controller.sample_time, when `base`
/// is continuous). The names must be distinct.
/// @throws ParameterError as above, or naming `controllers` for a name given twice.
[[nodiscard]] std::vector<ComparedRun> plan_comparison(const Validated<Scenario>& base,
                                                       std::span<const ComparedController> controllers);

/// How run_comparison runs.
struct ComparisonOptions {
  unsigned jobs = 1;          ///< runs in parallel (the results do not depend on it)
  bool keep_samples = false;  ///< record each run's trajectory (every output.interval) into its `samples`
  /// Sinks given each recorded sample of run i too (on run i's worker thread), as they come:
  /// empty, or one per run (a null SampleSink records nothing). They must outlive the call.
  std::vector<SampleSink> sinks;
  /// Called on the calling thread while the runs go (study/parallel.hpp); may throw to stop.
  std::function<void(std::size_t done)> progress;
};

/// Runs every run of `runs`, each into its own slot, recording every output.interval.
/// @throws what a run throws (RunStopped, ...), once every worker has stopped.
void run_comparison(std::vector<ComparedRun>& runs, const ComparisonOptions& options);

}  // namespace trackline::io
