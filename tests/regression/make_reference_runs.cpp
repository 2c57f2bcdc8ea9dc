// Writes tests/regression/reference_runs.csv: every summary index and the final vessel state of
// the paper's 15 runs (3 controllers x 3 cases, default parameters; NDO-TLC and FDO-TLC also
// with the printed ones), as trackline::simulate computes them. test_optimisation_equivalence
// checks that the library still produces these to 1e-9 relative.
//
// The committed file was written by the code as it stood before the issue-3 optimisations
// (commit 861ec8b plus this program), so the test pins the optimised step to the plain one:
//
//   cmake --build build --target trackline_make_reference_runs
//   build/tests/trackline_make_reference_runs > tests/regression/reference_runs.csv
//
// Regenerate only after a change that is meant to move the numbers, and say why in the commit.
#include <cstdio>
#include <string>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

int main() {
  using namespace trackline;
  std::printf("# Summary indices and final state of the paper's runs, step 0.01 s, 520 s.\n");
  std::printf("# Written by tests/regression/make_reference_runs.cpp; see the command there.\n");
  std::printf(
      "controller,case,parameter_set,itae_we,iae_y,itae_y,final_abs_y,max_abs_rudder,total_rudder_variation,"
      "final_x,final_y,final_psi,final_r\n");
  for (const paper::ParameterSet set : {paper::ParameterSet::reproduction, paper::ParameterSet::printed}) {
    for (const ControllerType c : paper::table2_controllers) {
      if (set == paper::ParameterSet::printed && c == ControllerType::tlc) continue;  // same as default
      for (int k = 1; k <= paper::case_count; ++k) {
        Sample last{};
        const RunResult r = simulate(paper::case_scenario(k, c, set), [&](const Sample& s) { last = s; });
        if (r.status == RunStatus::non_finite) return 1;
        std::printf("%s,%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                    std::string(to_string(c)).c_str(), k, std::string(trackline::to_string(set)).c_str(),
                    r.metrics.itae_we, r.metrics.iae_y, r.metrics.itae_y, r.metrics.final_abs_y,
                    r.metrics.max_abs_rudder, r.metrics.total_rudder_variation, last.vessel.x, last.vessel.y,
                    last.vessel.psi, last.vessel.r);
      }
    }
  }
  return 0;
}
