// A controller outside the registry in trackline's loop (issue 24 requirement 1,
// sim/external_controller.hpp, sim/simulate_with.hpp): a registered law run as an
// ExternalController (SampledLaw) or through simulate_with gives the built-in run bit for bit,
// on a line and on a filleted route with its switches, with a delay; a continuous scenario is
// refused naming controller.sample_time; an exception ends the run and is rethrown; a
// non-finite command is refused and the last one held; compare runs them beside the
// registered ones.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/simulate_with.hpp"
#include "trackline/study/compare.hpp"

namespace test_external_controller {

namespace fs = std::filesystem;
using namespace trackline;

Scenario shipped(const char* name) {
  return io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / name).scenario;
}

/// Every metric and the status equal bit for bit (NaN equal to NaN).
void expect_same_run(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.path_switches, b.path_switches);
  for (const MetricField& field : metric_fields) {
    const double x = field.get(a.metrics), y = field.get(b.metrics);
    if (std::isnan(y))
      EXPECT_TRUE(std::isnan(x)) << field.key;
    else
      EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y))
          << field.key << ": " << x << " vs " << y;
  }
}

Scenario sampled(Scenario s, ControllerType type, double sample_time, double delay) {
  s.controller.type = type;
  s.controller.connection.sample_time = sample_time;
  s.controller.connection.delay = delay;
  return s;
}

TEST(ExternalController, SampledLawGivesTheBuiltInRunBitForBit) {
  for (const char* file : {"paper-case3.yaml", "route-lawn-mower-fillets.yaml"}) {
    for (const ControllerType type : {ControllerType::tlc, ControllerType::fdo_tlc, ControllerType::ilos_pid}) {
      SCOPED_TRACE(std::string(file) + ", " + std::string(to_string(type)));
      const Validated<Scenario> s(sampled(shipped(file), type, 0.05, 2.0));
      const RunResult builtin = simulate(s);
      const RunResult external = visit_controller_type(type, [&]<class C>(std::type_identity<C>) {
        SampledLaw<C> law(make_controller_of<C>(s->resolved_controller()), "mine");
        return simulate(s, law);
      });
      expect_same_run(external, builtin);
      if (std::string(file).rfind("route", 0) == 0) EXPECT_GT(external.path_switches, 0);
    }
  }
}

TEST(ExternalController, SimulateWithAnUnregisteredLawGivesTheBuiltInRun) {
  // Continuous (integrated with the plant) and sampled: simulate_with runs any class that
  // models ContinuousController as the registry's dispatch runs the same class.
  for (const double sample_time : {0.0, 0.1}) {
    SCOPED_TRACE(sample_time);
    const Validated<Scenario> s(
        sampled(shipped("route-lawn-mower-fillets.yaml"), ControllerType::tlc, sample_time, 0.0));
    const Tlc law = make_controller_of<Tlc>(s->resolved_controller());
    expect_same_run(simulate_with(s, law), simulate(s));
  }
}

/// A PD law on psi_e and y_e that counts its calls.
class CountingPd final : public ExternalController {
 public:
  double update(const ControllerInput& in) override {
    ++updates;
    last = in;
    if (throw_at >= 0 && updates == throw_at) throw std::runtime_error("law failed at t = " + std::to_string(in.time));
    if (nan_from >= 0 && updates >= nan_from) return std::numeric_limits<double>::quiet_NaN();
    return -1.2 * (in.heading_error + std::atan(in.cross_track / 60.0)) - 0.9 * in.yaw_rate;
  }
  void reset() override { ++resets; }
  std::optional<double> on_path_switch(const ControllerInput& before, const ControllerInput& after) override {
    ++switches;
    EXPECT_EQ(after.segment, before.segment + 1);
    EXPECT_EQ(before.time, after.time);
    return std::nullopt;
  }
  [[nodiscard]] std::string name() const override { return "counting-pd"; }
  [[nodiscard]] std::string display_name() const override { return "Counting PD"; }

  int updates = 0, resets = 0, switches = 0;
  int throw_at = -1, nan_from = -1;
  ControllerInput last;
};

TEST(ExternalController, RunsAtTheSampleTimeAndIsToldOfEverySwitch) {
  Scenario s = shipped("route-lawn-mower-fillets.yaml");
  s.controller.connection.sample_time = 0.05;
  s.disturbance.sine.clear();  // a PD does not reject the case-3 sines
  CountingPd pd;
  std::vector<Sample> samples;
  const RunResult r = simulate(
      s, pd, [&](const Sample& x) { samples.push_back(x); }, 10);
  EXPECT_EQ(pd.resets, 1);
  EXPECT_EQ(pd.updates, static_cast<int>(std::llround(s.simulation.duration / 0.05)) + 1);
  EXPECT_EQ(pd.switches, r.path_switches);
  EXPECT_GT(r.path_switches, 0);
  EXPECT_EQ(r.status, RunStatus::converged) << r.metrics.tail_max_abs_y << " " << r.metrics.final_abs_y;
  EXPECT_DOUBLE_EQ(pd.last.time, s.simulation.duration);
  EXPECT_DOUBLE_EQ(pd.last.sample_time, 0.05);
  EXPECT_TRUE(std::isfinite(r.metrics.itae_we));
  // The input is what the built-in controllers see: exact sensors, so the truth.
  const Sample& end = samples.back();
  EXPECT_DOUBLE_EQ(pd.last.cross_track, end.sensed.cross_track);
  EXPECT_DOUBLE_EQ(pd.last.heading_error, end.sensed.heading);
  EXPECT_DOUBLE_EQ(pd.last.x, end.vessel.x);
  EXPECT_DOUBLE_EQ(pd.last.along_track, end.frame.along_track);
  EXPECT_DOUBLE_EQ(pd.last.path_tangent, end.frame.tangent);
}

TEST(ExternalController, ContinuousScenarioIsRefusedNamingTheSampleTime) {
  CountingPd pd;
  try {
    (void)simulate(shipped("paper-case1.yaml"), pd);
    FAIL() << "a continuous scenario ran";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.where(), "controller.sample_time");
  }
  EXPECT_EQ(pd.updates, 0);
}

TEST(ExternalController, AnExceptionEndsTheRunAndIsRethrown) {
  Scenario s = shipped("paper-case1.yaml");
  s.controller.connection.sample_time = 0.05;
  CountingPd pd;
  pd.throw_at = 50;  // t = 2.45 s
  EXPECT_THROW(
      {
        try {
          (void)simulate(s, pd);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("law failed"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  EXPECT_EQ(pd.updates, 50);  // the run ended at that sample
}

TEST(ExternalController, ANonFiniteCommandIsRefusedAndTheLastHeld) {
  Scenario s = shipped("paper-case1.yaml");
  s.controller.connection.sample_time = 0.05;
  s.simulation.duration = 20.0;
  CountingPd pd;
  pd.nan_from = 201;  // from t = 10 s
  std::vector<Sample> samples;
  const RunResult r = simulate(
      s, pd, [&](const Sample& x) { samples.push_back(x); }, 10);
  EXPECT_NE(r.status, RunStatus::non_finite);
  // From t = 10 s every command is refused: the one of t = 9.95 s is held.
  std::optional<double> held;
  for (const Sample& x : samples) {
    if (x.time < 10.0) {
      EXPECT_EQ(x.control.status, UpdateStatus::ok);
    } else {
      EXPECT_EQ(x.control.status, UpdateStatus::numerical_fault) << x.time;
      if (!held) held = x.control.rudder;
      EXPECT_EQ(x.control.rudder, *held) << x.time;
    }
  }
  ASSERT_TRUE(held.has_value());
  EXPECT_TRUE(std::isfinite(*held));
  EXPECT_NE(*held, 0.0);
}

TEST(ExternalController, CompareRunsThemBesideTheRegisteredOnes) {
  Scenario s = shipped("route-lawn-mower-fillets.yaml");
  s.controller.connection.sample_time = 0.05;
  const Validated<Scenario> base(s);
  CountingPd pd;
  std::vector<io::ComparedController> controllers{
      {ControllerType::tlc, std::nullopt},
      {ControllerType::tlc, io::external_run(pd)},
      {ControllerType::tlc, io::external_run(make_controller_of<Tlc>(s.resolved_controller()), "my-tlc", "My TLC")}};
  std::vector<io::ComparedRun> runs = io::plan_comparison(base, controllers);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name(), "tlc");
  EXPECT_EQ(runs[1].name(), "counting-pd");
  EXPECT_EQ(runs[1].display_name(), "Counting PD");
  EXPECT_EQ(runs[2].display_name(), "My TLC");
  io::run_comparison(runs, {2, true, {}, {}});
  expect_same_run(runs[2].result, runs[0].result);
  EXPECT_EQ(pd.resets, 1);
  EXPECT_GT(pd.updates, 0);
  EXPECT_FALSE(runs[1].samples.empty());
  // A name given twice is refused; so is an ExternalController on a continuous scenario.
  controllers.push_back({ControllerType::tlc, io::external_run(pd)});
  EXPECT_THROW((void)io::plan_comparison(base, controllers), ParameterError);
  s.controller.connection.sample_time = 0.0;
  const std::vector<io::ComparedController> one{{ControllerType::tlc, io::external_run(pd)}};
  EXPECT_THROW((void)io::plan_comparison(Validated<Scenario>(s), one), ParameterError);
}

}  // namespace test_external_controller
