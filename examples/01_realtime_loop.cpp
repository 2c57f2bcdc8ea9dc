// Example 1: embed FDO-TLC in a real-time loop.
//
// The controller is set up once (this is where validation and any allocation happen), then
// `update(measurement, dt, applied_rudder)` runs once per sample: noexcept, no allocation,
// constant time. Here a stand-in "vessel" (the library's Nomoto plant, integrated by RK4
// with the rudder held between samples) plays the real ship, behind a 35 deg, 10 deg/s
// steering machine; on a real USV the measurement comes from the navigation system, the
// command goes to the steering machine and its rudder-angle feedback comes back to
// update(), so the observers model the rudder the vessel felt (no wind-up under saturation).
// A NaN from a sensor is not an error: update() says `invalid_measurement` and holds the
// last valid command (docs/reliability.md).
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/sampled.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"

int main() {
  using namespace trackline;
  const NomotoParams vessel_params;  // the paper's LanXin USV
  const Nomoto vessel(vessel_params);
  const StraightLine track(StraightLinePath{});  // the x axis

  FdoTlcParams params;               // paper defaults (docs/reproduction.md)
  params.tlc.model = vessel_params;  // design model = vessel
  Sampled<FdoTlc> controller(params);  // the continuous-time law, run at a sample rate

  constexpr double sample_period = 0.01;   // [s], 100 Hz
  constexpr long samples = 400 * 100;      // 400 s
  constexpr double deg = std::numbers::pi / 180.0;
  const RudderLimits steering_machine{35.0 * deg, 10.0 * deg};  // [rad], [rad/s]
  VesselState x{0.0, 300.0, 0.0, 0.0};  // x [m], y [m], psi [rad], r [rad/s]
  double rudder = 0.0;  // applied by the steering machine [rad]
  long ignored = 0;
  for (long n = 0; n <= samples; ++n) {
    const double t = static_cast<double>(n) * sample_period;
    Measurement m = measure(vessel.pose(x), track.frame(vessel.pose(x)));
    if (n >= 10000 && n < 10050) m.heading = std::numeric_limits<double>::quiet_NaN();  // a 0.5 s compass dropout
    const ControlOutput out = controller.update(m, sample_period, rudder);
    if (out.status != UpdateStatus::ok) ++ignored;
    rudder = steering_machine.apply(out.rudder, rudder, sample_period);
    if (n % 4000 == 0)
      std::printf("t = %6.1f s   y = %9.4f m   psi = %8.4f rad   rudder = %8.4f rad   eta_hat = %7.4f\n", t,
                  m.cross_track, m.heading, rudder, out.disturbance_estimate);
    // The stand-in vessel, with the case-2 uncertainty eta = 0.2 sin(0.1 t) [rad/s^2].
    x = rk4_step(
        [&](double fraction, const VesselState& s) {
          const double time = t + fraction * sample_period;
          return vessel.derivative(s, rudder, EnvironmentSample{0.2 * std::sin(0.1 * time)}, time);
        },
        x, sample_period);
  }
  const double final_y = std::abs(x.y);
  std::printf("final |y| = %.4f m; %ld samples ignored\n", final_y, ignored);
  return final_y < 1.0 && ignored == 50 ? 0 : 1;  // the example doubles as a smoke test in CI
}
