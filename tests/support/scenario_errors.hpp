// The scenario-parsing helper that the validation test files share (test_sense.cpp,
// test_nonsense.cpp): what a scenario text's ScenarioError says.
#pragma once

#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"

namespace trackline::test {

/// The message of the ScenarioError that parsing `text` with `overrides` throws ("" if none).
inline std::string scenario_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)io::parse_scenario(text, "case.yaml", overrides);
  } catch (const io::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace trackline::test
