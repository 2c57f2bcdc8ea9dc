#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/report.hpp"
#include "trackline/sim/batch.hpp"

namespace trackline::cli {

void add_set_option(CLI::App& command, std::vector<std::string>& overrides) {
  // One value per --set, so that a following positional argument is never swallowed.
  command
      .add_option("--set", overrides,
                  "Override one scenario key after the file is read; the value is YAML "
                  "(e.g. --set vessel.T=0.4 --set disturbance.constant=0.01). Repeatable.")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        double value = std::numeric_limits<double>::quiet_NaN();
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) value = std::numeric_limits<double>::quiet_NaN();
        } catch (const std::exception&) {
        }
        return std::isfinite(value) ? std::string() : "must be a finite number, not '" + text + "'";
      },
      "", "finite number");
}

io::LoadedScenario load_scenario_reporting(const std::string& file, const std::vector<std::string>& overrides,
                                           ScenarioUse use) {
  io::LoadedScenario loaded = io::load_scenario(file, overrides, use);
  for (const std::string& note : loaded.notes) print_diagnostic("note: " + note);
  for (const std::string& warning : loaded.warnings) print_diagnostic("warning: " + warning);
  return loaded;
}

// User text (a scenario name, a key, a path) reaches stderr only escaped: no terminal control.
void print_diagnostic(const std::string& message) {
  std::cerr << "trackline: " << io::terminal_text(message, true) << '\n';
}

std::string shown(const std::filesystem::path& path) { return io::terminal_text(path.string()); }

void report_non_finite(const RunResult& result, const std::filesystem::path& details, const std::string& who) {
  print_diagnostic((who.empty() ? "" : who + ": ") + "the run became non-finite at step " +
                   std::to_string(result.failed_step) + " (t = " + format_short(result.failed_time, 6) + " s); see " +
                   details.string());
}

void check_cost(const io::RunCost& cost, std::string_view what, bool allow_long) {
  io::check_cost(cost, what, "pass --allow-long", allow_long,
                        [](const std::string& estimate) { print_diagnostic("warning: " + estimate); });
}

void add_allow_long_option(CLI::App& command, bool& allow_long) {
  command.add_flag("--allow-long", allow_long,
                   "Run even when the job is estimated above 10 min of CPU time, 1 GB written or 1 GB held in "
                   "memory (refused otherwise; docs/cli.md, \"Cost limits\")");
}

CLI::Option* add_out_option(CLI::App& command, std::string& out, const std::string& text) {
  return command.add_option("--out", out, text)->type_name("DIR");
}

CLI::Option* add_figure_options(CLI::App& command, bool& no_figures, const std::string& text) {
  CLI::Option* flag = command.add_flag("--no-figures", no_figures, text);
  add_figure_timeout_option(command);
  return flag;
}

void add_lanes_option(CLI::App& command, std::size_t& lanes) {
  command
      .add_option_function<std::string>(
          "--lanes", [&lanes](const std::string& value) { lanes = parse_lanes(value).value_or(0); },  // checked below
          "Cases of one structure run together in SIMD lanes: auto (the machine's widest: 8 with AVX-512, 4 "
          "with AVX2, 2 with SSE2), 2, 4, 8, or off (one case at a time); the results do not depend on it")
      ->check(CLI::IsMember({"auto", "off", "2", "4", "8"}))
      ->type_name("auto|off|2|4|8")
      ->default_str("auto");
}

void add_jobs_option(CLI::App& command, unsigned& jobs, unsigned most, const std::string& text) {
  command.add_option("--jobs", jobs, text)->check(CLI::Range(1u, most))->capture_default_str();
}

void add_scenario_argument(CLI::App& command, std::string& scenario) {
  command.add_option("SCENARIO", scenario, "Scenario file (YAML)")->required();
}

CLI::Option* add_replayable_scenario_argument(CLI::App& command, std::string& scenario) {
  return command.add_option("SCENARIO", scenario, "Scenario file (YAML); trackline defaults prints a template");
}

}  // namespace trackline::cli
