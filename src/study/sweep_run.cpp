// Running a sweep: one case with one controller, and all of them through parallel_for.
#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/study/parallel.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {

std::string_view to_string(CaseStatus status) noexcept {
  switch (status) {
    case CaseStatus::converged:
      return "converged";
    case CaseStatus::not_converged:
      return "not_converged";
    case CaseStatus::limit_cycle:
      return "limit_cycle";
    case CaseStatus::non_finite:
      return "non_finite";
    case CaseStatus::invalid:
      return "invalid";
  }
  return "unknown";
}

CaseRow run_case(const SweepSpec& spec, std::size_t index, ControllerType controller) {
  CaseRow row;
  row.case_index = index;
  row.controller = controller;
  for (const SweepValue& v : spec.case_values(index)) row.values.push_back(cell_text(v));
  row.metrics.fill(std::numeric_limits<double>::quiet_NaN());
  RunResult result;
  try {
    const LoadedScenario loaded = spec.case_scenario(index, controller);
    // The base's own warnings were printed once; a case's are those its values brought.
    for (std::size_t w = 0; w < loaded.warnings.size(); ++w)
      if (std::find(spec.warnings.begin(), spec.warnings.end(), loaded.warnings[w]) == spec.warnings.end())
        row.warnings.push_back(loaded.warning_keys[w]);
    // One metric column holds one unit: a case on a vessel steered by another yaw input than
    // the base scenario's is refused, naming the key that changed it.
    const YawInput& input = loaded.scenario.vessel.yaw_input();
    if (input != spec.yaw_input)
      throw ScenarioError(spec.file, 0, 0, "vessel.type",
                          "is " + std::string(to_string(loaded.scenario.vessel.type)) + ", steered by its " +
                              std::string(input.name) + " [" + std::string(input.unit) + "], but the sweep's base " +
                              "scenario's vessel by its " + std::string(spec.yaw_input.name) + " [" +
                              std::string(spec.yaw_input.unit) +
                              "]: one sweep's metric columns have one unit; "
                              "sweep the two kinds of vessel apart");
    result = simulate(loaded.validated());
  } catch (const ScenarioError& e) {
    // The override that carried the value is in the message's file part; the key path and
    // the rule are what a reader of cases.csv needs.
    row.reason = e.key_path().empty() ? e.problem() : e.key_path() + ": " + e.problem();
    return row;
  } catch (const ParameterError& e) {
    row.reason = e.what();
    return row;
  }
  const Metrics& m = result.metrics;
  for (std::size_t i = 0; i < metric_fields.size(); ++i) row.metrics[i] = metric_fields[i].get(m);
  row.steps = result.steps;
  switch (result.status) {
    case RunStatus::converged:
      row.status = CaseStatus::converged;
      break;
    case RunStatus::not_converged:
      row.status = CaseStatus::not_converged;
      break;
    case RunStatus::limit_cycle:
      row.status = CaseStatus::limit_cycle;
      break;
    case RunStatus::non_finite:
      row.status = CaseStatus::non_finite;
      row.reason = "the state became non-finite at step " + std::to_string(result.failed_step) +
                   " (t = " + format_number(result.failed_time) + " s)";
      break;
  }
  return row;
}

std::vector<CaseRow> run_sweep(const SweepSpec& spec, const Shard& shard, unsigned jobs,
                               const std::function<void(const SweepProgress&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  // The shard's size is checked before anything is allocated: a spec built past
  // parse_sweep_spec's limits must not be expanded case by case until memory runs out.
  const std::size_t count = spec.case_count();
  const std::size_t in_shard =
      shard.count == 0 || shard.index >= count ? 0 : (count - shard.index - 1) / shard.count + 1;
  const std::size_t per_case = spec.controllers.size();
  std::size_t runs = 0;
  if (__builtin_mul_overflow(in_shard, per_case, &runs) || runs > max_sweep_runs(spec.parameters.size()))
    throw std::length_error(
        "run_sweep: " + std::to_string(in_shard) + " cases x " + std::to_string(per_case) +
        " controllers exceed max_sweep_runs = " + std::to_string(max_sweep_runs(spec.parameters.size())));
  std::vector<std::size_t> cases;
  cases.reserve(in_shard);
  // i += N must not wrap: a huge N (which parse_shard refuses) would otherwise come round
  // below the case count and run cases of other shards, in reverse.
  for (std::size_t i = shard.index; i < count;) {
    cases.push_back(i);
    i = count - i > shard.count ? i + shard.count : count;
  }
  std::vector<CaseRow> rows(runs);

  std::atomic<std::size_t> cases_done{0};
  std::vector<std::atomic<std::size_t>> left(cases.size());  // controllers still to run, per case
  for (auto& l : left) l.store(per_case, std::memory_order_relaxed);
  const auto run = [&](std::size_t i) {
    rows[i] = run_case(spec, cases[i / per_case], spec.controllers[i % per_case]);
    if (left[i / per_case].fetch_sub(1, std::memory_order_relaxed) == 1)
      cases_done.fetch_add(1, std::memory_order_relaxed);
  };
  std::function<void(std::size_t)> report;
  if (progress)
    report = [&](std::size_t runs_done) {
      progress(
          SweepProgress{runs_done, runs, cases_done.load(), cases.size(), std::chrono::steady_clock::now() - start});
    };
  parallel_for(runs, jobs, run, report);
  return rows;
}

RunCost estimate_sweep(const SweepSpec& spec, const Shard& shard) {
  const std::size_t count = spec.case_count();
  const std::size_t in_shard =
      shard.count == 0 || shard.index >= count ? 0 : (count - shard.index - 1) / shard.count + 1;
  const std::size_t sampled = std::min(in_shard, estimated_sweep_cases);
  RunCost cost;
  for (std::size_t k = 0; k < sampled; ++k) {
    // The k-th of `sampled` evenly spread cases of the shard (no product wraps: k < 64).
    const std::size_t nth = static_cast<std::size_t>(static_cast<double>(k) * static_cast<double>(in_shard) /
                                                     static_cast<double>(sampled));
    const std::size_t index = shard.index + std::min(nth, in_shard - 1) * shard.count;
    for (ControllerType controller : spec.controllers) {
      try {
        // case_scenario validates, as the run's would: an invalid case throws here.
        cost += estimate_run(spec.case_scenario(index, controller).scenario, {});
      } catch (const ScenarioError&) {
        // An invalid case is refused before its run: it costs nothing (run_case).
      } catch (const ParameterError&) {
      }
    }
  }
  if (sampled > 0) {
    const double scale = static_cast<double>(in_shard) / static_cast<double>(sampled);
    cost.steps *= scale;
    cost.seconds *= scale;
  }
  return cost;
}

SweepInfo sweep_info(const SweepSpec& spec, const Shard& shard, std::string version) {
  return SweepInfo{spec.hash, std::move(version), spec.case_count(), spec.controllers, spec.key_paths(),
                   shard,     spec.yaw_input,     spec.metric};
}

}  // namespace trackline::io
