#pragma once
// The plant of a scenario's Nomoto vessel on its line, for the tests that run the template
// simulate() directly on the paper's setting (the library builds a plant of any registered
// vessel and path with make_plant(scenario, vessel, path)).

#include "trackline/sim/assembly.hpp"

namespace trackline::test {

using LinePlant = Plant<Nomoto, StraightLine>;

/// The plant of `scenario` with its Nomoto parameters and its line's (validates both).
[[nodiscard]] inline LinePlant line_plant(const Scenario& scenario) {
  return make_plant(scenario, Nomoto(scenario.vessel.of<Nomoto>()), StraightLine(scenario.path.of<StraightLine>()));
}

}  // namespace trackline::test
