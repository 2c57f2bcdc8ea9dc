// Runs one paper case-3 simulation of a given controller, step, duration, path and vessel, for
// instruction counting under valgrind --tool=callgrind (bench/callgrind-steps.sh): the
// difference between two durations divided by the difference in steps is the cost of one
// closed-loop step.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

std::optional<trackline::VesselType> parse_vessel(std::string_view name) {
  for (trackline::VesselType type : trackline::all_vessel_types)
    if (trackline::to_string(type) == name) return type;
  return std::nullopt;
}

/// Puts a ship in place of the paper's vessel, with the controller set up for it as in
/// tests/unit/test_vessel_types.cpp: a Nomoto design model of the order of the ship's zig-zag
/// fit (K = 0.055 1/s, T = 28 s, alpha = 0, at the ship's speed [m/s]), the stabiliser slowed
/// to omega_n = 0.1 rad/s and an LOS lookahead of two ship lengths [m]. The sea (case 3's two
/// sines), the initial state and the path stay the paper's, so that only the vessel differs.
void use_ship(trackline::Scenario& s, trackline::VesselType type) {
  const bool mariner = type == trackline::vessel_type_of<trackline::Mariner>;
  s.vessel.type = type;
  s.controller_model_from_vessel = false;
  s.controller.tlc.model = {0.055, 28.0, 0.0, mariner ? 7.7175 : 7.33};
  s.controller.tlc.omega_n = 0.1;
  s.controller.los.lookahead = 2.0 * (mariner ? trackline::Mariner::length : trackline::Container::length);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 6) {
    std::fprintf(stderr, "usage: %s CONTROLLER STEP_S DURATION_S [line|route] [nomoto|mariner|container]\n", argv[0]);
    return 64;
  }
  const auto type = trackline::parse_controller_type(argv[1]);
  if (!type) return 64;
  trackline::Scenario s = trackline::paper::case_scenario(3, *type);
  s.simulation.step = std::strtod(argv[2], nullptr);
  s.simulation.duration = std::strtod(argv[3], nullptr);
  const std::string path = argc >= 5 ? argv[4] : "line";
  if (path == "route") {
    // A lawn-mower route whose first leg is the paper's line: 1.5 km legs 300 m apart, 60 m
    // fillets (docs/performance.md, "Routes").
    s.path.type = trackline::path_type_of<trackline::WaypointRoute>;
    s.path.of<trackline::WaypointRoute>().points = {{0, 0}, {1500, 0}, {1500, 300}, {0, 300}, {0, 600}, {1500, 600}};
    s.path.of<trackline::WaypointRoute>().turn_radius = 60.0;
  } else if (path != "line") {
    return 64;
  }
  const auto vessel = parse_vessel(argc == 6 ? argv[5] : "nomoto");
  if (!vessel) return 64;
  if (*vessel != trackline::vessel_type_of<trackline::Nomoto>) use_ship(s, *vessel);
  const trackline::RunResult r = trackline::simulate(s);
  std::printf("%s %s steps=%lld switches=%lld itae_we=%.17g\n", argv[1], trackline::to_string(*vessel).data(),
              static_cast<long long>(r.steps), static_cast<long long>(r.path_switches), r.metrics.itae_we);
  return 0;
}
