// The enumerations' scenario spellings (core/spelling.hpp): one table each, from which
// to_string, parse_spelling and all_values follow, with no fallback to another value.

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "trackline/control/connection.hpp"
#include "trackline/control/los.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/manoeuvre.hpp"

namespace test_spelling {

using namespace trackline;

/// Every value of E prints as its own name, that name parses back to it, and no two values
/// share a name.
template <class E>
void expect_round_trip(std::size_t expected_count) {
  EXPECT_EQ(all_values<E>.size(), expected_count);
  std::set<std::string_view> names;
  for (const E value : all_values<E>) {
    const std::string_view name = to_string(value);
    EXPECT_NE(name, "unknown");
    EXPECT_TRUE(names.insert(name).second) << "two values are spelled " << name;
    EXPECT_EQ(parse_spelling<E>(name), value) << name;
  }
  EXPECT_FALSE(parse_spelling<E>("").has_value());
  EXPECT_FALSE(parse_spelling<E>("no such value").has_value());
}

TEST(Spelling, EveryEnumerationRoundTrips) {
  expect_round_trip<SoldStart>(2);
  expect_round_trip<SoldSwitch>(2);
  expect_round_trip<HeadingSource>(2);
  expect_round_trip<CircleDirection>(2);
  expect_round_trip<ManoeuvreType>(3);
  expect_round_trip<AtMaxRate>(2);
  expect_round_trip<GainSource>(2);
  expect_round_trip<paper::ParameterSet>(2);
}

TEST(Spelling, TheScenarioSpellingsAreTheDocumentedOnes) {
  EXPECT_EQ(to_string(SoldStart::command), "command");
  EXPECT_EQ(to_string(SoldSwitch::restart), "restart");
  EXPECT_EQ(to_string(HeadingSource::course), "course");
  EXPECT_EQ(to_string(CircleDirection::cw), "cw");
  EXPECT_EQ(to_string(ManoeuvreType::turning_circle), "turning-circle");
  EXPECT_EQ(to_string(ManoeuvreType::heading_steps), "heading-steps");
  EXPECT_EQ(to_string(AtMaxRate::keep_acceleration), "keep-acceleration");
  EXPECT_EQ(to_string(GainSource::derived), "derived");
  EXPECT_EQ(to_string(GainSource::given), "given");
  EXPECT_EQ(to_string(paper::ParameterSet::reproduction), "default");
}

TEST(Spelling, AValueOutsideTheTableIsUnknownNotAnotherValue) {
  // What a two-way ternary printed as the second name: a value the table does not list.
  const auto stray = static_cast<HeadingSource>(7);
  EXPECT_EQ(to_string(stray), "unknown");
  EXPECT_EQ(to_string(static_cast<CircleDirection>(5)), "unknown");
}

}  // namespace test_spelling
