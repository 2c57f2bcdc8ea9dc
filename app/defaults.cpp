/// @file
/// `trackline defaults [--controller TYPE]`: print a complete, commented default scenario.

#include <iostream>
#include <memory>

#include "commands.hpp"

namespace trackline::cli {

Command add_defaults(CLI::App& parent) {
  auto name = std::make_shared<std::string>(to_string(ControllerParams{}.type));
  CLI::App* app = parent.add_subcommand(
      "defaults", "Print a complete, commented scenario with every default: trackline defaults > my.yaml");
  std::vector<std::string> names;
  for (ControllerType t : all_controller_types) names.emplace_back(to_string(t));  // the registry
  app->add_option("--controller", *name, "Controller of the scenario")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  return {app, [name] {
            // IsMember has admitted only names that parse.
            std::cout << io::defaults_yaml(*parse_controller_type(*name));
            return ExitCode::success;
          }};
}

}  // namespace trackline::cli
