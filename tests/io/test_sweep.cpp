// Batch studies (study/sweep.hpp, docs/sweep.md): grid order, spec parsing, rows.json
// round trips, merging shards, and a small real sweep whose rows do not depend on the thread
// count or the sharding. The random numbers are tested in test_random.cpp, the statistics in
// test_statistics.cpp.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "support/sweep_specs.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace test_sweep {

const std::filesystem::path kFixtures = test::cli_fixtures();
using test::spec_error;
using test::spec_from;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// ---- the spec -----------------------------------------------------------------------------

TEST(SweepSpec, GridExpandsWithTheLastKeyFastest) {
  const SweepSpec spec = spec_from(
      "controllers: [tlc, fdo-tlc]\n"
      "grid:\n"
      "  vessel.K: [0.5, 0.7]\n"
      "  controller.sold_start: [output, command]\n"
      "  disturbance.sine[0].amplitude: [0, 0.1, 0.2]\n");
  ASSERT_EQ(spec.case_count(), 12u);
  EXPECT_EQ(spec.key_paths(),
            (std::vector<std::string>{"vessel.K", "controller.sold_start", "disturbance.sine[0].amplitude"}));
  std::size_t i = 0;
  for (double k : {0.5, 0.7})
    for (const char* start : {"output", "command"})
      for (double a : {0.0, 0.1, 0.2}) {
        const std::vector<SweepValue> v = spec.case_values(i++);
        EXPECT_EQ(std::get<double>(v[0]), k);
        EXPECT_EQ(std::get<std::string>(v[1]), start);
        EXPECT_EQ(std::get<double>(v[2]), a);
      }
  EXPECT_THROW((void)spec.case_values(12), std::out_of_range);
  EXPECT_EQ(spec.case_overrides(5, ControllerType::tlc),
            (std::vector<std::string>{"vessel.K=0.5", "controller.sold_start=\"command\"",
                                      "disturbance.sine[0].amplitude=0.2", "controller.type=tlc"}));
  EXPECT_EQ(spec_from("grid: {}\n").case_count(), 1u);
}

TEST(SweepSpec, MonteCarloResolvesRelativeFormsAndDrawsPerCase) {
  const SweepSpec spec = spec_from(
      "controllers: [tlc, ndo-tlc, fdo-tlc]\n"
      "monte_carlo:\n"
      "  seed: 7\n"
      "  cases: 12\n"
      "  draws:\n"
      "    vessel.K: {uniform_relative: 0.3}\n"
      "    vessel.T: {normal: {mean: 0.332, std: 0.03}}\n"
      "    disturbance.sine[1].amplitude: {uniform: [0.1, 0.5]}\n"
      "    initial.y: {normal_relative: 0.1}\n");
  ASSERT_EQ(spec.case_count(), 12u);
  ASSERT_EQ(spec.parameters.size(), 4u);
  const Distribution& k = spec.parameters[0].distribution;
  EXPECT_EQ(k.kind, Distribution::Kind::uniform);
  EXPECT_EQ(k.a, 0.707 - 0.3 * 0.707);
  EXPECT_EQ(k.b, 0.707 + 0.3 * 0.707);
  const Distribution& y = spec.parameters[3].distribution;
  EXPECT_EQ(y.kind, Distribution::Kind::normal);
  EXPECT_EQ(y.a, 300.0);
  EXPECT_EQ(y.b, 30.0);
  // Case 0 from the Python reference: the values, and the override text of each.
  const std::vector<SweepValue> v = spec.case_values(0);
  EXPECT_EQ(bits(std::get<double>(v[0])), bits(0.6309966497680212));
  EXPECT_EQ(bits(std::get<double>(v[1])), bits(0.3050790822665064));
  EXPECT_EQ(bits(std::get<double>(v[2])), bits(0.15646153605566063));
  EXPECT_EQ(spec.case_overrides(0, ControllerType::ndo_tlc)[0], "vessel.K=0.6309966497680212");
  // A case's values do not depend on which cases were drawn before it.
  EXPECT_EQ(spec.case_values(11), spec.case_values(11));
  EXPECT_NE(spec.case_values(1), spec.case_values(2));
  EXPECT_EQ(spec.hash.size(), 16u);
  EXPECT_NE(spec.hash,
            spec_from("monte_carlo: {seed: 8, cases: 12, draws: {vessel.K: {uniform_relative: 0.3}}}\n").hash);
}

TEST(SweepSpec, SetOverridesComeFirstAndDefaultControllerIsTheBases) {
  const SweepSpec spec = spec_from(
      "set:\n"
      "  simulation.duration: 5\n"
      "  'disturbance.sine': [{amplitude: 0.4, frequency: 0.2}]\n"
      "  name: \"run #2\"\n"
      "monte_carlo: {seed: 1, cases: 2, draws: {'disturbance.sine[0].amplitude': {uniform_relative: 0.5}}}\n");
  EXPECT_EQ(spec.controllers, std::vector<ControllerType>{ControllerType::fdo_tlc});
  EXPECT_EQ(spec.overrides,
            (std::vector<std::string>{"simulation.duration=5", "disturbance.sine=[{amplitude: 0.4, frequency: 0.2}]",
                                      "name=\"run #2\""}));
  // Relative to the value after `set`.
  EXPECT_EQ(spec.parameters[0].distribution.a, 0.2);
  EXPECT_EQ(spec.parameters[0].distribution.b, 0.4 + 0.5 * 0.4);
  const LoadedScenario s =
      parse_scenario(spec.base_text, spec.base_file.string(), spec.case_overrides(1, ControllerType::tlc));
  EXPECT_EQ(s.scenario.name, "run #2");
  EXPECT_EQ(s.scenario.simulation.duration, 5.0);
  EXPECT_EQ(s.scenario.controller.type, ControllerType::tlc);
  EXPECT_EQ(s.scenario.disturbance.sine.size(), 1u);
}

TEST(SweepSpec, NotesThatAnOmittedDesignModelFollowsAVariedVessel) {
  const SweepSpec spec = spec_from(
      "set: {controller.model: {}}\n"  // still given by sweep_base.yaml, so no note
      "grid: {vessel.K: [0.6]}\n");
  EXPECT_TRUE(spec.notes.empty());
  const SweepSpec follows = parse_sweep_spec("base: short.yaml\ngrid: {vessel.T: [0.3]}\n", "spec.yaml", kFixtures);
  ASSERT_EQ(follows.notes.size(), 1u);
  EXPECT_NE(follows.notes[0].find("the design model follows the vessel"), std::string::npos);
}

TEST(SweepSpec, ErrorsNameTheFilePositionAndKeyPath) {
  struct Case {
    const char* body;
    const char* message;
  };
  const Case cases[] = {
      {"controlers: [tlc]\ngrid: {}\n", "spec.yaml:2:1: controlers: unknown key (did you mean 'controllers'?)"},
      {"grid: {vessel.Kx: [1]}\n", "spec.yaml:2:8: grid.vessel.Kx: unknown key (did you mean 'K'?)"},
      {"grid: {vesel.K: [1]}\n", "spec.yaml:2:8: grid.vesel: unknown key (did you mean 'vessel'?)"},
      {"grid: {'disturbance.sine[2].amplitude': [1]}\n",
       "spec.yaml:2:8: grid.disturbance.sine[2]: index out of range: the list has 2 item(s)"},
      {"grid: {vessel: [1]}\n",
       "spec.yaml:2:8: grid.vessel: is a section, not a value: vary one of its keys (e.g. vessel.type)"},
      {"grid: {vessel.K: [\"0.7\"]}\n",
       "spec.yaml:2:19: grid.vessel.K[0]: expected a number, got the quoted string \"0.7\" (write numbers without "
       "quotes)"},
      {"grid: {vessel.K: []}\n", "spec.yaml:2:18: grid.vessel.K: the list is empty"},
      {"grid: {vessel.K: 0.7}\n", "spec.yaml:2:18: grid.vessel.K: expected a list, got '0.7'"},
      {"grid: {controller.sold_start: [outpt]}\n",
       "spec.yaml:2:32: grid.controller.sold_start: 'outpt' is not one of output, command (did you mean 'output'?)"},
      {"grid: {controller.type: [tlc]}\n",
       "spec.yaml:2:8: grid.controller.type: the controllers are given by 'controllers', not varied as a key"},
      {"controllers: [tlc, pid]\ngrid: {}\n",
       "spec.yaml:2:20: controllers[1]: 'pid' is not one of tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid, alos-pid"},
      {"controllers: [tlc, tlc]\ngrid: {}\n", "spec.yaml:2:20: controllers[1]: 'tlc' is given twice"},
      {"set: {vessel.T: fast}\ngrid: {}\n", "spec.yaml:2:7: set.vessel.T: expected a number, got 'fast'"},
      {"set: {vessel.T: -1}\ngrid: {}\n",
       "spec.yaml:2:7: set.vessel.T: -1 must be finite and > 0 and <= 10000 s (T < 0 is a course-unstable vessel and not supported: "
       "its yaw mode grows as exp(-t/T) whenever the rudder saturates)"},
      {"set: {vessel.K: 0.6}\ngrid: {vessel.K: [0.7]}\n",
       "spec.yaml:3:8: grid.vessel.K: is also given in set (line 2)"},
      {"set: {controller.type: tlc}\ngrid: {}\n",
       "spec.yaml:2:7: set.controller.type: the controllers are given by 'controllers', not set"},
      {"grid: {}\nmonte_carlo: {seed: 1, cases: 1, draws: {}}\n",
       "spec.yaml:3:1: monte_carlo: give either grid or monte_carlo, not both"},
      {"controllers: [tlc]\n", "spec.yaml:1:1: missing: grid or monte_carlo, the cases to run"},
      {"monte_carlo: {seed: -1, cases: 1, draws: {}}\n",
       "spec.yaml:2:21: monte_carlo.seed: expected a whole number from 0 to 18446744073709551615, got '-1'"},
      {"monte_carlo: {seed: 1, cases: 0, draws: {}}\n",
       "spec.yaml:2:31: monte_carlo.cases: expected a whole number from 1 to 500000, got '0'"},
      {"monte_carlo: {seed: 1, draws: {}}\n", "spec.yaml:2:1: monte_carlo.cases: missing"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {name: {uniform: [0, 1]}}}\n",
       "spec.yaml:2:42: monte_carlo.draws.name: is not a number ('cli-sweep-base'): draw numbers only; a grid can list "
       "other values"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {vessel.K: {uniform: [1, 0]}}}\n",
       "spec.yaml:2:66: monte_carlo.draws.vessel.K.uniform: high 0 must be >= low 1"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {vessel.K: {normal: {mean: 1, std: -1}}}}\n",
       "spec.yaml:2:76: monte_carlo.draws.vessel.K.normal.std: -1 must be finite and >= 0"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {vessel.K: {normal: {mean: 1}}}}\n",
       "spec.yaml:2:61: monte_carlo.draws.vessel.K.normal.std: missing"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {vessel.K: {uniform: [0, 1], normal: {mean: 0, std: 1}}}}\n",
       "spec.yaml:2:52: monte_carlo.draws.vessel.K: expected exactly one of uniform, normal, uniform_relative, "
       "normal_relative, got 2"},
      {"monte_carlo: {seed: 1, cases: 2, draws: {vessel.K: {gauss: 1}}}\n",
       "spec.yaml:2:53: monte_carlo.draws.vessel.K.gauss: unknown key (valid keys here: uniform, normal, "
       "uniform_relative, normal_relative)"},
      {"grid: {vessel.K: [1]}\ngrid: {vessel.T: [1]}\n",
       "spec.yaml:3:1: grid: duplicate key (first given at line 2, column 1)"},
  };
  for (const Case& c : cases) EXPECT_EQ(spec_error(c.body), c.message) << c.body;
  EXPECT_EQ(
      [] {
        try {
          (void)parse_sweep_spec("", "empty.yaml", kFixtures);
        } catch (const ScenarioError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      "empty.yaml: empty sweep spec");
}

TEST(SweepSpec, AMissingBaseOrSpecIsAnInputError) {
  EXPECT_THROW((void)parse_sweep_spec("base: no_such_base.yaml\ngrid: {}\n", "spec.yaml", kFixtures), InputError);
  EXPECT_THROW((void)load_sweep_spec(kFixtures / "no_such_spec.yaml"), InputError);
}

TEST(SweepSpec, ShardSyntaxIsZeroBasedKOverN) {
  EXPECT_EQ(parse_shard("0/1"), (Shard{0, 1}));
  EXPECT_EQ(parse_shard("3/4"), (Shard{3, 4}));
  for (const char* bad : {"4/4", "1/0", "-1/3", "1", "a/2", "1/2/3", " 1/2", "1/2 ", "/2", "1/", "+1/2"})
    EXPECT_FALSE(parse_shard(bad)) << bad;
  const Shard s{1, 3};
  EXPECT_TRUE(s.contains(1) && s.contains(4) && !s.contains(0) && !s.contains(5));
}

// ---- results ------------------------------------------------------------------------------

/// Rows of `cases` cases with tlc and fdo-tlc, with awkward values and every status.
std::vector<CaseRow> made_up_rows(std::size_t cases) {
  std::vector<CaseRow> rows;
  for (std::size_t i = 0; i < cases; ++i)
    for (ControllerType c : {ControllerType::tlc, ControllerType::fdo_tlc}) {
      CaseRow row;
      row.case_index = i;
      row.controller = c;
      row.values = {std::to_string(0.1 * static_cast<double>(i)), "a, \"quoted\" text"};
      row.status = i % 4 == 3 ? CaseStatus::invalid : i % 4 == 2 ? CaseStatus::non_finite : CaseStatus::converged;
      for (std::size_t m = 0; m < row.metrics.size(); ++m)
        row.metrics[m] = row.status == CaseStatus::invalid ? std::nan("") : 1.0 / 3.0 * static_cast<double>(i + m + 1);
      if (row.status == CaseStatus::non_finite) row.metrics[3] = std::nan("");
      if (i == 1) row.metrics[4] = -std::numeric_limits<double>::infinity();
      row.steps = row.status == CaseStatus::invalid ? 0 : 2000;
      if (failed(row.status)) row.reason = "vessel.T: -0.1 must be finite and > 0, \"really\"\nsecond line";
      rows.push_back(row);
    }
  return rows;
}

/// Equal rows, with NaN equal to NaN.
void expect_same_rows(const std::vector<CaseRow>& a, const std::vector<CaseRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t r = 0; r < a.size(); ++r) {
    EXPECT_EQ(a[r].case_index, b[r].case_index);
    EXPECT_EQ(a[r].controller, b[r].controller);
    EXPECT_EQ(a[r].values, b[r].values);
    EXPECT_EQ(a[r].status, b[r].status);
    for (std::size_t m = 0; m < a[r].metrics.size(); ++m) EXPECT_EQ(bits(a[r].metrics[m]), bits(b[r].metrics[m]));
    EXPECT_EQ(a[r].steps, b[r].steps);
    EXPECT_EQ(a[r].reason, b[r].reason);
  }
}

const std::vector<std::string> kParameters{"vessel.K", "name"};

SweepInfo made_up_info(std::size_t cases, Shard shard = {}) {
  return SweepInfo{"0123456789abcdef", "9.9.9", cases, {ControllerType::tlc, ControllerType::fdo_tlc},
                   kParameters,        shard};
}

TEST(SweepResults, CasesCsvQuotesCellsAndLeavesInvalidMetricsEmpty) {
  const std::string text = cases_csv(kParameters, made_up_rows(6));
  EXPECT_NE(text.find(",\"a, \"\"quoted\"\" text\","), std::string::npos);
  EXPECT_NE(text.find("\n3,tlc,0.300000,\"a, \"\"quoted\"\" text\",invalid,,,,,,,,,,,,,,,,,,,,,,,,,\"vessel.T"),
            std::string::npos);
}

TEST(SweepResults, RowsJsonRoundTripsExactly) {
  const SweepInfo info = made_up_info(6);
  const std::vector<CaseRow> rows = made_up_rows(6);
  const std::string text = json_text(rows_json(info, rows));
  const std::vector<CaseRow> back = parse_rows_json(text, "rows.json", info);
  expect_same_rows(rows, back);
  // What merge writes from the rows read back is the CSV of the rows computed, byte for byte.
  EXPECT_EQ(cases_csv(kParameters, back), cases_csv(kParameters, rows));
  EXPECT_EQ(json_text(rows_json(info, back)), text);
  EXPECT_NE(text.find("\"final_abs_we\": \"-inf\""), std::string::npos);
  EXPECT_NE(text.find("\"final_abs_y\": null"), std::string::npos);
}

TEST(SweepResults, RowsJsonErrorsNameTheRowAndKey) {
  const SweepInfo info = made_up_info(2);
  const auto error = [&](const Json& j) {
    try {
      (void)parse_rows_json(j.dump(), "r.json", info);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Json good = rows_json(info, made_up_rows(2));
  EXPECT_EQ(error(good), "");
  EXPECT_NE(std::string([&] {
              try {
                (void)parse_rows_json("[", "r.json", info);
              } catch (const ScenarioError& e) {
                return std::string(e.what());
              }
              return std::string();
            }())
                .find("r.json:1:2: not valid JSON"),
            std::string::npos);
  Json j = good;
  j["rows"][1]["metrics"]["itae_y"] = "oops";
  EXPECT_EQ(error(j), "r.json: rows[1].metrics.itae_y: expected a number, null, \"inf\" or \"-inf\", got \"oops\"");
  j = good;
  j["rows"][0]["controller"] = "pid";
  EXPECT_EQ(error(j), "r.json: rows[0].controller: \"pid\" is not a controller");
  j = good;
  j["rows"][0]["reason"] = "why";
  EXPECT_EQ(error(j), "r.json: rows[0].reason: only a failed case has a reason");
  j = good;
  j["rows"][0]["values"].erase("name");
  EXPECT_EQ(error(j), "r.json: rows[0].values.name: missing");
  j = good;
  j["rows"][0]["extra"] = 1;
  EXPECT_EQ(error(j), "r.json: rows[0].extra: unknown key");
  j = good;
  j["spec_hash"] = "ffffffffffffffff";
  EXPECT_EQ(error(j), "r.json: spec_hash: expected 0123456789abcdef, the spec_hash of its shard.json");
}

TEST(SweepResults, SummaryLeavesFailedRowsOut) {
  const std::vector<CaseRow> rows = made_up_rows(8);
  const Json s = sweep_summary(made_up_info(8), rows);
  EXPECT_EQ(s["cases"], 8);
  const Json& tlc = s["controllers"]["tlc"];
  EXPECT_EQ(tlc["runs"], 8);
  EXPECT_EQ(tlc["failed"], 4);
  EXPECT_EQ(tlc["status"]["converged"], 4);
  EXPECT_EQ(tlc["status"]["non_finite"], 2);
  EXPECT_EQ(tlc["status"]["invalid"], 2);
  // itae_we of the converged cases 0, 1, 4, 5: (i + 1)/3.
  const Json& itae = tlc["metrics"]["itae_we"];
  EXPECT_EQ(itae["count"], 4);
  EXPECT_EQ(itae["min"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(itae["max"].get<double>(), 1.0 / 3.0 * 6.0);
  // final_abs_we of case 1 is -inf: not finite, so left out of its statistics.
  EXPECT_EQ(tlc["metrics"]["final_abs_we"]["count"], 3);
}

TEST(SweepResults, ShardJsonRoundTrips) {
  const SweepInfo info = made_up_info(10, Shard{2, 3});
  const auto [back, rows] = parse_shard_json(json_text(shard_json(info, 6)), "shard.json");
  EXPECT_EQ(back, info);
  EXPECT_EQ(rows, 6u);
  const auto error = [](const std::string& text) {
    try {
      (void)parse_shard_json(text, "s.json");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[").find("s.json:1:2: not valid JSON"), std::string::npos);
  Json j = shard_json(info, 6);
  j["shard"] = 3;
  EXPECT_EQ(error(j.dump()), "s.json: shard: 3/3 is not K/N with 0 <= K < N");
  j = shard_json(info, 6);
  j["extra"] = 1;
  EXPECT_EQ(error(j.dump()), "s.json: extra: unknown key");
  j = shard_json(info, 6);
  j.erase("spec_hash");
  EXPECT_EQ(error(j.dump()), "s.json: spec_hash: missing");
}

// The yaw input that names the metrics: absent for the rudder (a ship's shard.json as before),
// `yaw_moment` for the Otter, and rows.json's metric keys follow it both ways.
TEST(SweepResults, ShardJsonRecordsTheYawInputThatNamesTheMetrics) {
  SweepInfo info = made_up_info(6, Shard{0, 1});
  EXPECT_FALSE(shard_json(info, 6).contains("yaw_input"));
  info.yaw_input = trackline::yaw_moment_input;
  const Json j = shard_json(info, 6);
  EXPECT_EQ(j["yaw_input"], "yaw_moment");
  const auto [back, rows] = parse_shard_json(json_text(j), "shard.json");
  EXPECT_EQ(back, info);
  const std::vector<CaseRow> made = made_up_rows(6);
  const Json rows_text = rows_json(info, made);
  EXPECT_TRUE(rows_text["rows"][0]["metrics"].contains("max_abs_yaw_moment"));
  EXPECT_FALSE(rows_text["rows"][0]["metrics"].contains("max_abs_rudder"));
  EXPECT_EQ(parse_rows_json(json_text(rows_text), "rows.json", info).size(), made.size());
  // The rudder's rows.json does not read as the Otter's: its keys are unknown there.
  EXPECT_THROW((void)parse_rows_json(json_text(rows_json(made_up_info(6, Shard{0, 1}), made)), "rows.json", info),
               ScenarioError);
  Json bad = j;
  bad["yaw_input"] = "tiller";
  EXPECT_THROW((void)parse_shard_json(bad.dump(), "s.json"), ScenarioError);
  EXPECT_NE(cases_csv(kParameters, made, trackline::yaw_moment_input).find("max_abs_yaw_moment"), std::string::npos);
}

/// The rows of shard `shard` of `rows`.
SweepPart shard_part(const std::vector<CaseRow>& rows, std::size_t cases, Shard shard, std::string name) {
  SweepPart part{std::move(name), made_up_info(cases, shard), {}};
  for (const CaseRow& r : rows)
    if (shard.contains(r.case_index)) part.rows.push_back(r);
  return part;
}

TEST(SweepResults, MergeRestoresTheUnshardedResult) {
  const std::vector<CaseRow> rows = made_up_rows(7);
  const SweepPart merged = merge_sweep_parts(
      {shard_part(rows, 7, {2, 3}, "c"), shard_part(rows, 7, {0, 3}, "a"), shard_part(rows, 7, {1, 3}, "b")});
  EXPECT_EQ(merged.info, made_up_info(7));
  expect_same_rows(merged.rows, rows);
  EXPECT_EQ(json_text(sweep_summary(merged.info, merged.rows)), json_text(sweep_summary(made_up_info(7), rows)));
}

TEST(SweepResults, MergeRefusesMismatchedOrIncompleteShards) {
  const std::vector<CaseRow> rows = made_up_rows(7);
  const auto error = [](const std::vector<SweepPart>& parts) {
    try {
      (void)merge_sweep_parts(parts);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const SweepPart a = shard_part(rows, 7, {0, 3}, "a"), b = shard_part(rows, 7, {1, 3}, "b"),
                  c = shard_part(rows, 7, {2, 3}, "c");
  EXPECT_EQ(error({a, b}), "merge: shard 2/3 is missing: every case must be given exactly once");
  EXPECT_EQ(error({a}), "merge: shards 1/3, 2/3 are missing: every case must be given exactly once");
  EXPECT_EQ(error({a, b, a}), "merge: a and a are both shard 0/3");
  SweepPart other = c;
  other.info.spec_hash = "ffffffffffffffff";
  EXPECT_EQ(error({a, b, other}),
            "merge: c belongs to another sweep: spec_hash ffffffffffffffff, but 0123456789abcdef in a");
  other = c;
  other.info.version = "0.0.1";
  EXPECT_EQ(error({a, b, other}),
            "merge: c was computed by trackline 0.0.1 but a by 9.9.9: results may differ between versions");
  EXPECT_EQ(error({a, shard_part(rows, 7, {1, 2}, "d")}),
            "merge: d is shard 1/2 but a is shard 0/3: the shard counts differ");
  other = c;
  other.rows.pop_back();
  EXPECT_EQ(error({a, b, other}), "merge: c lacks case 5 with fdo-tlc");
  other = c;
  other.rows.push_back(c.rows.front());
  EXPECT_EQ(error({a, b, other}), "merge: case 2 with tlc is given twice, in c and c");
}

// ---- a real sweep -------------------------------------------------------------------------

TEST(SweepRun, RowsDoNotDependOnThreadsOrShards) {
  const SweepSpec spec = spec_from(
      "controllers: [tlc, ndo-tlc, fdo-tlc]\n"
      "set: {simulation.duration: 2}\n"
      "monte_carlo:\n"
      "  seed: 11\n"
      "  cases: 7\n"
      "  draws:\n"
      "    vessel.T: {uniform: [-0.3, 0.5]}\n"  // cases 1 and 2 negative: invalid rows
      "    disturbance.constant: {normal: {mean: 0, std: 0.05}}\n");
  const std::vector<CaseRow> one = run_sweep(spec, {}, 1);
  ASSERT_EQ(one.size(), 21u);
  std::size_t progress_calls = 0;
  const std::vector<CaseRow> three = run_sweep(spec, {}, 3, [&](const SweepProgress&) { ++progress_calls; });
  EXPECT_GE(progress_calls, 1u);
  expect_same_rows(one, three);
  std::vector<SweepPart> parts;
  for (std::size_t k = 0; k < 2; ++k)
    parts.push_back({"part" + std::to_string(k), sweep_info(spec, {k, 2}, "test"), run_sweep(spec, {k, 2}, 2)});
  const SweepPart merged = merge_sweep_parts(parts);
  expect_same_rows(merged.rows, one);
  EXPECT_EQ(cases_csv(spec.key_paths(), merged.rows), cases_csv(spec.key_paths(), one));
  std::size_t invalid = 0;
  for (const CaseRow& r : one) {
    if (r.status != CaseStatus::invalid) continue;
    ++invalid;
    EXPECT_TRUE(r.reason.starts_with("vessel.T: -")) << r.reason;
    EXPECT_NE(r.reason.find("must be finite and > 0 and <= 10000 s (T < 0"), std::string::npos) << r.reason;
  }
  EXPECT_GT(invalid, 0u);
  EXPECT_LT(invalid, one.size());
}

// The rows of the cases run together in SIMD lanes (simulate_batch, sim/batch.hpp) are those of
// the cases run one at a time, at every lane width; invalid cases among them stay invalid
// rows, and a structure the lanes do not run (here: sensor noise) runs scalar beside them.
TEST(SweepRun, RowsDoNotDependOnTheLanes) {
  const SweepSpec spec = spec_from(
      "controllers: [tlc, ndo-tlc, fdo-tlc]\n"
      "set: {simulation.duration: 3}\n"
      "grid:\n"
      "  vessel.T: [-0.2, 0.3, 0.35]\n"
      "  initial.y: [-200, 100, 300]\n"
      "  rudder.max_angle: [0.3, 0.6]\n"
      "  sensors.noise.heading: [0, 0.01]\n");
  const std::vector<CaseRow> scalar = run_sweep(spec, {}, 1, {}, 1);
  ASSERT_EQ(scalar.size(), 108u);
  for (const std::size_t lanes : {0, 2, 4, 8}) expect_same_rows(run_sweep(spec, {}, 2, {}, lanes), scalar);
  EXPECT_EQ(sweep_chunk_runs(108, 2, 1), 1u);
  EXPECT_EQ(sweep_chunk_runs(108, 2, 4), 14u);
  EXPECT_EQ(sweep_chunk_runs(10, 2, 4), 4u);
  EXPECT_EQ(sweep_chunk_runs(100000, 2, 8), max_sweep_chunk_runs);
}

}  // namespace test_sweep
}  // namespace trackline::io

// ---- the primary metric (issue 24, requirement 4: a crab-aware index) --------------------

namespace primary_metric {

using trackline::io::parse_shard_json;
using trackline::io::shard_json;
using trackline::io::sweep_summary;
using trackline::io::SweepInfo;
using trackline::test::spec_error;
using trackline::test::spec_from;

std::size_t index_of(std::string_view key) {
  for (std::size_t i = 0; i < trackline::metric_fields.size(); ++i)
    if (trackline::metric_fields[i].key == key) return i;
  return trackline::metric_fields.size();
}

TEST(SweepSpec, MetricNamesThePrimaryIndexAndDefaultsToThePapersItae) {
  EXPECT_EQ(spec_from("grid: {}\n").metric, 0u);
  EXPECT_EQ(spec_from("metric: iae_y\ngrid: {}\n").metric, index_of("iae_y"));
  EXPECT_EQ(spec_from("metric: itae_y\ngrid: {}\n").metric, index_of("itae_y"));
  const std::string misspelt = spec_error("metric: rms_yy\ngrid: {}\n");
  EXPECT_EQ(misspelt.rfind("spec.yaml:2:9: metric: 'rms_yy' is not one of itae_we, iae_y, ", 0), 0u) << misspelt;
  EXPECT_NE(misspelt.find("(did you mean 'rms_y'?)"), std::string::npos) << misspelt;
  // The key is part of the spec's text, and so of its hash: two sweeps that differ in it differ.
  EXPECT_NE(spec_from("metric: iae_y\ngrid: {}\n").hash, spec_from("grid: {}\n").hash);
}

TEST(SweepResults, ThePrimaryMetricIsInTheSummaryAndSurvivesAShard) {
  SweepInfo info{"0123456789abcdef", "9.9.9", 4, {trackline::ControllerType::tlc}, {"vessel.K"}, {}};
  EXPECT_EQ(sweep_summary(info, {})["primary_metric"], "itae_we");
  EXPECT_FALSE(shard_json(info, 0).contains("metric")) << "a default sweep's shard.json is as it was";
  info.metric = index_of("itae_y");
  EXPECT_EQ(sweep_summary(info, {})["primary_metric"], "itae_y");
  const auto [back, rows] = parse_shard_json(shard_json(info, 0).dump(), "shard.json");
  EXPECT_EQ(back.metric, info.metric);
  trackline::io::Json bad = shard_json(info, 0);
  bad["metric"] = "itae_wee";
  try {
    (void)parse_shard_json(bad.dump(), "s.json");
    ADD_FAILURE() << "an unknown metric was accepted";
  } catch (const trackline::io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "s.json: metric: expected a metric key (metric_fields), got 'itae_wee'");
  }
}

}  // namespace primary_metric
