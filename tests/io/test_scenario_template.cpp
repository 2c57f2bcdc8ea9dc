// ScenarioTemplate (scenario/scenario_file.hpp): a scenario read once and varied through the
// field tables. Every variant must equal the scenario that parse_scenario reads from the same
// text with the equivalent --set overrides, field by field, notes and errors included; the
// sweep builds its cases this way (SweepSpec::case_scenario) instead of reading text per case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace test_scenario_template {

const std::filesystem::path kFixtures = std::filesystem::path(TRACKLINE_SOURCE_DIR) / "tests" / "cli" / "fixtures";

/// Every field of `s`: to_yaml writes each key of the field tables, numbers in their
/// shortest round-trip form, so equal texts are equal fields, bit for bit. The design model
/// is written even when it follows the vessel.
std::string every_field(Scenario s) {
  const bool from_vessel = s.controller_model_from_vessel;
  s.controller_model_from_vessel = false;
  return to_yaml(s, false) + "controller_model_from_vessel: " + (from_vessel ? "true" : "false") + "\n";
}

void expect_same(const LoadedScenario& built, const LoadedScenario& parsed) {
  EXPECT_EQ(every_field(built.scenario), every_field(parsed.scenario));
  EXPECT_EQ(built.scenario.vessel.of<trackline::Nomoto>().K, parsed.scenario.vessel.of<trackline::Nomoto>().K);
  EXPECT_EQ(built.scenario.controller.tlc.model.T, parsed.scenario.controller.tlc.model.T);
  EXPECT_EQ(built.scenario.controller.type, parsed.scenario.controller.type);
  EXPECT_EQ(built.notes, parsed.notes);
}

/// The message of the ScenarioError `f` throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    (void)f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioTemplate, GridCasesEqualTheScenariosParsedWithTheirOverrides) {
  const SweepSpec spec = parse_sweep_spec(
      "base: sweep_base.yaml\n"
      "controllers: [tlc, ndo-tlc, fdo-tlc]\n"
      "set: {simulation.duration: 5, 'disturbance.sine[1].phase': 0.5}\n"
      "grid:\n"
      "  vessel.K: [0.5, .inf]\n"
      "  controller.sold_start: [output, command]\n"
      "  'disturbance.sine[0].amplitude': [0, 0.1]\n"
      "  initial.psi: [0.1, 200 deg]\n"  // in degrees: the case runs 3.49 rad, wrapped with a warning
      "  name: [\"run: a\", \"null\"]\n",
      "spec.yaml", kFixtures);
  ASSERT_EQ(spec.case_count(), 32u);
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < spec.case_count(); ++i)
    for (ControllerType c : spec.controllers) {
      SCOPED_TRACE("case " + std::to_string(i) + " " + std::string(to_string(c)));
      const auto parse = [&] {
        return parse_scenario(spec.base_text, spec.base_file.string(), spec.case_overrides(i, c));
      };
      const auto build = [&] { return spec.case_scenario(i, c); };
      const std::string parse_error = error_of(parse), build_error = error_of(build);
      EXPECT_EQ(build_error, parse_error);  // vessel.K = inf is refused by both, in the same words
      if (!parse_error.empty()) {
        ++invalid;
        continue;
      }
      expect_same(build(), parse());
    }
  EXPECT_EQ(invalid, 48u);
}

TEST(ScenarioTemplate, DrawnVesselKeysMoveAnOmittedDesignModelAsTheOverridesDo) {
  const SweepSpec spec = parse_sweep_spec(
      "base: short.yaml\n"
      "controllers: [ndo-tlc]\n"
      "monte_carlo:\n"
      "  seed: 3\n"
      "  cases: 5\n"
      "  draws:\n"
      "    vessel.T: {uniform: [-0.1, 0.5]}\n"
      "    controller.model.K: {normal_relative: 0.1}\n"
      "    disturbance.sine[0].frequency: {uniform_relative: 0.5}\n",
      "spec.yaml", kFixtures);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < spec.case_count(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto parse = [&] {
      return parse_scenario(spec.base_text, spec.base_file.string(), spec.case_overrides(i, ControllerType::ndo_tlc));
    };
    const auto build = [&] { return spec.case_scenario(i, ControllerType::ndo_tlc); };
    const std::string parse_error = error_of(parse);
    EXPECT_EQ(error_of(build), parse_error);
    if (!parse_error.empty()) continue;
    ++valid;
    const LoadedScenario built = build();
    expect_same(built, parse());
    // controller.model.K drawn, T, alpha and speed still the vessel's.
    EXPECT_FALSE(built.scenario.controller_model_from_vessel);
    EXPECT_EQ(built.scenario.controller.tlc.model.T, built.scenario.vessel.of<trackline::Nomoto>().T);
    ASSERT_EQ(built.notes.size(), 1u);
    EXPECT_EQ(built.notes[0].rfind("controller.model.T, controller.model.alpha, controller.model.speed omitted", 0), 0u)
        << built.notes[0];
  }
  EXPECT_GT(valid, 0u);
  EXPECT_LT(valid, spec.case_count());
}

TEST(ScenarioTemplate, KeysAreCheckedOnceWithTheMessagesOfSet) {
  const ScenarioTemplate base("disturbance: {sine: [{amplitude: 0.1, frequency: 0.2}]}\ncontroller: {type: tlc}\n",
                              "t.yaml");
  const auto key_error = [&](const std::string& path) { return error_of([&] { return base.key(path); }); };
  EXPECT_EQ(key_error("vessel.k"), "--set vessel.k: vessel.k: unknown key (did you mean 'K'?)");
  EXPECT_EQ(key_error("disturbance.sine[1].amplitude"),
            "--set disturbance.sine[1].amplitude: disturbance.sine[1]: index out of range: the list has 1 item(s)");
  EXPECT_EQ(key_error("vessel"),
            "--set vessel: vessel: is a section, not a value: vary one of its keys (e.g. vessel.type)");
  EXPECT_EQ(key_error("disturbance.sine"),
            "--set disturbance.sine: disturbance.sine: is a list, not a value: vary a key of one item (e.g. "
            "disturbance.sine[0].amplitude)");
  EXPECT_EQ(key_error("vessel.K[0]"), "--set vessel.K[0]: vessel.K: is not a list, so it takes no [index]");
  EXPECT_EQ(key_error("vessel.K.x"), "--set vessel.K.x: vessel.K: expected a number, got a mapping");

  const ScenarioTemplate::Key k = base.key("vessel.K");
  const ScenarioTemplate::Key start = base.key("controller.sold_start");
  EXPECT_TRUE(k.is_number());
  EXPECT_FALSE(start.is_number());
  EXPECT_EQ(std::get<double>(k.value_in(base.resolve().scenario)), NomotoParams{}.K);
  EXPECT_EQ(std::get<std::string>(start.value_in(base.resolve().scenario)), "output");

  // A refused value gives the words of the equivalent --set.
  ScenarioTemplate t = base;
  EXPECT_EQ(error_of([&] { return t.set(start, std::string("outpt")); }), error_of([] {
              return parse_scenario("controller: {type: tlc}\n", "t.yaml", {"controller.sold_start=\"outpt\""});
            }));
  t = base;
  t.set(k, -0.5);
  EXPECT_EQ(error_of([&] { return t.resolve(); }),
            error_of([] { return parse_scenario("controller: {type: tlc}\n", "t.yaml", {"vessel.K=-0.5"}); }));
  // A copy is independent of the template it came from.
  EXPECT_EQ(base.resolve().scenario.vessel.of<trackline::Nomoto>().K, NomotoParams{}.K);
  EXPECT_EQ(yaml_number(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(yaml_number(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(yaml_number(std::nan("")), ".nan");
  EXPECT_EQ(yaml_number(0.1), "0.1");
}

}  // namespace test_scenario_template
}  // namespace trackline::io
