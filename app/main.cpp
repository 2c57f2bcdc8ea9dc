/// @file
/// The trackline CLI: parses the command line, runs one subcommand, and is the one place
/// that catches exceptions and turns them into a message and an exit code.

#include <signal.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/version.hpp"

using trackline::cli::ExitCode;
using trackline::cli::print_diagnostic;
using trackline::cli::to_int;

namespace {

/// Results on stdout are output too: a full device or a closed pipe must not pass as success.
/// False (after saying so) if what was written to stdout did not all reach it.
bool stdout_written() {
  std::cout.flush();
  if (std::cout) return true;
  print_diagnostic("cannot write standard output");
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // A closed pipe on stdout (`trackline defaults | head -1`) is a write error (EPIPE, exit 74)
  // reported like any other, not a silent death by SIGPIPE (141).
  ::signal(SIGPIPE, SIG_IGN);
  // SIGINT, SIGTERM, SIGHUP: remove the temporaries, kill gnuplot, then die by the signal.
  trackline::cli::install_interrupt_cleanup();
  // Every file a command reads is an input that no output of it may replace (exit 64).
  trackline::io::detail::set_file_read_observer(&trackline::io::register_input);
  CLI::App app(
      "trackline: path-following control of underactuated USVs, reproducing Qiu et al. 2018 "
      "(TLC, NDO-TLC, FDO-TLC).",
      "trackline");
  // "trackline 0.1.0 (git 0123456789ab)": the version from CMakeLists.txt's project() and the
  // revision the build was made from.
  app.set_version_flag("--version", "trackline " + std::string(trackline::version) + " (git " +
                                        std::string(trackline::build_revision()) + ")");
  // At most one; "none" is reported after parsing, so that an unknown word is named first.
  app.require_subcommand(0, 1);
  const std::array commands{
      trackline::cli::add_reproduce(app), trackline::cli::add_run(app),      trackline::cli::add_compare(app),
      trackline::cli::add_check(app),     trackline::cli::add_design(app),   trackline::cli::add_tune(app),
      trackline::cli::add_defaults(app),  trackline::cli::add_sweep(app),    trackline::cli::add_merge(app),
      trackline::cli::add_manoeuvre(app), trackline::cli::add_identify(app), trackline::cli::add_report(app)};
  app.footer(trackline::cli::exit_code_epilog());
  for (const auto& command : commands)
    command.app->footer(command.app->get_footer() + trackline::cli::exit_code_epilog());

  trackline::cli::record_invocation(argc, argv);
  // The first word names the command (the top level has only options): CLI11 would call an
  // unknown one "not expected", as though a command had been given.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string_view word = argv[1];
    std::vector<std::string_view> names;
    for (const auto& command : commands) names.push_back(command.app->get_name());
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      const auto near = trackline::io::detail::closest_name(word, names);
      print_diagnostic("unknown command '" + std::string(word) + "'" + (near ? " (did you mean " + *near + "?)" : "") +
                       " (see trackline --help)");
      return to_int(ExitCode::usage);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; CLI11 prints them.
    if (e.get_exit_code() == 0) {
      const int code = app.exit(e);
      return stdout_written() ? code : to_int(ExitCode::cannot_write);
    }
    print_diagnostic(std::string(e.what()) + " (see trackline --help)");
    return to_int(ExitCode::usage);
  }

  const auto chosen = std::find_if(commands.begin(), commands.end(), [](const auto& c) { return c.app->parsed(); });
  if (chosen == commands.end()) {
    print_diagnostic(
        "a command is required: reproduce, run, compare, check, design, tune, defaults, sweep, merge, manoeuvre, "
        "identify or "
        "report (see trackline --help)");
    return to_int(ExitCode::usage);
  }
  try {
    ExitCode code = chosen->run();
    if (!stdout_written()) return to_int(ExitCode::cannot_write);
    // Everything else is written and committed; a figure gnuplot could not render is missing.
    for (const std::string& note : trackline::io::output_notes()) print_diagnostic("note: " + note);
    const std::vector<std::string> failures = trackline::cli::figure_failures();
    for (const std::string& failure : failures) print_diagnostic("figure not rendered: " + failure);
    if (!failures.empty() && code == ExitCode::success) code = ExitCode::figures_failed;
    return to_int(code);
  } catch (const trackline::io::ScenarioError& e) {
    // Every error the reader found, one a line, then their count (ScenarioError::report).
    std::istringstream lines(e.report());
    for (std::string line; std::getline(lines, line);) print_diagnostic(line);
    return to_int(ExitCode::invalid_scenario);
  } catch (const trackline::ParameterError& e) {
    print_diagnostic(std::string("invalid scenario: ") + e.what());
    return to_int(ExitCode::invalid_scenario);
  } catch (const trackline::io::InputError& e) {
    print_diagnostic(e.what());
    return to_int(ExitCode::no_input);
  } catch (const trackline::io::OutputError& e) {
    print_diagnostic(e.what());
    switch (e.kind()) {
      case trackline::io::OutputError::Kind::create:
        return to_int(ExitCode::cannot_create);
      case trackline::io::OutputError::Kind::in_use:
        return to_int(ExitCode::in_use);
      case trackline::io::OutputError::Kind::input:
        return to_int(ExitCode::usage);
      case trackline::io::OutputError::Kind::write:
        break;
    }
    return to_int(ExitCode::cannot_write);
  } catch (const CLI::Error& e) {
    // A command line that only the command itself can judge (merge --out naming an input).
    print_diagnostic(std::string(e.what()) + " (see trackline --help)");
    return to_int(ExitCode::usage);
  } catch (const std::bad_alloc&) {
    print_diagnostic("out of memory");
    return to_int(ExitCode::internal);
  } catch (const std::exception& e) {
    print_diagnostic(std::string("internal error: ") + e.what());
    return to_int(ExitCode::internal);
  }
}
