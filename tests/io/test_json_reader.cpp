// The strict, bounded JSON reader (scenario/json_reader.hpp) and the YAML dialect shared by
// every YAML reader (scenario/yaml_reader.hpp): docs/reliability.md, section 11.
#include <gtest/gtest.h>

#include <string>

#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace test_json_reader {

using trackline::io::Json;
using trackline::io::ScenarioError;
namespace detail = trackline::io::detail;

constexpr detail::JsonLimits kLimits{1024, 4, 10};

std::string error_of(const std::string& text, const detail::JsonLimits& limits = kLimits) {
  try {
    (void)detail::parse_json_text(text, "f.json", limits);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReader, ParsesValidJson) {
  const Json j = detail::parse_json_text(R"({"a": [1, {"b": "x"}], "c": null})", "f.json", kLimits);
  EXPECT_EQ(j["a"][1]["b"], "x");
}

TEST(JsonReader, RefusesADuplicateKeyWithItsPathAndBothPlaces) {
  EXPECT_EQ(error_of("{\"a\": 1,\n \"a\": 2}"), "f.json:2:2: a: duplicate key (first given at line 1, column 2)");
  EXPECT_EQ(error_of(R"({"rows": [{}, {"k": 1, "k": 2}]})"),
            "f.json:1:24: rows[1].k: duplicate key (first given at line 1, column 16)");
  // Compared decoded: "\u0061" is "a".
  EXPECT_NE(error_of(R"({"a": 1, "\u0061": 2})").find("duplicate key"), std::string::npos);
  // The same key in two objects is not a duplicate.
  EXPECT_EQ(error_of(R"({"x": {"a": 1}, "y": {"a": 2}})"), "");
}

TEST(JsonReader, RefusesNestingBeyondTheLimitBeforeParsing) {
  EXPECT_EQ(error_of("[[[[1]]]]"), "");
  EXPECT_EQ(error_of("[[[[[1]]]]]"), "f.json:1:5: nested deeper than 4 levels");
  // Brackets inside strings do not count; 50,000 levels are refused, not a crash.
  EXPECT_EQ(error_of(R"(["[[[[[[[["])"), "");
  EXPECT_NE(error_of(std::string(50000, '['), {1 << 20, 4, 1 << 20}).find("nested deeper"), std::string::npos);
}

// Counted before nlohmann builds a value: brackets and commas outside strings.
TEST(JsonReader, RefusesMoreElementsThanTheLimitBeforeParsing) {
  EXPECT_EQ(error_of("[1,2,3,4,5,6,7,8,9]"), "");  // 1 bracket + 8 commas
  EXPECT_EQ(error_of("[1,2,3,4,5,6,7,8,9,10]"), "");
  EXPECT_EQ(error_of("[1,2,3,4,5,6,7,8,9,10,11]"),
            "f.json:1:22: more than 10 elements (array items and object members)");
  EXPECT_EQ(error_of(R"(["a,b,c,d,e,f,g,h,i,j,k,l"])"), "");  // commas in strings do not count
}

// Finding F3 (merge_input): nlohmann throws out_of_range, not parse_error, on such a number.
TEST(JsonReader, RefusesANumberBeyondADoubleAtItsPlace) {
  EXPECT_EQ(error_of("{\"shards\":\n 15235e646}"),
            "f.json:2:2: not valid JSON: the number 15235e646 is out of range for a double");
}

// Finding F4: nlohmann stops at a NUL byte as at the end of the input.
TEST(JsonReader, RefusesANulByteWhereverItIs) {
  EXPECT_EQ(error_of(std::string("{\"a\": 1}\0{\"\xff\": 2}", 17)),
            "f.json:1:9: not a text file (control character 0x00)");
  EXPECT_EQ(error_of(std::string("\"a\0\"", 4)), "f.json:1:3: not a text file (control character 0x00)");
}

TEST(JsonReader, PlacesSyntaxErrorsAndSizeLimits) {
  EXPECT_NE(error_of("{\n  \"a\": }").find("f.json:2:8: not valid JSON"), std::string::npos) << error_of("{\n  \"a\": }");
  EXPECT_NE(error_of(std::string(2000, ' ')).find("file is 2000 bytes; the limit is 1024 bytes"), std::string::npos);
}

TEST(JsonReader, HandsTheRowsOverOneByOne) {
  std::vector<std::size_t> seen;
  const Json j = detail::parse_json_text(R"({"rows": [{"a": 1}, 2, [3]], "other": [4]})", "f.json", kLimits,
                                         [&](std::size_t i, const Json&) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(j["rows"].empty());  // not kept
  EXPECT_EQ(j["other"].size(), 1u);
}

// ---- one YAML dialect ---------------------------------------------------------------------

std::string yaml_error(const std::string& text) {
  try {
    (void)detail::load_mapping_document(text, "f.yaml", "scenario");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlDialect, RefusesTagsAnchorsAliasesAndMergeKeysAlike) {
  EXPECT_EQ(yaml_error("a: !!int 0.707\n"), "f.yaml:1:4: tags (!!int) are not supported; write the value without one");
  EXPECT_EQ(yaml_error("a: !foo 1\n"), "f.yaml:1:4: tags (!foo) are not supported; write the value without one");
  EXPECT_EQ(yaml_error("a: !!binary AAAA\n"),
            "f.yaml:1:4: tags (!!binary) are not supported; write the value without one");
  EXPECT_EQ(yaml_error("a: &x 1\nb: *x\n"),
            "f.yaml:1:4: anchors and aliases (&name, *name) are not supported; write the value out");
  EXPECT_EQ(yaml_error("a: {<<: {b: 1}}\n"), "f.yaml:1:5: merge keys (<<) are not supported; write the keys out");
  // "<<" as a value, or quoted, is a plain string, not a merge key.
  EXPECT_EQ(yaml_error("a: <<\nb: {'<<': 1}\n"), "");
  EXPECT_EQ(yaml_error("a: \"x\"\nb: [1, {c: 2}]\n"), "");
}

// Counted before a node is built: the limit bounds yaml-cpp's memory (~500 bytes a value).
TEST(YamlDialect, RefusesMoreValuesThanTheLimitAtTheFirstOneTooMany) {
  const std::size_t limit = trackline::io::scenario_max_values;
  // The top-level mapping, "a" and its list: 3 values besides the items.
  const auto list_of = [](std::size_t items) {
    std::string text = "a: [";
    for (std::size_t i = 0; i < items; ++i) text += i == 0 ? "0" : ",0";
    return text + "]\n";
  };
  EXPECT_EQ(yaml_error(list_of(limit - 3)), "");
  const std::string error = yaml_error(list_of(limit - 2));
  EXPECT_EQ(error, "f.yaml:1:" + std::to_string(5 + 2 * (limit - 3)) + ": more than " + std::to_string(limit) +
                       " values (scalars, lists and mappings); a scenario is limited to that many");
  const detail::Origin origin{"--set a=x", 0, 0};
  try {
    (void)detail::load_value_document(list_of(limit).substr(3), origin, "a");
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "--set a=x: a: more than " + std::to_string(limit) +
                                         " values (scalars, lists and mappings); a --set value is limited to that many");
  }
}

TEST(YamlDialect, AnOverrideValueIsOneDocumentOfTheSameDialect) {
  const detail::Origin origin{"--set a=x", 0, 0};
  const auto error = [&](const std::string& text) {
    try {
      (void)detail::load_value_document(text, origin, "a");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("1\n---\nb: 2"),
            "--set a=x: a: the value is not valid YAML: more than one YAML document; a --set value is one value");
  EXPECT_EQ(error("!!int 0.707"), "--set a=x: a: tags (!!int) are not supported; write the value without one");
  EXPECT_EQ(error("{<<: {b: 1}}"), "--set a=x: a: merge keys (<<) are not supported; write the keys out");
  EXPECT_EQ(error("[1, 2]"), "");
}

}  // namespace test_json_reader
