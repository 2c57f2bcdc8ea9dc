/// @file
/// `trackline design SCENARIO [--all] [--set ...]`: the gains of the scenario's controller
/// (or of every built-in one), each with its value and the reason: the design rule with its
/// numbers (docs/tuning.md) or "given".

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/sim/gain_design.hpp"

namespace trackline::cli {

namespace {


std::string limit_text(double value, std::string_view unit) {
  return std::isfinite(value) ? format_short(value, 4) + " " + std::string(unit) : std::string("none");
}

}  // namespace

Command add_design(CLI::App& parent) {
  struct Options {
    std::string scenario;
    std::vector<std::string> overrides;
    bool all = false;
  };
  const auto [app, options] = add_subcommand<Options>(
      parent, "design",
      "Print the gains of the scenario's controller with the reason for each: the design rule from the design model "
      "and the yaw input's limits (docs/tuning.md), or given",
      "\nEach gain's value is the one the scenario runs with (controller.gains: derived derives every gain key the "
      "scenario does not set; given keeps them all). Notes and warnings go to stderr; exit 0 if the scenario is "
      "valid.\n");
  add_scenario_argument(*app, options->scenario);
  app->add_flag("--all", options->all, "Every built-in controller's gains, not only those of controller.type");
  add_set_option(*app, options->overrides);
  return {app, [options] {
            const Scenario scenario = load_scenario_reporting(options->scenario, options->overrides).scenario;
            const GainDesign design = scenario_gain_design(scenario);
            const NomotoParams model = scenario.resolved_controller().tlc.model;
            const YawInputLimits limits = yaw_input_limits(scenario);
            const std::string_view unit = scenario.vessel.yaw_input().is_angle ? "rad" : "N m";
            const std::string rate_unit = std::string(unit) + "/s";
            std::ostringstream out;
            out << "scenario          " << scenario.name << '\n'
                << "controller        "
                << (options->all ? std::string("all") : std::string(to_string(scenario.controller.type))) << '\n'
                << "controller.gains  " << to_string(scenario.controller.gains) << '\n'
                << "design model      K = " << format_short(model.K, 6) << ", T = " << format_short(model.T, 6)
                << " s, alpha = " << format_short(model.alpha, 6) << " s^2, U = " << format_short(model.speed, 6)
                << " m/s (b = K/T = " << format_short(model.K / model.T, 4) << ")\n"
                << "yaw input limits  " << limit_text(limits.max_input, unit) << ", rate "
                << limit_text(limits.max_rate, rate_unit) << "\n\n";
            std::size_t width = 4;
            for (const DesignedGain& g : design.gains) width = std::max(width, g.key.size());
            out << std::left << std::setw(static_cast<int>(width) + 2) << "gain" << std::setw(14) << "value"
                << std::setw(28) << "used by"
                << "reason\n";
            for (const DesignedGain& g : design.gains) {
              if (!options->all && !gain_used_by_includes(g.used_by, to_string(scenario.controller.type))) continue;
              out << std::left << std::setw(static_cast<int>(width) + 2) << g.key << std::setw(14)
                  << format_short(g.value, 6) << std::setw(28) << g.used_by
                  << (g.derived ? g.reason
                      : scenario.controller.gains == GainSource::given
                          ? std::string("given (controller.gains: given)")
                          : "given (the scenario sets controller." + std::string(g.key) + ")")
                  << '\n';
            }
            std::cout << out.str();
            return ExitCode::success;
          }};
}

}  // namespace trackline::cli
