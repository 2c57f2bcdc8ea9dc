// The test-only parts' out-of-line members (tests/parts/test_parts.hpp).
#include "test_parts.hpp"

#include "trackline/core/error.hpp"
#include "trackline/plant/nomoto.hpp"

namespace trackline {

TestBoat::State TestBoat::initial_state(const VesselState& start) const noexcept {
  return {start.x, start.y, start.psi, start.r};
}

PathSketch EastLine::sketch(const EastLineParams& params, const TrackReach& tracks) {
  double west = 0.0, east = 100.0;
  if (!tracks.plane.empty()) {
    west = tracks.plane.min_y - 10.0;
    east = tracks.plane.max_y + 10.0;
  }
  PathSketch sketch;
  sketch.title = "east line at x = " + format_number(params.north_offset) + " m";
  sketch.lines.push_back({{params.north_offset, west}, {params.north_offset, east}});
  return sketch;
}

TestSteering::TestSteering(const Validated<TestSteeringParams>& params)
    : guidance_gain_(params->tlc.k),
      proportional_(params->tlc.omega_n * params->tlc.omega_n * params->tlc.model.T / params->tlc.model.K),
      derivative_(2.0 * params->tlc.zeta * params->tlc.omega_n * params->tlc.model.T / params->tlc.model.K) {}

StepBound TestSteering::step_bound(const TestSteeringParams& params) noexcept {
  return real_pole_bound(2.0 * params.tlc.zeta * params.tlc.omega_n, "the test steering's closed-loop pole");
}

}  // namespace trackline
