// vessel.type (plant/vessel_type.hpp): the ship models run closed loop with every registered
// controller through simulate(const Scenario&), and the scenario rules that come with them.

#include <gtest/gtest.h>

#include <cmath>

#include "support/registered_controllers.hpp"
#include "trackline/core/error.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_vessel_types {

using trackline::Scenario;
using trackline::VesselType;

/// A ship scenario with a Nomoto design model of the order of its zig-zag fit (docs/vessels.md)
/// and stabiliser gains slowed down to the ship's time scale.
Scenario ship(VesselType type) {
  Scenario s;
  s.vessel.type = type;
  s.controller_model_from_vessel = false;
  s.controller.tlc.model = {0.055, 28.0, 0.0, type == trackline::vessel_type_of<trackline::Mariner> ? 7.7175 : 7.33};
  s.controller.tlc.omega_n = 0.1;
  // LOS lookahead of two ship lengths (Fossen 2021 on LOS guidance: 1.5-2.5 L), not the USV's.
  s.controller.los.lookahead = 2.0 * (type == trackline::vessel_type_of<trackline::Mariner> ? trackline::Mariner::length : trackline::Container::length);
  s.output.interval = 0.0;
  s.initial = {0.0, 100.0, 0.0, 0.0};
  s.disturbance.sine.clear();
  s.simulation.duration = 600.0;
  s.simulation.step = 0.05;
  return s;
}

TEST(VesselTypes, AShipNeedsADesignModel) {
  Scenario s = ship(trackline::vessel_type_of<trackline::Mariner>);
  s.controller_model_from_vessel = true;
  try {
    s.validate();
    ADD_FAILURE() << "accepted";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), "controller.model");
    EXPECT_NE(std::string(e.what()).find("trackline identify"), std::string::npos) << e.what();
  }
  // The manoeuvres and the identification need none.
  EXPECT_NO_THROW(s.validate(trackline::ScenarioUse::vessel_only));
}

TEST(VesselTypes, TheStepBoundIsTheShipsServo) {
  const Scenario s = ship(trackline::vessel_type_of<trackline::Container>);
  EXPECT_NEAR(s.vessel.step_bound().max_step, 2.7853, 1e-4);
  EXPECT_EQ(Scenario{}.vessel.step_bound().max_step, trackline::Nomoto::step_bound(Scenario{}.vessel.of<trackline::Nomoto>()).max_step);
}

class ShipsUnderEveryController : public ::testing::TestWithParam<std::tuple<VesselType, trackline::ControllerType>> {};

// Every controller steers each ship towards the path: the run stays finite, the rudder the
// controller is told never exceeds the servo's limit, and the cross-track error falls.
TEST_P(ShipsUnderEveryController, RunFiniteAndCloseTheTrack) {
  Scenario s = ship(std::get<0>(GetParam()));
  s.controller.type = std::get<1>(GetParam());
  // ILOS-PID's integral mode is slower than the path pole (registered_controllers.hpp); and
  // FDO-TLC's adaptive loop sqrt(beta (1 + P22)) is stiff on a slow design model (P22 grows
  // with T): take the step its bound allows, a whole fraction of the duration.
  s.simulation.duration = std::ceil(trackline::test::convergence_duration(s.controller.type, s.controller, 600.0));
  const double bound = trackline::SimulationParams::max_step(s.vessel, s.resolved_controller());
  s.simulation.step = s.simulation.duration / std::ceil(s.simulation.duration / std::min(0.05, 0.9 * bound));
  double max_rudder = 0.0;
  double first_y = 0.0, last_y = 0.0;
  bool first = true;
  const trackline::RunResult r = trackline::simulate(
      s,
      [&](const trackline::Sample& x) {
        max_rudder = std::max(max_rudder, std::abs(x.rudder));
        if (first) first_y = x.measurement.cross_track;
        first = false;
        last_y = x.measurement.cross_track;
        EXPECT_LE(std::abs(x.rudder_angle), s.vessel.of<trackline::Mariner>().servo.max_rudder + 1e-12);
        EXPECT_TRUE(std::isfinite(x.course) && std::isfinite(x.speed));
      },
      20);
  ASSERT_NE(r.status, trackline::RunStatus::non_finite);
  const double limit = s.vessel.type == trackline::vessel_type_of<trackline::Mariner> ? s.vessel.of<trackline::Mariner>().servo.max_rudder : s.vessel.of<trackline::Container>().servo.max_rudder;
  EXPECT_LE(max_rudder, limit);
  EXPECT_LT(std::abs(last_y), 0.5 * std::abs(first_y)) << "from " << first_y << " m to " << last_y << " m";
}

INSTANTIATE_TEST_SUITE_P(Ships, ShipsUnderEveryController,
                         ::testing::Combine(::testing::Values(trackline::vessel_type_of<trackline::Mariner>, trackline::vessel_type_of<trackline::Container>),
                                            ::testing::Values(trackline::ControllerType::tlc,
                                                              trackline::ControllerType::ndo_tlc,
                                                              trackline::ControllerType::fdo_tlc,
                                                              trackline::ControllerType::los_pid,
                                                              trackline::ControllerType::ilos_pid)));

}  // namespace test_vessel_types
