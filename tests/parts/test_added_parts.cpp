// The test-only parts of tests/parts/test_parts.hpp, registered by one line each, run end to
// end: the scenario reader and writer (`defaults`), validation, the runner, the outputs and
// the cost estimate know them through the registries alone (docs/architecture.md, "Adding a
// part"; issue 22 requirement 3).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "trackline/output/cost.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/study/compare.hpp"
#include "trackline/study/recorded_run.hpp"
#include "trackline/study/sweep.hpp"

namespace {

using trackline::Controllers;
using trackline::Paths;
using trackline::Vessels;

// A scenario naming all three test parts: a test boat following an east line 40 m south of
// its start, steered by the test PD law designed on the boat's own numbers.
constexpr const char* kScenario = R"(name: added parts
vessel:
  type: test-boat
  test_boat:
    gain: 0.5
    time_constant: 0.5
    speed: 3
initial: {x: 40, y: 0, psi: 1.5707963267948966, r: 0}
path:
  type: east-line
  north_offset: 0
controller:
  type: test-steering
  k: 0.05
  omega_n: 1.0
  zeta: 1.0
  model: {K: 0.5, T: 0.5, alpha: 0, speed: 3}
simulation: {duration: 120, step: 0.01}
)";

TEST(AddedParts, AreInTheRegistriesAfterTheShippedOnes) {
  EXPECT_EQ(Vessels::names.back(), "test-boat");
  EXPECT_EQ(Paths::names.back(), "east-line");
  EXPECT_EQ(Controllers::names.back(), "test-steering");
  EXPECT_EQ(to_string(trackline::vessel_type_of<trackline::TestBoat>), "test-boat");
  EXPECT_EQ(trackline::parse_part<Paths>("east-line"), trackline::path_type_of<trackline::EastLine>);
  EXPECT_EQ(trackline::parse_controller_type("test-steering"), trackline::controller_type_of<trackline::TestSteering>);
}

TEST(AddedParts, DefaultsListTheirKeysAndNames) {
  const std::string text = trackline::io::defaults_yaml(trackline::ControllerType::tlc);
  for (const char* expected : {"test_boat:", "gain:", "time_constant:", "north_offset:", "test-boat", "east-line",
                               "test-steering"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  // The defaults read back, and name the parts' keys under their sections.
  const auto back = trackline::io::parse_scenario(text, "defaults.yaml");
  EXPECT_EQ(back.scenario.vessel.of<trackline::TestBoat>().time_constant, trackline::TestBoatParams{}.time_constant);
}

TEST(AddedParts, RunEndToEndFromTheScenarioReader) {
  const auto loaded = trackline::io::parse_scenario(kScenario, "parts.yaml");
  const trackline::Scenario& s = loaded.scenario;
  ASSERT_EQ(s.vessel.type, trackline::vessel_type_of<trackline::TestBoat>);
  ASSERT_EQ(s.path.type, trackline::path_type_of<trackline::EastLine>);
  ASSERT_EQ(s.controller.type, trackline::controller_type_of<trackline::TestSteering>);
  EXPECT_EQ(s.vessel.of<trackline::TestBoat>().speed, 3.0);

  std::vector<trackline::Sample> samples;
  const auto record = [&](const trackline::Sample& sample) { samples.push_back(sample); };
  const trackline::RunResult result = trackline::simulate(loaded.validated(), record, s.record_every());
  // The boat starts 40 m north of the line (to its port side, y_e = -40 m), heading east,
  // and the PD law brings it onto the line.
  ASSERT_FALSE(samples.empty());
  EXPECT_DOUBLE_EQ(samples.front().measurement.cross_track, -40.0);
  EXPECT_EQ(result.status, trackline::RunStatus::converged);
  EXPECT_LT(result.metrics.final_abs_y, 0.05);
  EXPECT_GT(samples.back().vessel.y, 300.0);  // it went east, at about 3 m/s for 120 s
  EXPECT_TRUE(std::isnan(result.metrics.route_end_time));  // NeverEnds

  // The outputs: the trajectory CSV, the summary and the route figure's sketch of the path.
  const std::string csv = trackline::io::trajectory_csv(samples);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1000);
  const std::string summary = trackline::io::json_text(trackline::io::summary_json(s, result));
  EXPECT_NE(summary.find("\"controller\": \"test-steering\""), std::string::npos) << summary;
  trackline::io::RouteFigure figure{"route", "added parts", {{"TEST-PD", "trajectory.csv"}}, s.path, {}, 1};
  for (const auto& sample : samples) figure.extent.add(sample);
  const std::string script = trackline::io::gnuplot_route_script(figure, ".");
  EXPECT_NE(script.find("east line at x = 0 m"), std::string::npos);
}

TEST(AddedParts, AreValidatedWithTheirKeys) {
  try {
    (void)trackline::io::parse_scenario(kScenario, "parts.yaml", {"vessel.test_boat.time_constant=-1"});
    ADD_FAILURE() << "a negative time constant was accepted";
  } catch (const trackline::io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("vessel.test_boat.time_constant"), std::string::npos) << e.what();
  }
  // The test boat is no Nomoto model: without controller.model the scenario is refused.
  std::string without_model = kScenario;
  without_model.erase(without_model.find("  model:"), without_model.find("simulation:") - without_model.find("  model:"));
  EXPECT_THROW((void)trackline::io::parse_scenario(without_model, "parts.yaml"), trackline::io::ScenarioError);
}

TEST(AddedParts, CostAsTheirPartsDeclare) {
  EXPECT_EQ(trackline::io::nanoseconds_per_step(trackline::vessel_type_of<trackline::TestBoat>,
                                                trackline::controller_type_of<trackline::TestSteering>),
            trackline::TestBoat::step_cost_ns + trackline::TestSteering::step_cost_ns);
}

// ---- validated once (issue 22 requirement 6) -----------------------------------------------
// TestSteeringChecks counts the checks of a scenario's controller rules: Scenario::validate
// runs ControllerParams::validate_sections (every section's own rules: controller.fdo.epsilon
// among them) and ControllerParams::validate_across_sections (which calls the test steering's)
// once each, whatever controller.type is, and nothing else in a run checks the sections
// (make_controller builds from the Validated unchecked). So `scenario_rules` is also the
// number of times controller.fdo.epsilon is checked, for an FDO-TLC scenario too.
// TestPartChecks counts the checks of the test vessel's and the test path's Params: once per
// Scenario::validate (VesselParams::validate checks every model's, PathParams::validate the
// chosen path's), and the run builds both from the Validated unchecked (make_vessel_of,
// make_path), as it builds the disturbance, the sea and the ships.

using Checks = trackline::TestSteeringChecks;
using PartChecks = trackline::TestPartChecks;

void reset_checks() {
  Checks::scenario_rules = 0;
  Checks::whole = 0;
  PartChecks::boat = 0;
  PartChecks::east_line = 0;
}

/// Expects `n` checks of the test vessel's and the test path's Params since reset_checks().
void expect_part_checks(long n, const std::string& when) {
  EXPECT_EQ(PartChecks::boat, n) << "the test vessel's Params, " << when;
  EXPECT_EQ(PartChecks::east_line, n) << "the test path's Params, " << when;
}

/// `text` written to a file of its own, for the reader that every command uses.
std::filesystem::path scenario_file(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(file) << text;
  return file;
}

// An FDO-TLC scenario on the Nomoto vessel with the design model taken from the vessel: the
// case where Scenario::validate checked the controller twice (as given, then resolved). On the
// test path, so that its checks are counted too.
constexpr const char* kFdoTlcScenario = R"(name: fdo-tlc, model from the vessel
path: {type: east-line, north_offset: 40}
controller: {type: fdo-tlc, fdo: {epsilon: 0.01}}
simulation: {duration: 5, step: 0.01}
)";

TEST(ValidatedOnce, ALoadedScenarioRunsWithoutAnotherCheck) {
  for (const char* text : {kScenario, kFdoTlcScenario}) {
    reset_checks();
    const auto loaded = trackline::io::load_scenario(scenario_file("once.yaml", text));
    EXPECT_EQ(Checks::scenario_rules, 1) << "the reader: " << text;
    expect_part_checks(1, "the reader");
    const trackline::RunResult result = trackline::simulate(loaded.validated());
    EXPECT_GT(result.steps, 0);
    const trackline::io::RecordedRun recorded = trackline::io::simulate_recorded(loaded.validated());
    EXPECT_FALSE(recorded.samples.empty());
    EXPECT_EQ(Checks::scenario_rules, 1) << "the reader, then two runs: " << text;
    EXPECT_EQ(Checks::whole, 0) << "the test steering's Params checked apart from the scenario";
    expect_part_checks(1, std::string("the reader, then two runs: ") + text);
  }
}

TEST(ValidatedOnce, TheDesignModelFromTheVesselIsNoSecondCheck) {
  // The test steering on the Nomoto vessel, its design model the vessel's.
  reset_checks();
  const auto loaded = trackline::io::parse_scenario(
      "controller: {type: test-steering}\nsimulation: {duration: 5, step: 0.01}\n", "model-from-vessel.yaml");
  ASSERT_TRUE(loaded.scenario.controller_model_from_vessel);
  (void)trackline::simulate(loaded.validated());
  EXPECT_EQ(Checks::scenario_rules, 1);
  EXPECT_EQ(Checks::whole, 0);
  EXPECT_EQ(PartChecks::boat, 1) << "every vessel model's Params are checked, whatever vessel.type";
}

TEST(ValidatedOnce, AScenarioBuiltByHandIsCheckedOnceBySimulate) {
  trackline::Scenario s = trackline::io::parse_scenario(kFdoTlcScenario, "fdo.yaml").scenario;
  s.vessel.of<trackline::Nomoto>().K = 0.6;  // changed: no longer the validated scenario
  reset_checks();
  (void)trackline::simulate(s);
  EXPECT_EQ(Checks::scenario_rules, 1);
  EXPECT_EQ(Checks::whole, 0);
  expect_part_checks(1, "simulate(const Scenario&)");
}

TEST(ValidatedOnce, ACompareChecksEachOtherControllersScenarioOnce) {
  const auto loaded = trackline::io::parse_scenario(kFdoTlcScenario, "fdo.yaml");
  reset_checks();
  const std::vector<trackline::ControllerType> types{trackline::ControllerType::fdo_tlc,
                                                     trackline::controller_type_of<trackline::TestSteering>,
                                                     trackline::ControllerType::tlc};
  std::vector<trackline::io::ComparedRun> runs = trackline::io::plan_comparison(loaded.validated(), types);
  // The base's own type is the loaded scenario; the other two are new scenarios, checked once.
  EXPECT_EQ(Checks::scenario_rules, 2);
  expect_part_checks(2, "the plan");
  trackline::io::run_comparison(runs, {2, true, {}, {}});
  EXPECT_EQ(Checks::scenario_rules, 2) << "the runs checked again";
  EXPECT_EQ(Checks::whole, 0);
  expect_part_checks(2, "the plan, then the runs");
  for (const auto& run : runs) EXPECT_FALSE(run.samples.empty());
}

TEST(ValidatedOnce, ASweepChecksEachCaseOnce) {
  reset_checks();
  const trackline::io::SweepSpec spec = trackline::io::parse_sweep_spec(
      "base: fdo.yaml\ncontrollers: [fdo-tlc, test-steering]\ngrid: {controller.fdo.epsilon: [0.01, 0.02, 0.05]}\n",
      "spec.yaml", testing::TempDir(), std::string_view(kFdoTlcScenario));
  EXPECT_EQ(Checks::scenario_rules, 1) << "the base scenario";
  expect_part_checks(1, "the base scenario");
  reset_checks();
  const std::vector<trackline::io::CaseRow> rows = trackline::io::run_sweep(spec, trackline::io::Shard{}, 2);
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) EXPECT_NE(row.status, trackline::io::CaseStatus::invalid) << row.reason;
  EXPECT_EQ(Checks::scenario_rules, 6) << "one check per case and controller";
  EXPECT_EQ(Checks::whole, 0);
  expect_part_checks(6, "one check per case and controller");
}

}  // namespace
