#pragma once
/// @file
/// One scenario run with several controllers, only controller.type changed between them:
/// `trackline compare` and Python's `trackline.compare` both run it through here.

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::io {

/// The controllers named in `names`, in that order; no name at all is every registered
/// controller in registry order.
/// @return the types, or what is wrong with a name: "'x' is not one of ... (did you mean
/// 'y'?)" or "'x' is named twice".
[[nodiscard]] std::variant<std::vector<ControllerType>, std::string> controller_types(
    std::span<const std::string> names);

/// One controller's run of a comparison.
struct ComparedRun {
  ControllerType type{};
  Validated<Scenario> scenario;  ///< the base scenario with controller.type = type, validated once
  RunResult result;             ///< filled by run_comparison
  std::vector<Sample> samples;  ///< the recorded trajectory, if run_comparison was asked to keep it
};

/// The runs of comparing `types` on `base`, in that order, not yet run. Each scenario with
/// another controller.type than base's is validated here, once, so that one a controller
/// cannot run (e.g. a step too large for its modes) fails before any run; the one with
/// base's type is `base`, already validated.
/// @throws ParameterError for the first scenario that is invalid.
[[nodiscard]] std::vector<ComparedRun> plan_comparison(const Validated<Scenario>& base,
                                                       std::span<const ControllerType> types);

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
