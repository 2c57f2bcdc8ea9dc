// The fixed-step runner (sim/runner.hpp, sim/scenario.hpp): recording, status, rudder
// limits, and scenario validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/line_plant.hpp"
#include "support/invariant_checks.hpp"
#include "support/test_support.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_runner {

using trackline::ControllerType;

// A stand-in controller that commands a fixed rudder until `fail_after` seconds of its own
// clock (a state with rate 1), then NaN: exercises the runner's non-finite path.
struct FailingController {
  static constexpr std::size_t state_size = 1;
  using State = std::array<double, 1>;
  struct Evaluation {
    trackline::ControlOutput output;
  };
  double rudder = 0.05;
  double fail_after = 1.0;
  [[nodiscard]] State initial_state(const trackline::Measurement&) const noexcept { return {0.0}; }
  [[nodiscard]] Evaluation evaluate(const trackline::Measurement& m, const State& s) const noexcept {
    const double cmd = s[0] < fail_after ? rudder : std::numeric_limits<double>::quiet_NaN();
    return {trackline::ControlOutput{cmd, m.heading, 0.0, 0.0}};
  }
  [[nodiscard]] State derivative(const trackline::Measurement&, const State&, const Evaluation&, double) const noexcept {
    return {1.0};
  }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const trackline::Measurement&, const trackline::Measurement&) const noexcept {}
};
static_assert(trackline::ContinuousController<FailingController>);

trackline::test::LinePlant paper_plant(int paper_case = 1) {
  return trackline::test::line_plant(trackline::paper::case_scenario(paper_case, ControllerType::tlc));
}

TEST(Runner, NonFiniteStopsWithStepAndTime) {
  const trackline::test::InvariantChecksOff deliberately_non_finite;
  trackline::SimulationParams sim;
  sim.duration = 5.0;
  sim.step = 0.01;
  const trackline::RunResult r = trackline::simulate(paper_plant(), FailingController{}, {0, 300, 0, 0}, sim);
  EXPECT_EQ(r.status, trackline::RunStatus::non_finite);
  // The controller's clock (a state summed by RK4, so 1 s only to round-off) reaches 1 s at
  // the last stage of step 99 or within step 100: the first non-finite state is the one after
  // step 99, 100 or 101, and the report must be self-consistent.
  EXPECT_GE(r.failed_step, 100);
  EXPECT_LE(r.failed_step, 102);
  EXPECT_DOUBLE_EQ(r.failed_time, static_cast<double>(r.failed_step) * 0.01);
  EXPECT_EQ(r.steps, r.failed_step - 1);
}

TEST(Runner, RecordsFirstEveryNthAndLast) {
  trackline::SimulationParams sim;
  sim.duration = 1.05;
  sim.step = 0.01;
  std::vector<std::int64_t> steps;
  const trackline::Tlc tlc{trackline::TlcParams{}};
  (void)trackline::simulate(paper_plant(), tlc, {0, 300, 0, 0}, sim, [&](const trackline::Sample& s) { steps.push_back(s.step); }, 50);
  EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 50, 100, 105}));
  steps.clear();
  (void)trackline::simulate(paper_plant(), tlc, {0, 300, 0, 0}, sim, [&](const trackline::Sample& s) { steps.push_back(s.step); }, 0);
  EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 105}));
}

// The step h is held once: make_plant prepares the environment (eta's rotations, the sea's
// draws) for simulation.step, and a run at another step, or an environment whose parts were
// prepared for different steps, is refused with an error naming simulation.step.
TEST(Runner, TheEnvironmentIsPreparedForTheRunsStep) {
  const trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::tlc);
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  EXPECT_EQ(plant.environment.step(), sc.simulation.step);
  EXPECT_EQ(plant.environment.yaw_disturbance().step(), sc.simulation.step);
  trackline::SimulationParams other = sc.simulation;
  other.step = 2.0 * sc.simulation.step;
  other.duration = 1.0;
  const trackline::Tlc tlc(sc.resolved_controller().tlc);
  try {
    (void)trackline::simulate(plant, tlc, sc.initial, other);
    ADD_FAILURE() << "a run at another step than its environment's was accepted";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "simulation.step");
    EXPECT_NE(std::string(e.what()).find("prepared for 0.01 s"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)trackline::Environment(trackline::Disturbance(sc.disturbance, 0.01), trackline::SeaProcess(0.02)),
               trackline::ParameterError);
  EXPECT_NO_THROW((void)trackline::Environment(trackline::Disturbance(sc.disturbance, 0.01), trackline::SeaProcess(0.01)));
  // A disturbance prepared for no step makes no environment (its over_step would hold eta).
  EXPECT_THROW((void)trackline::Environment(trackline::Disturbance(sc.disturbance)), trackline::ParameterError);
}

// simulate(const Scenario&) validates once into a Validated<Scenario> and runs that; a
// scenario validated beforehand runs the same, bit for bit, without another check.
TEST(Runner, AValidatedScenarioRunsAsTheScenario) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  sc.simulation.duration = 20.0;
  const trackline::Validated<trackline::Scenario> checked(sc);
  const trackline::RunResult a = trackline::simulate(sc);
  const trackline::RunResult b = trackline::simulate(checked);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.metrics.itae_we, b.metrics.itae_we);
  EXPECT_EQ(a.metrics.final_abs_y, b.metrics.final_abs_y);
  sc.controller.fdo.epsilon = -1.0;
  EXPECT_THROW((void)trackline::Validated<trackline::Scenario>(sc), trackline::ParameterError);
}

// With limits on, every applied rudder is within the angle bound and moves by at most
// max_rate h between step boundaries (model.md M20).
TEST(Runner, RudderLimitsAreApplied) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  sc.rudder.max_angle = 10.0 * 3.141592653589793 / 180.0;
  sc.rudder.max_rate = 0.1;
  std::vector<double> rudder;
  const trackline::RunResult r = trackline::simulate(sc, [&](const trackline::Sample& s) { rudder.push_back(s.rudder); }, 1);
  ASSERT_NE(r.status, trackline::RunStatus::non_finite);
  double worst_rate = 0.0;
  for (std::size_t i = 0; i < rudder.size(); ++i) {
    EXPECT_LE(std::abs(rudder[i]), sc.rudder.max_angle * (1.0 + 1e-15));
    if (i > 0) worst_rate = std::max(worst_rate, std::abs(rudder[i] - rudder[i - 1]) / sc.simulation.step);
  }
  EXPECT_LE(worst_rate, sc.rudder.max_rate * (1.0 + 1e-9));
  EXPECT_GT(worst_rate, 0.5 * sc.rudder.max_rate) << "the rate limit should be active early in the run";
  EXPECT_LE(r.metrics.max_abs_rudder, sc.rudder.max_angle * (1.0 + 1e-15));
}

TEST(Runner, ConvergenceBandDecidesTheStatus) {
  trackline::Scenario sc = trackline::paper::case_scenario(1, ControllerType::tlc);
  EXPECT_EQ(trackline::simulate(sc).status, trackline::RunStatus::converged);
  sc.simulation.duration = 100.0;  // still ~70 m off the line in the last 10 s
  EXPECT_EQ(trackline::simulate(sc).status, trackline::RunStatus::not_converged);
}

struct ScenarioBadRow {
  const char* key;
  void (*spoil)(trackline::Scenario&);
};

TEST(ScenarioValidation, NamesTheKeyPath) {
  const std::vector<ScenarioBadRow> rows = {
      {"vessel.T", [](trackline::Scenario& s) { s.vessel.of<trackline::Nomoto>().T = 0.0; }},
      {"initial.y", [](trackline::Scenario& s) { s.initial.y = std::numeric_limits<double>::infinity(); }},
      {"disturbance.sine[0].frequency", [](trackline::Scenario& s) { s.disturbance.sine = {{0.1, -1.0, 0.0}}; }},
      {"path.course", [](trackline::Scenario& s) { s.path.of<trackline::StraightLine>().course = std::nan(""); }},
      {"rudder.max_angle", [](trackline::Scenario& s) { s.rudder.max_angle = 0.0; }},
      {"rudder.max_rate", [](trackline::Scenario& s) { s.rudder.max_rate = -1.0; }},
      {"controller.zeta", [](trackline::Scenario& s) { s.controller.tlc.zeta = 0.0; }},
      {"controller.fdo.beta", [](trackline::Scenario& s) { s.controller.fdo.beta = 0.0; }},
      {"simulation.step", [](trackline::Scenario& s) { s.simulation.step = 0.0; }},
      {"simulation.step", [](trackline::Scenario& s) { s.simulation.step = 0.25; }},  // above the closed-loop RK4 bound (model.md section 5.1)
      {"simulation.duration", [](trackline::Scenario& s) { s.simulation.duration = 520.005; }},
      {"simulation.duration", [](trackline::Scenario& s) { s.simulation.duration = -1.0; }},
      {"simulation.converged_cross_track", [](trackline::Scenario& s) { s.simulation.converged_cross_track = 0.0; }},
      {"output.interval", [](trackline::Scenario& s) { s.output.interval = -0.1; }},
  };
  for (const ScenarioBadRow& row : rows) {
    trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
    row.spoil(sc);
    SCOPED_TRACE(row.key);
    trackline::test::expect_rejected([&] { sc.validate(); }, row.key, false);
    EXPECT_THROW((void)trackline::simulate(sc), trackline::ParameterError);
  }
  // Every controller's parameters are validated, not only those of `type`, so a scenario
  // stays valid when only the type changes (ControllerParams::validate).
  trackline::Scenario sc = trackline::paper::case_scenario(1, ControllerType::tlc);
  sc.controller.ndo.gain = -1.0;
  try {
    sc.validate();
    ADD_FAILURE() << "an invalid NDO gain was accepted under type tlc";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "controller.ndo.gain");
  }
  // output.interval must be 0 or a whole number of steps.
  trackline::Scenario out = trackline::paper::case_scenario(1, ControllerType::tlc);
  out.output.interval = 0.015;
  EXPECT_THROW(out.validate(), trackline::ParameterError);
  out.output.interval = 0.0;
  EXPECT_NO_THROW(out.validate());
  EXPECT_EQ(out.record_every(), 1);
  out.output.interval = 0.1;
  EXPECT_EQ(out.record_every(), 10);
}

// Without a controller.model the design model is the vessel; with one (a model-mismatch
// study) the controller keeps its own.
TEST(ScenarioValidation, ResolvedControllerUsesTheVesselUnlessGivenAModel) {
  trackline::Scenario sc = trackline::paper::case_scenario(2, ControllerType::ndo_tlc);
  sc.vessel.of<trackline::Nomoto>().K = 0.5;
  sc.vessel.of<trackline::Nomoto>().T = 0.4;
  ASSERT_TRUE(sc.controller_model_from_vessel);
  EXPECT_EQ(sc.resolved_controller().tlc.model.K, 0.5);
  EXPECT_EQ(sc.resolved_controller().tlc.model.T, 0.4);
  sc.controller_model_from_vessel = false;
  EXPECT_EQ(sc.resolved_controller().tlc.model.K, trackline::NomotoParams{}.K);
  // A mismatched design model still runs and, with the observer, still converges.
  EXPECT_EQ(trackline::simulate(sc).status, trackline::RunStatus::converged);
}

TEST(ScenarioValidation, PaperCasesAreValidAndOthersRejected) {
  for (ControllerType c : trackline::paper::table2_controllers)
    for (int k = 1; k <= 3; ++k) EXPECT_NO_THROW(trackline::paper::case_scenario(k, c).validate());
  EXPECT_THROW((void)trackline::paper::case_scenario(0, ControllerType::tlc), trackline::ParameterError);
  EXPECT_THROW((void)trackline::paper::case_scenario(4, ControllerType::tlc), trackline::ParameterError);
  // The printed parameter set differs only where documented.
  const auto printed = trackline::paper::case_scenario(2, ControllerType::ndo_tlc, trackline::paper::ParameterSet::printed);
  EXPECT_EQ(printed.controller.tlc.omega_n, 2.0);
  EXPECT_EQ(printed.controller.fdo.epsilon, 4.0);
  EXPECT_EQ(trackline::paper::case_scenario(2, ControllerType::tlc, trackline::paper::ParameterSet::printed)
                .controller.tlc.omega_n,
            3.0);
}

TEST(ControllerNames, RoundTrip) {
  for (ControllerType c : trackline::paper::table2_controllers) {
    const auto parsed = trackline::parse_controller_type(trackline::to_string(c));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, c);
  }
  EXPECT_FALSE(trackline::parse_controller_type("TLC").has_value());
  EXPECT_EQ(trackline::display_name(ControllerType::fdo_tlc), "FDO-TLC");
  EXPECT_EQ(trackline::to_string(trackline::RunStatus::non_finite), "non_finite");
}

}  // namespace test_runner
