#pragma once
/// @file
/// Numerical gain tuning (`trackline tune`, docs/tuning.md "trackline tune", D18-D22): a
/// controller's gains searched by one of NLopt's derivative-free algorithms for the least
/// value of one index (any key of metric_fields) over one scenario or every case of a sweep
/// spec, under upper limits on other indices and with no run allowed to end limit_cycle,
/// non_finite or invalid. Each candidate's cases run in parallel (parallel_for); the search
/// is the same for any number of jobs and, for a given seed, from run to run.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/yaw_input.hpp"
#include "trackline/output/cost.hpp"
#include "trackline/output/json.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {

/// How the index of every case is made one number (D19).
enum class TuneAggregate { mean, max };

[[nodiscard]] constexpr auto spellings(std::type_identity<TuneAggregate>) noexcept {
  return std::array{Spelling{TuneAggregate::mean, "mean"}, Spelling{TuneAggregate::max, "max"}};
}

/// The NLopt algorithms `tune` offers (docs/tuning.md says why each): the local
/// derivative-free ones, and one global one followed by a local polish.
enum class TuneAlgorithm {
  sbplx,       ///< LN_SBPLX, Rowan's Subplex (the default): Nelder-Mead on subspaces
  bobyqa,      ///< LN_BOBYQA, Powell's quadratic models
  neldermead,  ///< LN_NELDERMEAD
  cobyla,      ///< LN_COBYLA, Powell's linear models
  crs2_sbplx,  ///< GN_CRS2_LM (seeded) for 2/3 of the budget, then LN_SBPLX from its best
};

[[nodiscard]] constexpr auto spellings(std::type_identity<TuneAlgorithm>) noexcept {
  return std::array{Spelling{TuneAlgorithm::sbplx, "LN_SBPLX"}, Spelling{TuneAlgorithm::bobyqa, "LN_BOBYQA"},
                    Spelling{TuneAlgorithm::neldermead, "LN_NELDERMEAD"}, Spelling{TuneAlgorithm::cobyla, "LN_COBYLA"},
                    Spelling{TuneAlgorithm::crs2_sbplx, "GN_CRS2_LM+LN_SBPLX"}};
}

/// The spellings (io's to_string overloads hide trackline's template otherwise).
[[nodiscard]] inline std::string_view to_string(TuneAggregate value) noexcept { return trackline::to_string(value); }
[[nodiscard]] inline std::string_view to_string(TuneAlgorithm value) noexcept { return trackline::to_string(value); }

/// One searched gain: a numeric key under `controller` and its range [lower, upper], searched
/// as ln(value) (D18); 0 < lower < upper.
struct TuneBound {
  std::string key;  ///< the key path, e.g. "controller.fdo.beta"
  double lower = 0.0;
  double upper = 0.0;
  friend bool operator==(const TuneBound&, const TuneBound&) = default;
};

/// The factor around the start value of a default bound: [x / f, x f] (D18).
inline constexpr double tune_default_bound_factor = 4.0;

/// An upper limit on an index (`--max KEY=VALUE`): the index, taken as the largest over the
/// cases, must not exceed `max` (D20).
struct TuneConstraint {
  std::size_t metric = 0;  ///< into metric_fields
  double max = 0.0;
  friend bool operator==(const TuneConstraint&, const TuneConstraint&) = default;
};

/// The penalty P of an infeasible candidate (D21): f = P (1 + v), above any feasible
/// candidate that is less than P times worse than the start.
inline constexpr double tune_infeasible_penalty = 1e3;

/// The search's parameters (`trackline tune`'s options; trackline.tune's arguments).
/// The index of metric_fields minimised by default: itae_y (M23), the crab-aware ITAE that a
/// run in a current needs (docs/sweep.md), found by key.
inline constexpr std::size_t tune_default_metric = [] {
  for (std::size_t i = 0; i < metric_fields.size(); ++i)
    if (metric_fields[i].key == "itae_y") return i;
  return metric_fields.size();
}();
static_assert(tune_default_metric < metric_fields.size(), "metric_fields has itae_y");

struct TuneOptions {
  /// The controller whose gains are tuned; nullopt: the scenario's (a spec's one controller).
  std::optional<ControllerType> controller;
  std::size_t metric = tune_default_metric;  ///< into metric_fields: the index minimised (tune_metric)
  /// The searched gains; empty: every gain of the design rule the controller uses that is > 0,
  /// within a factor tune_default_bound_factor of its start value.
  std::vector<TuneBound> bounds;
  std::vector<TuneConstraint> constraints;
  TuneAggregate aggregate = TuneAggregate::mean;
  TuneAlgorithm algorithm = TuneAlgorithm::sbplx;
  std::size_t max_evaluations = 100;  ///< candidates simulated (the start included), >= 2
  std::uint64_t seed = 1;             ///< nlopt_srand's seed: the global algorithm's draws
  unsigned jobs = 1;                  ///< cases run in parallel for each candidate
  /// The cases of one structure run together in SIMD lanes this wide (sim/batch.hpp): 0 the
  /// machine's widest, 1 one case at a time; the results do not depend on it.
  std::size_t lanes = 0;
  /// The search stops when a step changes every ln(gain) by less than this [-] (D22).
  double log_tolerance = 1e-3;
};

/// The index of metric_fields whose key (or its name for `input`, e.g. max_abs_yaw_moment)
/// is `name`. @throws ScenarioError (file `what`) naming the keys, with a did-you-mean.
[[nodiscard]] std::size_t tune_metric(std::string_view name, const std::string& what,
                                      const YawInput& input = rudder_angle_input);

/// "KEY=LO:HI" as a TuneBound; the key is canonicalised (canonical_key_path). Whether the
/// key exists is checked by make_tune_problem.
/// @throws ScenarioError (file "--bound TEXT") on any other form, or a range not 0 < LO < HI finite.
[[nodiscard]] TuneBound parse_tune_bound(std::string_view text);

/// "KEY=VALUE" as a TuneConstraint on the index KEY (tune_metric).
/// @throws ScenarioError (file "--max TEXT") on another form or a non-finite VALUE.
[[nodiscard]] TuneConstraint parse_tune_constraint(std::string_view text, const YawInput& input = rudder_angle_input);

/// What is tuned: the base scenario, the cases (a spec's, or the scenario alone), the
/// controller and the searched keys with their start values and ranges. Built once by
/// make_tune_problem; every candidate is the base with the gains' settings of
/// tune_overrides, then a case's values.
struct TuneProblem {
  std::string file;  ///< the scenario or spec, for messages
  /// The scenario file and the --set overrides (a spec's base and its `set`) that, with
  /// tune_overrides after them, give a candidate's base scenario: the replay's command line.
  /// make_tune_problem sets them for a spec; for a scenario, `file` and no overrides, which the
  /// caller completes with the overrides its template was read with.
  std::string replay_file;
  std::vector<std::string> replay_overrides;
  ScenarioTemplate base;                             ///< with --set and the spec's set applied
  std::vector<ScenarioTemplate::Key> case_keys;      ///< a spec's varied keys (none for a scenario)
  std::vector<std::vector<SweepValue>> case_values;  ///< one entry per case, in case order
  ControllerType controller = ControllerType::fdo_tlc;
  YawInput yaw_input = rudder_angle_input;  ///< the base vessel's: the index names
  /// Every gain of the design rule the controller uses, as "controller.KEY", with its value in
  /// the base scenario: written with each candidate so that it means the same over a scenario
  /// with controller.gains: derived (tune_overrides).
  std::vector<std::string> gain_keys;
  std::vector<double> gain_values;
  std::vector<TuneBound> bounds;                  ///< the searched keys, resolved
  std::vector<ScenarioTemplate::Key> bound_keys;  ///< their keys in `base`
  std::vector<double> start;                      ///< their values in the base scenario, within bounds
  /// The design rule's value of each (D1-D17 on the base scenario's design model and limits;
  /// the start's for a key the rule does not set), within bounds: candidate 1 (D22).
  std::vector<double> rule_start;
  std::vector<std::string> notes;  ///< e.g. a default gain left out (0) or a start clipped
};

/// Builds the problem of tuning `options.controller` (default the scenario's) on the scenario
/// `loaded`'s template `base` (file `file`).
/// @throws ScenarioError on an unknown or non-numeric --bound key (with the parser's
/// did-you-mean), a key outside `controller`, a key the controller does not use, one
/// given twice, or a spec varying a searched key.
[[nodiscard]] TuneProblem make_tune_problem(const ScenarioTemplate& base, const std::string& file,
                                            const TuneOptions& options);
/// The same over the cases of a sweep spec (its base, set and cases; its one controller
/// unless options.controller).
[[nodiscard]] TuneProblem make_tune_problem(const SweepSpec& spec, const TuneOptions& options);

/// The settings that make a candidate out of the base scenario, as --set overrides:
/// controller.type, controller.gains=given, then every key of problem.gain_keys (the
/// searched ones at `values`, the others at their base value), numbers as yaml_number.
[[nodiscard]] std::vector<std::string> tune_overrides(const TuneProblem& problem, const std::vector<double>& values);

/// The base scenario with the candidate `values` (tune_overrides), resolved and validated.
/// @throws ScenarioError if the scenario rules refuse the values.
[[nodiscard]] LoadedScenario tuned_scenario(const TuneProblem& problem, const std::vector<double>& values);

/// One candidate's runs and what the search made of them.
struct TuneEvaluation {
  std::size_t index = 0;       ///< 0 is the start, 1 the design rule's gains when they differ
  std::vector<double> values;  ///< the searched gains, in problem.bounds order
  double objective = 0.0;      ///< J: the aggregate of the index over the cases (D19); NaN if a case has none
  std::vector<double> constraint_values;  ///< per constraint, its index's largest over the cases (NaN: missing)
  std::size_t failed_cases = 0;           ///< cases that ended limit_cycle, non_finite or invalid
  std::string failure;                    ///< the first failed case's status and reason
  bool feasible = false;                  ///< no failed case, J finite, every constraint met
  double penalised = 0.0;                 ///< f, what NLopt minimised (D21)
};

/// The outcome of a search.
struct TuneResult {
  std::vector<TuneEvaluation> history;  ///< every candidate simulated, in order
  std::size_t best = 0;                 ///< the feasible candidate of least J (ties: the first); 0 if none
  bool found_feasible = false;          ///< some candidate is feasible
  double scale = 1.0;                   ///< J_0 of D21: the start's J, or 1 when it is not finite and > 0
  std::string stop_reason;              ///< why NLopt stopped (its result, in words)
  [[nodiscard]] const TuneEvaluation& start() const { return history.front(); }
  [[nodiscard]] const TuneEvaluation& best_evaluation() const { return history.at(best); }
};

/// Runs the search. `progress(evaluation, best_so_far)`, if given, is called on the calling
/// thread after each candidate. The result depends only on the problem and `options` other
/// than `jobs` (each case is run alone and the cases are aggregated in case order).
/// @throws ParameterError on options out of range (max_evaluations < 2, jobs 0, a
/// constraint's index out of range); whatever a run throws other than a scenario refusal.
[[nodiscard]] TuneResult run_tune(
    const TuneProblem& problem, const TuneOptions& options,
    const std::function<void(const TuneEvaluation&, const TuneEvaluation&)>& progress = {});

/// The cost of run_tune (output/cost.hpp): every case's run at the start's gains, times
/// options.max_evaluations (each candidate runs every case once).
/// @throws ScenarioError if a case at the start's gains is refused.
[[nodiscard]] RunCost estimate_tune(const TuneProblem& problem, const TuneOptions& options);

/// search.csv: index, the searched gains (by key), the index, each constraint's index, the
/// failed cases, feasible, f; numbers in the shortest round-trip text.
[[nodiscard]] std::string tune_search_csv(const TuneProblem& problem, const TuneOptions& options,
                                          const TuneResult& result);

/// tune.json: the scenario, controller, metric, aggregate, algorithm, seed, budget, bounds,
/// constraints, the start and best (values, J, feasible), the improvement, the evaluations,
/// why the search stopped and the --set overrides that replay the best (tune_overrides).
[[nodiscard]] Json tune_json(const TuneProblem& problem, const TuneOptions& options, const TuneResult& result);

/// tuned.yaml: the scenario fragment of the best candidate (tune_overrides as nested YAML).
[[nodiscard]] std::string tuned_fragment_yaml(const TuneProblem& problem, const TuneResult& result);

/// report.md: the search in words and tables.
[[nodiscard]] std::string tune_report_markdown(const TuneProblem& problem, const TuneOptions& options,
                                               const TuneResult& result);

}  // namespace trackline::io
