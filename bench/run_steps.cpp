// Runs one paper case-3 simulation of a given controller, step and duration, for instruction
// counting under valgrind --tool=callgrind (bench/callgrind-steps.sh): the difference between
// two durations divided by the difference in steps is the cost of one closed-loop step.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s CONTROLLER STEP_S DURATION_S [line|route]\n", argv[0]);
    return 64;
  }
  const auto type = trackline::parse_controller_type(argv[1]);
  if (!type) return 64;
  trackline::Scenario s = trackline::paper::case_scenario(3, *type);
  s.simulation.step = std::strtod(argv[2], nullptr);
  s.simulation.duration = std::strtod(argv[3], nullptr);
  if (argc == 5 && std::string(argv[4]) == "route") {
    // A lawn-mower route whose first leg is the paper's line: 1.5 km legs 300 m apart, 60 m
    // fillets (docs/performance.md, "Routes").
    s.path.type = trackline::PathType::waypoints;
    s.path.waypoints.points = {{0, 0}, {1500, 0}, {1500, 300}, {0, 300}, {0, 600}, {1500, 600}};
    s.path.waypoints.turn_radius = 60.0;
  } else if (argc == 5 && std::string(argv[4]) != "line") {
    return 64;
  }
  const trackline::RunResult r = trackline::simulate(s);
  std::printf("%s steps=%lld switches=%lld itae_we=%.17g\n", argv[1], static_cast<long long>(r.steps),
              static_cast<long long>(r.path_switches), r.metrics.itae_we);
  return 0;
}
