// controller.gains when a scenario is read (sim/gain_design.hpp, docs/tuning.md): derived
// gains for each key not set, a set key kept, `given` as written, the yaw input's limits of
// each vessel model, and a written scenario that replays the same gains.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/gain_design.hpp"

namespace trackline::io {
namespace test_gain_design {

const std::string slow_usv =
    "vessel: {K: 0.25, T: 4, alpha: 0, speed: 2.5}\n"
    "rudder: {max_angle: 0.6108652381980153}\n";

TEST(GainDesignReading, ThePapersScenarioKeepsThePapersGains) {
  const LoadedScenario loaded = parse_scenario("name: paper\n", "paper.yaml");
  EXPECT_EQ(loaded.scenario.controller.gains, GainSource::derived);
  EXPECT_EQ(loaded.scenario.controller.tlc.omega_n, 3.0);
  EXPECT_EQ(loaded.scenario.controller.fdo.beta, 1000.0);
  EXPECT_NE(loaded.scenario.controller_gains_derived, 0);
}

TEST(GainDesignReading, AnotherVesselDerivesTheGainsNotSetAndSaysWhich) {
  const LoadedScenario loaded = parse_scenario(slow_usv + "controller: {omega_n: 0.3}\n", "usv.yaml");
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.controller.tlc.omega_n, 0.3);  // set: kept
  EXPECT_FALSE(gain_derived(s, "omega_n"));
  EXPECT_TRUE(gain_derived(s, "fdo.theta_bound"));
  // Derived from the kept omega_n: epsilon = 1.6 * 0.3/3.
  EXPECT_DOUBLE_EQ(s.controller.fdo.epsilon, 0.16);
  EXPECT_LE(s.controller.fdo.theta_bound, 0.25 / 4 * 0.6108652381980153);
  // An override counts as set, as a file key does.
  const LoadedScenario over = parse_scenario(slow_usv, "usv.yaml", {"controller.fdo.beta=2"});
  EXPECT_EQ(over.scenario.controller.fdo.beta, 2.0);
  EXPECT_FALSE(gain_derived(over.scenario, "fdo.beta"));
}

TEST(GainDesignReading, GivenKeepsTheDefaults) {
  const LoadedScenario loaded = parse_scenario(slow_usv + "controller: {gains: given}\n", "usv.yaml");
  EXPECT_EQ(loaded.scenario.controller.tlc.omega_n, 3.0);
  EXPECT_EQ(loaded.scenario.controller.fdo.theta_bound, 10.0);
  EXPECT_EQ(loaded.scenario.controller_gains_derived, 0);
}

TEST(GainDesignReading, AWrittenScenarioReplaysTheSameGains) {
  const LoadedScenario loaded = parse_scenario(slow_usv, "usv.yaml");
  const std::string written = to_yaml(loaded.scenario, true);
  // Each derived gain is a comment, so that reading it back derives it again.
  EXPECT_NE(written.find("  # omega_n: "), std::string::npos) << written;
  EXPECT_NE(written.find("derived (docs/tuning.md"), std::string::npos);
  const LoadedScenario back = parse_scenario(written, "resolved.yaml");
  EXPECT_EQ(back.scenario.controller_gains_derived, loaded.scenario.controller_gains_derived);
  const ControllerParams& a = loaded.scenario.controller;
  const ControllerParams& b = back.scenario.controller;
  EXPECT_EQ(a.tlc.omega_n, b.tlc.omega_n);
  EXPECT_EQ(a.tlc.k, b.tlc.k);
  EXPECT_EQ(a.tlc.sold.time_constant, b.tlc.sold.time_constant);
  EXPECT_EQ(a.fdo.beta, b.fdo.beta);
  EXPECT_EQ(a.fdo.lyapunov_weight, b.fdo.lyapunov_weight);
  EXPECT_EQ(a.fdo.theta_bound, b.fdo.theta_bound);
  EXPECT_EQ(a.reference.omega, b.reference.omega);
}

TEST(GainDesignReading, TheYawInputsLimitsAreEachVesselsOwn) {
  const double deg = std::numbers::pi / 180.0;
  const LoadedScenario mariner = parse_scenario(
      "vessel: {type: mariner}\ncontroller: {model: {K: 0.05532, T: 28.38, alpha: 0, speed: 7.7175}}\n", "m.yaml");
  const YawInputLimits m = yaw_input_limits(mariner.scenario);
  EXPECT_DOUBLE_EQ(m.max_input, 40 * deg);  // the servo's (MSS mariner.m)
  EXPECT_DOUBLE_EQ(m.max_rate, 5 * deg);
  const LoadedScenario otter = parse_scenario("vessel: {type: otter}\n", "o.yaml");
  const YawInputLimits o = yaw_input_limits(otter.scenario);
  EXPECT_TRUE(std::isfinite(o.max_input));  // the allocation's largest yaw moment [N m]
  EXPECT_GT(o.max_input, 1.0);
  EXPECT_FALSE(std::isfinite(yaw_input_limits(parse_scenario("name: x\n", "x.yaml").scenario).max_input));
}

}  // namespace test_gain_design
}  // namespace trackline::io
