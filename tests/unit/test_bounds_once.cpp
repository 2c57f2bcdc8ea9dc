// Every bound is stated once (issue 22 item 4): the number a refusal prints is the field
// table's, and no validate() restates a single-field bound in a message of its own.
//
// 1. For every number of every field table reachable from Scenario (core/fields.hpp,
//    for_each_number), each bound of its range is crossed by the nearest refused value (the
//    bound itself when open, the next double outwards when closed) in an otherwise valid
//    scenario: Scenario::validate must refuse it naming the key, with exactly the table's
//    message, and that message must print the bound as the table spells it.
// 2. The source of every validate() (src/**/*.cpp) is read: a throw_parameter_error message
//    that compares with a number ("must be <= 10", "in [1, 15]") is a restated bound, unless
//    it is one of the named cross-field (or derived) rules listed below, each stated once.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "trackline/control/fuzzy.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/sim/scenario.hpp"

namespace test_bounds_once {

using namespace trackline;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The scenarios the numbers are spoiled in: the default (a line), and the waypoint route and
/// the circle, whose keys only their own path type validates. One sine, so that the item's
/// keys are reached.
std::vector<Scenario> bases() {
  Scenario line;
  line.disturbance.sine = {{0.1, 0.05, 0.0}};
  Scenario route = line;
  route.path.type = trackline::path_type_of<trackline::WaypointRoute>;
  route.path.of<trackline::WaypointRoute>().points = {{0.0, 0.0}, {1000.0, 0.0}, {1000.0, 1000.0}};
  Scenario circle = line;
  circle.path.type = trackline::path_type_of<trackline::CirclePath>;
  return {line, route, circle};
}

/// The nearest value outside `bound` (lower when `lower`).
double just_outside(const Bound& bound, bool lower) {
  if (!bound.closed) return bound.value;
  return std::nextafter(bound.value, lower ? -kInf : kInf);
}

struct Refusal {
  bool refused = false;
  std::string where;
  std::string message;
};

Refusal validate(const Scenario& s) {
  try {
    s.validate();
  } catch (const ParameterError& e) {
    return {true, e.where(), e.what()};
  }
  return {};
}

TEST(BoundsOnce, EveryBoundOfEveryTableIsTheRefusalsBound) {
  int bounds = 0;
  std::set<std::string> keys_seen;
  for (const Scenario& base : bases()) {
    ASSERT_FALSE(validate(base).refused) << validate(base).message;
    // The probes are listed in one walk of the tables and written in by path after it: a walk
    // by path inside the walk over the fields would instantiate it once for each kind of field
    // (test_fields.cpp, expect_table_enforced).
    struct Probe {
      std::string path;
      double value;
      std::string message;  ///< what the refusal must say
      std::string bound;    ///< the bound's text, which the message must hold
    };
    std::vector<Probe> probes;
    for_each_number(base, [&](const std::string& path, const auto& field, const auto&) {
      const Range& range = field.range;
      for (const bool lower : {true, false}) {
        if (!(lower ? range.has_lower : range.has_upper)) continue;
        const Bound& bound = lower ? range.lower : range.upper;
        double value = just_outside(bound, lower);
        if (range.zero_allowed && value == 0.0) value = std::nextafter(0.0, lower ? -kInf : kInf);
        if (range.contains(value)) continue;  // e.g. the other side of a sentinel
        probes.push_back({path, value, path + " = " + format_number(value) + ' ' + range.message(value, field.unit),
                          bound_text(bound)});
      }
    });
    const auto check = [&](const Probe& probe) {
      Scenario spoiled = base;
      ASSERT_TRUE(with_number_at(spoiled, probe.path, [&](const auto& f, auto& o) { f.set(o, probe.value); }))
          << probe.path;
      const Refusal r = validate(spoiled);
      // A key of a path type that this base does not validate: another base covers it.
      if (!r.refused && probe.path.starts_with("path.")) return;
      SCOPED_TRACE(probe.path + " = " + format_number(probe.value));
      ASSERT_TRUE(r.refused) << "accepted outside its table's range";
      EXPECT_EQ(r.where, probe.path) << r.message;
      EXPECT_EQ(r.message, probe.message);
      EXPECT_NE(r.message.find(probe.bound), std::string::npos) << r.message;
      keys_seen.insert(probe.path);
      ++bounds;
    };
    for (const Probe& probe : probes) check(probe);
  }
  // Every table key with a bound was reached, the path types' included.
  for (const char* key : {"vessel.T", "vessel.alpha", "vessel.speed", "vessel.mariner.speed", "vessel.mariner.max_rudder",
                          "vessel.container.shaft_speed", "vessel.container.start_speed", "environment.current.speed",
                          "environment.current.speed_sigma", "environment.waves.significant_height",
                          "environment.current.seed", "controller.fdo.beta", "controller.delay", "controller.model.T",
                          "path.switch_radius", "path.radius", "disturbance.sine[0].frequency"})
    EXPECT_TRUE(keys_seen.contains(key)) << key;
  EXPECT_GT(bounds, 60);
}

TEST(BoundsOnce, TheTablesPrintTheirBounds) {
  EXPECT_EQ(Range::positive().rule(), "must be finite and > 0");
  EXPECT_EQ(Range::nonnegative().at_most(10.0).rule(), "must be finite and >= 0 and <= 10");
  EXPECT_EQ(Range::positive().at_most(1.5, "π/2").rule(), "must be finite and > 0 and <= π/2");
  EXPECT_EQ(Range::at_least(1e-3).rule(), "must be finite and >= 0.001");
  EXPECT_EQ(Range::whole_between(0.0, 1000.0).rule(), "must be a whole number >= 0 and <= 1000");
  EXPECT_EQ(Range::between(1.0, 15.0).or_zero().rule(), "must be 0 or >= 1 and <= 15");
  EXPECT_EQ(Range::between(1.0, 15.0).docs(), "finite, in [1, 15]");
  EXPECT_EQ(Range::whole_between(0.0, 8.0, "2^3").docs(), "a whole number in [0, 2^3]");
  EXPECT_EQ(Range::positive().below(2.0).docs(), "finite, in (0, 2)");
  EXPECT_EQ(Range::at_least(1e-3).docs(), "finite, \u2265 0.001");
  EXPECT_EQ(Range::nonnegative().at_most(30.0).because_above("why").message(31.0, "m"),
            "must be finite and >= 0 and <= 30 m (why)");
  EXPECT_EQ(Range::positive("negative").at_most(10.0).message(-1.0, "s"), "must be finite and > 0 and <= 10 s (negative)");
  EXPECT_EQ(Range::positive().message(-1.0, "s"), "must be finite and > 0");  // 0 needs no unit
}

// ---- no validate() restates a bound --------------------------------------------------------

/// The throw_parameter_error calls of `text`, each from its name to its closing parenthesis.
std::vector<std::string> parameter_error_calls(const std::string& text) {
  std::vector<std::string> calls;
  const std::string name = "throw_parameter_error(";
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    int depth = 0;
    bool quoted = false;
    std::size_t end = at + name.size() - 1;
    for (; end < text.size(); ++end) {
      const char c = text[end];
      if (c == '"' && text[end - 1] != '\\') quoted = !quoted;
      if (quoted) continue;
      if (c == '(') ++depth;
      if (c == ')' && --depth == 0) break;
    }
    calls.push_back(text.substr(at, end - at + 1));
  }
  return calls;
}

/// The string literals of `call`, concatenated.
std::string literals(const std::string& call) {
  std::string out;
  static const std::regex literal(R"re("((?:[^"\\]|\\.)*)")re");
  for (auto it = std::sregex_iterator(call.begin(), call.end(), literal); it != std::sregex_iterator(); ++it)
    out += (*it)[1].str() + ' ';
  return out;
}

TEST(BoundsOnce, NoValidateRestatesASingleFieldBound) {
  // A literal that compares with a number or states an interval: "<= 10", ">= 1e-3",
  // "< 1.3e154", "in [1, 15]", "at most 1000".
  const std::regex restated(
      R"re((<=|>=|<|>|≤|≥|at most|at least|more than|less than)\s*[-+]?([0-9]|π)|in [\[(]\s*[-+]?[0-9])re");
  // The remaining rules whose messages print numbers, each stated once, as `file: part of
  // the literal`. (The derived rules of a square or an inverse that must be a finite double
  // print the double's limits, computed: finite_square_rule in src/control/control_parts.hpp.)
  const std::set<std::string> named_rules = {
      // Cross-field rules: a value against another field.
      "src/sim/scenario.cpp: the step must be at least 2^",                   // coordinates vs U h
      "src/sim/scenario.cpp: gives more than 1e12 steps",                     // duration / step
      "src/sim/scenario.cpp: must be a whole number (>= 1) of simulation.step",  // sample_time / step
      "src/sim/scenario.cpp: must be 0 or a whole multiple (>= 1) of simulation.step",  // interval / step
      "src/sim/manoeuvre.cpp: gives more than 1e8 steps",                     // duration / step
      "src/control/los_pid.cpp: > 1/(2 zeta omega_n)",                        // Routh: T_i vs zeta, omega_n
      "src/control/connection.cpp: needs controller.sample_time > 0",            // delay vs sample_time
      "src/control/lyapunov.cpp: with det(A) > 0 required",                    // a matrix, not a field
      // The generic checks of values that have no field table (core/error.hpp).
      "src/core/error.cpp: must be finite and > 0",
      "src/core/error.cpp: must be finite and >= 0",
      // The arguments of the CLI's trials and fits, which have no field table (yet):
      // ManoeuvreParams (`trackline manoeuvre`), ManoeuvreRecord and NomotoFitOptions
      // (`trackline identify`).
      "src/sim/manoeuvre.cpp: must be finite, nonzero and at most π/2 in magnitude",
      "src/sim/manoeuvre.cpp: must be finite and in (0, π)",
      "src/sim/manoeuvre.cpp: must be finite and >= 0",
      "src/study/identification.cpp: must be finite and > 0 [s]",
      "src/study/identification.cpp: must be finite and >= 0 [s^2]",
      "src/study/identification.cpp: must be finite and >= 0 [1/s]",
      "src/study/identification.cpp: must be >= 1",
      "src/study/identification.cpp: must be in [0, 1000] (0: automatic)",
      "src/study/identification.cpp: must be finite and > 0",
      "src/study/identification.cpp: must be in (0, 1)",
  };
  std::vector<std::string> offenders;
  std::set<std::string> used;
  const std::filesystem::path root = std::filesystem::path(TRACKLINE_SOURCE_DIR);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / "src")) {
    if (entry.path().extension() != ".cpp" || entry.path().filename() == "fields.cpp") continue;
    std::ifstream file(entry.path());
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string relative = std::filesystem::relative(entry.path(), root).generic_string();
    for (const std::string& call : parameter_error_calls(buffer.str())) {
      const std::string text = literals(call);
      if (!std::regex_search(text, restated)) continue;
      bool named = false;
      for (const std::string& rule : named_rules) {
        const std::size_t colon = rule.find(": ");
        if (rule.substr(0, colon) == relative && text.find(rule.substr(colon + 2)) != std::string::npos) {
          named = true;
          used.insert(rule);
        }
      }
      if (!named) offenders.push_back(relative + ": " + text);
    }
  }
  for (const std::string& o : offenders) ADD_FAILURE() << "a restated bound (move it into the field table): " << o;
  for (const std::string& rule : named_rules)
    EXPECT_TRUE(used.contains(rule)) << "a listed rule no longer exists (remove it from the list): " << rule;
}

TEST(BoundsOnce, CrossFieldRulesPrintTheirNamedConstants) {
  // The rules of two fields are code, each with a named constant; their docs rows and
  // messages print that constant.
  const auto K = std::get<0>(fields_of<NomotoParams>());
  EXPECT_NE(std::string(K.extra_rule).find("1e-6 ≤ |K/T| ≤ 1e6"), std::string::npos);
  EXPECT_EQ(min_rudder_effectiveness, 1e-6);
  EXPECT_EQ(max_rudder_effectiveness, 1e6);
  NomotoParams p;
  p.T = 1.0;
  p.K = 1e-7;
  try {
    p.validate("vessel");
    ADD_FAILURE() << "accepted |K/T| = 1e-7";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("outside [" + format_number(min_rudder_effectiveness) + ", " +
                                         format_number(max_rudder_effectiveness) + "]"),
              std::string::npos)
        << e.what();
  }
  const auto spacing = std::get<1>(fields_of<FuzzyParams>());
  EXPECT_NE(std::string(spacing.extra_rule).find("≤ " + format_number(FuzzyParams::max_spacing_ratio) + " `membership_width`"),
            std::string::npos)
      << spacing.extra_rule;
}

}  // namespace test_bounds_once
