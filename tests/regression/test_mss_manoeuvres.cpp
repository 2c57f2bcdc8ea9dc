// The Mariner's and the container ship's standard manoeuvres against Fossen's MSS toolbox (docs/vessels.md,
// "Manoeuvres, checked against MSS"). The reference values: MSS revision 736a3d1, mariner.m
// under GNU Octave 7.3 with MSS's own Euler loop (turncircle.m / zigzag.m) at h = 0.01 s, the
// rudder on from t = 9.5 s (MSS's `round(time) < t_rudderexecute` with t_rudderexecute = 10),
// starting straight at U0 = 7.7175 m/s; the trajectories scored with trackline's definitions
// (original heading psi(0), distances from the execute position, crossings interpolated, peaks
// by parabola). trackline integrates with RK4 at the same step; the differences are of the
// order of MSS's Euler error at h = 0.01 s (a tenth of its change from h = 0.1 to 0.01 s).

#include <gtest/gtest.h>

#include <numbers>

#include "trackline/sim/manoeuvre.hpp"

namespace test_mss_manoeuvres {

constexpr double degree = std::numbers::pi / 180.0;

trackline::ManoeuvreResult mariner_trial(trackline::ManoeuvreType type, double rudder_deg, double duration) {
  trackline::Scenario s;
  s.vessel.type = trackline::vessel_type_of<trackline::Mariner>;
  s.initial = {0.0, 0.0, 0.0, 0.0};
  s.simulation.step = 0.01;
  trackline::ManoeuvreParams p;
  p.type = type;
  p.rudder = rudder_deg * degree;
  p.heading_change = rudder_deg * degree;
  p.execute_time = 9.5;
  p.duration = duration;
  return trackline::run_manoeuvre(s, p);
}

TEST(MssManoeuvres, MarinerTurningCircle35) {
  const auto t = mariner_trial(trackline::ManoeuvreType::turning_circle, 35.0, 1200.0).turning_circle;
  EXPECT_NEAR(t.advance, 566.351, 0.5);
  EXPECT_NEAR(t.transfer, 420.207, 0.5);
  EXPECT_NEAR(t.tactical_diameter, 1029.132, 0.5);
  EXPECT_NEAR(t.time_to_90, 115.548, 0.1);
  EXPECT_NEAR(t.time_to_180, 257.627, 0.1);
  EXPECT_NEAR(t.steady_turning_radius, 555.721, 0.01);
  EXPECT_NEAR(t.steady_yaw_rate / degree, 0.6195494586, 1e-6);
  EXPECT_NEAR(t.steady_speed, 6.009110928, 1e-5);
}

TEST(MssManoeuvres, MarinerZigzag10) {
  const auto z = mariner_trial(trackline::ManoeuvreType::zigzag, 10.0, 600.0).zigzag;
  EXPECT_NEAR(z.first_overshoot / degree, 4.909, 0.02);
  EXPECT_NEAR(z.second_overshoot / degree, 4.463, 0.02);
  EXPECT_NEAR(z.initial_turning_time, 28.892, 0.05);
  EXPECT_NEAR(z.first_overshoot_time, 48.572, 0.1);
  EXPECT_NEAR(z.second_reversal_time, 118.863, 0.1);
  EXPECT_NEAR(z.second_overshoot_time, 137.108, 0.1);
}

TEST(MssManoeuvres, MarinerZigzag20) {
  const auto z = mariner_trial(trackline::ManoeuvreType::zigzag, 20.0, 600.0).zigzag;
  EXPECT_NEAR(z.first_overshoot / degree, 7.790, 0.02);
  EXPECT_NEAR(z.second_overshoot / degree, 6.315, 0.02);
  EXPECT_NEAR(z.initial_turning_time, 33.539, 0.05);
  EXPECT_NEAR(z.second_reversal_time, 134.988, 0.1);
}

// The container ship from MSS's start, u = 7 m/s (SIMcontainer.m, x0 = [7 0 ... 0 70]), at
// n_c = 70 rpm, the rudder 10 deg (its limit), against container.m under the same loop.
trackline::ManoeuvreResult container_trial(trackline::ManoeuvreType type, double duration) {
  trackline::Scenario s;
  s.vessel.type = trackline::vessel_type_of<trackline::Container>;
  s.vessel.of<trackline::Container>().start_speed = 7.0;
  s.initial = {0.0, 0.0, 0.0, 0.0};
  s.simulation.step = 0.01;
  trackline::ManoeuvreParams p;
  p.type = type;
  p.rudder = 10.0 * degree;
  p.heading_change = 10.0 * degree;
  p.execute_time = 9.5;
  p.duration = duration;
  return trackline::run_manoeuvre(s, p);
}

TEST(MssManoeuvres, ContainerTurningCircle10) {
  const auto t = container_trial(trackline::ManoeuvreType::turning_circle, 1200.0).turning_circle;
  EXPECT_NEAR(t.advance, 986.54, 0.5);
  EXPECT_NEAR(t.transfer, 669.49, 0.5);
  EXPECT_NEAR(t.tactical_diameter, 1469.03, 0.5);
  EXPECT_NEAR(t.time_to_90, 201.58, 0.1);
  EXPECT_NEAR(t.steady_turning_radius, 712.95, 0.05);
}

TEST(MssManoeuvres, ContainerZigzag10) {
  const auto z = container_trial(trackline::ManoeuvreType::zigzag, 600.0).zigzag;
  EXPECT_NEAR(z.first_overshoot / degree, 3.384, 0.02);
  EXPECT_NEAR(z.second_overshoot / degree, 4.597, 0.02);
  EXPECT_NEAR(z.initial_turning_time, 37.88, 0.05);
}

}  // namespace test_mss_manoeuvres
