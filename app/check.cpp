/// @file
/// `trackline check SCENARIO [--set ...]`: validate a scenario and print it resolved.

#include <iostream>
#include <memory>

#include "commands.hpp"

namespace trackline::cli {

Command add_check(CLI::App& parent) {
  struct Options {
    std::string scenario;
    std::vector<std::string> overrides;
  };
  const auto [app, options] = add_subcommand<Options>(
      parent, "check", "Validate a scenario and print it resolved: every key, with its unit, meaning and source",
      "\nNotes and warnings go to stderr; exit 0 if the scenario is valid.\n");
  add_scenario_argument(*app, options->scenario);
  add_set_option(*app, options->overrides);
  return {app, [options] {
            const Scenario scenario = load_scenario_reporting(options->scenario, options->overrides).scenario;
            std::cout << io::to_yaml(scenario, true);
            return ExitCode::success;
          }};
}

}  // namespace trackline::cli
