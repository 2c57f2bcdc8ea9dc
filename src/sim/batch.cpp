// Many scenarios at once (sim/scenario.hpp, simulate_batch): the cases of one structure (vessel,
// path and controller types) in the lanes of sim/batch.hpp, every other case through
// simulate(scenario); each result the bytes simulate(scenario) gives its case. The groups of
// each vessel model run in that model's unit (src/sim/batch_vessel.hpp).
#include <cstddef>
#include <vector>

#include "batch_vessel.hpp"
#include "trackline/sim/stop.hpp"

namespace trackline {
namespace {

/// What must be alike for cases to share lanes: the vessel, path and controller types.
struct Structure {
  std::size_t vessel;
  std::size_t path;
  std::size_t controller;
  bool operator==(const Structure&) const = default;
};

[[nodiscard]] Structure structure_of(const Scenario& s) {
  return {s.vessel.type.index(), s.path.type.index(), s.controller.type.index()};
}

}  // namespace

std::vector<RunResult> simulate_batch(std::span<const Validated<Scenario>* const> scenarios, std::size_t lanes) {
  std::vector<RunResult> results(scenarios.size());
  // The groups, in the order of their first case (the order changes no result).
  std::vector<Structure> keys;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = **scenarios[i];
    // A run cut at the route's end is run twice by simulate() (run_until_stop): scalar.
    if (lanes == 1 || s.simulation.stop != RunEnd::duration) {
      results[i] = simulate(*scenarios[i]);
      continue;
    }
    const Structure key = structure_of(s);
    std::size_t g = 0;
    while (g < keys.size() && !(keys[g] == key)) ++g;
    if (g == keys.size()) {
      keys.push_back(key);
      groups.emplace_back();
    }
    groups[g].push_back(i);
  }
  for (const std::vector<std::size_t>& group : groups)
    (**scenarios[group.front()]).vessel.visit_type([&]<class V>(std::type_identity<V>) {
      detail::simulate_batch_group<Vessels::index_of<V>()>(scenarios, group, results, lanes);
    });
  for (const RunResult& r : results)
    if (r.stopped) throw RunStopped();
  return results;
}

}  // namespace trackline
