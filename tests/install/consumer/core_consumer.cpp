// Uses the core library through the umbrella header only: runs the paper's case 1 with TLC
// and prints the version and the ITAE of w_e, which check_install.cmake compares with the
// value of Table 2.
#include <trackline/trackline.hpp>

#include <cstdio>
#include <string>

int main() {
  const trackline::Scenario scenario = trackline::paper::case_scenario(1, trackline::ControllerType::tlc);
  const trackline::RunResult result = trackline::simulate(scenario);
  // Four digits, as Table 2 prints it (16.82); the io consumer checks the full value.
  std::printf("version %s\nrevision %s\nitae_we %.4g\n", std::string(trackline::version).c_str(),
              std::string(trackline::build_revision()).c_str(), result.metrics.itae_we);
  return result.status == trackline::RunStatus::converged ? 0 : 1;
}
