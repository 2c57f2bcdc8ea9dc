// No silent nonsense, and messages that blame the right key (issue 12, items 7, 9 and 10;
// docs/reliability.md section 14): values that the ranges accepted but that could only give
// a meaningless run are refused or warned about, and check's printed scenario reads back
// to the same scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "support/scenario_errors.hpp"
#include "support/sweep_specs.hpp"
#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace test_sense {

const std::filesystem::path kFixtures = test::cli_fixtures();
using test::scenario_error;

std::string all_warnings(const LoadedScenario& loaded) {
  std::string all;
  for (const std::string& w : loaded.warnings) all += w + '\n';
  return all;
}

// ---- output.interval ----------------------------------------------------------------------

TEST(Sense, IntervalBelowTheStepIsRefusedNotAStrideOfZero) {
  // 1e-12 s passed the relative whole-multiple test and gave record_every() = 0.
  const std::string message = scenario_error("output: {interval: 1e-12}\n");
  EXPECT_NE(message.find("case.yaml:1:10: output.interval: 1e-12 must be 0 or a whole multiple (>= 1)"), std::string::npos)
      << message;
}

TEST(Sense, RecordStrideIsAtLeastOneAndNeverOverflows) {
  Scenario s;
  s.output.interval = 1e300;  // a whole multiple of any step: records the first and last rows
  ASSERT_NO_THROW(s.validate());
  EXPECT_EQ(s.record_every(), s.simulation.steps());
  s.output.interval = s.simulation.step;
  EXPECT_EQ(s.record_every(), 1);
}

// ---- periodic inputs resolved by the step ---------------------------------------------------

TEST(Sense, SineAboveNyquistIsRefused) {
  // 628 rad/s at h = 0.01 s: omega h = 6.28, read as no disturbance at all.
  for (const char* frequency : {"628", "314.2", "1e300"}) {
    const std::string message =
        scenario_error(std::string("disturbance: {sine: [{amplitude: 0.2, frequency: ") + frequency + ", phase: 0}]}\n");
    EXPECT_NE(message.find("disturbance.sine[0].frequency: "), std::string::npos) << frequency << ": " << message;
    EXPECT_NE(message.find(" is not resolved by simulation.step = 0.01 s"), std::string::npos)
        << frequency << ": " << message;
  }
  // Just below pi/h is accepted.
  EXPECT_EQ(scenario_error("disturbance: {sine: [{amplitude: 0.2, frequency: 314, phase: 0}]}\n"), "");
}

TEST(Sense, WavesAndCurrentBandwidthAboveNyquistAreRefused) {
  EXPECT_NE(scenario_error("environment: {waves: {significant_height: 1, peak_frequency: 400}}\n")
                .find("environment.waves.peak_frequency: 400 is not resolved"),
            std::string::npos);
  EXPECT_EQ(scenario_error("environment: {waves: {significant_height: 1, peak_frequency: 3}}\n"), "");
  // The Pierson-Moskowitz peak 1.259/sqrt(H_s) of a tiny height.
  EXPECT_NE(scenario_error("environment: {waves: {significant_height: 1e-6}}\n")
                .find("environment.waves.significant_height: 1e-06 is not resolved"),
            std::string::npos);
  EXPECT_NE(scenario_error("environment: {current: {speed: 0.5, speed_sigma: 0.1, time_constant: 0.001}}\n")
                .find("environment.current.time_constant: 0.001 is not resolved"),
            std::string::npos);
  // Without a variation the time constant is unused.
  EXPECT_EQ(scenario_error("environment: {current: {speed: 0.5, time_constant: 0.001}}\n"), "");
}

// ---- sine items ---------------------------------------------------------------------------

TEST(Sense, SineItemWithoutAmplitudeOrFrequencyIsAnError) {
  EXPECT_NE(scenario_error("disturbance: {sine: [{amplitude: 0.2}]}\n")
                .find("disturbance.sine[0].frequency: is missing"),
            std::string::npos);
  EXPECT_NE(scenario_error("name: x\n", {"disturbance.sine=[{frequency: 0.1}]"})
                .find("disturbance.sine[0].amplitude: is missing"),
            std::string::npos);
  // A left-out phase is phi = 0.
  EXPECT_EQ(scenario_error("disturbance: {sine: [{amplitude: 0.2, frequency: 0.1}]}\n"), "");
}

// ---- the initial heading ------------------------------------------------------------------

TEST(Sense, InitialHeadingBeyondPiIsWrappedWithAWarning) {
  const LoadedScenario loaded = parse_scenario("initial: {psi: 6}\n", "case.yaml");
  EXPECT_NEAR(loaded.scenario.initial.psi, 6.0 - 2.0 * std::numbers::pi, 1e-15);
  const std::string warnings = all_warnings(loaded);
  EXPECT_NE(warnings.find("case.yaml:1:11: initial.psi: 6 rad is outside [-pi, pi]: wrapped to"), std::string::npos)
      << warnings;
  // +-pi and everything inside stay as given, without a warning.
  for (const double psi : {std::numbers::pi, -std::numbers::pi, 3.0, -1.0}) {
    const LoadedScenario inside = parse_scenario("name: x\n", "case.yaml", {"initial.psi=" + format_number(psi)});
    EXPECT_EQ(inside.scenario.initial.psi, psi);
    EXPECT_EQ(all_warnings(inside).find("initial.psi"), std::string::npos) << psi;
  }
}

// ---- degrees suggested only where degrees fit ---------------------------------------------------

TEST(Sense, DegreesSuggestedOnlyWhereTheyFit) {
  const auto problem = [](const std::string& text) {
    try {
      (void)parse_scenario(text, "case.yaml");
    } catch (const ScenarioError& e) {
      return e.problem();
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(problem("path: {course: 90}\n").find("90 cannot be radians"), std::string::npos);
  EXPECT_NE(problem("path: {course: 90}\n").find("write `90 deg` for degrees"), std::string::npos);
  // 1e6 is no more degrees than radians: refused by the range alone.
  EXPECT_EQ(problem("path: {course: 1e6}\n").find("deg"), std::string::npos) << problem("path: {course: 1e6}\n");
  // Gains are no angles: a large one is neither refused nor warned about.
  const LoadedScenario gain = parse_scenario("controller: {omega_n: 30}\n", "case.yaml");
  EXPECT_EQ(all_warnings(gain).find("deg"), std::string::npos) << all_warnings(gain);
}

// ---- the step bound blames the key that moved it ------------------------------------------------

TEST(Sense, StepBoundNamesTheOverriddenControllerKey) {
  const std::string zeta = scenario_error("simulation: {step: 0.01}\n", {"controller.zeta=100"});
  EXPECT_NE(zeta.find("--set controller.zeta=100: controller.zeta: gives an RK4 step bound below simulation.step"),
            std::string::npos)
      << zeta;
  const std::string k = scenario_error("simulation: {step: 0.01}\n", {"controller.k=100"});
  EXPECT_NE(k.find("--set controller.k=100: controller.k: gives an RK4 step bound below simulation.step"),
            std::string::npos)
      << k;
  // A step overridden after the file's gain is the step's fault.
  const std::string step = scenario_error("controller: {k: 100}\n", {"simulation.step=0.01"});
  EXPECT_NE(step.find("simulation.step: 0.01 must be <="), std::string::npos) << step;
}

// ---- values inside the old ranges that failed at the first steps ---------------------------------

TEST(Sense, NomotoVesselOutsideWhatAnyVesselIsIsRefused) {
  // T = 1e300 "converged" with a 5.7e299 rad rudder.
  EXPECT_NE(scenario_error("vessel: {T: 1e300}\n").find("case.yaml:1:10: vessel.T: 1e+300 must be finite and > 0 and <= 10000 s"), std::string::npos)
      << scenario_error("vessel: {T: 1e300}\n");
  EXPECT_NE(scenario_error("vessel: {K: 1e-9}\n").find("vessel.K: 1e-09 gives a rudder effectiveness |K/T| ="),
            std::string::npos);
  EXPECT_EQ(scenario_error("vessel: {T: 1000, K: 0.01}\n"), "");  // a large tanker
  // alpha = 1e10 became non-finite at t = 4.4 s (h = 0.01 s); the design model's alpha too.
  EXPECT_NE(scenario_error("vessel: {alpha: 1e10}\n").find("case.yaml:1:10: vessel.alpha: 1e+10 must be finite and >= 0 and <= 10000 s²"),
            std::string::npos)
      << scenario_error("vessel: {alpha: 1e10}\n");
  EXPECT_NE(scenario_error("controller: {model: {alpha: 1e5}}\n").find("case.yaml:1:22: controller.model.alpha: 1e+05 must be finite and >= 0 and <= 10000"),
            std::string::npos)
      << scenario_error("controller: {model: {alpha: 1e5}}\n");
  EXPECT_EQ(scenario_error("vessel: {alpha: 1e4}\n"), "");
}

TEST(Sense, SeaOutsideWhatAnySeaIsIsRefused) {
  // A 1e6 m/s current "converged" (it swept the vessel along the line); H_s = 1e6 m became
  // non-finite at the fifth step.
  for (const char* key : {"speed", "speed_sigma"}) {
    const std::string message = scenario_error(std::string("environment: {current: {") + key + ": 1e6}}\n");
    EXPECT_NE(message.find(std::string("environment.current.") + key + ": 1e+06 must be finite and >= 0 and <= 10 m/s"), std::string::npos)
        << message;
    EXPECT_EQ(scenario_error(std::string("environment: {current: {") + key + ": 10}}\n"), "") << key;
  }
  const std::string waves = scenario_error("environment: {waves: {significant_height: 1e6}}\n");
  EXPECT_NE(waves.find("environment.waves.significant_height: 1e+06 must be finite and >= 0 and <= 30 m"), std::string::npos) << waves;
  EXPECT_EQ(scenario_error("environment: {waves: {significant_height: 19}}\n"), "");
}

TEST(Sense, TinyFdoBetaIsRefused) {
  // beta = 1e-300 ran to a 1e300 rudder at once: the robust term Xi/beta is a gain 1/beta.
  const std::string beta = scenario_error("controller: {type: fdo-tlc}\n", {"controller.fdo.beta=1e-300"});
  EXPECT_NE(beta.find("--set controller.fdo.beta=1e-300: controller.fdo.beta: 1e-300 must be finite and >= 0.001"),
            std::string::npos)
      << beta;
  EXPECT_EQ(scenario_error("controller: {type: fdo-tlc, fdo: {beta: 2}}\n"), "");
}

TEST(Sense, MarinerSpeedOutsideItsModelIsRefused) {
  for (const char* speed : {"1e-06", "0.5", "16", "1e+300"}) {
    const std::string message = scenario_error(std::string("vessel: {type: mariner, mariner: {speed: ") + speed +
                                               "}}\ncontroller: {model: {K: 0.05532, T: 28.38, alpha: 0, speed: 7.7}}\n");
    EXPECT_NE(message.find(std::string("vessel.mariner.speed: ") + speed + " must be finite and >= 1 and <= 15 m/s"), std::string::npos)
        << speed << ": " << message;
  }
  EXPECT_EQ(scenario_error("vessel: {type: mariner, mariner: {speed: 5}}\ncontroller: {model: {K: 0.05532, T: 28.38, alpha: 0, "
                           "speed: 5}}\n"),
            "");
}

// ---- uniform draws whose width overflows ------------------------------------------------------

TEST(Sense, UniformWidthThatOverflowsIsRefused) {
  const auto spec_error = [](const std::string& draws) {
    try {
      (void)parse_sweep_spec("base: sweep_base.yaml\ncontrollers: [tlc]\nmonte_carlo:\n  seed: 1\n  cases: 2\n  draws:\n" +
                                 draws,
                             "spec.yaml", kFixtures);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(spec_error("    disturbance.sine[0].amplitude: {uniform: [-1e308, 1e308]}\n").find("overflows"),
            std::string::npos);
  EXPECT_NE(spec_error("    disturbance.sine[0].amplitude: {normal: {mean: 0, std: 1e308}}\n").find("overflows"),
            std::string::npos);
  EXPECT_NE(spec_error("    vessel.K: {uniform_relative: 1e308}\n").find("overflows"), std::string::npos);
  EXPECT_EQ(spec_error("    disturbance.sine[0].amplitude: {uniform: [-1e300, 1e300]}\n"), "");
}

// ---- check's printed scenario reads back the same (item 9) ---------------------------------------

TEST(Sense, PartialDesignModelStaysInheritedOnReadBack) {
  const std::string text = "controller: {model: {K: 0.6}}\n";
  const LoadedScenario loaded = parse_scenario(text, "case.yaml");
  const std::string printed = to_yaml(loaded.scenario, true);
  // Read back with an override of the vessel's T: the design model's T must follow it, as it
  // does for the original file.
  const LoadedScenario original = parse_scenario(text, "case.yaml", {"vessel.T=0.5"});
  const LoadedScenario again = parse_scenario(printed, "printed.yaml", {"vessel.T=0.5"});
  EXPECT_EQ(original.scenario.controller.tlc.model.T, 0.5);
  EXPECT_EQ(again.scenario.controller.tlc.model.T, 0.5) << printed;
  EXPECT_EQ(again.scenario.controller.tlc.model.K, 0.6);
  EXPECT_EQ(to_yaml(again.scenario, true), to_yaml(original.scenario, true));
  // Without comments the inherited keys are left out.
  const LoadedScenario bare = parse_scenario(to_yaml(loaded.scenario, false), "bare.yaml", {"vessel.T=0.5"});
  EXPECT_EQ(bare.scenario.controller.tlc.model.T, 0.5);
}

}  // namespace test_sense
}  // namespace trackline::io
