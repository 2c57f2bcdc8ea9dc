// The optimised closed-loop step (shared trigonometry, eta once per distinct stage time, the
// fuzzy basis from one exponential and a recurrence as an outer product, states built in
// place) reproduces the plain implementation: every summary index and the final state of the
// paper's 15 runs agree with reference_runs.csv, written by make_reference_runs.cpp from the
// code before those changes, to 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_optimisation_equivalence {

using namespace trackline;

struct ReferenceRun {
  std::string controller, parameter_set;
  int paper_case = 0;
  std::vector<double> values;  // itae_we .. final_r, in the file's column order
};

std::vector<ReferenceRun> read_reference() {
  std::ifstream in(std::string(TRACKLINE_SOURCE_DIR) + "/tests/regression/reference_runs.csv");
  std::vector<ReferenceRun> runs;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream fields(line);
    ReferenceRun run;
    std::string cell;
    std::getline(fields, run.controller, ',');
    std::getline(fields, cell, ',');
    run.paper_case = std::stoi(cell);
    std::getline(fields, run.parameter_set, ',');
    while (std::getline(fields, cell, ',')) run.values.push_back(std::stod(cell));
    runs.push_back(run);
  }
  return runs;
}

// Relative agreement, with an absolute floor for quantities that end near zero (the final
// heading and yaw rate are of order 1e-6 and 1e-7).
void expect_close(double actual, double expected, const std::string& what) {
  const double tolerance = 1e-9 * std::max(std::abs(expected), 1e-3);
  EXPECT_NEAR(actual, expected, tolerance) << what;
}

TEST(OptimisationEquivalence, PaperRunsMatchThePlainImplementation) {
  const std::vector<ReferenceRun> runs = read_reference();
  ASSERT_EQ(runs.size(), 15u);
  for (const ReferenceRun& ref : runs) {
    const auto type = parse_controller_type(ref.controller);
    ASSERT_TRUE(type.has_value()) << ref.controller;
    const paper::ParameterSet set =
        ref.parameter_set == "printed" ? paper::ParameterSet::printed : paper::ParameterSet::reproduction;
    Sample last{};
    const RunResult r = simulate(paper::case_scenario(ref.paper_case, *type, set), [&](const Sample& s) { last = s; });
    ASSERT_NE(r.status, RunStatus::non_finite);
    const std::vector<double> actual{r.metrics.itae_we,        r.metrics.iae_y,          r.metrics.itae_y,
                                     r.metrics.final_abs_y,    r.metrics.max_abs_rudder, r.metrics.total_rudder_variation,
                                     last.vessel.x,            last.vessel.y,            last.vessel.psi,
                                     last.vessel.r};
    static const char* names[] = {"itae_we", "iae_y",   "itae_y",  "final_abs_y", "max_abs_rudder",
                                  "total_rudder_variation", "final_x", "final_y", "final_psi", "final_r"};
    ASSERT_EQ(ref.values.size(), actual.size());
    for (std::size_t i = 0; i < actual.size(); ++i)
      expect_close(actual[i], ref.values[i],
                   ref.controller + " case " + std::to_string(ref.paper_case) + " " + ref.parameter_set + " " + names[i]);
  }
}

}  // namespace test_optimisation_equivalence
