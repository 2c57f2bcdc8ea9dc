#pragma once
/// @file
/// Outcome of a simulation run: numerical trouble is a result, not an exception.

#include <array>
#include <cstdint>
#include <string_view>

namespace trackline {

/// How a run ended. Scoped, so it never converts to int by accident.
enum class RunStatus : std::uint8_t {
  converged,      ///< ran to the end, |y| inside the convergence band over the last 10 %, no limit cycle
  not_converged,  ///< ran to the end, finite, but outside the convergence band
  non_finite,     ///< a state, output or command became NaN or infinite; the run stopped
  /// ran to the end, finite, but the rudder kept swinging across its band in the last window
  /// (a limit cycle or chatter, model.md M80-M81), whatever |y| did
  limit_cycle,
};

/// Stable lower-case name used in JSON, CSV and messages.
constexpr std::string_view to_string(RunStatus status) noexcept {
  switch (status) {
    case RunStatus::converged: return "converged";
    case RunStatus::not_converged: return "not_converged";
    case RunStatus::non_finite: return "non_finite";
    case RunStatus::limit_cycle:
      return "limit_cycle";
  }
  return "unknown";
}

/// Every RunStatus, in declaration order.
inline constexpr std::array all_run_statuses{RunStatus::converged, RunStatus::not_converged, RunStatus::non_finite,
                                             RunStatus::limit_cycle};

/// What a status means, for people: the one description of each status name that
/// summary.json, results.json and cases.csv hold.
struct StatusMeaning {
  std::string_view name;     ///< as to_string spells it
  std::string_view meaning;  ///< one sentence
};

/// The descriptions of every status a run or a sweep case can end with: each RunStatus, and
/// `invalid`, a sweep case whose scenario was refused (study/sweep.hpp, CaseStatus). What
/// `trackline report` shows beside a status (tests/unit check that every name has one).
inline constexpr std::array status_meanings{
    StatusMeaning{"converged",
                  "the run went to its end, finite, with max |y| over the last 10 % within the convergence band "
                  "simulation.converged_cross_track and no limit cycle of the rudder (model.md M80-M81)"},
    StatusMeaning{"not_converged",
                  "the run went to its end, finite, but max |y| over the last 10 % stayed outside the convergence "
                  "band simulation.converged_cross_track: the vessel had not settled on the path"},
    StatusMeaning{"non_finite",
                  "a state, output or command became NaN or infinite, and the run stopped at that step (an "
                  "unstable step size, gains or model; summary.json names the step and the time)"},
    StatusMeaning{"limit_cycle",
                  "the run went to its end, finite, but the rudder kept swinging across the middle half of its range "
                  "in the last window, at least metrics.limit_cycle_reversals times (a limit cycle or chatter, "
                  "model.md M80-M81), whatever |y| did"},
    StatusMeaning{"invalid",
                  "a sweep case that did not run: its values made a scenario that validation refused (the row "
                  "carries the reason)"},
};

/// The meaning of the status spelled `name` (status_meanings), or empty for a name none has.
[[nodiscard]] constexpr std::string_view status_meaning(std::string_view name) noexcept {
  for (const StatusMeaning& m : status_meanings)
    if (m.name == name) return m.meaning;
  return {};
}

}  // namespace trackline
