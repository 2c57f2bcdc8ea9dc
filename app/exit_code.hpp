#pragma once
/// @file
/// The exit codes of the trackline CLI (sysexits.h values where one fits), and their
/// descriptions for --help; docs/cli.md lists the same table.

#include <array>
#include <string>
#include <string_view>

namespace trackline::cli {

/// What `trackline` returns to the shell.
enum class ExitCode : int {
  success = 0,     ///< done; also for a run that ends not_converged or limit_cycle
  run_failed = 1,  ///< run: the run became non-finite; compare: one of its runs did; sweep/merge: some case failed;
                   ///< tune: nothing feasible
  usage = 64,      ///< bad command line: unknown flag, missing argument (EX_USAGE)
  invalid_scenario = 65,  ///< invalid scenario or --set override; report: a malformed summary (EX_DATAERR)
  no_input = 66,          ///< scenario file missing or unreadable; report: no output directory (EX_NOINPUT)
  figures_failed = 69,    ///< the data are written, but gnuplot failed or timed out on a figure (EX_UNAVAILABLE)
  internal = 70,          ///< a bug or out of memory (EX_SOFTWARE)
  cannot_create = 73,     ///< output directory cannot be created (EX_CANTCREAT)
  cannot_write = 74,      ///< an output file or stdout cannot be written (EX_IOERR)
  in_use = 75,            ///< the output directory is in use by another trackline (EX_TEMPFAIL: try again)
};

/// The integer the process returns.
[[nodiscard]] constexpr int to_int(ExitCode code) noexcept { return static_cast<int>(code); }

/// One line of the exit-code table.
struct ExitCodeDoc {
  ExitCode code;
  std::string_view meaning;
};

/// Every exit code with its meaning, in the order --help shows them.
inline constexpr std::array<ExitCodeDoc, 10> exit_code_docs{{
    {ExitCode::success, "success (a run that ends not_converged or limit_cycle also succeeds)"},
    {ExitCode::run_failed,
     "run: the run became non-finite (summary.json is written and names the step and time); sweep, merge: at "
     "least one case failed (all outputs are written, failures carry their reason); compare: a controller's run "
     "became non-finite; tune: no candidate was feasible"},
    {ExitCode::usage, "usage error: unknown flag, missing or malformed argument"},
    {ExitCode::invalid_scenario,
     "invalid scenario: bad YAML, unknown/duplicate key, wrong type, out-of-range value, bad --set; a --from "
     "file that is not a manifest of this command; report: DIR's summary.json or results.json is malformed"},
    {ExitCode::no_input,
     "the scenario, spec or --from manifest is missing or unreadable; report: DIR is missing or not a trackline "
     "output directory, or a file it reads there is not a regular file"},
    {ExitCode::figures_failed,
     "the data files, scripts and manifest are written, but gnuplot failed on a figure or exceeded "
     "--figure-timeout (the reason is on stderr); that figure's .png/.svg are absent"},
    {ExitCode::internal, "internal error (a bug, or out of memory)"},
    {ExitCode::cannot_create,
     "the output directory cannot be created or written (e.g. it is an existing regular file, or read-only); "
     "checked before computing"},
    {ExitCode::cannot_write,
     "an output file (or stdout: a full device, a closed pipe) cannot be written; nothing half-written is left"},
    {ExitCode::in_use,
     "the output directory is in use by another trackline (its pid is named); nothing is written, try again "
     "when it has finished"},
}};

/// The table as the --help epilog.
[[nodiscard]] inline std::string exit_code_epilog() {
  std::string out = "\nExit codes:\n";
  for (const ExitCodeDoc& d : exit_code_docs) {
    const std::string code = std::to_string(to_int(d.code));
    out += "  " + std::string(4 - code.size(), ' ') + code + "  " + std::string(d.meaning) + "\n";
  }
  return out;
}

}  // namespace trackline::cli
