// Many scenarios at once (sim/scenario.hpp, simulate_batch): the cases of one structure (vessel,
// path and controller types) in the lanes of sim/batch.hpp, every other case through
// simulate(scenario); each result the bytes simulate(scenario) gives its case.
#include "trackline/sim/batch.hpp"

#include <cstddef>
#include <optional>
#include <vector>

#include "trackline/sim/assembly.hpp"
#include "trackline/sim/scenario.hpp"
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

/// The cases `group` of `scenarios` (one structure V, P, C) through the batch engine.
template <class V, class P, class C>
void run_in_lanes(std::span<const Validated<Scenario>* const> scenarios, std::span<const std::size_t> group,
                  std::span<RunResult> results, std::size_t lanes) {
  std::vector<Plant<V, P>> plants;
  std::vector<C> controllers;
  std::vector<BatchCase<V, P, C>> cases;
  plants.reserve(group.size());
  controllers.reserve(group.size());
  cases.reserve(group.size());
  for (const std::size_t i : group) {
    const Validated<Scenario>& checked = *scenarios[i];
    const Scenario& s = *checked;
    const V vessel = make_vessel_of<V>(part_of(checked, s.vessel));
    plants.push_back(make_plant(checked, vessel, std::get<P>(make_path(part_of(checked, s.path)))));
    controllers.push_back(std::get<C>(make_controller(part_of(checked, s.resolved_controller()))));
    cases.push_back({&plants.back(), &controllers.back(), initial_state_of(vessel, s.initial), s.simulation});
  }
  std::vector<RunResult> out(group.size());
  simulate_batch<V, P, C>(cases, out, lanes);
  for (std::size_t j = 0; j < group.size(); ++j) results[group[j]] = out[j];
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
  for (const std::vector<std::size_t>& group : groups) {
    const Scenario& first = **scenarios[group.front()];
    first.vessel.visit_type([&]<class V>(std::type_identity<V>) {
      first.path.visit_type([&]<class P>(std::type_identity<P>) {
        visit_controller_type(first.controller.type, [&]<class C>(std::type_identity<C>) {
          if constexpr (lane_structure<V, P, C>) {
            if (group.size() >= 2) return run_in_lanes<V, P, C>(scenarios, group, results, lanes);
          }
          for (const std::size_t i : group) results[i] = simulate(*scenarios[i]);
        });
      });
    });
  }
  for (const RunResult& r : results)
    if (r.stopped) throw RunStopped();
  return results;
}

}  // namespace trackline
