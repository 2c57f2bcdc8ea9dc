#pragma once
/// @file
/// Outcome of a simulation run: numerical trouble is a result, not an exception.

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

}  // namespace trackline
