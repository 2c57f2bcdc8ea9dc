#include "trackline/study/compare.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/study/parallel.hpp"

namespace trackline::io {

std::variant<std::vector<ControllerType>, std::string> controller_types(std::span<const std::string> names) {
  if (names.empty()) return std::vector<ControllerType>(all_controller_types.begin(), all_controller_types.end());
  std::vector<std::string_view> valid;
  for (ControllerType t : all_controller_types) valid.push_back(to_string(t));
  std::vector<ControllerType> types;
  for (const std::string& name : names) {
    const std::optional<ControllerType> type = parse_controller_type(name);
    if (!type) {
      const auto hint = detail::closest_name(name, valid);
      return "'" + name + "' is not one of " + detail::comma_list(valid) +
             (hint ? " (did you mean '" + *hint + "'?)" : "");
    }
    if (std::find(types.begin(), types.end(), *type) != types.end()) return "'" + name + "' is named twice";
    types.push_back(*type);
  }
  return types;
}

std::vector<ComparedRun> plan_comparison(const Validated<Scenario>& base, std::span<const ControllerType> types) {
  std::vector<ComparedRun> runs;
  runs.reserve(types.size());
  for (ControllerType type : types) {
    if (type == base->controller.type) {
      runs.push_back(ComparedRun{type, base, {}, {}});
      continue;
    }
    // Another controller.type is another scenario: its step bound and sample time are that
    // controller's, so it is checked, once.
    Scenario one = *base;
    one.controller.type = type;
    runs.push_back(ComparedRun{type, Validated<Scenario>(std::move(one)), {}, {}});
  }
  return runs;
}

ExternalRun external_run(ExternalController& controller) {
  return ExternalRun{controller.name(), controller.display_name(),
                     [&controller](const Validated<Scenario>& s, SampleSink sink, std::int64_t every) {
                       return simulate(s, controller, sink, every);
                     },
                     true};
}

std::vector<ComparedRun> plan_comparison(const Validated<Scenario>& base,
                                         std::span<const ComparedController> controllers) {
  std::vector<ControllerType> types;
  for (const ComparedController& c : controllers)
    if (!c.external) types.push_back(c.type);
  std::vector<ComparedRun> registered = plan_comparison(base, types);
  std::vector<ComparedRun> runs;
  runs.reserve(controllers.size());
  std::size_t next = 0;
  for (const ComparedController& c : controllers) {
    if (!c.external) {
      runs.push_back(std::move(registered[next++]));
    } else {
      if (c.external->needs_sampled) require_sampled_for_external(base->controller.connection);
      runs.push_back(ComparedRun{base->controller.type, base, {}, {}, c.external});
    }
    for (std::size_t i = 0; i + 1 < runs.size(); ++i)
      if (runs[i].name() == runs.back().name())
        throw ParameterError("controllers", "'" + runs.back().name() + "' is named twice");
  }
  return runs;
}

void run_comparison(std::vector<ComparedRun>& runs, const ComparisonOptions& options) {
  parallel_for(
      runs.size(), options.jobs,
      [&](std::size_t i) {
        ComparedRun& run = runs[i];
        const std::int64_t every = run.scenario->record_every();
        std::optional<TrajectoryRecorder> recorder;
        if (options.keep_samples) recorder.emplace(run.scenario->simulation.steps(), every);
        const SampleSink also = options.sinks.empty() ? SampleSink{} : options.sinks[i];
        RouteStatisticsAccumulator route(run.scenario->path);
        const auto record = [&](const Sample& sample) {
          also(sample);
          if (recorder) (*recorder)(sample);
          route.add(sample);
        };
        run.result =
            run.external ? run.external->run(run.scenario, record, every) : simulate(run.scenario, record, every);
        if (recorder) run.samples = recorder->take();
        run.route = route.result();
      },
      options.progress);
}

}  // namespace trackline::io
