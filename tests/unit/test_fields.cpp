// The field tables of core/fields.hpp: every number of every params struct is refused by its
// struct's validate() with NaN, infinities and the out-of-range values of its table's rule,
// with the exact message `key.path = value rule` (the tests are generated from the tables,
// so a field added to a table is tested without a new line here); the defaults are accepted;
// key paths find their fields; and docs/scenario-format.md's key tables are exactly the
// tables rendered by core/fields_markdown.hpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/fields_markdown.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/sim/scenario.hpp"

namespace test_fields {

using namespace trackline;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The tables are constant expressions, and so are their accessors.
static_assert(std::tuple_size_v<decltype(fields_of<NomotoParams>())> == 4);
static_assert(std::get<0>(fields_of<NomotoParams>()).key == "K");
static_assert(std::get<1>(fields_of<NomotoParams>()).get(NomotoParams{}) == 0.332);
static_assert(std::get<3>(fields_of<TlcParams>()).get(TlcParams{}) == SoldParams{}.time_constant);
// A row states no key: it is derived from the member pointer(s) (core/fields.hpp, the naming rule).
static_assert(detail::member_key<&TlcParams::omega_n>::value == "omega_n");
static_assert(detail::member_key<&TlcParams::sold, &SoldParams::time_constant>::value == "sold_time_constant");
static_assert(std::get<2>(fields_of<TlcParams>()).key == "omega_n");
static_assert(std::get<4>(fields_of<TlcParams>()).key == "sold_start");  // a choice<> row
static_assert(Range::positive().contains(1.0) && !Range::positive().contains(0.0) && !Range::positive().contains(kInf));
static_assert(Range::positive_or_infinite().contains(kInf) && !Range::positive_or_infinite().contains(kNaN));
static_assert(Range::nonnegative().contains(0.0) && !Range::nonnegative().contains(-1e-300));
static_assert(Range::nonzero().contains(-1.0) && !Range::nonzero().contains(-0.0));
static_assert(Range::finite().contains(-1e300) && !Range::finite().contains(-kInf));

static_assert(Range::nonnegative().at_most(10.0).contains(10.0) && !Range::nonnegative().at_most(10.0).contains(10.000000000000002));
static_assert(Range::positive().below(1.0).contains(0.5) && !Range::positive().below(1.0).contains(1.0));
static_assert(Range::between(1.0, 15.0).or_zero().contains(0.0) && !Range::between(1.0, 15.0).or_zero().contains(0.5));
static_assert(Range::whole_between(0.0, 1000.0).contains(1000.0) && !Range::whole_between(0.0, 1000.0).contains(2.5));
static_assert(!Range::at_least(1e-3).contains(kInf) && Range::at_least(1e-3).contains(1e300));
static_assert(Range::positive().at_most(1.5).or_infinite().contains(kInf) &&
              !Range::positive().at_most(1.5).or_infinite().contains(2.0) &&
              !Range::positive().at_most(1.5).or_infinite().contains(-kInf) &&
              !Range::positive().at_most(1.5).or_infinite().contains(kNaN));
static_assert(signed_angle_range.contains(-2.0 * std::numbers::pi) && !signed_angle_range.contains(7.0) &&
              !signed_angle_range.contains(-90.0) && angle_spread_range.contains(0.0) &&
              !angle_spread_range.contains(-0.1));

/// The values a rule refuses: NaN and the infinities it does not allow, each bound's nearest
/// refused value (the bound itself when open, the next double outwards when closed) and
/// beyond, 0 unless allowed, and a fraction for a whole number.
std::vector<double> refused_by(const Range& range) {
  switch (range.kind) {
    case Range::Kind::finite: break;
    case Range::Kind::nonzero: return {kNaN, kInf, -kInf, 0.0, -0.0};
    case Range::Kind::positive_or_infinite: return {kNaN, -kInf, 0.0, -0.0, -1.0};
  }
  std::vector<double> values{kNaN, -kInf};
  if (!range.infinite_allowed) values.push_back(kInf);
  if (range.has_lower) {
    const double edge = range.lower.closed ? std::nextafter(range.lower.value, -kInf) : range.lower.value;
    for (const double v : {edge, edge - 1.0, -1e300})
      if (!(range.zero_allowed && v == 0.0) && !range.contains(v) && v <= edge) values.push_back(v);
    if (range.lower.value == 0.0 && !range.lower.closed) values.push_back(-0.0);
  }
  if (range.has_upper) {
    const double edge = range.upper.closed ? std::nextafter(range.upper.value, kInf) : range.upper.value;
    for (const double v : {edge, 2.0 * edge + 1.0, 1e300})
      if (!range.contains(v) && v >= edge) values.push_back(v);
  }
  if (range.whole) values.push_back(range.lower.value + 0.5);
  return values;
}

/// `validate()` throws ParameterError with where() == key and exactly `message`.
template <class Validate>
void expect_refused(Validate&& validate, const std::string& key, const std::string& message) {
  try {
    validate();
    ADD_FAILURE() << "accepted: " << message;
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.where(), key);
    EXPECT_EQ(std::string(e.what()), message);
  }
}

/// Every number below `valid` (its own, embedded, in sections and list items): each refused
/// value of its table's rule, written into a copy of `valid`, makes `validate` throw naming
/// `where`.path with the table's rule; `valid` itself and every default value are accepted.
///
/// Two walks of the table, one after the other: the first lists each number's path, the values
/// its rule refuses and the message each must give; the second writes each value at its path.
/// (A walk by path inside the walk over the fields instantiates the whole walk once for each
/// kind of field: most of this file's compile time, and 2.6 GB under the sanitizers.)
template <class S, class Validate>
void expect_table_enforced(const S& valid, const std::string& where, Validate&& validate) {
  EXPECT_NO_THROW(validate(valid));
  struct Refusal {
    std::string key;  ///< `where`.path
    std::string path;
    double value;
    std::string message;
  };
  std::vector<Refusal> refusals;
  int numbers = 0;
  for_each_number(valid, [&](const std::string& path, const auto& field, const auto& owner) {
    ++numbers;
    EXPECT_TRUE(field.range.contains(field.get(owner))) << path << " = " << field.get(owner);
    const std::string key = where.empty() ? path : where + '.' + path;
    for (const double value : refused_by(field.range))
      refusals.push_back(
          {key, path, value, key + " = " + format_number(value) + ' ' + field.range.message(value, field.unit)});
  });
  EXPECT_GT(numbers, 0);
  const auto check = [&](const Refusal& refusal) {
    S spoiled = valid;
    ASSERT_TRUE(with_number_at(spoiled, refusal.path, [&](const auto& f, auto& o) { f.set(o, refusal.value); }))
        << refusal.path;
    SCOPED_TRACE(refusal.key + " = " + format_number(refusal.value));
    expect_refused([&] { validate(spoiled); }, refusal.key, refusal.message);
  };
  for (const Refusal& refusal : refusals) check(refusal);
}

/// A value outside every choice list: an enumerator past the end, or a registry index.
template <class E>
E invalid_choice() {
  if constexpr (std::is_enum_v<E>)
    return static_cast<E>(7);
  else
    return E{9};
}

/// Every choice of `valid`'s table (embedded ones included) refuses a value outside its list
/// with "must be a, b or c". The k-th choice is spoiled in a walk of a copy (one walk a
/// choice, not a walk by key inside the walk: see expect_table_enforced).
template <class S, class Validate>
void expect_choices_enforced(const S& valid, const std::string& where, Validate&& validate) {
  const auto is_choice = [](const auto& field) {
    return detail::is_a<std::remove_cvref_t<decltype(field)>, ChoiceField>;
  };
  int choices = 0;
  for_each_field(valid, [&](const auto& field, const auto&) { choices += is_choice(field) ? 1 : 0; });
  EXPECT_GT(choices, 0);
  for (int k = 0; k < choices; ++k) {
    S spoiled = valid;
    int seen = 0;
    std::string key, message;
    for_each_field(spoiled, [&](const auto& field, auto& owner) {
      using Field = std::remove_cvref_t<decltype(field)>;
      if constexpr (detail::is_a<Field, ChoiceField>) {
        if (seen++ != k) return;
        const auto bad = invalid_choice<typename Field::Value>();
        field.set(owner, bad);
        std::string names;
        for (std::size_t i = 0; i < field.values.size(); ++i)
          names += (i == 0                         ? ""
                    : i + 1 == field.values.size() ? " or "
                                                   : ", ") +
                   std::string(field.name(field.values[i]));
        key = where + '.' + std::string(field.key);
        message = key + " = " + format_number(choice_number(bad)) + " must be " + names;
      }
    });
    expect_refused([&] { validate(spoiled); }, key, message);
  }
}

Scenario scenario_with_sines() {
  Scenario s;
  s.disturbance.sine = {{0.2, 0.1, 0.0}, {0.3, 0.3, 1.0}};
  return s;
}

// ---- one table test per struct -----------------------------------------------------------

TEST(FieldTables, NomotoParams) {
  expect_table_enforced(NomotoParams{}, "vessel", [](const NomotoParams& p) { p.validate("vessel"); });
  expect_table_enforced(NomotoParams{}, "NomotoParams", [](const NomotoParams& p) { p.validate(); });
}

TEST(FieldTables, SoldParams) {
  // Its one field is keyed in TlcParams' table; alone it is named by `where`.
  for (const double value : refused_by(SoldParams::time_constant_info.range)) {
    SoldParams p;
    p.time_constant = value;
    const std::string key = "SoldParams.time_constant";
    expect_refused([&] { p.validate(); }, key, key + " = " + format_number(value) + " must be finite and > 0");
  }
  EXPECT_NO_THROW(SoldParams{}.validate());
}

TEST(FieldTables, TlcParams) {
  const auto validate = [](const TlcParams& p) { p.validate("controller"); };
  expect_table_enforced(TlcParams{}, "controller", validate);
  expect_choices_enforced(TlcParams{}, "controller", validate);
}

TEST(FieldTables, NdoParams) {
  expect_table_enforced(NdoParams{}, "controller.ndo", [](const NdoParams& p) { validate_params(p, "controller.ndo"); });
}

TEST(FieldTables, FdoParamsAndFuzzyParams) {
  expect_table_enforced(FdoParams{}, "controller.fdo", [](const FdoParams& p) { p.validate(); });
  expect_table_enforced(FuzzyParams{}, "controller.fdo", [](const FuzzyParams& p) { p.validate(); });
}

TEST(FieldTables, ControllerParams) {
  const auto validate = [](const ControllerParams& p) { p.validate("controller"); };
  expect_table_enforced(ControllerParams{}, "controller", validate);
  expect_choices_enforced(ControllerParams{}, "controller", validate);
}

TEST(FieldTables, DisturbanceParams) {
  const DisturbanceParams valid = scenario_with_sines().disturbance;
  expect_table_enforced(valid, "disturbance", [](const DisturbanceParams& p) { p.validate(); });
}

TEST(FieldTables, PlantPathAndMetrics) {
  const auto validate_rudder = [](const RudderLimits& p) { validate_params(p, "rudder"); };
  expect_table_enforced(RudderLimits{}, "rudder", validate_rudder);
  expect_table_enforced(RudderLimits{0.61, 0.17}, "rudder", validate_rudder);
  expect_table_enforced(StraightLinePath{}, "path", [](const StraightLinePath& p) { p.validate(); });
  expect_table_enforced(MetricsParams{}, "metrics", [](const MetricsParams& p) { validate_params(p, "metrics"); });
}

TEST(FieldTables, CirclePathParams) {
  const auto validate = [](const CirclePathParams& p) { p.validate(); };
  expect_table_enforced(CirclePathParams{}, "path", validate);
  expect_choices_enforced(CirclePathParams{}, "path", validate);
}

TEST(FieldTables, WaypointRoutePath) {
  // The points are checked by hand; the numbers by the table, with and without fillets.
  const auto validate = [](const WaypointRoutePath& p) { p.validate(); };
  expect_table_enforced(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 50.0}}, 10.0, 0.0}, "path", validate);
  expect_table_enforced(WaypointRoutePath{{{0.0, 0.0}, {100.0, 0.0}, {100.0, 50.0}}, 10.0, 5.0}, "path", validate);
}

TEST(FieldTables, StructsWithoutTheirOwnValidate) {
  // initial, output and a sine item are checked by their parents with check_fields.
  expect_table_enforced(Scenario{}.initial, "initial", [](const VesselState& s) { check_fields(s, "initial"); });
  expect_table_enforced(OutputParams{}, "output", [](const OutputParams& s) { check_fields(s, "output"); });
  expect_table_enforced(SineComponent{0.2, 0.1, 0.0}, "disturbance.sine[0]",
                        [](const SineComponent& s) { check_fields(s, "disturbance.sine[0]"); });
}

TEST(FieldTables, SimulationParams) {
  const Scenario s;
  const ControllerParams controller = s.resolved_controller();
  expect_table_enforced(SimulationParams{}, "simulation",
                        [&](const SimulationParams& p) { p.validate(s.vessel, controller); });
}

TEST(FieldTables, ScenarioNamesEveryKeyPath) {
  // Every number of the whole scenario, through Scenario::validate.
  expect_table_enforced(scenario_with_sines(), "", [](const Scenario& s) { s.validate(); });
}

// ---- the tables themselves ---------------------------------------------------------------

TEST(FieldTables, EveryNumberIsDescribed) {
  std::set<std::string> paths;
  for_each_number(scenario_with_sines(), [&](const std::string& path, const auto& field, const auto&) {
    EXPECT_TRUE(paths.insert(path).second) << "duplicate key path " << path;
    EXPECT_FALSE(field.unit.empty()) << path;
    EXPECT_FALSE(field.doc.empty()) << path;
    // An angle in rad is bounded within a full turn by its table's range, so that degrees
    // written bare (90) are refused, with the degrees suggested (core/quantity.hpp); the
    // bound is the range's, not a row's own text.
    if (field.unit == "rad") {
      EXPECT_TRUE(field.range.has_upper && field.range.upper.value <= 2.0 * std::numbers::pi) << path;
      EXPECT_FALSE(field.range.contains(90.0)) << path;
      EXPECT_FALSE(field.range.contains(-90.0)) << path;
    }
    EXPECT_EQ(field.extra_rule.find("2π"), std::string_view::npos) << path;
  });
  // vessel 4 + mariner 4 + container 4 + otter 7, initial 4, disturbance 1 + 2 sines x 3, path 3 + 2 + 1,
  // rudder 2, controller 5 + model 4 + ndo 1 + fdo 6 + los 4 + reference 4 + pid 1, simulation 3 +
  // stop_margin, output 1, metrics 2 + the oscillation's 3.
  EXPECT_EQ(paths.size(), 95u);
}

TEST(FieldTables, NumbersAreVisitedByKeyPathInFileOrder) {
  // The manifest's seeds and the list items' numbers are named as the scenario file's keys
  // ("list[i].key"), in the file's order (app/provenance.cpp, seeds_of).
  std::vector<std::string> sines;
  std::vector<std::string> seeds;
  double second_phase = 0.0;
  for_each_number(scenario_with_sines(), [&](const std::string& path, const auto& field, const auto& owner) {
    if (path.starts_with("disturbance.sine")) sines.push_back(path);
    if (field.key == "seed") seeds.push_back(path);
    if (path == "disturbance.sine[1].phase") second_phase = field.get(owner);
  });
  EXPECT_EQ(sines, (std::vector<std::string>{"disturbance.sine[0].amplitude", "disturbance.sine[0].frequency",
                                             "disturbance.sine[0].phase", "disturbance.sine[1].amplitude",
                                             "disturbance.sine[1].frequency", "disturbance.sine[1].phase"}));
  EXPECT_EQ(seeds, (std::vector<std::string>{"environment.current.seed", "environment.waves.seed", "sensors.noise.seed"}));
  EXPECT_EQ(second_phase, 1.0);
}

TEST(FieldTables, KeysInFileOrder) {
  std::vector<std::string_view> keys;
  for_each_field(ControllerParams{}, [&](const auto& field, const auto&) { keys.push_back(field.key); });
  EXPECT_EQ(keys, (std::vector<std::string_view>{"type",        "gains",       "k",
                                                 "zeta",        "omega_n",     "sold_time_constant",
                                                 "sold_start",  "sold_switch", "speed_source",
                                                 "command_we",  "model",       "output",
                                                 "sample_time", "delay",       "ndo",
                                                 "fdo",         "los",         "reference",
                                                 "pid",         "speed"}));
  keys.clear();
  for_each_field(Scenario{}, [&](const auto& field, const auto&) { keys.push_back(field.key); });
  EXPECT_EQ(keys, (std::vector<std::string_view>{"name", "vessel", "initial", "disturbance", "environment",
                                                 "sensors", "path", "rudder", "controller", "simulation",
                                                 "output", "metrics"}));
}

TEST(FieldTables, KeyPathsReadAndWriteTheirMember) {
  Scenario s = scenario_with_sines();
  const auto get = [&](std::string_view path) {
    double value = kNaN;
    EXPECT_TRUE(with_number_at(s, path, [&](const auto& f, const auto& owner) { value = f.get(owner); })) << path;
    return value;
  };
  const auto set = [&](std::string_view path, double value) {
    return with_number_at(s, path, [&](const auto& f, auto& owner) { f.set(owner, value); });
  };
  EXPECT_EQ(get("vessel.K"), 0.707);
  EXPECT_EQ(get("initial.y"), 300.0);
  EXPECT_EQ(get("controller.sold_time_constant"), 2.3885);
  EXPECT_EQ(get("controller.fdo.membership_spacing"), 0.1);
  EXPECT_EQ(get("disturbance.sine[1].frequency"), 0.3);
  EXPECT_EQ(get("rudder.max_angle"), kInf);
  EXPECT_TRUE(set("controller.model.T", 0.5));
  EXPECT_EQ(s.controller.tlc.model.T, 0.5);
  EXPECT_TRUE(set("controller.fdo.membership_width", 2.0));
  EXPECT_EQ(s.controller.fdo.fuzzy.membership_width, 2.0);
  EXPECT_TRUE(set("controller.sold_time_constant", 3.0));
  EXPECT_EQ(s.controller.tlc.sold.time_constant, 3.0);
  EXPECT_TRUE(set("disturbance.sine[0].phase", 0.25));
  EXPECT_EQ(s.disturbance.sine[0].phase, 0.25);
  // Paths that name no number.
  for (std::string_view path : {"vessel", "vessel.", "vessel.k", "vessel.K.x", "controller.model", "controller.type",
                                "controller.tlc.k", "disturbance.sine", "disturbance.sine[2].phase",
                                "disturbance.sine[x].phase", "disturbance.sine[].phase", "disturbance.sine[0]",
                                "name", "", "nope.K", "vessel[0].K"})
    EXPECT_FALSE(set(path, 1.0)) << path;
  // A const scenario is read through the same path.
  const Scenario c;
  double k = 0.0;
  EXPECT_TRUE(with_number_at(c, "metrics.k", [&](const auto& f, const auto& owner) { k = f.get(owner); }));
  EXPECT_EQ(k, 0.005);
}

// ---- docs/scenario-format.md -----------------------------------------------------------

/// The table rows ("| `key` | ...") of the "## Keys" part of docs/scenario-format.md.
std::vector<std::string> documented_rows() {
  std::ifstream file(std::string(TRACKLINE_SOURCE_DIR) + "/docs/scenario-format.md");
  EXPECT_TRUE(file) << "cannot read docs/scenario-format.md";
  std::vector<std::string> rows;
  bool in_keys = false;
  for (std::string line; std::getline(file, line);) {
    if (line.rfind("## ", 0) == 0) in_keys = line == "## Keys";
    if (in_keys && line.rfind("| `", 0) == 0) rows.push_back(line);
  }
  return rows;
}

std::string key_of(const std::string& row) {
  const std::size_t open = row.find('`');
  return row.substr(open + 1, row.find('`', open + 1) - open - 1);
}

TEST(FieldTables, DocsKeyTablesAreTheTables) {
  const std::vector<std::string> documented = documented_rows();
  ASSERT_FALSE(documented.empty());
  std::vector<std::string> generated = top_level_rows(Scenario{});
  const std::vector<std::string> keys = key_rows(Scenario{});
  generated.insert(generated.end(), keys.begin(), keys.end());
  // Every table row is in the document, byte for byte ...
  for (const std::string& row : generated) {
    const bool present = std::find(documented.begin(), documented.end(), row) != documented.end();
    std::string doc_row = "(none)";
    for (const std::string& d : documented)
      if (key_of(d) == key_of(row)) doc_row = d;
    EXPECT_TRUE(present) << "the tables give\n  " << row << "\nthe document has\n  " << doc_row;
  }
  // ... and every documented key has a table row.
  std::set<std::string> generated_keys;
  for (const std::string& row : generated) generated_keys.insert(key_of(row));
  for (const std::string& row : documented)
    EXPECT_TRUE(generated_keys.count(key_of(row))) << "documented but in no table: " << row;
  EXPECT_EQ(documented.size(), generated.size());
}

TEST(FieldTables, MarkdownRows) {
  std::vector<std::string> rows;
  append_key_rows(rows, NomotoParams{}, "vessel");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "| `vessel.K` | 1/s | 0.707 | finite, ≠ 0; 1e-6 ≤ \\|K/T\\| ≤ 1e6 1/s² (the rudder is commanded through T/K) | rudder gain K (paper section 5) |");
  rows.clear();
  append_key_rows(rows, RudderLimits{}, "rudder");
  EXPECT_EQ(rows[1], "| `rudder.max_rate` | rad/s | `.inf` | > 0, `.inf` = no limit | bound on \\|δ'\\| (no limit, as in the paper) |");
}

}  // namespace test_fields
