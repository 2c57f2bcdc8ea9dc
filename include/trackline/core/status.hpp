#pragma once
/// @file
/// Outcome of a simulation run: numerical trouble is a result, not an exception.

#include <cstdint>
#include <string_view>

namespace trackline {

/// How a run ended. Scoped, so it never converts to int by accident.
enum class RunStatus : std::uint8_t {
  converged,      ///< ran to the end and |w_e|, |y| ended inside the convergence band
  not_converged,  ///< ran to the end, finite, but outside the convergence band
  non_finite,     ///< a state, output or command became NaN or infinite; the run stopped
};

/// Stable lower-case name used in JSON, CSV and messages.
constexpr std::string_view to_string(RunStatus status) noexcept {
  switch (status) {
    case RunStatus::converged: return "converged";
    case RunStatus::not_converged: return "not_converged";
    case RunStatus::non_finite: return "non_finite";
  }
  return "unknown";
}

}  // namespace trackline
