// Runs one paper case-3 simulation of a given controller, step and duration, for instruction
// counting under valgrind --tool=callgrind (bench/callgrind-steps.sh): the difference between
// two durations divided by the difference in steps is the cost of one closed-loop step.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/runner.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s tlc|ndo-tlc|fdo-tlc STEP_S DURATION_S\n", argv[0]);
    return 64;
  }
  const auto type = trackline::parse_controller_type(argv[1]);
  if (!type) return 64;
  trackline::Scenario s = trackline::paper::case_scenario(3, *type);
  s.simulation.step = std::strtod(argv[2], nullptr);
  s.simulation.duration = std::strtod(argv[3], nullptr);
  const trackline::RunResult r = trackline::simulate(s);
  std::printf("%s steps=%lld itae_we=%.17g\n", argv[1], static_cast<long long>(r.steps), r.metrics.itae_we);
  return 0;
}
