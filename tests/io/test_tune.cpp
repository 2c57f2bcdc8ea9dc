// trackline tune's library (study/tune.hpp): the options' parsing and errors, the problem's
// bounds, the objective over a spec's cases, determinism for any --jobs, and the replay of
// the best candidate through its --set overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/study/tune.hpp"

using namespace trackline;
using namespace trackline::io;

namespace {

const std::string kFixtures = std::string(TRACKLINE_SOURCE_DIR) + "/tests/cli/fixtures";

/// The paper's case-2 vessel for 20 s: a short run whose ITAE of y the gains change.
const std::string kScenario =
    "name: tune-test\n"
    "disturbance: {sine: [{amplitude: 0.2, frequency: 0.1, phase: 0}]}\n"
    "initial: {y: -5}\n"
    "controller: {type: tlc}\n"
    "simulation: {duration: 20, step: 0.01}\n";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::size_t metric_index(std::string_view key) {
  for (std::size_t i = 0; i < metric_fields.size(); ++i)
    if (metric_fields[i].key == key) return i;
  return metric_fields.size();
}

TuneOptions small_options() {
  TuneOptions o;
  o.metric = metric_index("itae_y");
  o.max_evaluations = 12;
  return o;
}

}  // namespace

TEST(Tune, MetricByAnyKeyOfTheMetricFieldsWithADidYouMean) {
  for (std::size_t i = 0; i < metric_fields.size(); ++i)
    EXPECT_EQ(tune_metric(metric_fields[i].key, "--metric"), i) << metric_fields[i].key;
  const std::string message = error_of([] { (void)tune_metric("itae_yy", "--metric"); });
  EXPECT_NE(message.find("--metric"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'itae_y'"), std::string::npos) << message;
}

TEST(Tune, BoundsParseAndRefuseMalformedRanges) {
  const TuneBound b = parse_tune_bound("controller.omega_n=0.5:4");
  EXPECT_EQ(b.key, "controller.omega_n");
  EXPECT_EQ(b.lower, 0.5);
  EXPECT_EQ(b.upper, 4.0);
  for (const char* bad :
       {"controller.omega_n", "controller.omega_n=1", "controller.omega_n=2:1", "controller.omega_n=0:1",
        "controller.omega_n=-1:1", "controller.omega_n=a:1", "controller.omega_n=1:inf", "=1:2"}) {
    const std::string message = error_of([&] { (void)parse_tune_bound(bad); });
    EXPECT_NE(message.find("--bound"), std::string::npos) << bad << ": " << message;
  }
  const TuneConstraint c = parse_tune_constraint("rms_rudder_rate=0.5");
  EXPECT_EQ(c.metric, metric_index("rms_rudder_rate"));
  EXPECT_EQ(c.max, 0.5);
  EXPECT_NE(error_of([] { (void)parse_tune_constraint("rms_rudder_rat=1"); }).find("did you mean 'rms_rudder_rate'"),
            std::string::npos);
  EXPECT_NE(error_of([] { (void)parse_tune_constraint("rms_y=nan"); }).find("finite"), std::string::npos);
}

TEST(Tune, ABadBoundKeyIsNamedWithADidYouMean) {
  const ScenarioTemplate base(kScenario, "s.yaml");
  TuneOptions o = small_options();
  o.bounds = {parse_tune_bound("controller.omega_m=1:4")};
  std::string message = error_of([&] { (void)make_tune_problem(base, "s.yaml", o); });
  EXPECT_NE(message.find("controller.omega_m"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean"), std::string::npos) << message;
  // Only the controller's keys; not a gain the controller ignores; not twice.
  o.bounds = {parse_tune_bound("vessel.K=0.1:1")};
  EXPECT_NE(error_of([&] { (void)make_tune_problem(base, "s.yaml", o); }).find("controller"), std::string::npos);
  o.bounds = {parse_tune_bound("controller.fdo.beta=1:10")};
  message = error_of([&] { (void)make_tune_problem(base, "s.yaml", o); });
  EXPECT_NE(message.find("tlc does not use it"), std::string::npos) << message;
  o.bounds = {parse_tune_bound("controller.k=0.001:0.1"), parse_tune_bound("controller.k=0.002:0.1")};
  EXPECT_NE(error_of([&] { (void)make_tune_problem(base, "s.yaml", o); }).find("twice"), std::string::npos);
}

TEST(Tune, DefaultBoundsSpanTheGivenAndTheRuleGainsByTheFactor) {
  // Given gains on the paper's vessel with a rudder limit: the rule derives other values.
  const ScenarioTemplate base(kScenario + "rudder: {max_angle: 0.3}\n", "s.yaml", {"controller.gains=given"});
  const TuneProblem p = make_tune_problem(base, "s.yaml", small_options());
  ASSERT_FALSE(p.bounds.empty());
  ASSERT_EQ(p.bounds.size(), p.start.size());
  ASSERT_EQ(p.bounds.size(), p.rule_start.size());
  bool differs = false;
  for (std::size_t i = 0; i < p.bounds.size(); ++i) {
    SCOPED_TRACE(p.bounds[i].key);
    EXPECT_DOUBLE_EQ(p.bounds[i].lower, std::min(p.start[i], p.rule_start[i]) / tune_default_bound_factor);
    EXPECT_DOUBLE_EQ(p.bounds[i].upper, std::max(p.start[i], p.rule_start[i]) * tune_default_bound_factor);
    differs = differs || p.start[i] != p.rule_start[i];
  }
  EXPECT_TRUE(differs) << "the rudder limit caps omega_n below the paper's 3 rad/s";
  // TLC's gains only: no observer or LOS gain.
  for (const TuneBound& b : p.bounds) EXPECT_EQ(b.key.find("fdo."), std::string::npos) << b.key;
}

TEST(Tune, ImprovesOnTheStartAndTheBestReplaysThroughItsOverrides) {
  const ScenarioTemplate base(kScenario, "s.yaml");
  TuneOptions o = small_options();
  o.bounds = {parse_tune_bound("controller.omega_n=0.5:6"), parse_tune_bound("controller.k=0.001:0.05")};
  const TuneProblem p = make_tune_problem(base, "s.yaml", o);
  const TuneResult r = run_tune(p, o);
  ASSERT_EQ(r.history.size(), o.max_evaluations);
  ASSERT_TRUE(r.found_feasible);
  EXPECT_LT(r.best_evaluation().objective, r.start().objective);
  // The start is the scenario's own run.
  const LoadedScenario plain = parse_scenario(kScenario, "s.yaml");
  EXPECT_EQ(r.start().objective, simulate(plain.validated()).metrics.itae_y);
  // The --set overrides give the best's run bit for bit.
  const LoadedScenario replay = parse_scenario(kScenario, "s.yaml", tune_overrides(p, r.best_evaluation().values));
  EXPECT_EQ(simulate(replay.validated()).metrics.itae_y, r.best_evaluation().objective);
  // Every candidate stays within the bounds.
  for (const TuneEvaluation& e : r.history)
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      EXPECT_GE(e.values[i], p.bounds[i].lower);
      EXPECT_LE(e.values[i], p.bounds[i].upper);
    }
}

TEST(Tune, AConstraintMakesCandidatesInfeasible) {
  const ScenarioTemplate base(kScenario, "s.yaml");
  TuneOptions o = small_options();
  o.max_evaluations = 4;
  o.bounds = {parse_tune_bound("controller.omega_n=0.5:6")};
  // A limit no run meets: nothing is feasible, each candidate's constraint value is reported.
  o.constraints = {parse_tune_constraint("max_abs_rudder=-1")};
  const TuneProblem p = make_tune_problem(base, "s.yaml", o);
  const TuneResult r = run_tune(p, o);
  EXPECT_FALSE(r.found_feasible);
  for (const TuneEvaluation& e : r.history) {
    EXPECT_FALSE(e.feasible);
    ASSERT_EQ(e.constraint_values.size(), 1u);
    EXPECT_GT(e.constraint_values[0], 0.0);
    EXPECT_GE(e.penalised, tune_infeasible_penalty);
  }
  EXPECT_EQ(tune_json(p, o, r)["best"], nullptr);
  // The cost: the start's run times the budget.
  const RunCost cost = estimate_tune(p, o);
  EXPECT_EQ(cost.steps, estimate_run(tuned_scenario(p, p.start).scenario, {}).steps * 4.0);
}

TEST(Tune, OverASpecTheObjectiveIsTheMeanOrMaxOfTheCasesAndTheSameForAnyJobsAndLanes) {
  const SweepSpec spec = parse_sweep_spec(
      "base: sweep_base.yaml\ncontrollers: [tlc]\nset: {simulation.duration: 5}\n"
      "grid:\n  vessel.K: [0.5, 0.7, 0.9]\n",
      "spec.yaml", kFixtures);
  TuneOptions o = small_options();
  o.max_evaluations = 8;
  o.bounds = {parse_tune_bound("controller.omega_n=1:5"), parse_tune_bound("controller.zeta=0.3:2")};
  o.jobs = 1;
  const TuneProblem p = make_tune_problem(spec, o);
  ASSERT_EQ(p.case_values.size(), 3u);
  const TuneResult one = run_tune(p, o);
  o.jobs = 2;
  const TuneResult two = run_tune(p, o);
  // The cases one at a time (--lanes off) and two to a lane group: the same search.
  o.lanes = 1;
  const TuneResult scalar = run_tune(p, o);
  o.lanes = 2;
  const TuneResult paired = run_tune(p, o);
  o.lanes = 0;
  for (const TuneResult* other : {&two, &scalar, &paired}) {
    ASSERT_EQ(one.history.size(), other->history.size());
    for (std::size_t i = 0; i < one.history.size(); ++i) {
      EXPECT_EQ(one.history[i].values, other->history[i].values) << i;
      EXPECT_EQ(one.history[i].objective, other->history[i].objective) << i;
    }
    EXPECT_EQ(one.best, other->best);
  }
  // J at the start: the mean of the three cases' runs, each as the sweep would run it.
  double sum = 0.0, largest = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    ScenarioTemplate t = spec.base;
    for (const std::string& s : tune_overrides(p, p.start)) {
      const std::size_t eq = s.find('=');
      const ScenarioTemplate::Key k = t.key(s.substr(0, eq));
      if (k.is_number())
        t.set(k, std::stod(s.substr(eq + 1)));
      else
        t.set(k, s.substr(eq + 1));
    }
    t.set(spec.parameters[0].key, spec.case_values(c)[0]);
    const double m = simulate(t.resolve().validated()).metrics.itae_y;
    sum += m;
    largest = std::max(largest, m);
  }
  EXPECT_DOUBLE_EQ(one.start().objective, sum / 3.0);
  o.aggregate = TuneAggregate::max;
  o.max_evaluations = 2;
  EXPECT_DOUBLE_EQ(run_tune(p, o).start().objective, largest);
  // A searched key the spec varies is refused.
  TuneOptions varied = o;
  varied.bounds = {parse_tune_bound("controller.omega_n=1:5")};
  const SweepSpec gains = parse_sweep_spec(
      "base: sweep_base.yaml\ncontrollers: [tlc]\ngrid:\n  controller.omega_n: [1, 2]\n", "spec.yaml", kFixtures);
  EXPECT_NE(error_of([&] { (void)make_tune_problem(gains, varied); }).find("varied by the spec"), std::string::npos);
}

TEST(Tune, TheGlobalAlgorithmIsTheSameForASeed) {
  const ScenarioTemplate base(kScenario, "s.yaml");
  TuneOptions o = small_options();
  o.algorithm = TuneAlgorithm::crs2_sbplx;
  o.max_evaluations = 10;
  o.bounds = {parse_tune_bound("controller.omega_n=0.5:6"), parse_tune_bound("controller.k=0.001:0.05")};
  const TuneProblem p = make_tune_problem(base, "s.yaml", o);
  o.seed = 7;
  const TuneResult a = run_tune(p, o);
  const TuneResult b = run_tune(p, o);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].values, b.history[i].values) << i;
  o.seed = 8;
  const TuneResult c = run_tune(p, o);
  bool differs = false;
  for (std::size_t i = 0; i < std::min(a.history.size(), c.history.size()); ++i)
    differs = differs || a.history[i].values != c.history[i].values;
  EXPECT_TRUE(differs) << "another seed draws other candidates";
}

TEST(Tune, OptionsOutOfRangeAreRefused) {
  const ScenarioTemplate base(kScenario, "s.yaml");
  TuneOptions o = small_options();
  const TuneProblem p = make_tune_problem(base, "s.yaml", o);
  o.max_evaluations = 1;
  EXPECT_THROW((void)run_tune(p, o), ParameterError);
  o = small_options();
  o.jobs = 0;
  EXPECT_THROW((void)run_tune(p, o), ParameterError);
}
