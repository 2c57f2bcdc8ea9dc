// Uses the io libraries as installed: reads the scenario file named on the command line,
// runs it, and prints the summary JSON that `trackline run` writes to DIR/summary.json
// (check_install.cmake compares the two byte for byte).
#include <trackline/output/json.hpp>
#include <trackline/scenario/scenario_file.hpp>
#include <trackline/trackline.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: io_consumer SCENARIO\n";
    return 2;
  }
  try {
    const trackline::Scenario scenario = trackline::io::load_scenario(argv[1]).scenario;
    const trackline::RunResult result = trackline::simulate(scenario);
    std::cout << trackline::io::json_text(trackline::io::summary_json(scenario, result));
  } catch (const std::exception& e) {
    std::cerr << "io_consumer: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
