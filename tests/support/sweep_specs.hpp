// Sweep specs over the CLI tests' base scenario (tests/cli/fixtures/sweep_base.yaml, 20 s
// of the paper's case 3), shared by the sweep test files.
#pragma once

#include <filesystem>
#include <string>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::test {

/// The CLI tests' fixtures, where the specs' `base: sweep_base.yaml` is found.
inline std::filesystem::path cli_fixtures() {
  return std::filesystem::path(TRACKLINE_SOURCE_DIR) / "tests" / "cli" / "fixtures";
}

/// The spec `base: sweep_base.yaml` followed by `body`, parsed as "spec.yaml".
inline io::SweepSpec spec_from(const std::string& body) {
  return io::parse_sweep_spec("base: sweep_base.yaml\n" + body, "spec.yaml", cli_fixtures());
}

/// The message of the ScenarioError that parsing `body` throws ("" if none).
inline std::string spec_error(const std::string& body) {
  try {
    (void)spec_from(body);
  } catch (const io::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace trackline::test
