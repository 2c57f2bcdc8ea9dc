// Running a sweep: one case with one controller, and all of them through parallel_for.
#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>
#include <stdexcept>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/batch.hpp"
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

namespace {

/// Case `index` with `controller` loaded for its run into `row` (its values, its warnings), or
/// nothing with the row's reason when the rules refuse it.
std::optional<LoadedScenario> load_case(const SweepSpec& spec, std::size_t index, ControllerType controller,
                                        CaseRow& row) {
  row.case_index = index;
  row.controller = controller;
  for (const SweepValue& v : spec.case_values(index)) row.values.push_back(cell_text(v));
  row.metrics.fill(std::numeric_limits<double>::quiet_NaN());
  try {
    LoadedScenario loaded = spec.case_scenario(index, controller);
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
    return loaded;
  } catch (const ScenarioError& e) {
    // The override that carried the value is in the message's file part; the key path and
    // the rule are what a reader of cases.csv needs.
    row.reason = e.key_path().empty() ? e.problem() : e.key_path() + ": " + e.problem();
  } catch (const ParameterError& e) {
    row.reason = e.what();
  }
  return std::nullopt;
}

/// The row of a case from its run.
void fill_row(CaseRow& row, const RunResult& result) {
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
}

/// Runs `first` .. `last` - 1 of a sweep's runs (run i: case cases[i / per_case] with
/// controller i % per_case) into their rows, together: the cases of one structure in SIMD
/// lanes (simulate_batch), `lanes` wide.
void run_chunk(const SweepSpec& spec, const std::vector<std::size_t>& cases, std::size_t first, std::size_t last,
               std::vector<CaseRow>& rows, std::size_t lanes) {
  const std::size_t per_case = spec.controllers.size();
  std::vector<std::optional<LoadedScenario>> loaded;
  loaded.reserve(last - first);
  std::vector<const Validated<Scenario>*> batch;
  std::vector<std::size_t> batch_run;
  for (std::size_t i = first; i < last; ++i) {
    CaseRow& row = rows[i];
    row = CaseRow{};
    loaded.push_back(load_case(spec, cases[i / per_case], spec.controllers[i % per_case], row));
    if (loaded.back()) {
      batch.push_back(&loaded.back()->validated());
      batch_run.push_back(i);
    }
  }
  const std::vector<GuardedRun> runs = simulate_batch_guarded(batch, lanes);
  for (std::size_t j = 0; j < batch.size(); ++j) {
    if (runs[j].result)
      fill_row(rows[batch_run[j]], *runs[j].result);
    else
      rows[batch_run[j]].reason = runs[j].refusal;
  }
}

}  // namespace

CaseRow run_case(const SweepSpec& spec, std::size_t index, ControllerType controller) {
  CaseRow row;
  const std::optional<LoadedScenario> loaded = load_case(spec, index, controller, row);
  if (!loaded) return row;
  try {
    fill_row(row, simulate(loaded->validated()));
  } catch (const ParameterError& e) {
    row.reason = e.what();
  }
  return row;
}

std::vector<GuardedRun> simulate_batch_guarded(std::span<const Validated<Scenario>* const> batch, std::size_t lanes) {
  std::vector<GuardedRun> out(batch.size());
  try {
    std::vector<RunResult> results = simulate_batch(batch, lanes);
    for (std::size_t j = 0; j < batch.size(); ++j) out[j].result = results[j];
  } catch (const ParameterError&) {
    for (std::size_t j = 0; j < batch.size(); ++j) {
      try {
        out[j].result = simulate(*batch[j]);
      } catch (const ParameterError& e) {
        out[j].refusal = e.what();
      }
    }
  }
  return out;
}

std::size_t sweep_chunk_runs(std::size_t runs, unsigned jobs, std::size_t lanes) noexcept {
  if (lanes == 1) return 1;
  const std::size_t width = lanes == 0 ? batch_lane_width() : lanes;
  const std::size_t per_thread =
      (runs + 4 * std::size_t{std::max(jobs, 1u)} - 1) / (4 * std::size_t{std::max(jobs, 1u)});
  return std::max(width, std::min(max_sweep_chunk_runs, per_thread));
}

std::vector<CaseRow> run_sweep(const SweepSpec& spec, const Shard& shard, unsigned jobs,
                               const std::function<void(const SweepProgress&)>& progress, std::size_t lanes) {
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
  // The runs go in chunks, each run together (run_chunk: a structure's cases in SIMD lanes):
  // a few chunks per thread, so that the threads share the work, each at least a lane group.
  const std::size_t chunk = sweep_chunk_runs(runs, jobs, lanes);
  const std::size_t chunks = (runs + chunk - 1) / chunk;
  const auto run = [&](std::size_t c) {
    const std::size_t first = c * chunk;
    const std::size_t last = std::min(runs, first + chunk);
    run_chunk(spec, cases, first, last, rows, lanes);
    for (std::size_t i = first; i < last; ++i)
      if (left[i / per_case].fetch_sub(1, std::memory_order_relaxed) == 1)
        cases_done.fetch_add(1, std::memory_order_relaxed);
  };
  std::function<void(std::size_t)> report;
  if (progress)
    report = [&](std::size_t chunks_done) {
      progress(SweepProgress{std::min(runs, chunks_done * chunk), runs, cases_done.load(), cases.size(),
                             std::chrono::steady_clock::now() - start});
    };
  parallel_for(chunks, jobs, run, report);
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
