// Numerical gain tuning (study/tune.hpp; docs/tuning.md D18-D22): the problem, NLopt's search
// through its C interface, and the search's files.
#include "trackline/study/tune.hpp"

#include <nlopt.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "trackline/control/design.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/report.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/gain_design.hpp"
#include "trackline/study/parallel.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();


/// A whole text as a double (from_chars: no locale, no leading space, nothing after).
std::optional<double> number(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

Json json_number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

constexpr std::string_view gain_prefix = "controller.";

/// The problem's common part once the cases are known: the controller, its gains and the bounds.
void resolve_gains(TuneProblem& problem, const TuneOptions& options) {
  ScenarioTemplate base = problem.base;
  base.set_controller(problem.controller);
  const LoadedScenario resolved = base.resolve();
  problem.yaw_input = resolved.scenario.vessel.yaw_input();
  const std::string_view controller = to_string(problem.controller);
  for (const std::string_view key : gain_keys) {
    if (!gain_used_by_includes(gain_used_by(key), controller)) continue;
    const std::string path = std::string(gain_prefix) + std::string(key);
    problem.gain_keys.push_back(path);
    problem.gain_values.push_back(std::get<double>(base.key(path).value_in(resolved.scenario)));
  }
  // The design rule's gains on the scenario's design model and limits (D1-D17), every one derived.
  const GainDesign derived =
      design_gains(resolved.scenario.controller, resolved.scenario.resolved_controller().tlc.model,
                   yaw_input_limits(resolved.scenario), [](std::string_view) { return false; });
  const auto rule_value = [&](const std::string& path) -> std::optional<double> {
    for (const DesignedGain& g : derived.gains)
      if (std::string(gain_prefix) + std::string(g.key) == path && g.value > 0.0 && std::isfinite(g.value))
        return g.value;
    return std::nullopt;
  };
  if (options.bounds.empty()) {
    // D18: every gain of the rule the controller uses, from a factor below the lesser of its
    // value and the rule's to a factor above the greater, so that the search reaches the
    // derived gains from given ones (the Mariner's given M_theta = 10 against the rule's 0.0014);
    // a gain of 0 (the PID's T_i = 0: its own rule T_i = 10/omega_n) has no log-space range.
    for (std::size_t i = 0; i < problem.gain_keys.size(); ++i) {
      const double v = problem.gain_values[i];
      const double d = rule_value(problem.gain_keys[i]).value_or(v);
      if (!(v > 0.0) || !std::isfinite(v)) {
        problem.notes.push_back(problem.gain_keys[i] + " = " + format_number(v) +
                                " is not searched (a default bound is [x/4, 4x] around a value > 0); give --bound " +
                                problem.gain_keys[i] + "=LO:HI to search it");
        continue;
      }
      problem.bounds.push_back({problem.gain_keys[i], std::min(v, d) / tune_default_bound_factor,
                                std::max(v, d) * tune_default_bound_factor});
    }
    if (problem.bounds.empty())
      throw ScenarioError(problem.file, 0, 0, "controller",
                          std::string(controller) + " has no gain > 0 to search: give --bound KEY=LO:HI");
  } else {
    for (const TuneBound& bound : options.bounds) {
      const std::string what = "--bound " + bound.key;
      if (!bound.key.starts_with(gain_prefix))
        throw ScenarioError(what, 0, 0, bound.key, "only the controller's keys (controller.*) are tuned");
      ScenarioTemplate::Key key;
      try {
        key = base.key(bound.key);
      } catch (const ScenarioError& e) {
        throw ScenarioError(what, 0, 0, e.key_path(), e.problem());
      }
      if (!key.is_number()) throw ScenarioError(what, 0, 0, bound.key, "is not a number key");
      const std::string_view rest = std::string_view(bound.key).substr(gain_prefix.size());
      if (std::find(gain_keys.begin(), gain_keys.end(), rest) != gain_keys.end() &&
          !gain_used_by_includes(gain_used_by(rest), controller))
        throw ScenarioError(
            what, 0, 0, bound.key,
            std::string(controller) + " does not use it (it is a gain of " + std::string(gain_used_by(rest)) + ")");
      if (std::any_of(problem.bounds.begin(), problem.bounds.end(),
                      [&](const TuneBound& b) { return b.key == bound.key; }))
        throw ScenarioError(what, 0, 0, bound.key, "is bounded twice");
      problem.bounds.push_back(bound);
    }
  }
  for (const TuneBound& bound : problem.bounds) {
    const ScenarioTemplate::Key key = base.key(bound.key);
    problem.bound_keys.push_back(key);
    const double value = std::get<double>(key.value_in(resolved.scenario));
    const double start = std::clamp(std::isfinite(value) ? value : bound.lower, bound.lower, bound.upper);
    if (start != value)
      problem.notes.push_back(bound.key + " = " + format_number(value) + " is outside [" + format_number(bound.lower) +
                              ", " + format_number(bound.upper) + "]: the search starts at " + format_number(start));
    problem.start.push_back(start);
    problem.rule_start.push_back(std::clamp(rule_value(bound.key).value_or(start), bound.lower, bound.upper));
  }
  for (const ScenarioTemplate::Key& k : problem.case_keys)
    for (const TuneBound& bound : problem.bounds)
      if (k.path() == bound.key)
        throw ScenarioError(problem.file, 0, 0, bound.key, "is varied by the spec's cases and cannot be tuned");
}

/// The base with a candidate's settings (tune_overrides), set through the keys: the same
/// doubles as the overrides' texts, which yaml_number writes to read back bit for bit.
ScenarioTemplate candidate_template(const TuneProblem& problem, const std::vector<double>& values) {
  ScenarioTemplate scenario = problem.base;
  scenario.set_controller(problem.controller);
  scenario.set(scenario.key("controller.gains"), std::string(to_string(GainSource::given)));
  for (std::size_t i = 0; i < problem.gain_keys.size(); ++i) {
    const auto searched = std::find_if(problem.bounds.begin(), problem.bounds.end(),
                                       [&](const TuneBound& b) { return b.key == problem.gain_keys[i]; });
    scenario.set(scenario.key(problem.gain_keys[i]),
                 searched == problem.bounds.end()
                     ? problem.gain_values[i]
                     : values.at(static_cast<std::size_t>(searched - problem.bounds.begin())));
  }
  for (std::size_t i = 0; i < problem.bounds.size(); ++i) scenario.set(problem.bound_keys[i], values.at(i));
  return scenario;
}

/// One case of a candidate, run: the index values, the status.
struct CaseOutcome {
  RunStatus status = RunStatus::non_finite;
  bool invalid = false;
  std::string reason;
  Metrics metrics{};
  double input_limit = 1.0;  ///< the yaw input's limit A (finite whenever a limit cycle can be flagged, M81)
};

/// Case `index` of a candidate, resolved; nullopt, with `out` saying why, when it is invalid.
std::optional<LoadedScenario> load_candidate_case(const TuneProblem& problem, const ScenarioTemplate& candidate,
                                                  std::size_t index, CaseOutcome& out) {
  try {
    ScenarioTemplate scenario = candidate;
    if (!problem.case_keys.empty())
      for (std::size_t k = 0; k < problem.case_keys.size(); ++k)
        scenario.set(problem.case_keys[k], problem.case_values[index][k]);
    LoadedScenario loaded = scenario.resolve();
    out.input_limit = yaw_input_limits(loaded.scenario).max_input;
    return loaded;
  } catch (const ScenarioError& e) {
    out.invalid = true;
    out.reason = "invalid: " + (e.key_path().empty() ? e.problem() : e.key_path() + ": " + e.problem());
  } catch (const ParameterError& e) {
    out.invalid = true;
    out.reason = std::string("invalid: ") + e.what();
  }
  return std::nullopt;
}

/// The outcome of a case from its run.
void record_run(CaseOutcome& out, const RunResult& result) {
  out.status = result.status;
  out.metrics = result.metrics;
  if (result.status == RunStatus::non_finite)
    out.reason = "non_finite at step " + std::to_string(result.failed_step) +
                 " (t = " + format_number(result.failed_time) + " s)";
  else if (result.status == RunStatus::limit_cycle)
    out.reason = "limit_cycle";
}

/// Cases `first` .. `last` - 1 of a candidate, run together: the cases of one structure in
/// SIMD lanes `lanes` wide (simulate_batch), each outcome what its run alone gives.
void run_candidate_cases(const TuneProblem& problem, const ScenarioTemplate& candidate, std::size_t first,
                         std::size_t last, std::vector<CaseOutcome>& outcomes, std::size_t lanes) {
  std::vector<std::optional<LoadedScenario>> loaded;
  loaded.reserve(last - first);
  std::vector<const Validated<Scenario>*> batch;
  std::vector<std::size_t> batch_case;
  for (std::size_t i = first; i < last; ++i) {
    loaded.push_back(load_candidate_case(problem, candidate, i, outcomes[i]));
    if (loaded.back()) {
      batch.push_back(&loaded.back()->validated());
      batch_case.push_back(i);
    }
  }
  const std::vector<GuardedRun> runs = simulate_batch_guarded(batch, lanes);
  for (std::size_t j = 0; j < batch.size(); ++j) {
    CaseOutcome& out = outcomes[batch_case[j]];
    if (runs[j].result) {
      record_run(out, *runs[j].result);
    } else {
      out.invalid = true;
      out.reason = "invalid: " + runs[j].refusal;
    }
  }
}

std::vector<double> log_values(const std::vector<double>& values) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = std::log(values[i]);
  return out;
}

/// The search's state shared with NLopt's callback.
struct Search {
  const TuneProblem& problem;
  const TuneOptions& options;
  const std::function<void(const TuneEvaluation&, const TuneEvaluation&)>& progress;
  TuneResult result;
  std::map<std::vector<double>, double> seen;  ///< ln-gains already simulated -> f
  std::vector<double> origin;                  ///< the candidate NLopt starts from (D22)
  std::vector<double> origin_logs;             ///< ln(origin)
  std::size_t budget;                          ///< the candidates this stage may have simulated in all
  std::exception_ptr error;
  nlopt_opt running = nullptr;

  std::size_t case_count() const { return problem.case_keys.empty() ? 1 : problem.case_values.size(); }

  /// Simulates `values` (the searched gains) in every case: D19-D21.
  TuneEvaluation evaluate(const std::vector<double>& values) {
    const ScenarioTemplate candidate = candidate_template(problem, values);
    const std::size_t n = case_count();
    std::vector<CaseOutcome> outcomes(n);
    // In chunks, each run together (a structure's cases in SIMD lanes), a few per thread.
    const std::size_t chunk = sweep_chunk_runs(n, options.jobs, options.lanes);
    parallel_for((n + chunk - 1) / chunk, options.jobs, [&](std::size_t c) {
      run_candidate_cases(problem, candidate, c * chunk, std::min(n, (c + 1) * chunk), outcomes, options.lanes);
    });

    TuneEvaluation e;
    e.index = result.history.size();
    e.values = values;
    const MetricField& field = metric_fields[options.metric];
    double sum = 0.0, largest = -std::numeric_limits<double>::infinity();
    bool missing = false;
    double failed = 0.0;  // D21: the cases' failures, graded
    for (const CaseOutcome& c : outcomes) {
      if (c.invalid || c.status == RunStatus::non_finite || c.status == RunStatus::limit_cycle) {
        if (e.failed_cases++ == 0) e.failure = c.reason;
        // A limit cycle counts 1 plus its window amplitude over the input's limit (in [0, 1]),
        // which shrinks as the gains approach a loop without one: the search has a slope to
        // follow out of a limit-cycling start. A non-finite or invalid case counts 2.
        failed += c.status == RunStatus::limit_cycle && !c.invalid
                      ? 1.0 + std::min(1.0, std::abs(c.metrics.tail_rudder_amplitude) / c.input_limit)
                      : 2.0;
      }
      const double m = c.invalid ? nan : field.get(c.metrics);
      if (!std::isfinite(m)) missing = true;
      sum += m;
      largest = std::max(largest, m);
    }
    // D19: the mean (sum in case order, then one division) or the largest.
    e.objective = missing ? nan : options.aggregate == TuneAggregate::mean ? sum / static_cast<double>(n) : largest;
    double violation = failed / static_cast<double>(n);
    if (e.failed_cases == 0 && missing) violation += 1.0;
    for (const TuneConstraint& constraint : options.constraints) {
      // D20: the largest over the cases.
      double worst = -std::numeric_limits<double>::infinity();
      bool absent = false;
      for (const CaseOutcome& c : outcomes) {
        const double m = c.invalid ? nan : metric_fields[constraint.metric].get(c.metrics);
        if (!std::isfinite(m)) absent = true;
        worst = std::max(worst, m);
      }
      const double value = absent ? nan : worst;
      e.constraint_values.push_back(value);
      if (!std::isfinite(value))
        violation += 1.0;
      else if (value > constraint.max)
        violation += (value - constraint.max) / (constraint.max != 0.0 ? std::abs(constraint.max) : 1.0);
    }
    e.feasible = violation == 0.0;
    // D21: the feasible candidate's J relative to the start's; an infeasible one above them all.
    e.penalised = e.feasible ? e.objective / result.scale : tune_infeasible_penalty * (1.0 + violation);
    return e;
  }

  /// Records `e` as the next candidate and reports it.
  double record(TuneEvaluation e) {
    result.history.push_back(std::move(e));
    const TuneEvaluation& last = result.history.back();
    if (last.feasible && (!result.found_feasible || last.objective < result.best_evaluation().objective)) {
      result.best = last.index;
      result.found_feasible = true;
    }
    if (progress) progress(last, result.best_evaluation());
    return last.penalised;
  }

  bool budget_spent() const { return result.history.size() >= budget; }

  double objective(unsigned n, const double* x) {
    std::vector<double> logs(x, x + n);
    if (const auto it = seen.find(logs); it != seen.end()) return it->second;
    if (budget_spent()) {
      nlopt_force_stop(running);
      return tune_infeasible_penalty * 2.0;
    }
    std::vector<double> values(n);
    // A gain the step left at its start keeps the start's value, not exp(ln(start)) (an ulp off).
    for (unsigned i = 0; i < n; ++i)
      values[i] = x[i] == origin_logs[i] ? origin[i]
                                         : std::clamp(std::exp(x[i]), problem.bounds[i].lower, problem.bounds[i].upper);
    const double f = record(evaluate(values));
    seen.emplace(std::move(logs), f);
    if (budget_spent()) nlopt_force_stop(running);
    return f;
  }
};

extern "C" double nlopt_objective(unsigned n, const double* x, double* gradient, void* data) {
  auto& search = *static_cast<Search*>(data);
  (void)gradient;  // derivative-free algorithms only: NLopt passes nullptr
  // No exception may cross NLopt's C frames: kept, the search stopped, rethrown by run_tune.
  try {
    return search.objective(n, x);
  } catch (...) {
    search.error = std::current_exception();
    nlopt_force_stop(search.running);
    return tune_infeasible_penalty * 2.0;
  }
}

std::string stop_text(nlopt_result r, bool spent, std::size_t budget) {
  if (spent) return "the evaluation budget (" + std::to_string(budget) + ") was spent";
  switch (r) {
    case NLOPT_SUCCESS:
      return "NLopt: success";
    case NLOPT_STOPVAL_REACHED:
      return "NLopt: stopval reached";
    case NLOPT_FTOL_REACHED:
      return "converged: the objective changed less than ftol";
    case NLOPT_XTOL_REACHED:
      return "converged: a step changed every ln(gain) by less than the tolerance";
    case NLOPT_MAXEVAL_REACHED:
      return "NLopt: maxeval reached";
    case NLOPT_MAXTIME_REACHED:
      return "NLopt: maxtime reached";
    case NLOPT_FAILURE:
      return "NLopt: generic failure";
    case NLOPT_INVALID_ARGS:
      return "NLopt: invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "NLopt: out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "NLopt: roundoff limited";
    case NLOPT_FORCED_STOP:
      return "stopped";
    case NLOPT_NUM_FAILURES:
    case NLOPT_NUM_RESULTS:
      break;
  }
  return "NLopt: result " + std::to_string(static_cast<int>(r));
}

/// One NLopt run of `algorithm` from `x` (ln-gains, updated to its best), stopping when
/// `search` has spent `budget` candidates in all.
nlopt_result optimise(Search& search, nlopt_algorithm algorithm, std::vector<double>& x) {
  const TuneProblem& problem = search.problem;
  const unsigned n = static_cast<unsigned>(problem.bounds.size());
  nlopt_opt opt = nlopt_create(algorithm, n);
  if (!opt) throw std::bad_alloc();
  std::vector<double> lower(n), upper(n), step(n);
  for (unsigned i = 0; i < n; ++i) {
    lower[i] = std::log(problem.bounds[i].lower);
    upper[i] = std::log(problem.bounds[i].upper);
    // An eighth of each range: the first simplex (or trust region) spans a factor of 4^(1/4)
    // = 1.41 of each gain with the default bounds.
    step[i] = (upper[i] - lower[i]) / 8.0;
    x[i] = std::clamp(x[i], lower[i], upper[i]);
  }
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, nlopt_objective, &search);
  nlopt_set_xtol_abs1(opt, search.options.log_tolerance);
  nlopt_set_initial_step(opt, step.data());
  // NLopt counts the cached calls too; the budget of simulated candidates is Search's.
  nlopt_set_maxeval(opt, static_cast<int>(std::min<std::size_t>(search.options.max_evaluations * 20, 1u << 30)));
  search.running = opt;
  double best = 0.0;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &best);
  search.running = nullptr;
  nlopt_destroy(opt);
  if (search.error) std::rethrow_exception(search.error);
  return r;
}

/// The YAML of the --set overrides "a.b.c=v", nested, in their order.
struct YamlNode {
  std::string name;
  std::string value;
  std::vector<YamlNode> children;
};

void add_yaml_path(YamlNode& node, std::string_view path, const std::string& value) {
  const std::size_t dot = path.find('.');
  const std::string head(path.substr(0, dot));
  auto it = std::find_if(node.children.begin(), node.children.end(), [&](const YamlNode& c) { return c.name == head; });
  if (it == node.children.end()) {
    node.children.push_back({head, "", {}});
    it = node.children.end() - 1;
  }
  if (dot == std::string_view::npos)
    it->value = value;
  else
    add_yaml_path(*it, path.substr(dot + 1), value);
}

void write_yaml(std::ostringstream& out, const YamlNode& node, int depth) {
  for (const YamlNode& c : node.children) {
    out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << c.name << ':';
    if (c.children.empty()) {
      out << ' ' << c.value << '\n';
    } else {
      out << '\n';
      write_yaml(out, c, depth + 1);
    }
  }
}

std::string aggregate_text(TuneAggregate a) { return std::string(to_string(a)); }

}  // namespace

std::size_t tune_metric(std::string_view name, const std::string& what, const YawInput& input) {
  std::array<std::string, metric_fields.size()> keys;
  std::array<std::string_view, metric_fields.size()> views;
  std::string listed;
  for (std::size_t i = 0; i < metric_fields.size(); ++i) {
    keys[i] = input.key(metric_fields[i].key);
    views[i] = keys[i];
    if (name == keys[i] || name == metric_fields[i].key) return i;
    listed += (i == 0 ? "" : ", ") + keys[i];
  }
  const std::optional<std::string> hint = detail::closest_name(name, views);
  throw ScenarioError(what, 0, 0, "",
                      "'" + std::string(name) + "' is not an index: one of " + listed +
                          (hint ? " (did you mean '" + *hint + "'?)" : ""));
}

TuneBound parse_tune_bound(std::string_view text) {
  const std::string what = "--bound " + std::string(text);
  const std::size_t eq = text.find('=');
  const std::size_t colon = eq == std::string_view::npos ? eq : text.find(':', eq);
  if (eq == std::string_view::npos || colon == std::string_view::npos || eq == 0)
    throw ScenarioError(what, 0, 0, "", "expected KEY=LO:HI, e.g. controller.omega_n=0.05:0.4");
  TuneBound bound;
  bound.key = canonical_key_path(std::string(text.substr(0, eq)));
  const std::optional<double> lo = number(text.substr(eq + 1, colon - eq - 1));
  const std::optional<double> hi = number(text.substr(colon + 1));
  if (!lo || !hi) throw ScenarioError(what, 0, 0, bound.key, "LO and HI must be numbers (KEY=LO:HI)");
  bound.lower = *lo;
  bound.upper = *hi;
  if (!(std::isfinite(*lo) && std::isfinite(*hi) && *lo > 0.0 && *lo < *hi))
    throw ScenarioError(what, 0, 0, bound.key,
                        "the range must be finite with 0 < LO < HI (gains are searched as ln(value), D18)");
  return bound;
}

TuneConstraint parse_tune_constraint(std::string_view text, const YawInput& input) {
  const std::string what = "--max " + std::string(text);
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ScenarioError(what, 0, 0, "", "expected KEY=VALUE, e.g. rms_rudder_rate=0.01");
  TuneConstraint c;
  c.metric = tune_metric(text.substr(0, eq), what, input);
  const std::optional<double> max = number(text.substr(eq + 1));
  if (!max || !std::isfinite(*max))
    throw ScenarioError(what, 0, 0, std::string(text.substr(0, eq)), "VALUE must be a finite number");
  c.max = *max;
  return c;
}

TuneProblem make_tune_problem(const ScenarioTemplate& base, const std::string& file, const TuneOptions& options) {
  TuneProblem problem;
  problem.file = file;
  problem.replay_file = file;
  problem.base = base;
  problem.controller = options.controller ? *options.controller : base.resolve().scenario.controller.type;
  resolve_gains(problem, options);
  return problem;
}

TuneProblem make_tune_problem(const SweepSpec& spec, const TuneOptions& options) {
  TuneProblem problem;
  problem.file = spec.file;
  problem.replay_file = spec.base_file.string();
  problem.replay_overrides = spec.overrides;
  problem.base = spec.base;
  if (options.controller) {
    problem.controller = *options.controller;
  } else if (spec.controllers.size() == 1) {
    problem.controller = spec.controllers.front();
  } else {
    std::string names;
    for (ControllerType c : spec.controllers) names += (names.empty() ? "" : ", ") + std::string(to_string(c));
    throw ScenarioError(
        spec.file, 0, 0, "controllers",
        "the spec runs " + std::to_string(spec.controllers.size()) + " controllers (" + names + "): give --controller");
  }
  for (const SweepParameter& p : spec.parameters) problem.case_keys.push_back(p.key);
  const std::size_t count = spec.case_count();
  for (std::size_t i = 0; i < count; ++i) problem.case_values.push_back(spec.case_values(i));
  resolve_gains(problem, options);
  return problem;
}

std::vector<std::string> tune_overrides(const TuneProblem& problem, const std::vector<double>& values) {
  std::vector<std::string> out{"controller.type=" + std::string(to_string(problem.controller)),
                               "controller.gains=given"};
  const auto searched = [&](const std::string& key) -> std::optional<double> {
    for (std::size_t i = 0; i < problem.bounds.size(); ++i)
      if (problem.bounds[i].key == key) return values.at(i);
    return std::nullopt;
  };
  for (std::size_t i = 0; i < problem.gain_keys.size(); ++i)
    out.push_back(problem.gain_keys[i] + "=" +
                  yaml_number(searched(problem.gain_keys[i]).value_or(problem.gain_values[i])));
  for (std::size_t i = 0; i < problem.bounds.size(); ++i)
    if (std::find(problem.gain_keys.begin(), problem.gain_keys.end(), problem.bounds[i].key) == problem.gain_keys.end())
      out.push_back(problem.bounds[i].key + "=" + yaml_number(values.at(i)));
  return out;
}

LoadedScenario tuned_scenario(const TuneProblem& problem, const std::vector<double>& values) {
  return candidate_template(problem, values).resolve();
}

TuneResult run_tune(const TuneProblem& problem, const TuneOptions& options,
                    const std::function<void(const TuneEvaluation&, const TuneEvaluation&)>& progress) {
  if (options.max_evaluations < 2)
    throw ParameterError("TuneOptions.max_evaluations", std::to_string(options.max_evaluations) + " must be >= 2");
  if (options.jobs == 0) throw ParameterError("TuneOptions.jobs", "0 must be >= 1");
  if (options.metric >= metric_fields.size())
    throw ParameterError("TuneOptions.metric", std::to_string(options.metric) + " is not an index of metric_fields");
  for (const TuneConstraint& c : options.constraints)
    if (c.metric >= metric_fields.size())
      throw ParameterError("TuneOptions.constraints", std::to_string(c.metric) + " is not an index of metric_fields");
  if (!(options.log_tolerance > 0.0))
    throw ParameterError("TuneOptions.log_tolerance", format_number(options.log_tolerance) + " must be > 0");
  if (problem.bounds.empty() || problem.bounds.size() != problem.start.size())
    throw ParameterError("TuneProblem.bounds", "no searched gain (make_tune_problem builds the problem)");

  Search search{problem, options, progress, {}, {}, {}, {}, options.max_evaluations, nullptr, nullptr};
  // The start is candidate 0, its J the scale of D21. Candidate 1 is the design rule's gains
  // (when they differ): NLopt starts from the better of the two (the lesser f, D22), whose
  // first call then hits the cache. ln then exp is not a value bit for bit: a gain NLopt
  // leaves at its origin keeps the origin's exact value.
  search.result.scale = 1.0;
  TuneEvaluation start = search.evaluate(problem.start);
  if (std::isfinite(start.objective) && start.objective > 0.0) {
    search.result.scale = start.objective;
    if (start.feasible) start.penalised = 1.0;
  }
  search.seen.emplace(log_values(problem.start), search.record(std::move(start)));
  std::vector<double> origin = problem.start;
  if (problem.rule_start != problem.start) {
    const double f = search.record(search.evaluate(problem.rule_start));
    search.seen.emplace(log_values(problem.rule_start), f);
    if (f < search.result.history.front().penalised) origin = problem.rule_start;
  }
  search.origin = origin;
  search.origin_logs = log_values(origin);
  std::vector<double> x = search.origin_logs;

  // The global algorithm's draws; the local ones draw nothing.
  nlopt_srand(static_cast<unsigned long>(options.seed));
  nlopt_result r = NLOPT_SUCCESS;
  switch (options.algorithm) {
    case TuneAlgorithm::sbplx:
      r = optimise(search, NLOPT_LN_SBPLX, x);
      break;
    case TuneAlgorithm::bobyqa:
      r = optimise(search, NLOPT_LN_BOBYQA, x);
      break;
    case TuneAlgorithm::neldermead:
      r = optimise(search, NLOPT_LN_NELDERMEAD, x);
      break;
    case TuneAlgorithm::cobyla:
      r = optimise(search, NLOPT_LN_COBYLA, x);
      break;
    case TuneAlgorithm::crs2_sbplx: {
      // Two thirds of the budget for the global search, the rest for the local polish from
      // the best candidate it found (the least f if none is feasible).
      search.budget = std::max<std::size_t>(2, 1 + (options.max_evaluations - 1) * 2 / 3);
      r = optimise(search, NLOPT_GN_CRS2_LM, x);
      search.budget = options.max_evaluations;
      if (!search.budget_spent()) {
        const std::vector<TuneEvaluation>& h = search.result.history;
        const TuneEvaluation& from =
            search.result.found_feasible
                ? search.result.best_evaluation()
                : *std::min_element(h.begin(), h.end(), [](const TuneEvaluation& a, const TuneEvaluation& b) {
                    return a.penalised < b.penalised;
                  });
        x = log_values(from.values);
        r = optimise(search, NLOPT_LN_SBPLX, x);
      }
      break;
    }
  }
  search.result.stop_reason = stop_text(r, search.budget_spent(), options.max_evaluations);
  return std::move(search.result);
}

RunCost estimate_tune(const TuneProblem& problem, const TuneOptions& options) {
  const ScenarioTemplate candidate = candidate_template(problem, problem.start);
  const std::size_t cases = problem.case_keys.empty() ? 1 : problem.case_values.size();
  // Up to estimated_sweep_cases cases spread evenly, scaled to all (as estimate_sweep).
  const std::size_t sampled = std::min(cases, estimated_sweep_cases);
  RunCost cost;
  for (std::size_t k = 0; k < sampled; ++k) {
    ScenarioTemplate scenario = candidate;
    const std::size_t index = k * cases / sampled;
    for (std::size_t j = 0; j < problem.case_keys.size(); ++j)
      scenario.set(problem.case_keys[j], problem.case_values[index][j]);
    try {
      cost += estimate_run(scenario.resolve().scenario, {});
    } catch (const ScenarioError&) {
      // A case the rules refuse costs nothing: it is not run (an invalid case).
    }
  }
  const double scale = static_cast<double>(cases) / static_cast<double>(std::max<std::size_t>(sampled, 1)) *
                       static_cast<double>(options.max_evaluations);
  cost.steps *= scale;
  cost.seconds *= scale;
  return cost;
}

std::string tune_search_csv(const TuneProblem& problem, const TuneOptions& options, const TuneResult& result) {
  std::ostringstream out;
  out << "index";
  for (const TuneBound& b : problem.bounds) out << ',' << b.key;
  out << ',' << metric_name(metric_fields[options.metric], problem.yaw_input).key;
  for (const TuneConstraint& c : options.constraints)
    out << ",max_" << metric_name(metric_fields[c.metric], problem.yaw_input).key;
  out << ",failed_cases,feasible,penalised\n";
  const auto cell = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(); };
  for (const TuneEvaluation& e : result.history) {
    out << e.index;
    for (double v : e.values) out << ',' << format_number(v);
    out << ',' << cell(e.objective);
    for (double v : e.constraint_values) out << ',' << cell(v);
    out << ',' << e.failed_cases << ',' << (e.feasible ? "true" : "false") << ',' << cell(e.penalised) << '\n';
  }
  return out.str();
}

Json tune_json(const TuneProblem& problem, const TuneOptions& options, const TuneResult& result) {
  const auto candidate = [&](const TuneEvaluation& e) {
    Json gains = Json::object();
    for (std::size_t i = 0; i < problem.bounds.size(); ++i) gains[problem.bounds[i].key] = e.values[i];
    Json out{{"index", e.index},
             {"gains", gains},
             {"value", json_number(e.objective)},
             {"feasible", e.feasible},
             {"failed_cases", e.failed_cases}};
    if (!e.failure.empty()) out["failure"] = e.failure;
    Json constraints = Json::object();
    for (std::size_t j = 0; j < options.constraints.size(); ++j)
      constraints[metric_name(metric_fields[options.constraints[j].metric], problem.yaw_input).key] =
          json_number(e.constraint_values[j]);
    out["constraints"] = constraints;
    return out;
  };
  Json bounds = Json::array();
  for (std::size_t i = 0; i < problem.bounds.size(); ++i)
    bounds.push_back({{"key", problem.bounds[i].key},
                      {"lower", problem.bounds[i].lower},
                      {"upper", problem.bounds[i].upper},
                      {"start", problem.start[i]}});
  Json constraints = Json::array();
  for (const TuneConstraint& c : options.constraints)
    constraints.push_back({{"metric", metric_name(metric_fields[c.metric], problem.yaw_input).key}, {"max", c.max}});
  const TuneEvaluation& start = result.start();
  const TuneEvaluation& best = result.best_evaluation();
  Json out{{"format", "trackline-tune/1"},
           {"scenario", problem.file},
           {"cases", problem.case_keys.empty() ? std::size_t{1} : problem.case_values.size()},
           {"controller", std::string(to_string(problem.controller))},
           {"metric", metric_name(metric_fields[options.metric], problem.yaw_input).key},
           {"unit", metric_name(metric_fields[options.metric], problem.yaw_input).unit},
           {"aggregate", aggregate_text(options.aggregate)},
           {"algorithm", std::string(to_string(options.algorithm))},
           {"seed", options.seed},
           {"max_evaluations", options.max_evaluations},
           {"evaluations", result.history.size()},
           {"log_tolerance", options.log_tolerance},
           {"stop_reason", result.stop_reason},
           {"bounds", bounds},
           {"constraints", constraints},
           {"start", candidate(start)},
           {"found_feasible", result.found_feasible}};
  if (result.found_feasible) {
    out["best"] = candidate(best);
    // Relative to the start's J: 0.25 is 25 % less.
    out["improvement"] = json_number(std::isfinite(start.objective) && start.objective != 0.0
                                         ? (start.objective - best.objective) / start.objective
                                         : nan);
    out["set"] = tune_overrides(problem, best.values);
    out["replay"] = {{"scenario", problem.replay_file}, {"overrides", problem.replay_overrides}};
  } else {
    out["best"] = nullptr;
    out["improvement"] = nullptr;
    out["set"] = nullptr;
    out["replay"] = nullptr;
  }
  return out;
}

std::string tuned_fragment_yaml(const TuneProblem& problem, const TuneResult& result) {
  YamlNode root;
  for (const std::string& o : tune_overrides(problem, result.best_evaluation().values)) {
    const std::size_t eq = o.find('=');
    add_yaml_path(root, o.substr(0, eq), o.substr(eq + 1));
  }
  std::ostringstream out;
  out << "# trackline tune: the gains of " << to_string(problem.controller) << " tuned on " << problem.file
      << " (candidate " << result.best << ").\n"
      << "# Searched:";
  for (const TuneBound& b : problem.bounds) out << ' ' << b.key;
  out << "\n# The controller's other gains are written at their value in the scenario, so that the fragment\n"
      << "# means the same over a scenario with controller.gains: derived. Apply it with the --set list\n"
      << "# of report.md, or run tuned-scenario.yaml.\n";
  write_yaml(out, root, 0);
  return out.str();
}

std::string tune_report_markdown(const TuneProblem& problem, const TuneOptions& options, const TuneResult& result) {
  const MetricName metric = metric_name(metric_fields[options.metric], problem.yaw_input);
  const std::size_t cases = problem.case_keys.empty() ? 1 : problem.case_values.size();
  const TuneEvaluation& start = result.start();
  const TuneEvaluation& best = result.best_evaluation();
  const auto value = [](double v) { return std::isfinite(v) ? format_short(v, 6) : std::string("-"); };
  std::ostringstream out;
  out << "# trackline tune: " << to_string(problem.controller) << " on " << problem.file << "\n\n"
      << "- index: `" << metric.key << "` [" << metric.unit << "], " << metric.doc << "; the "
      << to_string(options.aggregate) << " over " << cases << (cases == 1 ? " case" : " cases") << " (D19)\n"
      << "- algorithm: NLopt " << to_string(options.algorithm) << ", seed " << options.seed << ", budget "
      << options.max_evaluations << " candidates, ln-gain tolerance " << format_number(options.log_tolerance)
      << "\n- evaluations: " << result.history.size() << "; stopped: " << result.stop_reason << '\n'
      << "- constraints (D20): no case limit_cycle, non_finite or invalid";
  for (const TuneConstraint& c : options.constraints)
    out << "; " << metric_name(metric_fields[c.metric], problem.yaw_input).key << " <= " << format_number(c.max);
  out << "\n\n";
  for (const std::string& note : problem.notes) out << "Note: " << note << "\n\n";
  out << "## Result\n\n";
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"start", value(start.objective), start.feasible ? "yes" : "no (" + start.failure + ")"});
  if (problem.rule_start != problem.start && result.history.size() > 1) {
    const TuneEvaluation& rule = result.history[1];
    rows.push_back({"the design rule's (candidate 1)", value(rule.objective),
                    rule.feasible ? "yes" : "no (" + rule.failure + ")"});
  }
  if (result.found_feasible)
    rows.push_back({"tuned (candidate " + std::to_string(best.index) + ")", value(best.objective), "yes"});
  out << markdown_table({"gains", metric.key, "feasible"}, rows, {Align::left, Align::right, Align::left}) << '\n';
  if (!result.found_feasible) {
    out << "No candidate was feasible: nothing is tuned.\n";
    return out.str();
  }
  if (std::isfinite(start.objective))
    out << "The tuned " << metric.key << " is "
        << format_short(100.0 * (start.objective - best.objective) / start.objective, 3) << " % below the start's.\n\n";
  std::vector<std::vector<std::string>> gains;
  for (std::size_t i = 0; i < problem.bounds.size(); ++i)
    gains.push_back({problem.bounds[i].key, format_number(problem.bounds[i].lower),
                     format_number(problem.bounds[i].upper), format_number(problem.start[i]),
                     format_number(problem.rule_start[i]), format_number(best.values[i])});
  out << markdown_table({"gain", "lower", "upper", "start", "rule", "tuned"}, gains,
                        {Align::left, Align::right, Align::right, Align::right, Align::right, Align::right})
      << "\nReplay:\n\n```\ntrackline run " << problem.replay_file;
  for (const std::string& o : problem.replay_overrides) out << " --set " << o;
  for (const std::string& o : tune_overrides(problem, best.values)) out << " --set " << o;
  out << "\n```\n\nsearch.csv has every candidate; tuned.yaml the fragment; tuned-scenario.yaml the whole scenario.\n";
  return out.str();
}

}  // namespace trackline::io
