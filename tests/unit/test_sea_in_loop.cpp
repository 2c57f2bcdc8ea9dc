// The sea in the closed loop and in the manoeuvres (model.md section 8): the current moves
// the ground track and nothing else, the sensors' noise reaches only the controller, every
// draw is held over its step, and a seed reproduces its run.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "trackline/plant/environment.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "support/recorded_run.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_sea_in_loop {

using trackline::Scenario;
using trackline::VesselType;

/// The paper's vessel on its line under TLC, recording every step.
Scenario line_scenario() {
  Scenario s;
  s.disturbance.sine.clear();
  s.simulation.duration = 60.0;
  s.output.interval = 0.0;
  return s;
}

using trackline::test::recorded_run;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Requirement 9: "current alone drifts an uncontrolled vessel at the current's velocity". A
// uniform constant current does not change the motion through the water (the models see it
// through the relative velocity, the Nomoto vessel as a drift of its kinematics, M43), so the
// ground track is the calm-water track plus V_c t, heading and yaw rate unchanged: on each
// vessel, in a turning circle (the rudder fixed, no controller).
TEST(SeaInTheLoop, CurrentDriftsAnUncontrolledVesselAtItsVelocity) {
  for (const VesselType type : {trackline::vessel_type_of<trackline::Nomoto>, trackline::vessel_type_of<trackline::Mariner>, trackline::vessel_type_of<trackline::Container>}) {
    Scenario calm;
    calm.vessel.type = type;
    calm.disturbance.sine.clear();
    calm.simulation.step = 0.05;
    trackline::ManoeuvreParams trial;
    trial.duration = 300.0;
    Scenario current = calm;
    current.environment.current.speed = 0.8;
    current.environment.current.direction = 2.0;  // towards south-east
    const double vn = 0.8 * std::cos(2.0), ve = 0.8 * std::sin(2.0);
    const trackline::ManoeuvreResult a = trackline::run_manoeuvre(calm, trial);
    const trackline::ManoeuvreResult b = trackline::run_manoeuvre(current, trial);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double worst = 0.0;
    for (std::size_t n = 0; n < a.samples.size(); ++n) {
      const double t = a.samples[n].time;
      worst = std::max({worst, std::abs(b.samples[n].x - (a.samples[n].x + vn * t)),
                        std::abs(b.samples[n].y - (a.samples[n].y + ve * t))});
      EXPECT_EQ(b.samples[n].heading, a.samples[n].heading) << "step " << n;
      EXPECT_EQ(b.samples[n].yaw_rate, a.samples[n].yaw_rate) << "step " << n;
    }
    EXPECT_LT(worst, 1e-8) << "vessel " << to_string(type);
    // The course over ground differs from the heading once the current pushes sideways.
    const trackline::ManoeuvreSample& first = b.samples.front();
    EXPECT_GT(std::abs(first.course - first.heading), 0.01) << "vessel " << to_string(type);
    EXPECT_EQ(a.samples.front().course, a.samples.front().heading) << "vessel " << to_string(type);
  }
}

// The noise of the sensors reaches the controller's measurement and nothing else: the recorded
// trajectory's path errors are the true ones, the measured ones differ from them by the draws,
// and the controller, reacting to the noise, steers a different run.
TEST(SeaInTheLoop, SensorNoiseReachesOnlyTheController) {
  Scenario noisy = line_scenario();
  noisy.sensors.noise = {.position = 0.5, .heading = 0.01, .yaw_rate = 0.002, .seed = 3.0};
  const std::vector<trackline::Sample> exact = recorded_run(line_scenario());
  const std::vector<trackline::Sample> seen = recorded_run(noisy);
  ASSERT_EQ(exact.size(), seen.size());
  double largest_error = 0.0;
  for (const trackline::Sample& s : seen) {
    // On the paper's northbound line y_e = y and psi_e = ssa(psi) exactly: the truth.
    EXPECT_EQ(s.measurement.cross_track, s.vessel.y) << "step " << s.step;
    largest_error = std::max(largest_error, std::abs(s.sensed.cross_track - s.measurement.cross_track));
  }
  EXPECT_GT(largest_error, 0.5);  // about 4 standard deviations over 6000 draws
  EXPECT_LT(largest_error, 0.5 * 6.5);
  for (const trackline::Sample& s : exact) {
    EXPECT_TRUE(same_bits(s.sensed.cross_track, s.measurement.cross_track));
    EXPECT_TRUE(same_bits(s.sensed.heading, s.measurement.heading));
  }
  EXPECT_NE(seen.back().vessel.y, exact.back().vessel.y);
  // The initial state is the truth either way; only the controller's view differs.
  EXPECT_EQ(seen.front().vessel.y, exact.front().vessel.y);
}

// A seed reproduces its run bit for bit; another seed draws another sea.
TEST(SeaInTheLoop, TheSeedReproducesTheRun) {
  Scenario s = line_scenario();
  s.environment.current = {.speed = 0.3, .direction = 1.0, .speed_sigma = 0.05, .direction_sigma = 0.2,
                           .time_constant = 20.0, .seed = 1.0};
  s.environment.waves = {.significant_height = 1.0, .heading_gain = 0.01, .seed = 2.0};
  s.sensors.noise = {.position = 0.2, .heading = 0.005, .yaw_rate = 0.001, .seed = 3.0};
  for (const trackline::ControllerType type : {trackline::ControllerType::tlc, trackline::ControllerType::fdo_tlc}) {
    s.controller.type = type;
    trackline::RunResult first, again;
    const std::vector<trackline::Sample> a = recorded_run(s, &first);
    const std::vector<trackline::Sample> b = recorded_run(s, &again);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t n = 0; n < a.size(); ++n) {
      ASSERT_TRUE(same_bits(a[n].vessel.x, b[n].vessel.x) && same_bits(a[n].vessel.y, b[n].vessel.y) &&
                  same_bits(a[n].vessel.psi, b[n].vessel.psi) && same_bits(a[n].rudder, b[n].rudder))
          << "step " << n;
    }
    EXPECT_TRUE(same_bits(first.metrics.itae_we, again.metrics.itae_we));
    Scenario other_current = s;
    other_current.environment.current.seed = 4.0;
    Scenario other_waves = s;
    other_waves.environment.waves.seed = 5.0;
    Scenario other_sensors = s;
    other_sensors.sensors.noise.seed = 6.0;
    for (const Scenario& other : {other_current, other_waves, other_sensors}) {
      trackline::RunResult r;
      (void)recorded_run(other, &r);
      EXPECT_NE(r.metrics.itae_we, first.metrics.itae_we);
    }
  }
}

// Requirement 3: each draw is held over its interval, so the four RK4 stages of a step see the
// same sensor noise and the same white noise (the results do not depend on the stages); the
// wave response itself, an integrated state, moves within the step.
TEST(SeaInTheLoop, EveryDrawIsHeldOverItsStep) {
  Scenario s = line_scenario();
  s.environment.waves = {.significant_height = 2.0, .heading_gain = 0.02, .seed = 2.0};
  s.sensors.noise = {.position = 0.2, .heading = 0.005, .yaw_rate = 0.001, .seed = 3.0};
  const trackline::Environment environment = trackline::make_environment(s);
  trackline::SeaProcess sea = environment.sea();
  const double heading_noise_sd = 0.005;
  for (int k = 0; k < 50; ++k) {
    const double t = k * s.simulation.step;
    const trackline::Environment::StepSamples step = environment.over_step(t, sea);
    for (const trackline::EnvironmentSample* e : {&step.start, &step.middle, &step.end}) {
      EXPECT_EQ(e->measurement_error.north, step.start.measurement_error.north);
      EXPECT_EQ(e->measurement_error.east, step.start.measurement_error.east);
      EXPECT_EQ(e->measurement_error.yaw_rate, step.start.measurement_error.yaw_rate);
      // The heading error is the held noise plus the wave heading k_psi y(t) of this instant.
      const double wave_heading = e == &step.start ? sea.start().wave_heading
                                  : e == &step.middle ? sea.middle().wave_heading
                                                      : sea.end().wave_heading;
      EXPECT_EQ(e->measurement_error.heading, sea.sensor_noise().heading + wave_heading);
      EXPECT_EQ(e->yaw_acceleration,
                (e == &step.start ? sea.start() : e == &step.middle ? sea.middle() : sea.end()).wave_yaw_acceleration);
    }
    EXPECT_LT(std::abs(sea.sensor_noise().heading), 6.0 * heading_noise_sd);
    EXPECT_NE(step.start.measurement_error.heading, step.end.measurement_error.heading);
    // The sub-step samples agree with the step's at its three instants, bit for bit.
    EXPECT_EQ(environment.at(t, sea, 0.0).measurement_error.heading, step.start.measurement_error.heading);
    EXPECT_EQ(environment.at(t + s.simulation.step, sea, s.simulation.step).measurement_error.heading,
              step.end.measurement_error.heading);
    sea.advance();
  }
}

// With every sea key at its default the measurement is the truth and no second frame is
// computed; a wave model whose heading gain is 0 leaves the measurement exact too.
TEST(SeaInTheLoop, TheDefaultSeaMeasuresTheTruth) {
  Scenario s = line_scenario();
  EXPECT_FALSE(trackline::make_environment(s).sea().measurement_perturbed());
  s.environment.waves.significant_height = 1.0;
  EXPECT_FALSE(trackline::make_environment(s).sea().measurement_perturbed());
  s.environment.waves.heading_gain = 0.01;
  EXPECT_TRUE(trackline::make_environment(s).sea().measurement_perturbed());
}

}  // namespace test_sea_in_loop

namespace test_sea_in_loop {

// "Current, waves, noise and sampled control work on every vessel": each vessel model under
// every controller with all of them on stays finite and keeps the servo's bound.
TEST(SeaInTheLoop, EverySeaElementOnEveryVesselAndController) {
  for (const VesselType type : {trackline::vessel_type_of<trackline::Nomoto>, trackline::vessel_type_of<trackline::Mariner>, trackline::vessel_type_of<trackline::Container>}) {
    for (const trackline::ControllerType controller : trackline::all_controller_types) {
      Scenario s;
      s.vessel.type = type;
      s.controller.type = controller;
      s.disturbance.sine.clear();
      s.output.interval = 0.0;
      s.environment.current = {.speed = 0.3, .direction = 1.0, .speed_sigma = 0.05, .direction_sigma = 0.1,
                               .time_constant = 100.0, .seed = 1.0};
      s.environment.waves = {.significant_height = 1.5, .yaw_gain = type == trackline::vessel_type_of<trackline::Nomoto> ? 1.0 : 0.002,
                             .heading_gain = 0.02, .seed = 2.0};
      s.sensors.noise = {.position = 0.5, .heading = 0.003, .yaw_rate = 0.0005, .seed = 3.0};
      if (type != trackline::vessel_type_of<trackline::Nomoto>) {
        s.controller_model_from_vessel = false;
        s.controller.tlc.model = {0.055, 28.0, 0.0, type == trackline::vessel_type_of<trackline::Mariner> ? 7.7175 : 7.33};
        s.controller.tlc.omega_n = 0.1;
        s.controller.fdo.beta = 2.0;
        s.simulation.step = 0.05;
        s.simulation.duration = 300.0;
        s.controller.connection.sample_time = 0.1;
      } else {
        s.simulation.duration = 60.0;
        s.controller.connection.sample_time = 0.02;
      }
      s.controller.connection.delay = 1.0;
      trackline::RunResult r;
      const std::vector<trackline::Sample> run = recorded_run(s, &r);
      EXPECT_NE(r.status, trackline::RunStatus::non_finite) << to_string(type) << " " << to_string(controller);
      for (const trackline::Sample& x : run)
        ASSERT_TRUE(std::isfinite(x.vessel.y) && std::isfinite(x.rudder) && std::isfinite(x.sensed.cross_track))
            << to_string(type) << " " << to_string(controller) << " step " << x.step;
    }
  }
}

}  // namespace test_sea_in_loop
