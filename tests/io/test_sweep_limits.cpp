// Arithmetic that cannot wrap and one key, one meaning (docs/reliability.md, section 13): the
// shard count and the sweep sizes are capped at documented limits that keep a sweep's rows
// in memory, no index computation wraps, and every spelling of a key path is one key in
// --set, set, grid and draws.
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "support/sweep_specs.hpp"
#include "trackline/output/json.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace test_sweep_limits {

const std::filesystem::path kFixtures = test::cli_fixtures();
using test::spec_error;
using test::spec_from;

/// A YAML flow list of `count` numbers 0.1, 0.1 + 1e-6, ...
std::string values(std::size_t count) {
  std::string list = "[";
  for (std::size_t i = 0; i < count; ++i) list += (i ? ", " : "") + std::to_string(0.1 + 1e-6 * static_cast<double>(i));
  return list + "]";
}

// ---- shards and sizes ------------------------------------------------------------------------

TEST(SweepLimits, TheDocumentedNumbers) {
  // docs/sweep.md, "Limits", states these.
  EXPECT_EQ(max_sweep_cases, 500'000u);
  EXPECT_EQ(max_sweep_shards, 500'000u);
  EXPECT_EQ(max_sweep_runs(0), 500'000u);
  EXPECT_EQ(max_sweep_runs(4), 428'571u);
  // A key count whose cost would overflow is capped, not wrapped, to one run.
  EXPECT_EQ(max_sweep_runs(std::numeric_limits<std::size_t>::max()), 1u);
}

TEST(SweepLimits, ShardCountIsCappedSoNoIndexWraps) {
  EXPECT_FALSE(parse_shard("2/18446744073709551615"));
  EXPECT_FALSE(parse_shard("2/18446744073709551616"));  // beyond size_t: not a number at all
  EXPECT_FALSE(parse_shard("0/" + std::to_string(max_sweep_shards + 1)));
  EXPECT_EQ(parse_shard("499999/" + std::to_string(max_sweep_shards)), (Shard{499'999, max_sweep_shards}));
}

TEST(SweepLimits, RunSweepStepsThroughAShardWithoutWrapping) {
  const SweepSpec spec =
      spec_from("controllers: [tlc]\nset: {simulation.duration: 0.5}\ngrid: {vessel.T: [0.3, 0.4, 0.5]}\n");
  ASSERT_EQ(spec.case_count(), 3u);
  // parse_shard refuses such an N; run_sweep, given one, still runs only shard K's cases
  // (before, i += N wrapped round below the case count and ran cases 1 and 0 as well).
  const std::vector<CaseRow> rows = run_sweep(spec, Shard{2, std::numeric_limits<std::size_t>::max()}, 1);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].case_index, 2u);
  const std::vector<CaseRow> first = run_sweep(spec, Shard{0, std::numeric_limits<std::size_t>::max() - 1}, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].case_index, 0u);
}

TEST(SweepLimits, ACaseCountThatWouldWrapIsTheLargestNotASmallOne) {
  SweepSpec spec = spec_from("grid: {vessel.T: [0.3, 0.4]}\n");
  // Built by hand past parse_sweep_spec's limit: 2^33 x 2^33 values would wrap to 0.
  spec.parameters.front().values.resize(2);
  SweepSpec huge = spec;
  huge.parameters.push_back(spec.parameters.front());
  huge.parameters[0].values.resize(std::size_t{1} << 17);
  huge.parameters[1].values.resize(std::size_t{1} << 17);
  huge.parameters.push_back(huge.parameters[0]);
  huge.parameters.push_back(huge.parameters[0]);
  EXPECT_EQ(huge.case_count(), std::numeric_limits<std::size_t>::max());  // 2^68 cases
  EXPECT_THROW((void)run_sweep(huge, Shard{}, 1), std::length_error);
}

TEST(SweepLimits, GridAndMonteCarloSizesBeyondTheLimitsAreRefused) {
  // The 1e9-case grid that ran out of memory: refused at the key that passes the limit.
  EXPECT_EQ(spec_error("grid:\n  vessel.T: " + values(1000) + "\n  vessel.K: " + values(1000) +
                       "\n  controller.k: " + values(1000) + "\n"),
            "spec.yaml:4:3: grid.vessel.K: the grid has more than 500000 cases (the limit that keeps a sweep's rows "
            "within 3 GB of memory, docs/sweep.md)");
  // Within max_sweep_cases but not within the runs its controllers and keys may have.
  EXPECT_EQ(spec_error("controllers: [tlc, fdo-tlc]\ngrid:\n  vessel.T: " + values(500) +
                       "\n  vessel.K: " + values(500) + "\n"),
            "spec.yaml:5:3: grid.vessel.K: 250000 cases x 2 controllers exceed the limit of 461538 runs for a sweep "
            "of 2 keys (its rows must fit in 3 GB of memory, docs/sweep.md)");
  EXPECT_EQ(spec_error("monte_carlo: {seed: 1, cases: 1e18, draws: {vessel.T: {uniform: [0.3, 0.4]}}}\n"),
            "spec.yaml:2:31: monte_carlo.cases: expected a whole number from 1 to 500000, got '1e18'");
  EXPECT_EQ(spec_error("controllers: [tlc, fdo-tlc]\nmonte_carlo: {seed: 1, cases: 300000, draws: {vessel.T: {uniform: "
                       "[0.3, 0.4]}}}\n"),
            "spec.yaml:3:24: monte_carlo.cases: 300000 cases x 2 controllers exceed the limit of 480000 runs for a "
            "sweep of 1 key (its rows must fit in 3 GB of memory, docs/sweep.md)");
  // The limits themselves are accepted.
  EXPECT_EQ(spec_from("controllers: [tlc]\nmonte_carlo: {seed: 1, cases: 480000, draws: {vessel.T: {uniform: "
                      "[0.3, 0.4]}}}\n")
                .case_count(),
            480'000u);
  EXPECT_EQ(spec_from("controllers: [tlc]\ngrid:\n  vessel.T: " + values(666) + "\n  vessel.K: " + values(666) + "\n")
                .case_count(),
            443'556u);
}

TEST(SweepLimits, MergeRefusesARowOutsideTheSweep) {
  // merge_sweep_parts indexes its slots by case x controller: a row of a case past the end,
  // or of a controller not in the sweep, must be refused, not written into another slot.
  const SweepInfo info{"0123456789abcdef", "9.9.9", 2, {ControllerType::tlc}, {"vessel.K"}, Shard{0, 1}};
  const auto error = [&](std::size_t case_index, ControllerType controller) {
    CaseRow first, row;
    first.case_index = 0;
    first.controller = ControllerType::tlc;
    row.case_index = case_index;
    row.controller = controller;
    try {
      (void)merge_sweep_parts({SweepPart{"a", info, {first, row}}});
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(1, ControllerType::tlc), "");
  EXPECT_EQ(error(2, ControllerType::tlc), "merge: a has case 2 with tlc, which is not in the sweep of 2 cases");
  EXPECT_EQ(error(0, ControllerType::fdo_tlc),
            "merge: a has case 0 with fdo-tlc, which is not in the sweep of 2 cases");
}

TEST(SweepLimits, MergeRefusesShardFilesBeyondTheLimits) {
  const auto error = [](const Json& j) {
    try {
      (void)parse_shard_json(j.dump(), "s.json");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const SweepInfo info{"0123456789abcdef", "9.9.9",    10, {ControllerType::tlc, ControllerType::fdo_tlc},
                       {"vessel.K"},       Shard{0, 1}};
  EXPECT_EQ(error(shard_json(info, 20)), "");
  Json j = shard_json(info, 20);
  j["shards"] = 18446744073709551615u;
  // At most one shard a case (and so at most max_sweep_shards): a wrapped N is refused.
  EXPECT_EQ(error(j), "s.json: shards: expected a whole number from 0 to 10, got 18446744073709551615");
  j = shard_json(info, 20);
  j["cases"] = 300000;  // x 2 controllers
  EXPECT_EQ(error(j),
            "s.json: cases: 300000 cases x 2 controllers exceed the limit of 480000 runs for a sweep of 1 key");
}

// ---- key paths ------------------------------------------------------------------------------

TEST(KeyPaths, EverySpellingOfAKeyIsOneSpelling) {
  EXPECT_EQ(canonical_key_path("disturbance.sine[00].amplitude"), "disturbance.sine[0].amplitude");
  EXPECT_EQ(canonical_key_path(" disturbance . sine [ 007 ] . amplitude "), "disturbance.sine[7].amplitude");
  EXPECT_EQ(canonical_key_path("vessel.T"), "vessel.T");
  for (const char* bad : {"vessel..T", "sine[].a", "sine[-1].a", "sine[1", "[0].a", "sine[0x1].a", "a[0].b[1].c", ""})
    EXPECT_THROW((void)canonical_key_path(bad), ScenarioError) << bad;
}

TEST(KeyPaths, SetOverridesOfOneKeyInTwoSpellingsSetOneKey) {
  const std::string text = "name: k\ndisturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1, phase: 0}\n";
  const Scenario a = parse_scenario(text, "s.yaml", {"disturbance.sine[00].amplitude=0.4"}).scenario;
  const Scenario b = parse_scenario(text, "s.yaml", {"disturbance . sine[0] .amplitude=0.4"}).scenario;
  ASSERT_EQ(a.disturbance.sine.size(), 1u);
  EXPECT_EQ(a.disturbance.sine[0].amplitude, 0.4);
  EXPECT_EQ(b.disturbance.sine[0].amplitude, 0.4);
  // Applied in order, as one key: the later spelling wins as the later same spelling would.
  const Scenario c =
      parse_scenario(text, "s.yaml", {"disturbance.sine[0].amplitude=0.4", "disturbance.sine[000].amplitude=0.5"})
          .scenario;
  EXPECT_EQ(c.disturbance.sine[0].amplitude, 0.5);
}

TEST(KeyPaths, TheSweepNamesEachKeyByItsOneSpelling) {
  const SweepSpec spec = spec_from("grid: {\"disturbance.sine [01] . amplitude\": [0.1, 0.2]}\n");
  ASSERT_EQ(spec.parameters.size(), 1u);
  EXPECT_EQ(spec.parameters[0].key_path, "disturbance.sine[1].amplitude");
  const SweepSpec drawn =
      spec_from("monte_carlo: {seed: 1, cases: 2, draws: {\"vessel . T\": {uniform: [0.3, 0.4]}}}\n");
  EXPECT_EQ(drawn.parameters[0].key_path, "vessel.T");
  const SweepSpec set = spec_from("set: {\"disturbance.sine[01].amplitude\": 0.7}\ngrid: {vessel.T: [0.3]}\n");
  EXPECT_EQ(set.overrides, std::vector<std::string>{"disturbance.sine[1].amplitude=0.7"});
}

TEST(KeyPaths, TwoSpellingsOrOverlappingKeysAreRefused) {
  // The report: both spellings varied, and cases.csv listed values that never ran.
  EXPECT_EQ(spec_error("grid:\n  disturbance.sine[00].amplitude: [0.1, 0.2]\n  disturbance.sine[0].amplitude: [0.3]\n"),
            "spec.yaml:4:3: grid.disturbance.sine[0].amplitude: 'disturbance.sine[0].amplitude' and "
            "grid.disturbance.sine[00].amplitude (line 3) are two spellings of one key, "
            "disturbance.sine[0].amplitude: give it once");
  // A nested set and a dotted grid key.
  EXPECT_EQ(spec_error("set: {controller: {k: 1}}\ngrid: {controller.k: [0.5, 1]}\n"),
            "spec.yaml:3:8: grid.controller.k: is also given in set (line 2)");
  // A key set after a key within it would replace that one whole: refused.
  EXPECT_EQ(spec_error("set:\n  'disturbance.sine[0].amplitude': 0.3\n"
                       "  disturbance.sine: [{amplitude: 0.1, frequency: 0.1, phase: 0}]\ngrid: {vessel.T: [0.3]}\n"),
            "spec.yaml:4:3: set.disturbance.sine: contains set.disturbance.sine[0].amplitude (line 3), which it would "
            "override (given later, the outer key replaces it whole): give the outer key first, or one of them");
  // The other way round, or a list set whole and an item of it varied, refines what was set.
  EXPECT_EQ(spec_error("set: {disturbance.sine: [{amplitude: 0.1, frequency: 0.1, phase: 0}]}\n"
                       "grid: {'disturbance.sine[0].amplitude': [0.5, 1]}\n"),
            "");
  // Two spellings in set itself.
  EXPECT_NE(spec_error("set: {vessel.T: 0.3, \"vessel . T\": 0.4}\ngrid: {vessel.K: [0.5]}\n")
                .find("are two spellings of one key, vessel.T: give it once"),
            std::string::npos);
  // Distinct keys that share a prefix are not an overlap.
  EXPECT_EQ(spec_error("set: {'disturbance.sine[0].amplitude': 0.1}\ngrid: {'disturbance.sine[1].amplitude': [0.5]}\n"),
            "");
}

}  // namespace test_sweep_limits
}  // namespace trackline::io
