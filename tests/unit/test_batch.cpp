// The batch engine (sim/batch.hpp, issue 26): every case run in lanes gives the bytes
// simulate() gives it, at every lane width and on every instruction set this machine has,
// with per-lane parameters, limits, steps and durations; a lane that faults ends alone; the
// lanes' loop allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/line_plant.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/batch.hpp"

namespace test_batch {

using trackline::BatchCase;
using trackline::ControllerType;
using trackline::LaneInstructionSet;
using trackline::Nomoto;
using trackline::RunResult;
using trackline::StraightLine;
using trackline::test::LinePlant;

/// The cases of one controller: the paper's three cases with the vessel, the gains, the
/// rudder's limits, the start, the step and the duration varied from case to case, so that
/// no two lanes share a parameter.
template <class C>
struct Cases {
  std::vector<trackline::Scenario> scenarios;
  std::vector<LinePlant> plants;
  std::vector<C> controllers;
  std::vector<BatchCase<Nomoto, StraightLine, C>> cases;
};

template <class C>
Cases<C> cases_of(ControllerType type, int count) {
  Cases<C> out;
  for (int i = 0; i < count; ++i) {
    trackline::Scenario sc = trackline::paper::case_scenario(1 + i % 3, type);
    sc.simulation.duration = 40.0 + 7.0 * i;
    sc.simulation.step = i % 4 == 3 ? 0.02 : 0.01;
    sc.vessel.of<Nomoto>().K *= 1.0 + 0.03 * i;
    sc.vessel.of<Nomoto>().T *= 1.0 - 0.02 * i;
    sc.initial.y += 4.0 * i;
    sc.initial.psi += 0.01 * i;
    sc.controller.tlc.k *= 1.0 + 0.05 * i;
    sc.controller.tlc.omega_n *= 1.0 + 0.02 * i;
    if (i % 3 == 1) sc.rudder.max_angle = 0.5 + 0.01 * i;
    if (i % 5 == 2) sc.rudder.max_rate = 0.1 + 0.01 * i;
    // The LOS family's own keys: the lanes mix the reference filters (the third-order model
    // with and without its rate bound, each a_d rule, and the LOS observer), so that every
    // select of theirs takes both sides.
    sc.controller.los.lookahead *= 1.0 - 0.03 * i;
    sc.controller.los.integral_gain *= 1.0 + 0.1 * i;
    sc.controller.los.adaptive_gain *= 1.0 + 0.2 * i;
    sc.controller.los.crab_angle_bound = 0.02 + 0.01 * i;
    sc.controller.reference.omega *= 1.0 + 0.04 * i;
    if (i % 4 == 1) {
      sc.controller.reference.type = trackline::ReferenceFilter::los_observer;
      sc.controller.reference.observer_gain = 0.2 + 0.02 * i;
    } else if (i % 4 != 3) {
      sc.controller.reference.max_rate = 0.005 + 0.001 * i;
      if (i % 8 == 2) sc.controller.reference.at_max_rate = trackline::AtMaxRate::keep_acceleration;
    }
    out.scenarios.push_back(sc);
  }
  out.plants.reserve(out.scenarios.size());
  out.controllers.reserve(out.scenarios.size());
  for (const trackline::Scenario& sc : out.scenarios) {
    out.plants.push_back(trackline::test::line_plant(sc));
    out.controllers.push_back(trackline::make_controller_of<C>(sc.controller));
  }
  for (std::size_t i = 0; i < out.scenarios.size(); ++i)
    out.cases.push_back({&out.plants[i], &out.controllers[i], out.scenarios[i].initial, out.scenarios[i].simulation});
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every field of two results, bit for bit.
void expect_same(const RunResult& lanes, const RunResult& scalar, const std::string& what) {
  EXPECT_EQ(lanes.status, scalar.status) << what;
  EXPECT_EQ(lanes.steps, scalar.steps) << what;
  EXPECT_EQ(lanes.failed_step, scalar.failed_step) << what;
  EXPECT_TRUE(same_bits(lanes.failed_time, scalar.failed_time)) << what;
  EXPECT_EQ(lanes.path_switches, scalar.path_switches) << what;
  EXPECT_EQ(lanes.stopped, scalar.stopped) << what;
  for (const trackline::MetricField& f : trackline::metric_fields)
    EXPECT_TRUE(same_bits(f.get(lanes.metrics), f.get(scalar.metrics)))
        << what << " " << f.key << ": lanes " << f.get(lanes.metrics) << " scalar " << f.get(scalar.metrics);
}

/// The instruction sets this machine can run, narrowest first.
std::vector<LaneInstructionSet> instruction_sets() {
  std::vector<LaneInstructionSet> sets{LaneInstructionSet::sse2};
  const LaneInstructionSet best = trackline::lane_instruction_set();
  if (best != LaneInstructionSet::sse2) sets.push_back(LaneInstructionSet::avx2);
  if (best == LaneInstructionSet::avx512) sets.push_back(LaneInstructionSet::avx512);
  return sets;
}

template <class C>
void expect_lanes_are_scalar(ControllerType type) {
  // 11 cases: more than any width, and not a multiple of one, so lanes are refilled and idle.
  const Cases<C> c = cases_of<C>(type, 11);
  std::vector<RunResult> scalar;
  for (const auto& one : c.cases) {
    ASSERT_TRUE((trackline::runs_in_lanes<Nomoto, StraightLine, C>(*one.plant))) << C::name;
    scalar.push_back(trackline::simulate(*one.plant, *one.controller, one.initial, one.sim));
    ASSERT_NE(scalar.back().status, trackline::RunStatus::non_finite);
  }
  const LaneInstructionSet best = trackline::lane_instruction_set();
  for (const LaneInstructionSet set : instruction_sets()) {
    trackline::limit_lane_instruction_set(set);
    for (const std::size_t width : {2, 4, 8}) {
      std::vector<RunResult> lanes(c.cases.size());
      trackline::simulate_batch<Nomoto, StraightLine, C>(c.cases, lanes, width);
      for (std::size_t i = 0; i < c.cases.size(); ++i)
        expect_same(lanes[i], scalar[i],
                    std::string(C::name) + " case " + std::to_string(i) + " width " + std::to_string(width) + " on " +
                        trackline::to_string(set));
    }
  }
  trackline::limit_lane_instruction_set(best);
}

TEST(Batch, TlcInLanesIsTheScalarRunBitForBit) { expect_lanes_are_scalar<trackline::Tlc>(ControllerType::tlc); }
TEST(Batch, NdoTlcInLanesIsTheScalarRunBitForBit) {
  expect_lanes_are_scalar<trackline::NdoTlc>(ControllerType::ndo_tlc);
}
TEST(Batch, FdoTlcInLanesIsTheScalarRunBitForBit) {
  expect_lanes_are_scalar<trackline::FdoTlc>(ControllerType::fdo_tlc);
}
TEST(Batch, LosPidInLanesIsTheScalarRunBitForBit) {
  expect_lanes_are_scalar<trackline::LosPid>(ControllerType::los_pid);
}
TEST(Batch, IlosPidInLanesIsTheScalarRunBitForBit) {
  expect_lanes_are_scalar<trackline::IlosPid>(ControllerType::ilos_pid);
}
TEST(Batch, AlosPidInLanesIsTheScalarRunBitForBit) {
  expect_lanes_are_scalar<trackline::AlosPid>(trackline::controller_type_of<trackline::AlosPid>);
}

/// simulate_batch(batch) at every width on every instruction set this machine has: each
/// result `scalar`'s bit for bit (`what` names the group in a failure).
void expect_batch_is_scalar(const std::vector<const trackline::Validated<trackline::Scenario>*>& batch,
                            const std::vector<RunResult>& scalar, std::string_view what) {
  const LaneInstructionSet best = trackline::lane_instruction_set();
  for (const LaneInstructionSet set : instruction_sets()) {
    trackline::limit_lane_instruction_set(set);
    for (const std::size_t width : {2, 4, 8}) {
      const std::vector<RunResult> lanes = trackline::simulate_batch(batch, width);
      for (std::size_t i = 0; i < batch.size(); ++i)
        expect_same(lanes[i], scalar[i],
                    std::string(what) + " case " + std::to_string(i) + " width " + std::to_string(width) + " on " +
                        trackline::to_string(set));
    }
  }
  trackline::limit_lane_instruction_set(best);
}

/// Mariner scenarios on the paper's line (the design model given, as a ship needs: docs/vessels.md),
/// varied case by case; every third in a steady current, so that the lanes mix poses with and
/// without one (the select of pose_through_water and of the Mariner's speed through the water).
std::vector<trackline::Validated<trackline::Scenario>> mariner_scenarios(ControllerType type, int count) {
  std::vector<trackline::Validated<trackline::Scenario>> out;
  for (int i = 0; i < count; ++i) {
    trackline::Scenario s;
    s.vessel.type = trackline::vessel_type_of<trackline::Mariner>;
    s.controller.type = type;
    s.controller_model_from_vessel = false;
    s.controller.tlc.model = {0.055 * (1.0 + 0.02 * i), 28.0 * (1.0 - 0.01 * i), 0.0, 7.7175};
    s.controller.tlc.omega_n = 0.1 * (1.0 + 0.05 * i);
    s.controller.tlc.k *= 1.0 - 0.04 * i;
    // ship-mariner-sea.yaml's observer and adaptive-law gains, which the ship's step allows.
    s.controller.ndo.gain = 0.2;
    s.controller.fdo.beta = 2.0;
    s.controller.fdo.epsilon = 0.05 * (1.0 + 0.03 * i);
    s.vessel.of<trackline::Mariner>().servo.max_rudder_rate *= 1.0 + 0.05 * i;
    s.initial = {0.0, 100.0 + 20.0 * i, 0.01 * i, 0.0};
    s.disturbance.sine.clear();
    s.simulation.duration = 200.0 + 15.0 * i;
    s.simulation.step = 0.05;
    if (i % 3 == 1) {
      s.environment.current.speed = 0.2 + 0.05 * i;
      s.environment.current.direction = 1.0 + 0.3 * i;
    }
    out.emplace_back(s);
  }
  return out;
}

// The Mariner (a rudder servo in its state: the actual rudder lags the command) on a line under
// each TLC controller and ILOS-PID and ALOS-PID (their anti-windup against the servo's angle), through
// simulate_batch(scenarios): every result the bytes simulate() gives its scenario, at every width and instruction set.
TEST(Batch, TheMarinerInLanesIsTheScalarRunBitForBit) {
  for (const ControllerType type : {ControllerType::tlc, ControllerType::ndo_tlc, ControllerType::fdo_tlc,
                                    ControllerType::ilos_pid, trackline::controller_type_of<trackline::AlosPid>}) {
    const auto scenarios = mariner_scenarios(type, 7);
    std::vector<const trackline::Validated<trackline::Scenario>*> batch;
    std::vector<RunResult> scalar;
    for (const auto& s : scenarios) {
      batch.push_back(&s);
      scalar.push_back(trackline::simulate(s));
      ASSERT_NE(scalar.back().status, trackline::RunStatus::non_finite) << to_string(type);
    }
    expect_batch_is_scalar(batch, scalar, to_string(type));
  }
  // They ran in lanes, not through simulate() beside them: the structure has lane forms, and a
  // case in a current is one the engine takes.
  const auto scenarios = mariner_scenarios(ControllerType::fdo_tlc, 2);
  const trackline::Validated<trackline::Scenario>& checked = scenarios[1];
  const trackline::Mariner vessel =
      trackline::make_vessel_of<trackline::Mariner>(trackline::part_of(checked, checked->vessel));
  const auto plant = trackline::make_plant(
      checked, vessel, std::get<StraightLine>(trackline::make_path(trackline::part_of(checked, checked->path))));
  EXPECT_TRUE((trackline::runs_in_lanes<trackline::Mariner, StraightLine, trackline::FdoTlc>(plant)));
}

/// The Mariner on ship-mariner-sea.yaml's filleted route (three legs joined by 800 m arcs) in
/// its current (0.5 m/s across the first leg, Gauss-Markov variations: each lane's environment
/// is evaluated alone; every third without them, a steady sea whose samples are lane constants), continuous control and
/// no sensor noise, each case started elsewhere, with its own design model, lookahead and duration; every fourth on the
/// route without fillets (switched within a radius of each waypoint), so that the lanes switch at different steps, on
/// lines and arcs, and some reach the route's end.
std::vector<trackline::Validated<trackline::Scenario>> mariner_route_scenarios(ControllerType type, int count) {
  std::vector<trackline::Validated<trackline::Scenario>> out;
  for (int i = 0; i < count; ++i) {
    trackline::Scenario s;
    s.vessel.type = trackline::vessel_type_of<trackline::Mariner>;
    s.path.type = trackline::path_type_of<trackline::WaypointRoute>;
    auto& route = s.path.of<trackline::WaypointRoute>();
    route.points = {{0.0, 0.0}, {3000.0, 0.0}, {5000.0, 2000.0}, {5000.0, 5000.0}};
    if (i % 4 == 3)
      route.switch_radius = 300.0 + 20.0 * i;
    else
      route.turn_radius = 800.0 - 30.0 * i;
    s.controller.type = type;
    s.controller_model_from_vessel = false;
    s.controller.tlc.model = {0.05532 * (1.0 + 0.02 * i), 28.38 * (1.0 - 0.01 * i), 0.0, 7.7175};
    s.controller.tlc.omega_n = 0.1 * (1.0 + 0.05 * i);
    s.controller.tlc.k = 0.003 * (1.0 - 0.04 * i);
    s.controller.ndo.gain = 0.2;
    s.controller.fdo.beta = 2.0;
    s.controller.fdo.epsilon = 0.05;
    s.controller.los.lookahead = 322.0 * (1.0 + 0.05 * i);
    s.controller.los.integral_gain = 1.9 * (1.0 - 0.05 * i);
    s.initial = {100.0 * i, -200.0 + 30.0 * i, 0.02 * i, 0.0};
    s.disturbance.sine.clear();
    // Every third current steady (no variations: the sea's samples in lanes as constants).
    const bool steady = i % 3 == 0;
    s.environment.current = {0.5 + 0.02 * i, 1.5708 - 0.1 * i, steady ? 0.0 : 0.05, steady ? 0.0 : 0.1, 600.0, 1.0 + i};
    s.simulation.duration = 400.0 + 250.0 * i;
    s.simulation.step = i % 5 == 2 ? 0.1 : 0.05;
    out.emplace_back(s);
  }
  return out;
}

// A switching path in lanes: the Mariner on the filleted route in a varying current under
// ILOS-PID (the requirement's case) and the TLC family (whose SOLD restarts or carries over at
// a switch, M31), through simulate_batch(scenarios): every result, the switches, the route's
// end and the overshoot after the corners among them, the bytes simulate() gives, at every
// width and instruction set.
TEST(Batch, TheMarinerOnTheFilletedRouteInLanesIsTheScalarRunBitForBit) {
  for (const ControllerType type : {ControllerType::ilos_pid, ControllerType::tlc, ControllerType::fdo_tlc}) {
    const auto scenarios = mariner_route_scenarios(type, 9);
    std::vector<const trackline::Validated<trackline::Scenario>*> batch;
    std::vector<RunResult> scalar;
    bool ended = false;
    for (const auto& s : scenarios) {
      batch.push_back(&s);
      scalar.push_back(trackline::simulate(s));
      ASSERT_NE(scalar.back().status, trackline::RunStatus::non_finite) << to_string(type);
      ended = ended || !std::isnan(scalar.back().metrics.route_end_time);
    }
    // The cases switch: on every leg some, at the last some reach the end.
    EXPECT_GT(scalar.back().path_switches, 2) << to_string(type);
    EXPECT_TRUE(ended) << to_string(type);
    expect_batch_is_scalar(batch, scalar, to_string(type));
  }
  // They ran in lanes: the structure has lane forms and the cases are ones the engine takes.
  const auto scenarios = mariner_route_scenarios(ControllerType::ilos_pid, 1);
  const trackline::Validated<trackline::Scenario>& checked = scenarios[0];
  const trackline::Mariner vessel =
      trackline::make_vessel_of<trackline::Mariner>(trackline::part_of(checked, checked->vessel));
  const auto plant = trackline::make_plant(
      checked, vessel,
      std::get<trackline::WaypointRoute>(trackline::make_path(trackline::part_of(checked, checked->path))));
  EXPECT_TRUE((trackline::runs_in_lanes<trackline::Mariner, trackline::WaypointRoute, trackline::IlosPid>(plant)));
}

// A lane whose state turns non-finite ends there, with the scalar run's status, step and
// indices, and the lanes beside it finish as they would alone. (With the invariant harness off:
// it aborts a run that ends non-finite, the scalar one too.)
TEST(Batch, ALaneThatFaultsEndsAloneAsTheScalarRun) {
  const bool checks = trackline::invariant_checks_enabled();
  trackline::set_invariant_checks(false);
  Cases<trackline::FdoTlc> c = cases_of<trackline::FdoTlc>(ControllerType::fdo_tlc, 6);
  c.cases[1].initial.psi = std::numeric_limits<double>::quiet_NaN();
  c.cases[4].initial.r = std::numeric_limits<double>::infinity();
  std::vector<RunResult> lanes(c.cases.size());
  trackline::simulate_batch<Nomoto, StraightLine, trackline::FdoTlc>(c.cases, lanes, 4);
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const auto& one = c.cases[i];
    const RunResult scalar = trackline::simulate(*one.plant, *one.controller, one.initial, one.sim);
    expect_same(lanes[i], scalar, "case " + std::to_string(i));
    const bool faulty = i == 1 || i == 4;
    EXPECT_EQ(scalar.status == trackline::RunStatus::non_finite, faulty) << i;
  }
  trackline::set_invariant_checks(checks);
}

// A case outside the lanes' reach (here: sampled control) runs through simulate(), beside
// the cases in lanes, with its own bytes.
TEST(Batch, ACaseOutsideTheLanesRunsScalarBesideThem) {
  Cases<trackline::Tlc> c = cases_of<trackline::Tlc>(ControllerType::tlc, 5);
  c.plants[2].connection.sample_time = 0.1;
  ASSERT_FALSE((trackline::runs_in_lanes<Nomoto, StraightLine, trackline::Tlc>(c.plants[2])));
  std::vector<RunResult> lanes(c.cases.size());
  trackline::simulate_batch<Nomoto, StraightLine, trackline::Tlc>(c.cases, lanes, 4);
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const auto& one = c.cases[i];
    expect_same(lanes[i], trackline::simulate(*one.plant, *one.controller, one.initial, one.sim),
                "case " + std::to_string(i));
  }
}

// The engine's loop (its run, after setup) allocates nothing.
TEST(Batch, TheLanesLoopAllocatesNothing) {
  const Cases<trackline::FdoTlc> c = cases_of<trackline::FdoTlc>(ControllerType::fdo_tlc, 9);
  std::vector<RunResult> results(c.cases.size());
  auto engine = std::make_unique<trackline::detail::LaneBatch<4, Nomoto, StraightLine, trackline::FdoTlc>>();
  const long before = trackline::test::allocations();
  engine->run(c.cases, results);
  const long after = trackline::test::allocations();
  EXPECT_EQ(after - before, 0);
  for (const RunResult& r : results) EXPECT_NE(r.status, trackline::RunStatus::non_finite);
}

}  // namespace test_batch
