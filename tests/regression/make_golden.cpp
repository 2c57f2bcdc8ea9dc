// Writes tests/regression/golden_itae.csv: the ITAE of w_e for the 9 cells of the paper's
// Table 2 with the library's default (reproduction) parameters, as trackline::simulate
// computes them. Regenerate deliberately, after a change that is meant to move the numbers:
//
//   cmake --build build-core --target trackline_make_golden
//   build-core/tests/trackline_make_golden > tests/regression/golden_itae.csv
//
// and say in the commit why the values moved. The test (test_table2.cpp) reads the file.
#include <cstdio>
#include <string>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

int main() {
  std::printf("# ITAE of w_e [rad s^2], paper Table 2 cells, default parameter set, RK4 step 0.01 s, 520 s.\n");
  std::printf("# Written by tests/regression/make_golden.cpp; see the command there.\n");
  std::printf("controller,case,itae_we\n");
  for (const trackline::ControllerType c : trackline::paper::table2_controllers) {
    for (int k = 1; k <= trackline::paper::case_count; ++k) {
      const trackline::RunResult r = trackline::simulate(trackline::paper::case_scenario(k, c));
      if (r.status == trackline::RunStatus::non_finite) {
        std::fprintf(stderr, "%s case %d: non-finite at step %lld\n", std::string(trackline::to_string(c)).c_str(), k,
                     static_cast<long long>(r.failed_step));
        return 1;
      }
      // %.17g round-trips a double exactly.
      std::printf("%s,%d,%.17g\n", std::string(trackline::to_string(c)).c_str(), k, r.metrics.itae_we);
    }
  }
  return 0;
}
