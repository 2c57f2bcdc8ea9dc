// Running a sweep: one case with one controller, and the thread pool over all of them.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline::io {

std::string_view to_string(CaseStatus status) noexcept {
  switch (status) {
    case CaseStatus::converged:
      return "converged";
    case CaseStatus::not_converged:
      return "not_converged";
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
    const LoadedScenario loaded =
        parse_scenario(spec.base_text, spec.base_file.string(), spec.case_overrides(index, controller));
    result = simulate(loaded.scenario);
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
  row.metrics = {m.itae_we,      m.iae_y,          m.itae_y,         m.final_abs_y,
                 m.final_abs_we, m.tail_max_abs_y, m.max_abs_rudder, m.total_rudder_variation};
  row.steps = result.steps;
  switch (result.status) {
    case RunStatus::converged:
      row.status = CaseStatus::converged;
      break;
    case RunStatus::not_converged:
      row.status = CaseStatus::not_converged;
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
  std::vector<std::size_t> cases;
  for (std::size_t i = shard.index; i < spec.case_count(); i += shard.count) cases.push_back(i);
  const std::size_t per_case = spec.controllers.size();
  const std::size_t runs = cases.size() * per_case;
  std::vector<CaseRow> rows(runs);

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> runs_done{0};
  std::atomic<std::size_t> cases_done{0};
  std::vector<std::atomic<std::size_t>> left(cases.size());  // controllers still to run, per case
  for (auto& l : left) l.store(per_case, std::memory_order_relaxed);
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t workers_running = 0;
  std::exception_ptr error;

  const auto worker = [&] {
    try {
      for (std::size_t i = next++; i < runs && !stop.load(std::memory_order_relaxed); i = next++) {
        rows[i] = run_case(spec, cases[i / per_case], spec.controllers[i % per_case]);
        runs_done.fetch_add(1, std::memory_order_relaxed);
        if (left[i / per_case].fetch_sub(1, std::memory_order_relaxed) == 1)
          cases_done.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
    const std::lock_guard lock(mutex);
    --workers_running;
    changed.notify_all();
  };

  const std::size_t threads = std::max<std::size_t>(1, std::min<std::size_t>(jobs, runs));
  std::vector<std::thread> pool;
  pool.reserve(threads);
  workers_running = threads;
  for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  const auto report = [&] {
    if (progress)
      progress(SweepProgress{runs_done.load(), runs, cases_done.load(), cases.size(),
                             std::chrono::steady_clock::now() - start});
  };
  {
    std::unique_lock lock(mutex);
    while (!changed.wait_for(lock, std::chrono::milliseconds(250), [&] { return workers_running == 0; })) {
      lock.unlock();
      report();
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  report();
  return rows;
}

SweepInfo sweep_info(const SweepSpec& spec, const Shard& shard, std::string version) {
  return SweepInfo{spec.hash, std::move(version), spec.case_count(), spec.controllers, spec.key_paths(), shard};
}

}  // namespace trackline::io
