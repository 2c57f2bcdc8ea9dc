#pragma once
// A scenario's run with every step recorded: the samples of simulate(const Scenario&).

#include <vector>

#include "trackline/sim/assembly.hpp"

namespace trackline::test {

/// Every step's sample of `scenario`'s run; its result in `*result` if given.
inline std::vector<Sample> recorded_run(const Scenario& scenario, RunResult* result = nullptr) {
  std::vector<Sample> samples;
  const RunResult r = simulate(scenario, [&](const Sample& x) { samples.push_back(x); }, 1);
  if (result != nullptr) *result = r;
  return samples;
}

}  // namespace trackline::test
