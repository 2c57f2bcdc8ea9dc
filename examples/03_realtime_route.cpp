// Example 3: follow a waypoint route in a real-time loop.
//
// What an autopilot on a USV does each sample: read the navigation solution, find the path
// frame of the active leg or fillet, switch to the next segment once the switching function
// says the vessel has passed into it, run the controller one sample, send the rudder command.
// The route (guidance/waypoint_route.hpp, model.md M26-M28) and the controller are set up once
// (validation and every allocation happen there); the loop itself is noexcept calls only.
//
// The controller runs digitally at 10 Hz (Sampled<FdoTlc>: the continuous-time law advanced
// one sample period per update, control/sampled.hpp); between samples the command is held and
// a stand-in "vessel" (the library's Nomoto plant with the paper's case-2 uncertainty, RK4 at
// 100 Hz, behind a 35 deg, 10 deg/s steering machine) plays the real ship. The switching here
// is tested once a sample, as an autopilot can: the simulator (`trackline run`) locates each
// switch inside its step instead, so its tracks differ from this loop's by up to one sample's
// travel (0.5 m at 5 m/s) at each switch.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/sampled.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/rudder.hpp"

int main() {
  using namespace trackline;
  const NomotoParams vessel_params;  // the paper's LanXin USV, U = 5 m/s
  const Nomoto vessel(vessel_params);

  // A survey pattern (north, east) [m]: two long legs joined by a short one, the corners
  // rounded by fillets of 40 m (the route ends on the normal through the last waypoint).
  WaypointRoutePath route_params;
  route_params.points = {{0.0, 0.0}, {600.0, 0.0}, {600.0, 150.0}, {0.0, 150.0}};
  route_params.turn_radius = 40.0;
  WaypointRoute route(route_params);  // validates: throws ParameterError naming the bad key

  FdoTlcParams params;               // paper defaults (docs/reproduction.md)
  params.tlc.model = vessel_params;  // design model = vessel
  Sampled<FdoTlc> controller(params);

  constexpr double control_period = 0.1;                    // [s], 10 Hz autopilot
  constexpr int substeps = 10;                              // plant steps per control period (100 Hz)
  constexpr double plant_step = control_period / substeps;  // [s]
  constexpr long max_samples = 10 * 600;                    // 600 s at most
  constexpr double deg = std::numbers::pi / 180.0;
  const RudderLimits steering_machine{35.0 * deg, 10.0 * deg};  // [rad], [rad/s]

  VesselState x{-50.0, 20.0, 0.0, 0.0};  // x north [m], y east [m], psi [rad], r [rad/s]
  double rudder = 0.0;                   // applied by the steering machine [rad]
  double rudder_command = 0.0;           // the controller's, held between samples [rad]
  double worst_cross_track = 0.0;        // max |y_e| after the first leg's approach [m]
  long sample = 0;
  for (; sample < max_samples; ++sample) {
    const double t = static_cast<double>(sample) * control_period;  // time as n h
    const Pose pose = vessel.pose(x);
    // Switching (M27): the active segment is left once its switching function is >= 0. A
    // sample may pass two switches when a fillet is shorter than one sample's travel.
    while (route.switching_function(pose) >= 0.0) {
      route.advance();
      std::printf("t = %6.1f s   segment %zu of %zu (%s)\n", t, route.active_segment() + 1, route.segment_count(),
                  route.is_arc(route.active_segment()) ? "fillet" : "leg");
    }
    // The route's end (M39): on the last segment, past the normal through the last waypoint.
    if (route.active_segment() + 1 == route.segment_count() && route.end_function(pose) >= 0.0) break;
    const Measurement m = measure(pose, route.frame(pose));
    if (route.active_segment() > 0) worst_cross_track = std::max(worst_cross_track, std::abs(m.cross_track));
    const ControlOutput out = controller.update(m, control_period, rudder);
    rudder_command = out.rudder;  // a refused measurement holds the last valid command
    for (int k = 0; k < substeps; ++k) {
      const double t0 = t + static_cast<double>(k) * plant_step;
      rudder = steering_machine.apply(rudder_command, rudder, plant_step);
      x = rk4_step(
          [&](double fraction, const VesselState& s) {
            const double time = t0 + fraction * plant_step;
            return vessel.derivative(s, rudder, EnvironmentSample{0.2 * std::sin(0.1 * time)}, time);
          },
          x, plant_step);
    }
  }
  const double end_time = static_cast<double>(sample) * control_period;
  std::printf("route ended at t = %.1f s; max |y_e| after the first leg = %.3f m\n", end_time, worst_cross_track);
  // The example doubles as a smoke test in CI: the route is finished (every segment passed)
  // within the time, and the vessel stayed within a few metres of it at the fillets.
  const bool finished = sample < max_samples && route.active_segment() + 1 == route.segment_count();
  return finished && worst_cross_track < 5.0 ? 0 : 1;
}
